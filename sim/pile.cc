#include "sim/pile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/check.h"
#include "core/enum_names.h"
#include "core/format.h"
#include "scenes/json_archive.h"
#include "sim/heap.h"

namespace supportbench {

// The names of Recipe, one table both ways (core/enum_names.h).
constexpr EnumNames<Recipe, 10> kRecipeNames{"recipe",
                                             {{{Recipe::kDrop, "drop"},
                                               {Recipe::kStack, "stack"},
                                               {Recipe::kBridge, "bridge"},
                                               {Recipe::kCounterweight, "counterweight"},
                                               {Recipe::kShiftedMass, "shifted_mass"},
                                               {Recipe::kLeaning, "leaning"},
                                               {Recipe::kSideBySide, "side_by_side"},
                                               {Recipe::kCylinderUpright, "cylinder_upright"},
                                               {Recipe::kCylinderLying, "cylinder_lying"},
                                               {Recipe::kCradle, "cradle"}}}};

const char* RecipeName(Recipe recipe) { return kRecipeNames.Name(recipe); }

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  const double u1 = Uniform01(rng), u2 = Uniform01(rng), u3 = Uniform01(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2),
                            a * std::cos(2 * M_PI * u2), b * std::sin(2 * M_PI * u3))
      .normalized();
}

const char* FamilyName(Family family) { return family == Family::kHeap ? "heap" : "groups"; }

const char* FamilyChoiceName(FamilyChoice choice) { return kFamilyChoiceNames.Name(choice); }

FamilyChoice ParseFamilyChoice(const std::string& name) { return kFamilyChoiceNames.Parse(name); }

Family SceneFamily(std::uint64_t seed, FamilyChoice choice) {
  if (choice == FamilyChoice::kGroups) return Family::kGroups;
  if (choice == FamilyChoice::kHeap) return Family::kHeap;
  // A stream of its own: the scene's own stream stays that of its family.
  std::mt19937_64 rng(seed ^ 0x6d69786564ULL);  // "mixed"
  return Chance(rng, 0.5) ? Family::kHeap : Family::kGroups;
}

void HeapOptions::Validate() const {
  const std::pair<const char*, double> shares[] = {{"heap.cube_share", cube_share},
                                                   {"heap.brick_share", brick_share},
                                                   {"heap.board_share", board_share},
                                                   {"heap.cylinder_share", cylinder_share},
                                                   {"heap.sphere_share", sphere_share}};
  double total = 0;
  for (const auto& [field, share] : shares) {
    ThrowUnless(std::isfinite(share) && share >= 0, field, "finite and >= 0", share);
    total += share;
  }
  ThrowUnless(total > 0, "heap.*_share (sum)", "positive", total);
  ThrowUnless(std::isfinite(min_density) && min_density > 0, "heap.min_density", "> 0",
              min_density);
  ThrowUnless(std::isfinite(max_density) && max_density >= min_density, "heap.max_density",
              ">= min_density", max_density);
  ThrowUnless(std::isfinite(min_mass_kg) && min_mass_kg > 0, "heap.min_mass_kg", "> 0",
              min_mass_kg);
  ThrowUnless(std::isfinite(max_mass_kg) && max_mass_kg >= min_mass_kg, "heap.max_mass_kg",
              ">= min_mass_kg", max_mass_kg);
  ThrowUnless(off_centre_fraction >= 0 && off_centre_fraction <= 1, "heap.off_centre_fraction",
              "in [0, 1]", off_centre_fraction);
  ThrowUnless(off_centre_extent >= 0 && off_centre_extent <= 1, "heap.off_centre_extent",
              "in [0, 1]", off_centre_extent);
  ThrowUnless(std::isfinite(fill) && fill >= 0.2 && fill <= 10, "heap.fill", "in [0.2, 10]", fill);
  ThrowUnless(std::isfinite(wall_height_m) && wall_height_m > 0 && wall_height_m <= 2,
              "heap.wall_height_m", "in (0, 2]", wall_height_m);
  ThrowUnless(std::isfinite(walled_max_s) && walled_max_s > 0 && walled_max_s <= 60,
              "heap.walled_max_s", "in (0, 60] seconds", walled_max_s);
  ThrowUnless(std::isfinite(table_margin_m) && table_margin_m >= 0 && table_margin_m <= 5,
              "heap.table_margin_m", "in [0, 5]", table_margin_m);
  ThrowUnless(std::isfinite(rest_horizon_s) && rest_horizon_s >= 0 && rest_horizon_s <= 600,
              "heap.rest_horizon_s", "in [0, 600] seconds", rest_horizon_s);
  ThrowUnless(rest_rounds >= 1 && rest_rounds <= 100, "heap.rest_rounds", "in [1, 100]",
              rest_rounds);
}

