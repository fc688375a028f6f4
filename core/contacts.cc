#include "core/contacts.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "core/format.h"

namespace supportbench {
namespace {

// A shape placed in the world, with its support function in world coordinates.
struct Placed {
  Placed(const Shape* s, const Eigen::Isometry3d& X)
      : shape(s), X_W(X), R_T(X.linear().transpose()) {
    p_W = X.translation();
  }
  const Shape* shape;
  Eigen::Isometry3d X_W;
  Eigen::Matrix3d R_T;  // world-to-body rotation, cached
  Eigen::Vector3d p_W;
  // h(n) = max over the placed shape of x . n.
  double Support(const Eigen::Vector3d& n_W) const {
    return n_W.dot(p_W) + ShapeSupport(*shape, R_T * n_W);
  }
  Eigen::Vector3d SupportPoint(const Eigen::Vector3d& n_W) const {
    return X_W * ShapeSupportPoint(*shape, R_T * n_W);
  }
};

// Gap along unit n from a toward b: min over b of x.n minus max over a of x.n.
double Gap(const Placed& a, const Placed& b, const Eigen::Vector3d& n) {
  return -a.Support(n) - b.Support(-n);
}

bool IsBox(const Shape& s) { return std::holds_alternative<Box>(s); }

// Axes of a shape that can be the direction of least overlap: box face normals,
// a cylinder's axis.
void ShapeAxes(const Placed& p, std::vector<Eigen::Vector3d>* axes) {
  if (IsBox(*p.shape)) {
    for (int i = 0; i < 3; ++i) axes->push_back(p.X_W.linear().col(i));
  } else if (std::holds_alternative<Cylinder>(*p.shape)) {
    axes->push_back(p.X_W.linear().col(2));
  }
}

// Unit directions spread evenly over the sphere (Fibonacci lattice), computed once.
const std::vector<Eigen::Vector3d>& SphereSamples() {
  static const std::vector<Eigen::Vector3d> samples = [] {
    constexpr int kCount = 128;
    std::vector<Eigen::Vector3d> out;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kCount; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / kCount;
      const double r = std::sqrt(1.0 - z * z);
      out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    return out;
  }();
  return samples;
}

// Pattern search on the unit sphere for a local maximum of the gap, from n. The gap of two
// boxes apart is piecewise linear: along a ridge between two pieces the search can crawl at
// a tiny step for millions of moves (42 s for one pair of boxes 0.3 m apart), so it stops
// after kMaxRefineMoves accepted moves, at the best direction found (a lower bound on the
// distance, off by less than the gap change of the last moves).
constexpr int kMaxRefineMoves = 4000;
Eigen::Vector3d Refine(const Placed& a, const Placed& b, Eigen::Vector3d n, double* gap) {
  double best = Gap(a, b, n);
  double step = 0.03;
  int accepted = 0;
  while (step > 1e-10 && accepted < kMaxRefineMoves) {
    // Tangent basis at n.
    const Eigen::Vector3d t1 = n.unitOrthogonal();
    const Eigen::Vector3d t2 = n.cross(t1);
    bool improved = false;
    const double h = std::sqrt(0.5);
    const std::array<Eigen::Vector3d, 8> moves = {
        t1, -t1, t2, -t2, h * (t1 + t2), h * (t1 - t2), h * (t2 - t1), -h * (t1 + t2)};
    for (const Eigen::Vector3d& t : moves) {
      const Eigen::Vector3d m = (n + step * t).normalized();
      const double g = Gap(a, b, m);
      if (g > best + 1e-15) {
        best = g;
        n = m;
        improved = true;
        ++accepted;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  *gap = best;
  return n;
}

}  // namespace

Separation ComputeSeparation(const Shape& shape_a, const Eigen::Isometry3d& X_WA,
                             const Shape& shape_b, const Eigen::Isometry3d& X_WB,
                             const Eigen::Vector3d& hint_W) {
  const Placed a{&shape_a, X_WA};
  const Placed b{&shape_b, X_WB};
  const bool both_boxes = IsBox(shape_a) && IsBox(shape_b);

  // Candidate directions: each shape's axes, their cross products (the 15 SAT axes for
  // two boxes), and for round shapes the centre line and its parts across each axis.
  std::vector<Eigen::Vector3d> axes_a, axes_b, candidates;
  ShapeAxes(a, &axes_a);
  ShapeAxes(b, &axes_b);
  for (const auto& u : axes_a) candidates.push_back(u);
  for (const auto& u : axes_b) candidates.push_back(u);
  for (const auto& u : axes_a) {
    for (const auto& v : axes_b) {
      const Eigen::Vector3d c = u.cross(v);
      if (c.norm() > 1e-9) candidates.push_back(c.normalized());
    }
  }
  if (hint_W.norm() > 1e-12) candidates.push_back(hint_W.normalized());
  const Eigen::Vector3d d = X_WB.translation() - X_WA.translation();
  if (!both_boxes) {
    if (d.norm() > 1e-12) candidates.push_back(d.normalized());
    for (const auto* axes : {&axes_a, &axes_b}) {
      for (const auto& u : *axes) {
        const Eigen::Vector3d perp = d - d.dot(u) * u;
        if (perp.norm() > 1e-12) candidates.push_back(perp.normalized());
      }
    }
  }

  // Best candidate with either sign.
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
  double best_gap = -std::numeric_limits<double>::infinity();
  auto consider = [&](const Eigen::Vector3d& n) {
    for (const Eigen::Vector3d& m : std::array<Eigen::Vector3d, 2>{n, -n}) {
      const double g = Gap(a, b, m);
      if (g > best_gap) {
        best_gap = g;
        best_n = m;
      }
    }
  };
  for (const auto& n : candidates) consider(n);

  // Two boxes: the SAT axes hold the exact answer when they overlap. Apart, and for
  // round shapes, search the sphere and refine the best few local maxima.
  if (!both_boxes || best_gap > 0) {
    std::vector<std::pair<double, Eigen::Vector3d>> starts;
    for (const auto& n : candidates) {
      starts.push_back({Gap(a, b, n), n});
      starts.push_back({Gap(a, b, -n), -n});
    }
    for (const auto& n : SphereSamples()) starts.push_back({Gap(a, b, n), n});
    const size_t keep = std::min<size_t>(2, starts.size());
    std::partial_sort(starts.begin(), starts.begin() + keep, starts.end(),
                      [](const auto& x, const auto& y) { return x.first > y.first; });
    for (size_t i = 0; i < keep; ++i) {
      double g = 0;
      const Eigen::Vector3d n = Refine(a, b, starts[i].second, &g);
      if (g > best_gap + 1e-14) {
        best_gap = g;
        best_n = n;
      }
    }
  }

  Separation out;
  out.distance_m = best_gap;
  out.normal_W = best_n;
  out.p_WA = a.SupportPoint(best_n);
  out.p_WB = b.SupportPoint(-best_n);
  return out;
}

namespace {

// FCL geometry for a primitive, optionally grown by `inflate` on every side.
std::shared_ptr<fcl::CollisionGeometryd> MakeFclShape(const Shape& shape, double inflate) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    const Eigen::Vector3d s = box->size + Eigen::Vector3d::Constant(2 * inflate);
    return std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z());
  }
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    return std::make_shared<fcl::Cylinderd>(cyl->radius + inflate, cyl->height + 2 * inflate);
  }
  return std::make_shared<fcl::Sphered>(std::get<Sphere>(shape).radius + inflate);
}

// Broad-phase callback: collect the index pairs whose inflated AABBs overlap.
struct PairCollector {
  std::vector<std::pair<int, int>> pairs;
};
bool CollectPair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* collector = static_cast<PairCollector*>(data);
  const int i = static_cast<int>(reinterpret_cast<intptr_t>(o1->getUserData()));
  const int j = static_cast<int>(reinterpret_cast<intptr_t>(o2->getUserData()));
  collector->pairs.emplace_back(std::min(i, j), std::max(i, j));
  return false;  // keep going
}

}  // namespace

