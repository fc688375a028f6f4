// Perception: time to perceive a 15-object, 3-view scene (target <= 2 s), and the
// matched-object rate and mean centre/extent errors over N generated piles, clean and noisy
// depth, oracle and PCL (LCCP) segmentation (targets on noisy 3-view scenes: >= 90 % matched
// with oracle, >= 75 % with PCL).
//   build/bench/bench_perception_bench --benchmark_filter=Perceive15
//     (PCL and oracle, all cores and one thread; counters: mean wall ms per stage)
//   SUPPORTBENCH_PERCEPTION_SCENES=50 build/bench/bench_perception_bench
//   --benchmark_filter=Accuracy
// Piles come from sim/pile.h (drawn and settled by seed, no ground truth needed) and are
// rendered with WriteRenderedViews into /tmp/supportbench_perception_bench/.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include "perception/matching.h"
#include "perception/perceive.h"
#include "perception/report.h"
#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/pile.h"
#include "sim/render/outputs.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = "/tmp/supportbench_perception_bench";

// A settled pile drawn from `seed` (redrawn deterministically until one settles).
Scene SettledPile(std::uint64_t seed, int min_objects, int max_objects) {
  PileOptions options;
  options.min_objects = min_objects;
  options.max_objects = max_objects;
  std::mt19937_64 rng(seed);
  RejectCounts rejects;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    const PileDraw draw = DrawPile(rng, options);
    Scene settled;
    if (SettlePile(draw.scene, options, &settled, &rejects)) {
      settled.name = "pile_" + std::to_string(seed);
      return settled;
    }
  }
  throw std::runtime_error("no settled pile for seed " + std::to_string(seed));
}

// Renders a scene into kRoot/NAME (3 default views) and returns the folder; a folder that
// already holds this scene's rendering (same scene.json) is reused.
std::string Render(const Scene& scene, bool noise, std::uint64_t seed, const std::string& name) {
  const fs::path dir = kRoot / name;
  const fs::path scene_path = dir / kSceneFile;
  if (fs::exists(scene_path) && fs::exists(dir / kCameraFile) &&
      ReadTextFile(scene_path.string()) == SceneToJson(scene)) {
    return dir.string();
  }
  RenderOptions options;
  options.sensor.noise = noise;
  options.sensor.seed = seed;
  options.write_rgb = false;
  options.write_cloud = false;
  WriteRenderedViews(scene, options, dir.string());
  WriteFileAtomic(scene_path.string(), SceneToJson(scene));
  return dir.string();
}

// Perceives a rendered 15-object pile, from reading the images to the fitted scene.
void BM_Perceive15(benchmark::State& state) {
  const bool oracle = state.range(0) == 1;
  const Scene scene = SettledPile(1015, 15, 15);
  const std::string dir = Render(scene, true, 1015, "perceive15");
  PerceptionOptions options;
  options.segmentation = oracle ? SegmentationMethod::kOracle : SegmentationMethod::kPcl;
  options.threads = static_cast<int>(state.range(1));
  MatchSummary summary;
  std::map<std::string, double> stage_ms;  // summed over iterations
  for (auto _ : state) {
    const PerceptionResult result = PerceiveSceneDir(dir, options);
    summary = SummarizeMatch(MatchObjects(scene, result.scene, {}));
    for (const auto& [name, seconds] : result.stage_seconds) stage_ms[name] += 1e3 * seconds;
  }
  // Mean wall time per stage, in ms (counters "<stage>_ms").
  for (const auto& [name, ms] : stage_ms) {
    state.counters[name + "_ms"] = ms / static_cast<double>(state.iterations());
  }
  state.SetLabel(std::string(oracle ? "oracle" : "pcl") + ", " +
                 (options.threads ? std::to_string(options.threads) + " thread(s)" : "all cores"));
  state.counters["objects"] = static_cast<double>(scene.objects.size() - 1);
  state.counters["matched"] = summary.matched;
}
// Args: segmentation (0 pcl, 1 oracle), threads (0 all cores).
// The first perceptions in a process are slower (register_downsample 243 ms against 78 ms
// later, table_plane 122 against 43), which made all cores, run first, look slower than one
// thread. A warm-up run helps only partly: compare medians of --benchmark_repetitions=3 or
// more (2026-12-15, idle 2 cores: pcl all cores 1.03 s, one thread 1.37 s).
BENCHMARK(BM_Perceive15)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinWarmUpTime(1.0)
    ->UseRealTime();