void PileOptions::Validate() const {
  const std::string objects = std::to_string(min_objects) + ":" + std::to_string(max_objects);
  ThrowUnless(min_objects >= 1 && max_objects >= min_objects && max_objects <= 500,
              "objects MIN:MAX", "1 <= MIN <= MAX <= 500", objects);
  ThrowUnless(off_centre_fraction >= 0 && off_centre_fraction <= 1, "off_centre_fraction",
              "in [0, 1]", off_centre_fraction);
  ThrowUnless(settle_max_s > 0, "settle_max_s", "positive", settle_max_s);
  ThrowUnless(settle_min_s >= 0, "settle_min_s", ">= 0", settle_min_s);
  ThrowUnless(settle_quiet_s > 0, "settle_quiet_s", "positive", settle_quiet_s);
  ThrowUnless(max_attempts >= 1, "max_attempts", ">= 1", max_attempts);
  const std::string heap_range =
      "within " + std::to_string(kHeapMinObjects) + " to " + std::to_string(kHeapMaxObjects);
  ThrowUnless(family == FamilyChoice::kGroups ||
                  (min_objects >= kHeapMinObjects && max_objects <= kHeapMaxObjects),
              "objects MIN:MAX of a heap", heap_range, objects);
  heap.Validate();
  gt.Validate();
}

