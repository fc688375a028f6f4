// Small builders for hand-made scenes in core tests.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/geometry.h"
#include "core/ud.h"

namespace supportbench::testing {

using ::supportbench::MakeObject;  // core/geometry.h

inline Object MakeBox(const std::string& id, const Eigen::Vector3d& size,
                      const Eigen::Vector3d& p_WB,
                      const Eigen::Quaterniond& q_WB = Eigen::Quaterniond::Identity()) {
  return MakeObject(id, Box{size}, p_WB, q_WB);
}

// An upright box of size_m at p_WB with the given mass (not the default density's).
inline Object MakeBoxOfMass(const std::string& id, const Eigen::Vector3d& size_m,
                            const Eigen::Vector3d& p_WB, double mass_kg = 0.2) {
  Object o = MakeObject(id, Box{size_m}, p_WB);
  o.mass_kg = mass_kg;
  return o;
}

// A static 1 m x 1 m x 0.1 m table whose top is at z = 0.
inline Object MakeTable() {
  return MakeObject("table", Box{Eigen::Vector3d(1, 1, 0.1)}, Eigen::Vector3d(0, 0, -0.05),
                    Eigen::Quaterniond::Identity(), true);
}

using ::supportbench::RegularPolygon;  // core/ud.h

// Rotation about a world axis by an angle in degrees.
inline Eigen::Quaterniond AxisAngleDeg(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * M_PI / 180.0, axis.normalized()));
}

}  // namespace supportbench::testing
