// Algorithm 1 figures: wall time of one manipulate, and detection
// accuracy and falls prevented over the validation scenes and a seeded generated set of
// board-on-box variants (lift and push), each against its removal ground truth.
//
//   bench_manipulate_bench                        # summary table, then the timing benchmark
//   bench_manipulate_bench --generated=12         # more generated variants (default 8)
//   bench_manipulate_bench --benchmark_filter=xx  # summary only (no benchmark matches)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "core/extractor.h"
#include "core/random.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"

namespace supportbench {
namespace {

const std::string kBundled = std::string(SUPPORTBENCH_BUNDLED_SCENES_DIR);

Scene Bundled(const std::string& name) { return ReadSceneFile(kBundled + "/" + name + ".json"); }

// One task: scene, action, target T on S (the object that may fall), direction.
struct Task {
  Scene scene;
  ActionType action;
  std::string target, secured;
  Eigen::Vector3d direction_W{0, 1, 0};
};

ManipulationTask ToTask(const Task& t) {
  ManipulationTask m;
  m.action = t.action;
  m.target = t.scene.IndexOf(t.target);
  m.from = t.scene.IndexOf(t.secured);
  m.direction_W = t.direction_W;
  return m;
}

Object MakeBox(const std::string& id, const Eigen::Vector3d& size, const Eigen::Vector3d& p,
               double mass_kg, double friction) {
  Object o;
  o.id = id;
  o.shape = Box{size};
  o.position_WB = p;
  o.mass_kg = mass_kg;
  o.friction = friction;
  return o;
}

// A board S on a box C with an overhang towards +y and a box T on the supported end: the
// board's inner weight, C's length and T's mass are drawn, so both cases occur.
Task Generated(std::uint64_t seed, ActionType action) {
  std::mt19937_64 rng(seed);
  Task t;
  t.action = action;
  t.target = "T";
  t.secured = "S";
  Scene& s = t.scene;
  s.name =
      std::string(action == ActionType::kLift ? "gen_lift_" : "gen_push_") + std::to_string(seed);
  Object table = MakeBox("table", {1, 1, 0.1}, {0, 0, -0.05}, 0, 0.8);
  table.is_static = true;
  const double x = UniformIn(rng, -0.2, -0.05);
  const double c_len = UniformIn(rng, 0.10, 0.16);
  const double c_h = UniformIn(rng, 0.11, 0.14);
  const double board_len = UniformIn(rng, 0.36, 0.42);
  const double y_end = -0.17;  // supported end of the board
  Object C = MakeBox("C", {0.14, c_len, c_h}, {x, y_end + c_len / 2, c_h / 2}, 1.0, 1.0);
  Object S =
      MakeBox("S", {0.10, board_len, 0.02}, {x, y_end + board_len / 2, c_h + 0.01}, 0.4, 1.0);
  // Inner weight: anywhere from over C's middle to well into the overhang.
  S.p_BoBcm_B = Eigen::Vector3d(0, UniformIn(rng, -board_len / 2 + c_len / 2, 0.08), 0);
  const double t_h = action == ActionType::kLift ? 0.10 : 0.12;
  const double t_w = action == ActionType::kLift ? 0.10 : 0.08;
  Object T = MakeBox("T", {t_w, t_w, t_h}, {x, y_end + c_len / 2, c_h + 0.02 + t_h / 2},
                     UniformIn(rng, 1.2, 1.8), action == ActionType::kLift ? 0.8 : 0.3);
  s.objects = {table, C, S, T};
  return t;
}

struct Tally {
  int tasks = 0, executed = 0, correct = 0, top_down = 0, caught = 0, naive_falls = 0,
      false_alarms = 0, corrected = 0;
  double wall_s = 0;
};

// Ground truth, Algorithm 1 (auto mode) and one-handed execution for one task.
void Evaluate(const Task& t, Tally* tally) {
  GroundTruthOptions gt_options;
  const GroundTruth gt = ComputeGroundTruth(t.scene, gt_options);
  if (!gt.at_rest()) {
    std::printf("  %-22s skipped: not at rest\n", t.scene.name.c_str());
    return;
  }
  const ManipulationTask task = ToTask(t);
  const bool top_down = gt.removal.HasEdge(task.target, task.from);
  const SupportGraph graph = ExtractSupport(t.scene, ExtractorOptions{}).graph;
  const ManipulationResult safe = Manipulate(t.scene, graph, task, ManipulationMode::kAuto);
  const ManipulationResult naive = Manipulate(t.scene, graph, task, ManipulationMode::kNaive);
  const int S = task.from;
  auto has = [](const ObjectOutcome& o, const std::string& id) {
    return std::find(o.touches.begin(), o.touches.end(), id) != o.touches.end();
  };
  const bool caught = has(safe.objects[S], "hand_left") || has(safe.objects[S], "hand_right");
  const bool fell_safe = safe.objects[S].moved && has(safe.objects[S], "table");
  const bool fell_naive = naive.objects[S].moved;
  ++tally->tasks;
  tally->wall_s += safe.wall_s;
  if (safe.executed && safe.safe_strategy) {
    ++tally->executed;
    tally->correct += safe.sensor.fall_detected == top_down;
    tally->false_alarms += safe.sensor.fall_detected && !top_down;
    tally->corrected += !safe.sensor.fall_detected && !safe.graph_corrected.HasEdge(task.target, S);
  }
  tally->top_down += top_down;
  tally->caught += top_down && caught && !fell_safe;
  tally->naive_falls += fell_naive;
  std::printf(
      "  %-22s GT(T,S) %d  safe: %s detected %d peak %6.3f caught %d  naive: S moved %d "
      "(%.3f m)  %.2f s\n",
      t.scene.name.c_str(), top_down, safe.executed ? "ran" : "NOT RUN", safe.sensor.fall_detected,
      safe.sensor.peak_filtered_force_units, caught, fell_naive, naive.objects[S].displacement_m,
      safe.wall_s);
  if (!safe.executed) std::printf("    why: %s\n", safe.why.c_str());
}

void PrintTally(const char* name, const Tally& t) {
  std::printf(
      "%s: %d tasks, Algorithm 1 ran %d, detection correct %d/%d, false alarms %d, "
      "G_corr edge removed %d; top-down cases %d, falls prevented %d/%d, one-hand "
      "falls %d; mean wall %.2f s\n",
      name, t.tasks, t.executed, t.correct, t.executed, t.false_alarms, t.corrected, t.top_down,
      t.caught, t.top_down, t.naive_falls, t.tasks ? t.wall_s / t.tasks : 0.0);
}

void Summary(int generated) {
  std::printf("Validation scenes (a10N+UD, auto mode vs naive):\n");
  Tally v;
  Evaluate({Bundled("vl_counterweight"), ActionType::kLift, "B", "A", {1, 0, 0}}, &v);
  Evaluate({Bundled("vl_shifted"), ActionType::kLift, "B", "A", {1, 0, 0}}, &v);
  Evaluate({Bundled("vp_counterweight"), ActionType::kPush, "T", "S", {0, 1, 0}}, &v);
  Evaluate({Bundled("vp_shifted"), ActionType::kPush, "T", "S", {0, 1, 0}}, &v);
  PrintTally("validation", v);
  if (generated <= 0) return;
  std::printf("Generated board-on-box variants (seeds 1..%d per action):\n", generated);
  Tally g;
  for (int seed = 1; seed <= generated; ++seed) {
    Evaluate(Generated(seed, ActionType::kLift), &g);
    Evaluate(Generated(1000 + seed, ActionType::kPush), &g);
  }
  PrintTally("generated", g);
}

// Wall time of one manipulate (Algorithm 1 lift on the counterweight scene, robot included).
void BM_ManipulateSafeLift(benchmark::State& state) {
  const Scene scene = Bundled("vl_counterweight");
  const SupportGraph graph = ExtractSupport(scene, ExtractorOptions{}).graph;
  ManipulationTask task;
  task.target = scene.IndexOf("B");
  task.from = scene.IndexOf("A");
  double simulated = 0;
  for (auto _ : state) {
    const ManipulationResult r = Manipulate(scene, graph, task, ManipulationMode::kAuto);
    simulated = r.simulated_s;
    benchmark::DoNotOptimize(r.sensor.peak_filtered_force_units);
  }
  state.counters["simulated_s"] = simulated;
}
BENCHMARK(BM_ManipulateSafeLift)->Unit(benchmark::kMillisecond)->Iterations(3);

// Median wall time of one execution (<= 0.5 s on one core) over the validation
// tasks, each run one-handed and in auto mode (Algorithm 1): 8 executions per iteration.
void BM_OneExecutionMedian(benchmark::State& state) {
  struct Item {
    Scene scene;
    ManipulationTask task;
    SupportGraph graph;
  };
  std::vector<Item> items;
  const std::tuple<const char*, ActionType, const char*, const char*, Eigen::Vector3d> specs[] = {
      {"vl_counterweight", ActionType::kLift, "B", "A", {1, 0, 0}},
      {"vl_shifted", ActionType::kLift, "B", "A", {1, 0, 0}},
      {"vp_counterweight", ActionType::kPush, "T", "S", {0, 1, 0}},
      {"vp_shifted", ActionType::kPush, "T", "S", {0, 1, 0}}};
  for (const auto& [name, action, target, from, direction] : specs) {
    Item it{Bundled(name), {}, {}};
    it.task.action = action;
    it.task.target = it.scene.IndexOf(target);
    it.task.from = it.scene.IndexOf(from);
    it.task.direction_W = direction;
    it.graph = ExtractSupport(it.scene, ExtractorOptions{}).graph;
    items.push_back(std::move(it));
  }
  std::vector<double> wall, simulated;
  for (auto _ : state) {
    for (const Item& it : items) {
      for (ManipulationMode mode : {ManipulationMode::kNaive, ManipulationMode::kAuto}) {
        const ManipulationResult r = Manipulate(it.scene, it.graph, it.task, mode);
        wall.push_back(r.wall_s);
        simulated.push_back(r.simulated_s);
      }
    }
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  state.counters["median_execution_s"] = median(wall);
  state.counters["median_simulated_s"] = median(simulated);
}
BENCHMARK(BM_OneExecutionMedian)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) {
  int generated = 8;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--generated=", 12) == 0) {
      generated = std::atoi(argv[i] + 12);
    } else {
      rest.push_back(argv[i]);
    }
  }
  supportbench::Summary(generated);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