std::vector<Contact> ComputeContacts(const Scene& scene, const ContactOptions& options) {
  if (!(options.margin_m >= 0 && options.margin_m <= kMaxContactMargin_m)) {
    throw std::invalid_argument("contact margin must be in [0, " +
                                ExactNumber(kMaxContactMargin_m) + "] m, got " +
                                ExactNumber(options.margin_m));
  }
  const int n = static_cast<int>(scene.objects.size());
  std::vector<Eigen::Isometry3d> poses(n);
  for (int i = 0; i < n; ++i) poses[i] = scene.objects[i].X_WB();

  // Broad phase: a dynamic AABB tree over shapes grown by half the margin, so any two
  // objects within the margin have overlapping boxes.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> broad(n);
  std::vector<fcl::CollisionObjectd*> broad_ptrs(n);
  for (int i = 0; i < n; ++i) {
    broad[i] = std::make_unique<fcl::CollisionObjectd>(
        MakeFclShape(scene.objects[i].shape, 0.5 * options.margin_m + 1e-9), poses[i]);
    broad[i]->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    broad[i]->computeAABB();
    broad_ptrs[i] = broad[i].get();
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(broad_ptrs);
  manager.setup();
  PairCollector collector;
  manager.collide(&collector, CollectPair);
  std::sort(collector.pairs.begin(), collector.pairs.end());
  collector.pairs.erase(std::unique(collector.pairs.begin(), collector.pairs.end()),
                        collector.pairs.end());

  // Narrow phase: FCL signed distance on the exact primitives filters the candidates;
  // the exact separation then gives the plane normal and the distance used.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> exact(n);
  for (int i = 0; i < n; ++i) {
    exact[i] =
        std::make_unique<fcl::CollisionObjectd>(MakeFclShape(scene.objects[i].shape, 0), poses[i]);
  }
  // FCL's signed distance runs EPA, which asserts on some penetrating round pairs in
  // FCL 0.7: ask FCL whether a pair collides first and measure only pairs that do not.
  fcl::CollisionRequestd collide_request(1, /*enable_contact=*/false);
  fcl::DistanceRequestd distance_request(/*enable_nearest_points=*/true,
                                         /*enable_signed_distance=*/false, 0.0, 0.0,
                                         /*distance_tolerance=*/1e-9, fcl::GST_LIBCCD);
  std::vector<Contact> contacts;
  for (const auto& [i, j] : collector.pairs) {
    if (scene.objects[i].is_static && scene.objects[j].is_static) continue;
    fcl::CollisionResultd collide_result;
    fcl::collide(exact[i].get(), exact[j].get(), collide_request, collide_result);
    Eigen::Vector3d hint = Eigen::Vector3d::Zero();
    if (!collide_result.isCollision()) {
      fcl::DistanceResultd result;
      fcl::distance(exact[i].get(), exact[j].get(), distance_request, result);
      // FCL's distance on round shapes is only good to ~0.2 mm: keep a slack before the
      // exact test below decides.
      if (result.min_distance > options.margin_m + 1e-3) continue;
      hint = result.nearest_points[1] - result.nearest_points[0];
    }
    const Separation sep =
        ComputeSeparation(scene.objects[i].shape, poses[i], scene.objects[j].shape, poses[j], hint);
    if (sep.distance_m > options.margin_m) continue;
    Contact c;
    c.a = i;
    c.b = j;
    c.distance_m = sep.distance_m;
    c.normal_W = sep.normal_W;
    c.p_WA = sep.p_WA;
    c.p_WB = sep.p_WB;
    c.p_WPlane = 0.5 * (sep.p_WA + sep.p_WB);
    contacts.push_back(c);
  }
  return contacts;
}

// FCL collision of `a` grown by margin_m (its faces moved out, covering the Minkowski sum with
// a ball of radius margin_m) rules most pairs out; pairs it keeps that do not overlap get
// FCL's GJK distance (good to ~0.2 mm on round shapes, see ComputeContacts).
bool WithinDistance(const Shape& shape_a, const Eigen::Isometry3d& X_WA, const Shape& shape_b,
                    const Eigen::Isometry3d& X_WB, double margin_m) {
  const double m = std::max(0.0, margin_m);
  const fcl::CollisionObjectd grown(MakeFclShape(shape_a, m), X_WA);
  const fcl::CollisionObjectd a(MakeFclShape(shape_a, 0), X_WA);
  const fcl::CollisionObjectd b(MakeFclShape(shape_b, 0), X_WB);
  const fcl::CollisionRequestd request(1, /*enable_contact=*/false);
  fcl::CollisionResultd near, overlap;
  fcl::collide(&grown, &b, request, near);
  if (!near.isCollision()) return false;
  fcl::collide(&a, &b, request, overlap);
  if (overlap.isCollision()) return true;
  const fcl::DistanceRequestd distance_request(false, false, 0.0, 0.0, 1e-9, fcl::GST_LIBCCD);
  fcl::DistanceResultd distance;
  fcl::distance(&a, &b, distance_request, distance);
  return distance.min_distance < m;
}

}  // namespace supportbench
