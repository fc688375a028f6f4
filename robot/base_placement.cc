#include "robot/base_placement.h"

#include <algorithm>
#include <cmath>

#include "core/geometry.h"

namespace supportbench {

Eigen::Isometry3d StandBehind(const Scene& scene, const Eigen::Isometry3d& X_WB) {
  const Eigen::Vector3d forward_W = X_WB.linear() * Eigen::Vector3d::UnitX();
  // Horizontal: the robot stands upright, so only the way it faces across the floor counts.
  const Eigen::Vector3d f_W = Eigen::Vector3d(forward_W.x(), forward_W.y(), 0).normalized();
  const double front = f_W.dot(X_WB.translation()) + kPedestalFront_m;
  double nearest = front;
  for (const Object& o : scene.objects) {
    const double top_z = o.position_WB.z() + ShapeSupport(o.shape, o.orientation_WB.inverse() *
                                                                       Eigen::Vector3d::UnitZ());
    if (top_z < -0.01) continue;
    const double near =
        f_W.dot(o.position_WB) - ShapeSupport(o.shape, o.orientation_WB.inverse() * -f_W);
    nearest = std::min(nearest, near);
  }
  Eigen::Isometry3d out = X_WB;
  out.translation() -= (front - nearest) * f_W;
  return out;
}

std::vector<Stand> Stands(const Scene& scene, const Eigen::Isometry3d& X_WB) {
  // The turns about W's vertical axis, in the order tried.
  const std::pair<const char*, double> turns_rad[kStandCount] = {
      {"behind", 0.0}, {"far side", M_PI}, {"left side", -M_PI / 2}, {"right side", M_PI / 2}};
  std::vector<Stand> out;
  for (const auto& [name, turn_rad] : turns_rad) {
    const Eigen::Isometry3d turned =
        turn_rad == 0.0
            ? X_WB
            : Eigen::Isometry3d(Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ())) * X_WB;
    out.push_back({name, StandBehind(scene, turned)});
  }
  return out;
}

}  // namespace supportbench