namespace {

// Draw order: every random draw is a statement of its own. C++ leaves the order in which a
// call's arguments are evaluated unspecified (GCC goes last to first, Clang first to last),
// so two draws in one call would make a scene depend on the compiler. Draws that used to be
// arguments of one call are made last argument first: the order GCC gave them, so that sets
// generated before keep their bytes.
constexpr double kGap = 0.0005;  // placement gap between touching objects, metres

// Objects of one recipe group in the group frame G (origin on the table top at the cell
// centre, z up); placed into the scene with the group's yaw and cell offset.
struct Group {
  std::vector<Object> objects;
};

double Friction(std::mt19937_64& rng) { return UniformIn(rng, 0.3, 0.9); }

// Mass from a density draw, kept in the household range.
double Mass(std::mt19937_64& rng, const Shape& shape) {
  return std::clamp(UniformIn(rng, 200, 900) * ShapeVolume(shape), 0.05, 2.0);
}

Object MakeObject(const std::string& id, Shape shape, const Eigen::Vector3d& p_GB, double mass_kg,
                  double friction) {
  Object o;
  o.id = id;
  o.shape = std::move(shape);
  o.position_WB = p_GB;
  o.mass_kg = mass_kg;
  o.friction = friction;
  return o;
}

// A box with a random size, mass and friction; a fraction get an off-centre mass (small
// enough that a box lying flat stays stable).
Object RandomBox(std::mt19937_64& rng, const std::string& id, const Eigen::Vector3d& lo,
                 const Eigen::Vector3d& hi, const PileOptions& options) {
  const double size_z = UniformIn(rng, lo.z(), hi.z()), size_y = UniformIn(rng, lo.y(), hi.y()),
               size_x = UniformIn(rng, lo.x(), hi.x());  // last first (draw order)
  const Eigen::Vector3d size(size_x, size_y, size_z);
  Object o = MakeObject(id, Box{size}, Eigen::Vector3d::Zero(), 0, Friction(rng));
  o.mass_kg = Mass(rng, o.shape);
  if (Chance(rng, options.off_centre_fraction)) {
    for (int k = 0; k < 3; ++k) o.p_BoBcm_B[k] = UniformIn(rng, -0.2, 0.2) * 0.5 * size[k];
  }
  return o;
}

// Stack of 2-4 boxes, each smaller than the one below and fully on it.
Group Stack(std::mt19937_64& rng, int count, const std::string& g, const PileOptions& options) {
  Group out;
  double z = 0;
  Eigen::Vector2d xy(0, 0);
  Eigen::Vector3d lo(0.10, 0.10, 0.04), hi(0.25, 0.25, 0.12);
  for (int k = 0; k < count; ++k) {
    Object o = RandomBox(rng, g + "_box" + std::to_string(k), lo, hi, options);
    const Eigen::Vector3d size = std::get<Box>(o.shape).size;
    if (k > 0) {
      const Eigen::Vector3d below = std::get<Box>(out.objects.back().shape).size;
      for (int a = 0; a < 2; ++a) {
        xy[a] = out.objects.back().position_WB[a] +
                UniformIn(rng, -0.4, 0.4) * 0.5 * (below[a] - size[a]);
      }
    }
    o.position_WB = Eigen::Vector3d(xy.x(), xy.y(), z + 0.5 * size.z() + kGap);
    z += size.z() + kGap;
    // The next box fits on this one.
    lo = Eigen::Vector3d(0.03, 0.03, 0.03);
    hi = Eigen::Vector3d(size.x() * 0.95, size.y() * 0.95, 0.12);
    lo = lo.cwiseMin(hi);
    out.objects.push_back(o);
  }
  return out;
}

// A board across two equal-height boxes.
Group Bridge(std::mt19937_64& rng, const std::string& g) {
  Group out;
  const double w = UniformIn(rng, 0.06, 0.10), h = UniformIn(rng, 0.06, 0.15);
  const double depth = UniformIn(rng, 0.08, 0.15);
  const double gap = UniformIn(rng, 0.10, 0.20);
  const double overlap = UniformIn(rng, 0.03, w);
  const double L = std::min(gap + 2 * overlap, 0.40);
  const double t = UniformIn(rng, 0.015, 0.03), bw = UniformIn(rng, 0.06, depth);
  for (int side = 0; side < 2; ++side) {
    Shape s = Box{Eigen::Vector3d(w, depth, h)};
    const double x = (side == 0 ? -1 : 1) * (0.5 * gap + 0.5 * w);
    const double friction = Friction(rng), mass = UniformIn(rng, 0.3, 2.0);
    out.objects.push_back(MakeObject(g + (side == 0 ? "_left" : "_right"), s,
                                     Eigen::Vector3d(x, 0, 0.5 * h), mass, friction));
  }
  Shape board = Box{Eigen::Vector3d(L, bw, t)};
  const double board_friction = Friction(rng), board_mass = UniformIn(rng, 0.1, 0.6);
  out.objects.push_back(MakeObject(g + "_board", board, Eigen::Vector3d(0, 0, h + kGap + 0.5 * t),
                                   board_mass, board_friction));
  return out;
}

// An overhanging board on a support box with a counterweight on its inner end. With
// `shifted` the board's centre of mass is moved over the support (counterweight not needed).
Group Counterweight(std::mt19937_64& rng, const std::string& g, bool shifted) {
  Group out;
  const double w = UniformIn(rng, 0.08, 0.12), h = UniformIn(rng, 0.06, 0.14);
  const double e = 0.5 * w;  // support edges at x = -e, +e
  const double L = UniformIn(rng, 0.28, 0.38), t = UniformIn(rng, 0.015, 0.025);
  const double bw = UniformIn(rng, 0.08, 0.12);
  const double c = e + UniformIn(rng, 0.03, 0.06);  // board centre past the right edge
  const double mb = UniformIn(rng, 0.1, 0.4);
  double cw = UniformIn(rng, 0.04, 0.07);
  const double left = std::max(c - 0.5 * L, -e) + 0.005;
  cw = std::min(cw, e - 0.005 - left);
  const double xc = left + 0.5 * cw;
  // Counterweight mass: 2.5-4 times what balances the board about the right edge.
  const double needed = mb * (c - e) / (e - xc);
  const double mc = std::clamp(needed * UniformIn(rng, 2.5, 4.0), 0.05, 2.0);
  const double support_friction = UniformIn(rng, 0.5, 0.9), support_mass = UniformIn(rng, 0.8, 2.0);
  out.objects.push_back(MakeObject(g + "_support", Box{Eigen::Vector3d(w, bw + 0.02, h)},
                                   Eigen::Vector3d(0, 0, 0.5 * h), support_mass, support_friction));
  Object board =
      MakeObject(g + "_board", Box{Eigen::Vector3d(L, bw, t)},
                 Eigen::Vector3d(c, 0, h + kGap + 0.5 * t), mb, UniformIn(rng, 0.5, 0.9));
  const double x_com = UniformIn(rng, -0.3, 0.3) * e;
  if (shifted) board.p_BoBcm_B = Eigen::Vector3d(x_com - c, 0, 0);
  out.objects.push_back(board);
  out.objects.push_back(MakeObject(g + "_weight", Box{Eigen::Vector3d(cw, std::min(cw, bw), cw)},
                                   Eigen::Vector3d(xc, 0, h + kGap + t + kGap + 0.5 * cw),
                                   std::max(mc, 1.5 * needed), UniformIn(rng, 0.5, 0.9)));
  if (out.objects.back().mass_kg > 2.0) {
    // Keep masses in range: lighten the board instead.
    out.objects.back().mass_kg = 2.0;
    out.objects[1].mass_kg = std::max(0.05, std::min(mb, 2.0 / 3.0 * (e - xc) / (c - e)));
  }
  return out;
}

// A board leaning on the top edge of a heavy box, its foot on the table.
Group Leaning(std::mt19937_64& rng, const std::string& g) {
  Group out;
  const double theta = UniformIn(rng, 25.0, 35.0) * M_PI / 180.0;
  const double frac = UniformIn(rng, 0.7, 0.85);  // where along the board the edge touches
  double h = UniformIn(rng, 0.08, 0.16);
  double L = h / (std::sin(theta) * frac);
  if (L > 0.4) {
    L = 0.4;
    h = L * std::sin(theta) * frac;
  }
  const double t = UniformIn(rng, 0.012, 0.02);
  const double sx = UniformIn(rng, 0.06, 0.12), sy = UniformIn(rng, 0.12, 0.25);
  const double bw = UniformIn(rng, 0.06, std::min(0.15, sy));
  const Eigen::Vector3d u(std::cos(theta), 0, std::sin(theta));
  const Eigen::Vector3d n(-std::sin(theta), 0, std::cos(theta));
  const double xe = h / std::tan(theta);
  const double x0 = -0.5 * (xe + sx);  // foot corner, so the group is centred
  const Eigen::Vector3d c = Eigen::Vector3d(x0, 0, kGap) + 0.5 * L * u + 0.5 * t * n;
  const double box_friction = UniformIn(rng, 0.8, 0.9), box_mass = UniformIn(rng, 0.8, 2.0);
  out.objects.push_back(MakeObject(g + "_box", Box{Eigen::Vector3d(sx, sy, h)},
                                   Eigen::Vector3d(x0 + xe + 0.5 * sx, 0, 0.5 * h), box_mass,
                                   box_friction));
  const double board_friction = UniformIn(rng, 0.8, 0.9), board_mass = UniformIn(rng, 0.05, 0.3);
  Object board =
      MakeObject(g + "_board", Box{Eigen::Vector3d(L, bw, t)}, c, board_mass, board_friction);
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()));
  out.objects.push_back(board);
  return out;
}

