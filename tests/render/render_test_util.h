// Shared fixtures of the render tests: small analytic scenes and an exact ray caster.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "core/geometry.h"
#include "scenes/camera.h"

namespace supportbench::test {

inline Object MakeBox(const std::string& id, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& position,
                      const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity(),
                      bool is_static = false) {
  Object o;
  o.id = id;
  o.shape = Box{size};
  o.position_WB = position;
  o.orientation_WB = q;
  o.mass_kg = is_static ? 0 : 1;
  o.is_static = is_static;
  return o;
}

// A 1.2 m x 0.8 m static table whose top is the plane z = 0.
inline Object MakeTable() {
  return MakeBox("table", {1.2, 0.8, 0.05}, {0, 0, -0.025}, Eigen::Quaterniond::Identity(), true);
}

// A camera at p_WEye looking straight down (-z) with image up along world +y.
inline CameraView TopDownView(const Eigen::Vector3d& p_WEye) {
  CameraView view;
  view.X_WC = LookAt(p_WEye, p_WEye - Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  return view;
}

// Ray of pixel (u, v) in the world frame, scaled so that its camera-frame z is 1: then
// the ray parameter of a hit is its depth.
inline Eigen::Vector3d PixelRay_W(const CameraView& view, double u, double v) {
  const CameraIntrinsics& k = view.intrinsics;
  return view.X_WC.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
}

// Exact hit of a ray with a box (slab method in the body frame): the depth, the face
// margin (distance of the hit from the face's nearest edge, m), or nothing.
struct BoxHit {
  double depth = 0;
  double edge_margin = 0;
};
inline std::optional<BoxHit> RayBox(const Object& box, const Eigen::Vector3d& p_WO,
                                    const Eigen::Vector3d& d_W) {
  const Eigen::Isometry3d X_BW = box.X_WB().inverse();
  const Eigen::Vector3d o = X_BW * p_WO, d = X_BW.linear() * d_W;
  const Eigen::Vector3d h = 0.5 * std::get<Box>(box.shape).size;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > h[i]) return std::nullopt;
      continue;
    }
    double a = (-h[i] - o[i]) / d[i], b = (h[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    if (a > t0) {
      t0 = a;
      axis = i;
    }
    t1 = std::min(t1, b);
  }
  if (t0 > t1 || t0 <= 0 || axis < 0) return std::nullopt;
  const Eigen::Vector3d p = o + t0 * d;
  double margin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (i != axis) margin = std::min(margin, h[i] - std::abs(p[i]));
  }
  return BoxHit{t0, margin};
}

}  // namespace supportbench::test
