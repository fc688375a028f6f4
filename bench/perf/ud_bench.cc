// UD geometry costs: one intersection
// of two overlapping 64-gons, and a 20-object pile's worth of UD work (20 projections of a
// tilted cylinder, hull of 128 points, and 30 support-area ratios against two supporters).
//   build/bench/bench_ud_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench/perf/fixtures.h"
#include "core/ud.h"

namespace supportbench {
namespace {

void BM_IntersectWith64Gons(benchmark::State& state) {
  const Polygon2 a = perf::RegularPolygon(0, 0, 0.1, 64);
  const std::vector<Polygon2> others{perf::RegularPolygon(0.07, 0.02, 0.08, 64, 0.3)};
  for (auto _ : state) benchmark::DoNotOptimize(IntersectWith(a, others));
}
BENCHMARK(BM_IntersectWith64Gons)->Unit(benchmark::kMicrosecond);

void BM_UdPileWorth(benchmark::State& state) {
  Object cyl;
  cyl.id = "c";
  cyl.shape = Cylinder{0.05, 0.2};
  cyl.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d down(0, 0, -1);
  for (auto _ : state) {
    std::vector<Polygon2> p;
    for (int k = 0; k < 20; ++k) {
      Object o = cyl;
      o.position_WB = Eigen::Vector3d(0.03 * (k % 5), 0.03 * (k / 5), 0);
      p.push_back(ProjectToGround(o, down));
    }
    double sink = 0;
    for (int k = 0; k < 30; ++k) {
      sink += SupportAreaRatio(p[k % 20], {p[(k + 1) % 20], p[(k + 5) % 20]});
    }
    benchmark::DoNotOptimize(sink);
  }
}
BENCHMARK(BM_UdPileWorth)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
