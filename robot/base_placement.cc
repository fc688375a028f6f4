#include "robot/base_placement.h"

#include <algorithm>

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

}  // namespace supportbench
