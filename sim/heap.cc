#include "sim/heap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace supportbench {
namespace {

// Draw order: every random draw is a statement of its own. C++ leaves the order in which a
// call's arguments are evaluated unspecified (GCC goes last to first, Clang first to last),
// so two draws in one call would make a scene depend on the compiler. Draws that used to be
// arguments of one call are made last argument first: the order GCC gave them, so that sets
// generated before keep their bytes.
constexpr double kDropGap_m = 0.003;  // clearance between bounding spheres at the drop
constexpr double kWallThickness_m = 0.02;

enum class HeapItem { kCube, kBrick, kBoard, kCylinder, kSphere };

// The names of HeapItem, one table both ways (core/enum_names.h).
constexpr EnumNames<HeapItem, 5> kHeapItemNames{"heap item",
                                                {{{HeapItem::kCube, "cube"},
                                                  {HeapItem::kBrick, "brick"},
                                                  {HeapItem::kBoard, "board"},
                                                  {HeapItem::kCylinder, "cylinder"},
                                                  {HeapItem::kSphere, "sphere"}}}};

const char* HeapItemName(HeapItem item) { return kHeapItemNames.Name(item); }

// One kind, drawn with the options' shares.
HeapItem DrawItem(std::mt19937_64& rng, const HeapOptions& h) {
  const double shares[] = {h.cube_share, h.brick_share, h.board_share, h.cylinder_share,
                           h.sphere_share};
  double total = 0;
  for (double s : shares) total += s;
  double u = Uniform01(rng) * total;
  for (int k = 0; k < 4; ++k) {
    if (u < shares[k]) return static_cast<HeapItem>(k);
    u -= shares[k];
  }
  return HeapItem::kSphere;
}

// A box of sorted extents long >= mid >= short along x, y, z.
Shape DrawBoxShape(std::mt19937_64& rng, HeapItem item) {
  if (item == HeapItem::kCube) {
    const double s = UniformIn(rng, 0.04, 0.10);
    return Box{Eigen::Vector3d(s, s, s)};
  }
  if (item == HeapItem::kBoard) {
    const double length = UniformIn(rng, 0.12, 0.30), width = UniformIn(rng, 0.05, 0.12);
    return Box{Eigen::Vector3d(length, width, UniformIn(rng, 0.01, 0.02))};
  }
  const double length = UniformIn(rng, 0.08, 0.20), mid = UniformIn(rng, 0.04, 0.10);
  return Box{Eigen::Vector3d(length, mid, UniformIn(rng, 0.03, std::min(mid, 0.07)))};
}

// Shape, mass, centre of mass and friction of one object; the pose comes later.
Object DrawHeapObject(std::mt19937_64& rng, HeapItem item, const std::string& id,
                      const HeapOptions& h) {
  Object o;
  o.id = id;
  switch (item) {
    case HeapItem::kCylinder:
      o.shape = Cylinder{UniformIn(rng, 0.02, 0.05), UniformIn(rng, 0.04, 0.18)};
      break;
    case HeapItem::kSphere:
      o.shape = Sphere{UniformIn(rng, 0.025, 0.06)};
      break;
    default:
      o.shape = DrawBoxShape(rng, item);
      break;
  }
  const double density = UniformIn(rng, h.min_density, h.max_density);
  o.mass_kg = std::clamp(density * ShapeVolume(o.shape), h.min_mass_kg, h.max_mass_kg);
  o.friction = UniformIn(rng, 0.3, 0.9);
  // Off-centre mass for some boxes and cylinders (a ball's would only make it roll).
  if (item != HeapItem::kSphere && Chance(rng, h.off_centre_fraction)) {
    Eigen::Vector3d half;
    if (const auto* box = std::get_if<Box>(&o.shape)) {
      half = 0.5 * box->size;
    } else {
      const Cylinder& c = std::get<Cylinder>(o.shape);
      half = Eigen::Vector3d(c.radius, c.radius, 0.5 * c.height);
    }
    for (int k = 0; k < 3; ++k) {
      o.p_BoBcm_B[k] = UniformIn(rng, -h.off_centre_extent, h.off_centre_extent) * half[k];
    }
  }
  return o;
}

// Orientation at the drop: bricks and cubes tumble freely; boards fall roughly flat (tilted
// up to 30 degrees); cylinders fall upright or lying (half each); spheres as they are.
Eigen::Quaterniond DrawDropOrientation(std::mt19937_64& rng, HeapItem item) {
  const Eigen::Quaterniond yaw(
      Eigen::AngleAxisd(UniformIn(rng, 0, 2 * M_PI), Eigen::Vector3d::UnitZ()));
  const double tilt_axis = UniformIn(rng, 0, 2 * M_PI);
  const Eigen::Vector3d axis(std::cos(tilt_axis), std::sin(tilt_axis), 0);
  switch (item) {
    case HeapItem::kCube:
    case HeapItem::kBrick:
      return RandomRotation(rng);
    case HeapItem::kBoard:
      return (Eigen::AngleAxisd(UniformIn(rng, 0, 30) * M_PI / 180, axis) * yaw).normalized();
    case HeapItem::kCylinder: {
      const bool lying = Chance(rng, 0.5);
      const Eigen::Quaterniond base =
          lying ? Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()))
                : Eigen::Quaterniond::Identity();
      return (Eigen::AngleAxisd(UniformIn(rng, 0, 10) * M_PI / 180, axis) * yaw * base)
          .normalized();
    }
    case HeapItem::kSphere:
      break;
  }
  return Eigen::Quaterniond::Identity();
}

