#include "robot/hazard_kind.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/ud.h"
#include "robot/manipulation_geometry.h"
#include "robot/secure_pose.h"

namespace supportbench {
namespace {

using manipulation::Inside;
using manipulation::MaxZ;
using manipulation::MinZ;
using Vec2 = Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

Polygon2 Footprint(const Object& o) { return ProjectToGround(o, Eigen::Vector3d(0, 0, -1), 48); }

// The convex hull of points, counter-clockwise (Andrew's monotone chain); fewer than three
// distinct points give a degenerate polygon that Inside() rejects.
Polygon2 ConvexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  Polygon2 hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// S's centre of mass projected onto the table plane.
Vec2 CentreOfMass2(const Object& o) {
  const Eigen::Vector3d c = o.X_WB() * o.p_BoBcm_B;
  return {c.x(), c.y()};
}

// Whether S's centre of mass lies over the support polygon of its supporters other than T.
bool OverSupporters(const Scene& scene, int secured, int target, const SecurePoseConfig& c) {
  const Object& S = scene.objects[secured];
  const Polygon2 foot_S = Footprint(S);
  std::vector<Polygon2> supporters;
  const double bottom = MinZ(S);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == secured || j == target) continue;
    if (std::abs(MaxZ(scene.objects[j]) - bottom) < c.supporter_band_m) {
      supporters.push_back(Footprint(scene.objects[j]));
    }
  }
  std::vector<Vec2> points;
  for (const Polygon2& piece : IntersectWith(foot_S, supporters)) {
    points.insert(points.end(), piece.begin(), piece.end());
  }
  return Inside(ConvexHull(std::move(points)), CentreOfMass2(S));
}

}  // namespace

double TiltFromLevel_deg(const Object& S) {
  const Eigen::Matrix3d R_WB = S.orientation_WB.toRotationMatrix();
  if (std::holds_alternative<Box>(S.shape)) {
    // The most upward face normal's angle from +z_W.
    const double up = R_WB.row(2).cwiseAbs().maxCoeff();
    return std::acos(std::clamp(up, -1.0, 1.0)) * 180.0 / kPi;
  }
  if (std::holds_alternative<Cylinder>(S.shape)) {
    const double from_vertical =
        std::acos(std::clamp(std::abs(R_WB(2, 2)), 0.0, 1.0)) * 180.0 / kPi;
    return std::min(from_vertical, 90.0 - from_vertical);
  }
  return 0.0;
}

HazardKind ClassifyHazard(const Scene& scene, int secured, int target,
                          const SecurePoseConfig& config) {
  const Object& S = scene.objects[secured];
  const Object& T = scene.objects[target];
  if (MinZ(S) >= MaxZ(T) - config.supporter_band_m && Inside(Footprint(T), CentreOfMass2(S))) {
    return HazardKind::kStacked;
  }
  if (TiltFromLevel_deg(S) > config.lean_deg) return HazardKind::kLeaning;
  if (!OverSupporters(scene, secured, target, config)) return HazardKind::kOverhanging;
  return HazardKind::kOther;
}

HazardKind ClassifyHazard(const Scene& scene, int secured, int target) {
  return ClassifyHazard(scene, secured, target, SecurePoseConfig{});
}

}  // namespace supportbench
