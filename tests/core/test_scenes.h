// Small builders for hand-made scenes in core tests.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/geometry.h"

namespace supportbench::testing {

inline Object MakeObject(const std::string& id, Shape shape, const Eigen::Vector3d& p_WB,
                         const Eigen::Quaterniond& q_WB = Eigen::Quaterniond::Identity(),
                         bool is_static = false) {
  Object o;
  o.id = id;
  o.shape = shape;
  o.position_WB = p_WB;
  o.orientation_WB = q_WB.normalized();
  o.is_static = is_static;
  o.mass_kg = is_static ? 0.0 : kDefaultDensity * ShapeVolume(shape);
  return o;
}

inline Object MakeBox(const std::string& id, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& p_WB,
                      const Eigen::Quaterniond& q_WB = Eigen::Quaterniond::Identity()) {
  return MakeObject(id, Box{size}, p_WB, q_WB);
}

// A static 1 m x 1 m x 0.1 m table whose top is at z = 0.
inline Object MakeTable() {
  return MakeObject("table", Box{Eigen::Vector3d(1, 1, 0.1)}, Eigen::Vector3d(0, 0, -0.05),
                    Eigen::Quaterniond::Identity(), true);
}

// Rotation about a world axis by an angle in degrees.
inline Eigen::Quaterniond AxisAngleDeg(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()));
}

}  // namespace supportbench::testing