// 2-3 boxes in a row along x, touching or nearly.
Group SideBySide(std::mt19937_64& rng, int count, const std::string& g,
                 const PileOptions& options) {
  Group out;
  double x = 0;
  for (int k = 0; k < count; ++k) {
    Object o = RandomBox(rng, g + "_box" + std::to_string(k), Eigen::Vector3d(0.05, 0.05, 0.05),
                         Eigen::Vector3d(0.15, 0.15, 0.2), options);
    const Eigen::Vector3d size = std::get<Box>(o.shape).size;
    o.position_WB = Eigen::Vector3d(x + 0.5 * size.x(), 0, 0.5 * size.z() + kGap);
    x += size.x() + UniformIn(rng, 0.0, 0.002);
    out.objects.push_back(o);
  }
  for (Object& o : out.objects) o.position_WB.x() -= 0.5 * x;
  return out;
}

// An upright cylinder, with a box on top when `count` is 2.
Group CylinderUpright(std::mt19937_64& rng, int count, const std::string& g) {
  Group out;
  const double r = UniformIn(rng, 0.02, 0.06);
  const double height = UniformIn(rng, 0.05, std::min(0.2, 5 * r));
  Shape cyl = Cylinder{r, height};
  const double friction = Friction(rng), mass = Mass(rng, cyl);
  out.objects.push_back(
      MakeObject(g + "_cylinder", cyl, Eigen::Vector3d(0, 0, 0.5 * height + kGap), mass, friction));
  if (count == 2) {
    const double s = UniformIn(rng, 1.5 * r, 4 * r), tz = UniformIn(rng, 0.02, 0.06);
    Shape top = Box{Eigen::Vector3d(s, s, tz)};
    const double top_friction = Friction(rng), top_mass = std::min(Mass(rng, top), 1.0);
    out.objects.push_back(MakeObject(g + "_top", top,
                                     Eigen::Vector3d(0, 0, height + 2 * kGap + 0.5 * tz), top_mass,
                                     top_friction));
  }
  return out;
}

