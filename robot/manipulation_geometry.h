// Geometry shared by the manipulation stages (robot/safe_manipulation.cc, robot/motion_plan.cc):
// palm frames, object extents along world directions, the hand box of robot/armar.urdf.
//
// Frames: W world (table top z = 0, gravity -z_W), P palm (+z palm normal, +x fingers).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/ud.h"

namespace supportbench::manipulation {

// Hand box (robot/armar.urdf): 0.14 m along the fingers, 0.09 m across, 0.03 m thick, behind
// the palm surface.
constexpr double kHandHalfLength_m = 0.07;
constexpr double kHandHalfWidth_m = 0.045;
constexpr double kHandThickness_m = 0.03;

// "(x, y, z)" with millimetre precision, for messages.
inline std::string Str(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// Palm frame from its normal z_P and finger direction x_P (made orthogonal to z_P).
inline Eigen::Isometry3d PalmFrame(const Eigen::Vector3d& p_W, const Eigen::Vector3d& z_P,
                                   const Eigen::Vector3d& x_hint) {
  const Eigen::Vector3d z = z_P.normalized();
  const Eigen::Vector3d x = (x_hint - x_hint.dot(z) * z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = p_W;
  return X;
}

// The horizontal unit vector at yaw_rad from +x_W.
inline Eigen::Vector3d Yaw(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad), 0}; }

// Fingers of a palm facing horizontally along n: horizontal and across n, pointing along +x_W
// (away from the robot) at yaw 0, turned about n by yaw_rad.
inline Eigen::Vector3d Fingers(const Eigen::Vector3d& n, double yaw_rad) {
  Eigen::Vector3d f = Eigen::Vector3d::UnitZ().cross(n).normalized();
  if (f.x() < 0 || (f.x() == 0 && f.y() < 0)) f = -f;
  return Eigen::AngleAxisd(yaw_rad, n.normalized()) * f;
}

// Extent of an object along a world direction d_W from its origin.
inline double Extent(const Object& o, const Eigen::Vector3d& d_W) {
  return ShapeSupport(o.shape, o.orientation_WB.inverse() * d_W);
}

// Lowest / highest world z of an object.
inline double MinZ(const Object& o) {
  return o.position_WB.z() - Extent(o, -Eigen::Vector3d::UnitZ());
}
inline double MaxZ(const Object& o) {
  return o.position_WB.z() + Extent(o, Eigen::Vector3d::UnitZ());
}

// Whether p lies inside the convex counter-clockwise polygon (a footprint from
// ProjectToGround, world x and y), or within `margin` outside it (a negative margin demands
// that much depth inside).
inline bool Inside(const Polygon2& poly, const Eigen::Vector2d& p, double margin = 0) {
  if (poly.size() < 3) return false;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d e = (b - a).normalized();
    // Signed distance to the left of edge a->b (inside for a CCW polygon).
    if (e.x() * (p - a).y() - e.y() * (p - a).x() < -margin) return false;
  }
  return true;
}

// The hand's box pose (robot/armar.urdf: behind the palm surface) at palm pose X_WP.
inline Eigen::Isometry3d HandBoxPose(const Eigen::Isometry3d& X_WP) {
  return X_WP * Eigen::Translation3d(0, 0, -kHandThickness_m / 2);
}

// A part of the arm rigid with the palm behind the hand (robot/armar.urdf's ft_* link: no
// joint moves it against the palm), its shape at X_PS in the palm frame P.
struct WristPart {
  const char* name;
  Shape shape;
  Eigen::Isometry3d X_PS;
};

// The wrist parts rigid with the palm (robot/armar.urdf ft_left / ft_right collision shapes):
// the sensor box just past the hand's heel (0.015 x 0.076 x 0.042 m, from 3 mm to 45 mm behind
// the palm surface) and the sphere at the wrist centre (r 0.015 m). Wherever the hand is, they
// are there in every arm posture; the wrist's moving links are not among them.
inline const std::vector<WristPart>& WristParts() {
  static const std::vector<WristPart> parts = [] {
    const auto at = [](double x, double y, double z) {
      return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
    };
    return std::vector<WristPart>{
        {"sensor", Box{Eigen::Vector3d(0.015, 0.076, 0.042)}, at(-0.0775, 0, -0.024)},
        {"wrist centre", Sphere{0.015}, at(-0.115, 0, -0.015)}};
  }();
  return parts;
}

}  // namespace supportbench::manipulation
