// Timing of the comparison table: loading scene folders and scoring six strategies.
//
//   SUPPORTBENCH_BENCH_SET=DIR bench_table_bench   scores an existing set (e.g. 200 scenes)
//   bench_table_bench                              generates 20 scenes into a temp folder
// For the end-to-end CLI figure with peak memory see docs/scale-out.md:
//   /usr/bin/time -v supportbench table DIR --threads 2
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "bench/dataset.h"
#include "bench/scoring.h"
#include "bench/table_output.h"
#include "bench/views.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

// The set to score: $SUPPORTBENCH_BENCH_SET, or 20 generated scenes (seeds 3000..).
const std::string& SetDir() {
  static const std::string dir = [] {
    if (const char* d = std::getenv("SUPPORTBENCH_BENCH_SET"); d && *d) return std::string(d);
    const std::string tmp =
        (fs::temp_directory_path() / ("supportbench_table_bench_" + std::to_string(::getpid())))
            .string();
    PileOptions options;
    options.min_objects = 5;
    options.max_objects = 15;
    for (int i = 0; i < 20; ++i) {
      WriteGeneratedScene(GeneratePile(3000 + i, options), options, SceneFolderPath(tmp, i));
    }
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(
          fs::temp_directory_path() / ("supportbench_table_bench_" + std::to_string(::getpid())),
          ec);
    });
    return tmp;
  }();
  return dir;
}

void BM_LoadScenes(benchmark::State& state) {
  const auto dirs = ResolveSceneDirs({SetDir()});
  for (auto _ : state) {
    benchmark::DoNotOptimize(LoadScenes(dirs, GtMode::kDirect, false, state.range(0)));
  }
  state.counters["scenes"] = static_cast<double>(dirs.size());
}
BENCHMARK(BM_LoadScenes)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_ScoreSixStrategies(benchmark::State& state) {
  const auto scenes = LoadScenes(ResolveSceneDirs({SetDir()}), GtMode::kDirect, false, 0);
  TableOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(TableJson(ScoreScenes(scenes, options)));
  state.counters["scenes"] = static_cast<double>(scenes.size());
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(scenes.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ScoreSixStrategies)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