// A cylinder lying on its side (axis along the group's y).
Group CylinderLying(std::mt19937_64& rng, const std::string& g) {
  Group out;
  const double r = UniformIn(rng, 0.02, 0.06), length = UniformIn(rng, 0.06, 0.25);
  Shape cyl = Cylinder{r, length};
  const double friction = Friction(rng), mass = Mass(rng, cyl);
  Object o = MakeObject(g + "_cylinder", cyl, Eigen::Vector3d(0, 0, r + kGap), mass, friction);
  o.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()));
  out.objects.push_back(o);
  return out;
}

// A sphere resting on the inner top edges of two bars.
Group Cradle(std::mt19937_64& rng, const std::string& g) {
  Group out;
  const double r = UniformIn(rng, 0.03, 0.07);
  const double gap = UniformIn(rng, 0.6, 1.2) * r;
  const double h = UniformIn(rng, 0.03, 0.08);
  const double bx = UniformIn(rng, std::max(0.04, h), 0.1), by = UniformIn(rng, 0.1, 0.2);
  const double ms = std::clamp(UniformIn(rng, 200, 900) * ShapeVolume(Sphere{r}), 0.05, 1.0);
  for (int side = 0; side < 2; ++side) {
    const double x = (side == 0 ? -1 : 1) * (0.5 * gap + 0.5 * bx);
    const double friction = UniformIn(rng, 0.5, 0.9),
                 mass = std::min(2.0, UniformIn(rng, 2.0, 4.0) * ms);
    out.objects.push_back(MakeObject(g + (side == 0 ? "_left" : "_right"),
                                     Box{Eigen::Vector3d(bx, by, h)},
                                     Eigen::Vector3d(x, 0, 0.5 * h), mass, friction));
  }
  out.objects.push_back(MakeObject(
      g + "_sphere", Sphere{r},
      Eigen::Vector3d(0, 0, h + std::sqrt(r * r - 0.25 * gap * gap) + kGap), ms, Friction(rng)));
  return out;
}

// 1-6 boxes and cylinders with random orientations dropped above the cell centre.
Group Drop(std::mt19937_64& rng, int count, const std::string& g, const PileOptions& options) {
  Group out;
  double z = 0.01;
  for (int k = 0; k < count; ++k) {
    Object o;
    const std::string id = g + "_item" + std::to_string(k);
    if (Chance(rng, 0.7)) {
      o = RandomBox(rng, id, Eigen::Vector3d(0.03, 0.03, 0.02), Eigen::Vector3d(0.15, 0.15, 0.1),
                    options);
    } else {
      const double r = UniformIn(rng, 0.02, 0.06);
      Shape cyl = Cylinder{r, UniformIn(rng, 0.04, 0.15)};
      const double friction = Friction(rng), mass = Mass(rng, cyl);
      o = MakeObject(id, cyl, Eigen::Vector3d::Zero(), mass, friction);
    }
    o.orientation_WB = RandomRotation(rng);
    const double radius = ShapeBoundingRadius(o.shape);
    const double y = UniformIn(rng, -0.05, 0.05), x = UniformIn(rng, -0.05, 0.05);
    o.position_WB = Eigen::Vector3d(x, y, z + radius);
    z += 2 * radius + 0.005;
    out.objects.push_back(o);
  }
  return out;
}

// One planned recipe group: its recipe and object count.
struct PlannedGroup {
  Recipe recipe;
  int count;
};

// Recipes drawn until n objects are planned: each draw picks uniformly among the recipes
// whose minimum count fits the remainder, then a count within its range and the remainder.
std::vector<PlannedGroup> PlanGroups(std::mt19937_64& rng, int n) {
  struct Option {
    Recipe recipe;
    int min_count, max_count;
  };
  static const Option kOptions[] = {
      {Recipe::kDrop, 1, 6},          {Recipe::kStack, 2, 4},
      {Recipe::kBridge, 3, 3},        {Recipe::kCounterweight, 3, 3},
      {Recipe::kShiftedMass, 3, 3},   {Recipe::kLeaning, 2, 2},
      {Recipe::kSideBySide, 2, 3},    {Recipe::kCylinderUpright, 1, 2},
      {Recipe::kCylinderLying, 1, 1}, {Recipe::kCradle, 3, 3}};
  std::vector<PlannedGroup> plan;
  int remaining = n;
  while (remaining > 0) {
    std::vector<Option> fit;
    for (const Option& o : kOptions) {
      if (o.min_count <= remaining) fit.push_back(o);
    }
    const Option& pick = fit[UniformInt(rng, 0, static_cast<int>(fit.size()) - 1)];
    const int count = UniformInt(rng, pick.min_count, std::min(pick.max_count, remaining));
    plan.push_back({pick.recipe, count});
    remaining -= count;
  }
  return plan;
}

