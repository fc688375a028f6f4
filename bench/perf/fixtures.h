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

using ::supportbench::MakeObject;  // core/geometry.h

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