// Area an object covers lying on its largest face, and its largest horizontal extent.
double Footprint(const Shape& shape) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    Eigen::Vector3d s = box->size;
    std::sort(s.data(), s.data() + 3);
    return s[1] * s[2];
  }
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    return 2 * c->radius * std::max(2 * c->radius, c->height);
  }
  const double d = 2 * std::get<Sphere>(shape).radius;
  return d * d;
}

double LongestExtent(const Shape& shape) {
  if (const auto* box = std::get_if<Box>(&shape)) return box->size.maxCoeff();
  if (const auto* c = std::get_if<Cylinder>(&shape)) return std::max(2 * c->radius, c->height);
  return 2 * std::get<Sphere>(shape).radius;
}

// Drop positions in order: a uniform spot in the region (kept inside by the object's
// bounding radius where it fits), as low as it goes without its bounding sphere meeting
// those of the objects dropped before it (or the table).
void PlaceDrops(std::mt19937_64& rng, double half_region_m, std::vector<Object>* objects) {
  std::vector<double> radius;
  for (Object& o : *objects) {
    const double r = ShapeBoundingRadius(o.shape);
    const double room = std::max(0.0, half_region_m - r);
    const double y = UniformIn(rng, -room, room),
                 x = UniformIn(rng, -room, room);  // last first (draw order)
    const Eigen::Vector2d xy(x, y);
    double z = r + kDropGap_m;
    for (std::size_t j = 0; j < radius.size(); ++j) {
      const Object& below = (*objects)[j];
      const double reach = r + radius[j] + kDropGap_m;
      const double d = (xy - below.position_WB.head<2>()).norm();
      if (d < reach) z = std::max(z, below.position_WB.z() + std::sqrt(reach * reach - d * d));
    }
    o.position_WB = Eigen::Vector3d(xy.x(), xy.y(), z);
    radius.push_back(r);
  }
}

// A static box.
Object StaticBox(const std::string& id, const Eigen::Vector3d& size, const Eigen::Vector3d& p) {
  Object o;
  o.id = id;
  o.shape = Box{size};
  o.position_WB = p;
  o.is_static = true;
  o.friction = 0.8;
  return o;
}

}  // namespace