// The objects of one planned group named g (ids "<g>_..."), in the group's frame.
Group DrawGroup(std::mt19937_64& rng, const PlannedGroup& planned, const std::string& g,
                const PileOptions& options) {
  switch (planned.recipe) {
    case Recipe::kDrop:
      return Drop(rng, planned.count, g, options);
    case Recipe::kStack:
      return Stack(rng, planned.count, g, options);
    case Recipe::kBridge:
      return Bridge(rng, g);
    case Recipe::kCounterweight:
      return Counterweight(rng, g, false);
    case Recipe::kShiftedMass:
      return Counterweight(rng, g, true);
    case Recipe::kLeaning:
      return Leaning(rng, g);
    case Recipe::kSideBySide:
      return SideBySide(rng, planned.count, g, options);
    case Recipe::kCylinderUpright:
      return CylinderUpright(rng, planned.count, g);
    case Recipe::kCylinderLying:
      return CylinderLying(rng, g);
    case Recipe::kCradle:
      return Cradle(rng, g);
  }
  return Group{};
}

// The static table "table" under a grid of cols x rows cells of cell_m, with 5 cm to spare
// on each side; top face at z = 0, 4 cm thick, friction 0.8.
Object GridTable(int cols, int rows, double cell_m) {
  Object table;
  table.id = "table";
  table.shape = Box{Eigen::Vector3d(cols * cell_m + 0.1, rows * cell_m + 0.1, 0.04)};
  table.position_WB = Eigen::Vector3d(0, 0, -0.02);
  table.is_static = true;
  table.friction = 0.8;
  return table;
}

}  // namespace

PileDraw DrawPile(std::mt19937_64& rng, const PileOptions& options) {
  PileDraw out;
  const int n = UniformInt(rng, options.min_objects, options.max_objects);
  // Recipes until the object count is reached; a drop group fills any remainder.
  const std::vector<PlannedGroup> plan = PlanGroups(rng, n);

  // A table with one cell per group, in a grid as square as possible.
  const int groups = static_cast<int>(plan.size());
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(groups))));
  const int rows = (groups + cols - 1) / cols;
  const double cell = options.cell_m;
  out.scene.objects.push_back(GridTable(cols, rows, cell));

  // Each group in its cell, turned by a random yaw about the cell centre.
  for (int k = 0; k < groups; ++k) {
    const Group group = DrawGroup(rng, plan[k], "g" + std::to_string(k), options);
    const Eigen::Vector3d p_WG((k % cols - 0.5 * (cols - 1)) * cell,
                               (k / cols - 0.5 * (rows - 1)) * cell, 0);
    const Eigen::Quaterniond R_WG(
        Eigen::AngleAxisd(UniformIn(rng, 0, 2 * M_PI), Eigen::Vector3d::UnitZ()));
    for (Object o : group.objects) {
      o.position_WB = p_WG + R_WG * o.position_WB;
      o.orientation_WB = (R_WG * o.orientation_WB).normalized();
      out.scene.objects.push_back(o);
    }
    out.recipes.push_back(plan[k].recipe);
  }
  return out;
}

SettleOptions PileSettleOptions(const PileOptions& options) {
  SettleOptions settle;
  settle.min_s = options.settle_min_s;
  settle.max_s = options.settle_max_s;
  settle.quiet_s = options.settle_quiet_s;
  settle.explode_speed_mps = options.explode_speed_mps;
  settle.gt = options.gt;
  return settle;
}

bool CountReject(const SettleResult& result, RejectCounts* rejects) {
  switch (result.status) {
    case SettleStatus::kSettled:
      return true;
    case SettleStatus::kExploded:
      ++rejects->exploded;
      break;
    case SettleStatus::kOffTable:
      ++rejects->off_table;
      break;
    case SettleStatus::kNotSettled:
      ++rejects->not_settled;
      break;
    case SettleStatus::kNotAtRest:
      ++rejects->not_at_rest;
      break;
  }
  return false;
}

std::string PileOptionsJson(const PileOptions& options) { return ToJson(options).dump(2); }

}  // namespace supportbench
