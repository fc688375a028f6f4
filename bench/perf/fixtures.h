// Scene-building helpers for the performance benchmarks (bench/perf/*.cc), so that the
// benches build from bench/ alone, never from tests/. The benches' scenes must stay the same
// objects as when they were first measured: change a builder and the figures they were
// compared with no longer apply.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/geometry.h"
#include "core/ud.h"

namespace supportbench::perf {

// An object at p_WB with orientation q_WB (normalized); dynamic objects get the default
// density's mass, static ones none.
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

// A regular n-gon of radius r about (cx, cy), counter-clockwise, its first vertex at angle
// phase (rad).
inline Polygon2 RegularPolygon(double cx, double cy, double r, int n, double phase = 0) {
  Polygon2 p;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n + phase;
    p.emplace_back(cx + r * std::cos(t), cy + r * std::sin(t));
  }
  return p;
}

}  // namespace supportbench::perf