PileDraw DrawHeap(std::mt19937_64& rng, const PileOptions& options) {
  const HeapOptions& h = options.heap;
  PileDraw out;
  out.family = Family::kHeap;
  const int n = UniformInt(rng, options.min_objects, options.max_objects);

  // The objects, in drop order; ids name the kind and the drop index.
  std::vector<Object> objects;
  std::vector<HeapItem> items;
  double footprint = 0, longest = 0;
  for (int k = 0; k < n; ++k) {
    const HeapItem item = DrawItem(rng, h);
    char id[32];
    std::snprintf(id, sizeof(id), "%s%02d", HeapItemName(item), k);
    objects.push_back(DrawHeapObject(rng, item, id, h));
    objects.back().orientation_WB = DrawDropOrientation(rng, item);
    items.push_back(item);
    footprint += Footprint(objects.back().shape);
    longest = std::max(longest, LongestExtent(objects.back().shape));
  }

  // The region: summed footprint / fill, at least as wide as the longest object.
  const double region = std::max(1.05 * longest, std::sqrt(footprint / h.fill));
  const double half = 0.5 * region;
  PlaceDrops(rng, half, &objects);

  // Table (top face at z = 0), the four walls around the region, then the objects.
  const double table = region + 2 * h.table_margin_m;
  Object top =
      StaticBox("table", Eigen::Vector3d(table, table, 0.04), Eigen::Vector3d(0, 0, -0.02));
  out.scene.objects.push_back(top);
  const double wall_z = 0.5 * h.wall_height_m, reach = half + 0.5 * kWallThickness_m;
  const double span = region + 2 * kWallThickness_m;
  const std::string prefix = kHeapWallPrefix;
  out.scene.objects.push_back(StaticBox(prefix + "xn",
                                        Eigen::Vector3d(kWallThickness_m, span, h.wall_height_m),
                                        Eigen::Vector3d(-reach, 0, wall_z)));
  out.scene.objects.push_back(StaticBox(prefix + "xp",
                                        Eigen::Vector3d(kWallThickness_m, span, h.wall_height_m),
                                        Eigen::Vector3d(reach, 0, wall_z)));
  out.scene.objects.push_back(StaticBox(prefix + "yn",
                                        Eigen::Vector3d(span, kWallThickness_m, h.wall_height_m),
                                        Eigen::Vector3d(0, -reach, wall_z)));
  out.scene.objects.push_back(StaticBox(prefix + "yp",
                                        Eigen::Vector3d(span, kWallThickness_m, h.wall_height_m),
                                        Eigen::Vector3d(0, reach, wall_z)));
  for (Object& o : objects) out.scene.objects.push_back(std::move(o));
  return out;
}

bool SettleHeap(const Scene& drawn, const PileOptions& options, Scene* settled,
                RejectCounts* rejects, bool* creeping) {
  // The drop, inside the walls: it only has to form the heap, so a heap still creeping when
  // the walled time is up goes on; an explosion or a fall ends the draw.
  SettleOptions settle = PileSettleOptions(options);
  SettleOptions walled_settle = settle;
  walled_settle.max_s = std::min(settle.max_s, options.heap.walled_max_s);
  walled_settle.min_s = std::min(settle.min_s, walled_settle.max_s);
  walled_settle.quiet_s = std::min(settle.quiet_s, walled_settle.max_s);
  SettleResult walled = SettleOnce(drawn, walled_settle);
  if (walled.status != SettleStatus::kNotSettled && !CountReject(walled, rejects)) return false;

  // The walls removed, the heap settles again. Objects that still creep slowly at max_s
  // (rolling balls and cylinders, boards sliding by millimetres) are left to the rest check.
  Scene unwalled = walled.scene;
  unwalled.objects.erase(std::remove_if(unwalled.objects.begin(), unwalled.objects.end(),
                                        [](const Object& o) {
                                          return o.is_static && o.id.rfind(kHeapWallPrefix, 0) == 0;
                                        }),
                         unwalled.objects.end());
  SettleResult result = SettleOnce(unwalled, settle);
  *creeping = result.status == SettleStatus::kNotSettled;
  if (!*creeping && !CountReject(result, rejects)) return false;
  *settled = std::move(result.scene);
  return true;
}

}  // namespace supportbench
