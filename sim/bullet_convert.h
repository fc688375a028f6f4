// Eigen <-> Bullet conversions (double-precision Bullet: btScalar is double, so nothing is
// rounded). Shared by the sim world and the robot's multibody.
#pragma once

#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

namespace supportbench {

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// A rigid transform; X's linear part must be a rotation (an Isometry3d's is).
inline btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), ToBt(X.translation()));
}

// The rotation is rebuilt from Bullet's quaternion, normalised.
inline Eigen::Isometry3d FromBt(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = FromBt(X.getOrigin());
  return out;
}

}  // namespace supportbench
