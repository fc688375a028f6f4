#include "scenes/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/check.h"
#include "core/format.h"

namespace supportbench {

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

void CameraIntrinsics::Validate() const {
  // Image size: positive, and small enough for 16-bit-indexed buffers in GL.
  ThrowUnless(width > 0 && width <= 16384, "camera intrinsics: width", "in 1..16384", width);
  ThrowUnless(height > 0 && height <= 16384, "camera intrinsics: height", "in 1..16384", height);
  // Focal lengths and principal point: finite, focal lengths positive.
  ThrowUnless(fx > 0 && std::isfinite(fx), "camera intrinsics: fx", "> 0", fx);
  ThrowUnless(fy > 0 && std::isfinite(fy), "camera intrinsics: fy", "> 0", fy);
  ThrowUnless(std::isfinite(cx), "camera intrinsics: cx", "finite", cx);
  ThrowUnless(std::isfinite(cy), "camera intrinsics: cy", "finite", cy);
  // Working range: 0 < min < max, and max within what a 16-bit mm PNG can hold.
  ThrowUnless(min_depth_m > 0, "camera intrinsics: min_depth_m", "> 0", min_depth_m);
  ThrowUnless(max_depth_m > min_depth_m && max_depth_m <= 65.535, "camera intrinsics: max_depth_m",
              "in (min_depth_m " + ExactNumber(min_depth_m) + ", 65.535]", max_depth_m);
}

void ViewRig::Validate() const {
  ThrowUnless(num_views >= 0 && num_views <= 999, "view rig: num_views", "in 0..999", num_views);
  ThrowUnless(distance_m > 0 && std::isfinite(distance_m), "view rig: distance_m", "> 0",
              distance_m);
  ThrowUnless(elevation_deg > -90 && elevation_deg < 90, "view rig: elevation_deg", "in (-90, 90)",
              elevation_deg);
  ThrowUnless(fit_margin > 0 && std::isfinite(fit_margin), "view rig: fit_margin", "> 0",
              fit_margin);
  ThrowUnless(min_distance_m > 0 && std::isfinite(min_distance_m), "view rig: min_distance_m",
              "> 0", min_distance_m);
  ThrowUnless(max_distance_m >= min_distance_m && std::isfinite(max_distance_m),
              "view rig: max_distance_m", ">= min_distance_m", max_distance_m);
  ThrowUnless(std::isfinite(azimuth_offset_deg), "view rig: azimuth_offset_deg", "finite",
              azimuth_offset_deg);
}

ViewRig GeneratedSetRig(int num_views) {
  ViewRig rig;
  rig.num_views = num_views;
  rig.fit_to_scene = true;
  return rig;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_WEye, const Eigen::Vector3d& p_WTarget,
                         const Eigen::Vector3d& up_W) {
  // Forward is +z_C; right (+x_C) is forward x up; down (+y_C) completes the frame.
  const Eigen::Vector3d forward = p_WTarget - p_WEye;
  if (forward.norm() < 1e-12) throw std::invalid_argument("LookAt: eye and target coincide");
  const Eigen::Vector3d z_C = forward.normalized();
  const Eigen::Vector3d right = z_C.cross(up_W);
  if (right.norm() < 1e-9) {
    throw std::invalid_argument("LookAt: view direction is parallel to the up direction");
  }
  const Eigen::Vector3d x_C = right.normalized();
  const Eigen::Vector3d y_C = z_C.cross(x_C);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x_C;
  X_WC.linear().col(1) = y_C;
  X_WC.linear().col(2) = z_C;
  X_WC.translation() = p_WEye;
  return X_WC;
}

Eigen::AlignedBox3d PileBounds(const Scene& scene) {
  // Which objects count: the dynamic ones, or all if the scene has none.
  bool any_dynamic = false;
  for (const Object& o : scene.objects) any_dynamic |= !o.is_static;
  Eigen::AlignedBox3d box;  // empty
  // World bounding box from the support function along +-x, +-y, +-z.
  for (const Object& o : scene.objects) {
    if (any_dynamic && o.is_static) continue;
    const Eigen::Isometry3d X_WB = o.X_WB();
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e_B = X_WB.linear().transpose().col(i);
      const double h = ShapeSupport(o.shape, e_B);
      Eigen::Vector3d lo = X_WB.translation(), hi = X_WB.translation();
      lo[i] -= h;
      hi[i] += h;
      box.extend(lo);
      box.extend(hi);
    }
  }
  return box;
}

Eigen::Vector3d PileCentre(const Scene& scene) {
  const Eigen::AlignedBox3d box = PileBounds(scene);
  return box.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(box.center());
}

double RigDistance(const Scene& scene, const ViewRig& rig, const CameraIntrinsics& intrinsics) {
  if (!rig.fit_to_scene) return rig.distance_m;
  const Eigen::AlignedBox3d box = PileBounds(scene);
  const double radius = box.isEmpty() ? 0.0 : 0.5 * box.diagonal().norm();
  // Half the narrower field of view (pixel centres span width - 1 and height - 1).
  const double half_fov = std::min(std::atan(0.5 * intrinsics.width / intrinsics.fx),
                                   std::atan(0.5 * intrinsics.height / intrinsics.fy));
  const double fitted = rig.fit_margin * radius / std::sin(half_fov);
  return std::clamp(fitted, rig.min_distance_m, rig.max_distance_m);
}

std::vector<CameraView> DefaultViews(const Scene& scene, const ViewRig& rig,
                                     const CameraIntrinsics& intrinsics) {
  rig.Validate();
  intrinsics.Validate();
  // Up against gravity; a horizontal basis (e1, e2) starting from world x where possible.
  Eigen::Vector3d up_W = -scene.gravity_W;
  up_W = up_W.norm() > 1e-12 ? up_W.normalized() : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - up_W * up_W.x();
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - up_W * up_W.y();
  e1.normalize();
  const Eigen::Vector3d e2 = up_W.cross(e1);
  // Cameras at equal azimuth steps, same elevation and distance.
  const Eigen::Vector3d p_WTarget = PileCentre(scene);
  const double distance_m = RigDistance(scene, rig, intrinsics);
  const double el = rig.elevation_deg * M_PI / 180.0;
  std::vector<CameraView> views;
  for (int k = 0; k < rig.num_views; ++k) {
    const double az = (rig.azimuth_offset_deg + 360.0 * k / rig.num_views) * M_PI / 180.0;
    const Eigen::Vector3d dir =
        std::cos(el) * (std::cos(az) * e1 + std::sin(az) * e2) + std::sin(el) * up_W;
    CameraView view;
    view.intrinsics = intrinsics;
    view.X_WC = LookAt(p_WTarget + distance_m * dir, p_WTarget, up_W);
    views.push_back(view);
  }
  return views;
}

Eigen::Vector2d ProjectToPixel(const CameraView& view, const Eigen::Vector3d& p_W,
                               double* depth_m) {
  const Eigen::Vector3d p_C = view.X_CW() * p_W;
  if (depth_m) *depth_m = p_C.z();
  const CameraIntrinsics& k = view.intrinsics;
  return {k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy};
}

Eigen::Vector3d BackProjectToWorld(const CameraView& view, double u, double v, double depth_m) {
  const CameraIntrinsics& k = view.intrinsics;
  const Eigen::Vector3d p_C((u - k.cx) / k.fx * depth_m, (v - k.cy) / k.fy * depth_m, depth_m);
  return view.X_WC * p_C;
}

}  // namespace supportbench