// Optional LCCP overrides for tuning: SUPPORTBENCH_PERCEPTION_LCCP="voxel_m,seed_m,
// concavity_deg,k_factor,normal_importance,smoothness" (any prefix of the list), and
// SUPPORTBENCH_PERCEPTION_MIN_POINTS (PerceptionOptions::min_lccp_segment_points),
// SUPPORTBENCH_PERCEPTION_NO_MERGE (merge_fragments = false).
PerceptionOptions WithOverrides(PerceptionOptions options) {
  if (const char* env = std::getenv("SUPPORTBENCH_PERCEPTION_LCCP")) {
    double v[6] = {options.lccp.voxel_m,
                   options.lccp.seed_m,
                   options.lccp.concavity_tolerance_deg,
                   double(options.lccp.k_factor),
                   options.lccp.normal_importance,
                   options.lccp.smoothness_threshold};
    std::sscanf(env, "%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]);
    options.lccp.voxel_m = v[0];
    options.lccp.seed_m = v[1];
    options.lccp.concavity_tolerance_deg = v[2];
    options.lccp.k_factor = static_cast<int>(v[3]);
    options.lccp.normal_importance = v[4];
    options.lccp.smoothness_threshold = v[5];
  }
  if (std::getenv("SUPPORTBENCH_PERCEPTION_NO_MERGE")) options.merge_fragments = false;
  if (const char* env = std::getenv("SUPPORTBENCH_PERCEPTION_MIN_POINTS")) {
    options.min_lccp_segment_points = std::atoi(env);
  }
  return options;
}

// Matched rate and mean errors over N piles for each (noise, segmentation); prints a
// Markdown table and reports the noisy figures as counters.
void BM_Accuracy(benchmark::State& state) {
  const char* env = std::getenv("SUPPORTBENCH_PERCEPTION_SCENES");
  const int num_scenes = env ? std::max(1, std::atoi(env)) : 10;
  const bool pcl_only = std::getenv("SUPPORTBENCH_PERCEPTION_PCL_ONLY") != nullptr;
  struct Totals {
    int matched = 0, true_objects = 0, perceived = 0, spurious = 0;
    double centre_mm = 0, extent_mm = 0, seconds = 0;
  };
  Totals totals[2][2];  // [noise][oracle]
  for (auto _ : state) {
    for (int k = 0; k < num_scenes; ++k) {
      const std::uint64_t seed = 5000 + k;
      const Scene scene = SettledPile(seed, 5, 15);
      for (int noise = 0; noise < 2; ++noise) {
        const std::string dir =
            Render(scene, noise == 1, seed, fmt::format("acc_{}_{}", k, noise ? "noisy" : "clean"));
        for (int oracle = 0; oracle < 2; ++oracle) {
          if (pcl_only && oracle) continue;
          PerceptionOptions options = WithOverrides({});
          options.segmentation = oracle ? SegmentationMethod::kOracle : SegmentationMethod::kPcl;
          const PerceptionResult result = PerceiveSceneDir(dir, options);
          const MatchResult match = MatchObjects(scene, result.scene, {});
          Totals& t = totals[noise][oracle];
          for (const MatchPair& p : match.pairs) {
            t.centre_mm += p.errors.centre_mm;
            t.extent_mm += p.errors.mean_extent_mm;
          }
          t.matched += static_cast<int>(match.pairs.size());
          t.true_objects += match.num_true_dynamic;
          t.perceived += match.num_perceived_dynamic;
          t.spurious += static_cast<int>(match.unmatched_perceived.size());
          t.seconds += result.seconds;
        }
      }
    }
  }
  std::cout << fmt::format("\n{} piles (5-15 objects, 3 views):\n", num_scenes)
            << "| depth | segmentation | matched | perceived | spurious | centre err mm | "
               "extent err mm | s/scene |\n|---|---|---|---|---|---|---|---|\n";
  for (int noise = 0; noise < 2; ++noise) {
    for (int oracle = 1; oracle >= 0; --oracle) {
      const Totals& t = totals[noise][oracle];
      std::cout << fmt::format(
          "| {} | {} | {}/{} ({:.1f} %) | {} | {} | {:.1f} | {:.1f} | {:.2f} |\n",
          noise ? "noisy" : "clean", oracle ? "oracle" : "pcl", t.matched, t.true_objects,
          100.0 * t.matched / std::max(1, t.true_objects), t.perceived, t.spurious,
          t.centre_mm / std::max(1, t.matched), t.extent_mm / std::max(1, t.matched),
          t.seconds / num_scenes);
    }
  }
  const auto rate = [&](int noise, int oracle) {
    return double(totals[noise][oracle].matched) / std::max(1, totals[noise][oracle].true_objects);
  };
  state.counters["noisy_oracle_matched"] = rate(1, 1);
  state.counters["noisy_pcl_matched"] = rate(1, 0);
  state.counters["clean_oracle_matched"] = rate(0, 1);
  state.counters["clean_pcl_matched"] = rate(0, 0);
}
BENCHMARK(BM_Accuracy)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace supportbench

BENCHMARK_MAIN();
