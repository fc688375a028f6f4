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

using ::supportbench::RegularPolygon;  // core/ud.h

}  // namespace supportbench::perf
