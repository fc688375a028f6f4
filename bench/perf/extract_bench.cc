// Extractor speed: a 20-object pile (target <= 2 ms median) and layered grids of boxes
// from 200 to 2000 objects (target <= 2 s at 2000 including load; growth ~ n log n).
// The sea strategy (static equilibrium analysis, every removal under every sample): the
// 20-object pile (target <= 50 ms on one core) and grids of 200 and 500 boxes (target
// <= 5 s at 2000, not met: see README, Speed).
//   build/bench/bench_extract_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>

#include "bench/perf/fixtures.h"
#include "core/extractor.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using perf::MakeObject;

// A pile of 19 mixed objects on a table: three layers of boxes, cylinders and spheres
// resting on each other with small gaps and overlaps, as perception would give.
Scene Pile20() {
  Scene scene;
  scene.name = "pile20";
  scene.objects.push_back(MakeObject("table", Box{{1, 1, 0.1}}, {0, 0, -0.05}, {1, 0, 0, 0}, true));
  std::mt19937 rng(42);
  auto u = [&] { return (rng() % 1000001) / 1000000.0; };
  int k = 0;
  for (int layer = 0; layer < 3; ++layer) {
    for (int i = 0; i < (layer == 2 ? 7 : 6); ++i, ++k) {
      const double x = -0.25 + 0.1 * (i % 3) + 0.02 * u() + 0.05 * layer;
      const double y = -0.1 + 0.12 * (i / 3) + 0.02 * u();
      const double z = 0.05 + 0.1 * layer + 0.004 * (u() - 0.5);
      const std::string id = "o" + std::to_string(k);
      if (k % 4 == 3) {
        scene.objects.push_back(MakeObject(id, Cylinder{0.04, 0.1}, {x, y, z}));
      } else if (k % 7 == 6) {
        scene.objects.push_back(MakeObject(id, Sphere{0.05}, {x, y, z}));
      } else {
        scene.objects.push_back(
            MakeObject(id, Box{{0.09, 0.11, 0.1}}, {x, y, z},
                       Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * u(), Eigen::Vector3d::UnitZ()))));
      }
    }
  }
  return scene;
}

// A layered brick grid: n boxes, each layer offset by half a brick.
Scene Grid(int n) {
  Scene scene;
  scene.name = "grid" + std::to_string(n);
  const int per_side = 10;
  scene.objects.push_back(
      MakeObject("table", Box{{20, 20, 0.1}}, {0, 0, -0.05}, {1, 0, 0, 0}, true));
  for (int i = 0; i < n; ++i) {
    const int layer = i / (per_side * per_side), r = (i / per_side) % per_side, c = i % per_side;
    const double off = (layer % 2) * 0.05;
    scene.objects.push_back(MakeObject("b" + std::to_string(i), Box{{0.1, 0.1, 0.05}},
                                       {c * 0.1 + off, r * 0.1 + off, 0.025 + 0.05 * layer}));
  }
  return scene;
}

void BM_ExtractPile20(benchmark::State& state) {
  const Scene scene = Pile20();
  ExtractorOptions options;
  size_t edges = 0;
  for (auto _ : state) {
    const Extraction ex = ExtractSupport(scene, options);
    edges = ex.graph.num_edges();
    benchmark::DoNotOptimize(edges);
  }
  state.counters["edges"] = static_cast<double>(edges);
}
BENCHMARK(BM_ExtractPile20)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();

void BM_ContactsPile20(benchmark::State& state) {
  const Scene scene = Pile20();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeContacts(scene, {0.01}).size());
}
BENCHMARK(BM_ContactsPile20)->Unit(benchmark::kMillisecond);

// Load from a written file and extract, as `supportbench extract` does.
void BM_LoadAndExtractGrid(benchmark::State& state) {
  const std::string path =
      "/tmp/supportbench_bench_grid_" + std::to_string(state.range(0)) + ".json";
  WriteSceneFile(Grid(static_cast<int>(state.range(0))), path);
  ExtractorOptions options;
  for (auto _ : state) {
    const Scene scene = ReadSceneFile(path);
    benchmark::DoNotOptimize(ExtractSupport(scene, options).graph.num_edges());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_LoadAndExtractGrid)
    ->Arg(200)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// A failed analysis stops early, so its time is not that of the analysis: the run is
// reported as an error instead. True if it was.
bool SkippedAsFailed(const SeaAnalysis& sea, benchmark::State& state) {
  if (sea.failed) state.SkipWithError(("sea failed: " + sea.lp_status).c_str());
  return sea.failed;
}

// sea on the pile: contacts, regions, the nominal LP and every removal under all 11 samples.
void BM_SeaPile20(benchmark::State& state) {
  const Scene scene = Pile20();
  ExtractorOptions options;
  options.strategy = Strategy::Parse("sea");
  int solves = 0, edges = 0;
  long iterations = 0;
  for (auto _ : state) {
    const Extraction ex = ExtractSupport(scene, options);
    solves = ex.sea->lp_solves;
    iterations = ex.sea->lp_iterations;
    edges = ex.graph.num_edges();
    if (SkippedAsFailed(*ex.sea, state)) break;
  }
  state.counters["lp_solves"] = solves;
  state.counters["lp_iterations"] = static_cast<double>(iterations);
  state.counters["edges"] = edges;
}
BENCHMARK(BM_SeaPile20)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly();

// sea on a grid of range(0) boxes with its samples on range(1) threads (0 = all cores);
// wall time, and the CPU time of all threads.
void BM_SeaGrid(benchmark::State& state) {
  const Scene scene = Grid(static_cast<int>(state.range(0)));
  ExtractorOptions options;
  options.strategy = Strategy::Parse("sea");
  options.sea.threads = static_cast<int>(state.range(1));
  int solves = 0;
  for (auto _ : state) {
    const Extraction ex = ExtractSupport(scene, options);
    solves = ex.sea->lp_solves;
    if (SkippedAsFailed(*ex.sea, state)) break;
  }
  state.counters["lp_solves"] = solves;
}
// 1000 and 2000 boxes are not registered: 500 boxes take over an hour on one core (README,
// Speed), and the cost grows faster than the box count.
// no Complexity(): a fit over a failed (skipped) run crashed the run.
BENCHMARK(BM_SeaGrid)
    ->ArgNames({"boxes", "threads"})
    ->Args({200, 1})
    ->Args({200, 0})
    ->Args({500, 1})
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
