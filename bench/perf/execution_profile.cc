// Where one execution's wall time goes. Re-runs the executed runs of a scored set's
// robot_runs.json caches (one hand and Algorithm 1, true shapes, as `table --input oracle`
// runs them: the direct ground truth as the decision graph, default ManipulationOptions) and
// reports, per kind of run, how many physics steps each part of the run took (robot/execute.h
// Run::step_tally: the segments, settle, sensor warm-up, observation) and their wall time,
// and what Bullet spends per step by its own profile zones (broadphase, narrowphase, solver,
// multibody). Each re-run is checked against the cache: simulated time, the detection
// signal and the peak filtered force must be equal to the cache's printed digits, so a
// change meant to keep executions byte-identical can be checked on a set scored before it.
//
//   bench_execution_profile SET_DIR [--max-runs N] [--scene NAME] [--unreachable yes|no]
//                           [--shape-bound yes|no]
//
// With --unreachable yes the runs the cache says were unreachable are re-run too (planning
// only, reported apart), and every kind reports the Plan stage's thread CPU; --shape-bound no
// turns the IK's arm-shape bound off (IkOptions::shape_bound: the planning as before it).

// Perceived decisions ("@perceived" keys) are skipped. Single-threaded: run it with `nice`.
#include <LinearMath/btQuickprof.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/scoring_io.h"
#include "robot/push_direction.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// Bullet's profile zones (BT_PROFILE in the library) timed inclusively per zone path
// ("stepSimulation/solveConstraints"), through Bullet's enter/leave hooks. One profiler for
// the process (Bullet's hooks are global): installed by main for this bench only.
struct ZoneProfile {
  struct Open {
    std::string path;
    Clock::time_point t0;
  };
  std::vector<Open> stack;
  std::map<std::string, double> seconds;
  std::map<std::string, long> calls;
};
ZoneProfile* g_profile = nullptr;

void EnterZone(const char* name) {
  ZoneProfile& p = *g_profile;
  std::string path = p.stack.empty() ? name : p.stack.back().path + "/" + name;
  p.stack.push_back({std::move(path), Clock::now()});
}

void LeaveZone() {
  ZoneProfile& p = *g_profile;
  if (p.stack.empty()) return;
  const ZoneProfile::Open& z = p.stack.back();
  p.seconds[z.path] += std::chrono::duration<double>(Clock::now() - z.t0).count();
  ++p.calls[z.path];
  p.stack.pop_back();
}

// CPU time of the calling thread (s): what one execution costs, whatever else loads the machine.
double ThreadCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<std::string> Split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, c);) out.push_back(part);
  return out;
}

// The task of a cache key "lift:T:FROM" or "push:T:FROM:DIRECTION" (robot/push_direction.h
// names), its secured object from the decision ("naive" or "safe:ID").
ManipulationTask TaskOf(const Scene& scene, const std::string& task_key,
                        const std::string& decision) {
  const std::vector<std::string> f = Split(task_key, ':');
  ManipulationTask t;
  t.action = f.at(0) == "push" ? ActionType::kPush : ActionType::kLift;
  t.target = scene.IndexOf(f.at(1));
  t.from = scene.IndexOf(f.at(2));
  if (f.size() > 3) t.direction_W = ParsePushDirection(f[3]);
  if (decision.rfind("safe:", 0) == 0) t.secure = scene.IndexOf(decision.substr(5));
  return t;
}

// Steps and wall time of one part over every run of a kind.
struct PartTotal {
  long steps = 0;
  double wall_s = 0;
  int runs = 0;
};

// The motion phases of one name over every run of a kind: how long they took, the palm's
// path, the durations the joint limits and the palm cap ask for, and how often the joint
// limits set the duration.
struct PhaseTotal {
  int count = 0, joint_timed = 0;
  double duration_s = 0, palm_path_m = 0, joint_bound_s = 0, palm_bound_s = 0;
};

// One kind of run ("one hand", "Algorithm 1"): runs, wall, steps by part in first-seen
// order, the Bullet zones.
struct KindTotal {
  int runs = 0, mismatches = 0;
  std::vector<double> wall_s, cpu_s, step_wall_s, plan_cpu_s;
  std::vector<long> steps;
  std::vector<std::string> order;
  std::map<std::string, PartTotal> parts;
  std::map<std::string, PhaseTotal> phases;
  ZoneProfile zones, idle;
};

// The cache's value as robot_runs.json prints it against the re-run's, to the digits written.
bool Same(const Json& cached, const char* field, double value) {
  if (!cached.contains(field)) return true;
  const double c = cached[field].get<double>();
  return c == value || std::abs(c - value) <= 1e-12 * std::max(1.0, std::abs(c));
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Re-runs one cached run into `kind`; prints a line when it differs from the cache.
void Profile(const SceneData& data, const std::string& key, const Json& cached,
             const ManipulationOptions& options, KindTotal* kind) {
  const std::size_t bar = key.rfind('|');
  const std::string decision = key.substr(bar + 1);
  const ManipulationTask task = TaskOf(data.truth, key.substr(0, bar), decision);
  const ManipulationMode mode =
      decision == "naive" ? ManipulationMode::kNaive : ManipulationMode::kSafe;
  ZoneProfile zones;
  g_profile = &zones;
  const auto t0 = Clock::now();
  const double cpu0_s = ThreadCpu_s();
  const ManipulationResult r = Manipulate(data.truth, data.gt_direct, task, mode, options);
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  kind->cpu_s.push_back(ThreadCpu_s() - cpu0_s);
  kind->plan_cpu_s.push_back(r.planning_cpu_s);
  g_profile = &kind->idle;  // zones entered between runs (none expected) go nowhere
  const bool same = Same(cached, "simulated_s", r.simulated_s) &&
                    Same(cached, "detection_fraction", r.sensor.detection_fraction) &&
                    Same(cached, "peak_filtered_force_N", r.sensor.peak_filtered_force_N);
  if (!same) {
    ++kind->mismatches;
    std::printf(
        "  differs from the cache: %s %s: simulated %.6f vs %.6f s, detection %.6g vs %.6g\n",
        data.label.c_str(), key.c_str(), r.simulated_s, cached.value("simulated_s", 0.0),
        r.sensor.detection_fraction, cached.value("detection_fraction", 0.0));
  }
  ++kind->runs;
  kind->wall_s.push_back(wall_s);
  long steps = 0;
  double step_wall = 0;
  for (const StepTally& t : r.step_tally) {
    if (!kind->parts.count(t.part)) kind->order.push_back(t.part);
    PartTotal& p = kind->parts[t.part];
    p.steps += t.steps;
    p.wall_s += t.wall_s;
    ++p.runs;
    steps += t.steps;
    step_wall += t.wall_s;
  }
  for (const MotionPhase& ph : r.phases) {
    PhaseTotal& p = kind->phases[ph.name];
    ++p.count;
    p.duration_s += ph.duration_s;
    p.palm_path_m += ph.palm_path_m;
    p.joint_bound_s += ph.joint_bound_s;
    p.palm_bound_s += ph.palm_bound_s;
    p.joint_timed += ph.joint_bound_s >= ph.palm_bound_s;
  }
  kind->steps.push_back(steps);
  kind->step_wall_s.push_back(step_wall);
  for (const auto& [path, s] : zones.seconds) kind->zones.seconds[path] += s;
  for (const auto& [path, n] : zones.calls) kind->zones.calls[path] += n;
}

void Print(const std::string& name, const KindTotal& k) {
  if (k.runs == 0) return;
  long steps = 0;
  double step_wall = 0;
  for (const auto& [part, p] : k.parts) {
    steps += p.steps;
    step_wall += p.wall_s;
  }
  std::vector<double> steps_d(k.steps.begin(), k.steps.end());
  std::printf(
      "\n%s: %d runs (%d differ from the cache); Manipulate (planning included) median %.3f s "
      "thread CPU, %.3f s wall; stepping median %.3f s wall, steps median %.0f; %.1f us per "
      "step (Run::Step, wall)\n",
      name.c_str(), k.runs, k.mismatches, Median(k.cpu_s), Median(k.wall_s), Median(k.step_wall_s),
      Median(steps_d), 1e6 * step_wall / std::max(1L, steps));
  double plan_total_s = 0;
  for (double t : k.plan_cpu_s) plan_total_s += t;
  std::printf("  planning (Plan stage) thread CPU: median %.3f s, mean %.3f s, total %.2f s\n",
              Median(k.plan_cpu_s), plan_total_s / k.runs, plan_total_s);
  std::printf("  %-40s %8s %8s %7s %9s\n", "part", "runs", "steps/run", "steps %", "us/step");
  for (const std::string& part : k.order) {
    const PartTotal& p = k.parts.at(part);
    std::printf("  %-40s %8d %8.0f %6.1f%% %9.1f\n", part.c_str(), p.runs,
                static_cast<double>(p.steps) / k.runs, 100.0 * p.steps / std::max(1L, steps),
                1e6 * p.wall_s / std::max(1L, p.steps));
  }
  std::printf("  %-40s %6s %9s %9s %9s %9s %8s\n", "motion phase", "count", "mean s", "palm m",
              "joint s", "palm s", "by joints");
  for (const auto& [name, p] : k.phases) {
    std::printf("  %-40s %6d %9.3f %9.3f %9.3f %9.3f %7d\n", name.c_str(), p.count,
                p.duration_s / p.count, p.palm_path_m / p.count, p.joint_bound_s / p.count,
                p.palm_bound_s / p.count, p.joint_timed);
  }
  std::printf("  Bullet zones (inclusive, us per step, share of Run::Step's wall):\n");
  for (const auto& [path, s] : k.zones.seconds) {
    if (s < 0.002 * step_wall) continue;
    std::printf("    %-72s %8.1f %5.1f%%\n", path.c_str(), 1e6 * s / std::max(1L, steps),
                100.0 * s / std::max(1e-12, step_wall));
  }
}

// The bench's flags (the usage line below); nullopt once it has printed what is wrong.
struct Args {
  fs::path set;
  int max_runs = 1 << 30;
  std::string only;          // one scene folder's name, or all
  bool unreachable = false;  // also the unreachable runs (planning only)
  ManipulationOptions options;
};
std::optional<Args> ParseArgs(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s SET_DIR [--max-runs N] [--scene NAME] [--speed-fraction F] "
                 "[--palm-speed-mps V] [--unreachable yes|no] [--shape-bound yes|no]\n",
                 argv[0]);
    return std::nullopt;
  }
  Args args;
  args.set = argv[1];
  for (int i = 2; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (i + 1 == argc) {
      std::fprintf(stderr, "%s: needs a value\n", flag.c_str());
      return std::nullopt;
    }
    if (flag == "--speed-fraction" || flag == "--palm-speed-mps") {
      char* end = nullptr;
      const double v = std::strtod(argv[i + 1], &end);
      if (end == argv[i + 1] || *end != '\0' || !(v > 0) || !std::isfinite(v)) {
        std::fprintf(stderr, "%s: '%s' must be a positive number\n", flag.c_str(), argv[i + 1]);
        return std::nullopt;
      }
      (flag == "--speed-fraction" ? args.options.speed_fraction : args.options.palm_speed_mps) = v;
    } else if (flag == "--max-runs") {
      args.max_runs = std::atoi(argv[i + 1]);
      if (args.max_runs <= 0) {
        std::fprintf(stderr, "--max-runs: '%s' must be a positive integer\n", argv[i + 1]);
        return std::nullopt;
      }
    } else if (flag == "--scene") {
      args.only = argv[i + 1];
    } else if (flag == "--unreachable" || flag == "--shape-bound") {
      const std::string v = argv[i + 1];
      if (v != "yes" && v != "no") {
        std::fprintf(stderr, "%s: '%s' must be yes or no\n", flag.c_str(), argv[i + 1]);
        return std::nullopt;
      }
      (flag == "--unreachable" ? args.unreachable : args.options.ik.shape_bound) = v == "yes";
    } else {
      std::fprintf(stderr, "unknown flag '%s'\n", flag.c_str());
      return std::nullopt;
    }
  }
  return args;
}

int Main(int argc, char** argv) {
  const std::optional<Args> parsed = ParseArgs(argc, argv);
  if (!parsed) return 2;
  const fs::path& set = parsed->set;
  const int max_runs = parsed->max_runs;
  const std::string& only = parsed->only;
  const bool unreachable = parsed->unreachable;
  const ManipulationOptions& options = parsed->options;
  if (!fs::is_directory(set / "scenes")) {
    std::fprintf(stderr, "%s: no scenes/ folder\n", set.c_str());
    return 2;
  }
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(set / "scenes")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  ZoneProfile idle;
  g_profile = &idle;
  btEnterProfileZoneFunc* const enter_before = btGetCurrentEnterProfileZoneFunc();
  btLeaveProfileZoneFunc* const leave_before = btGetCurrentLeaveProfileZoneFunc();
  btSetCustomEnterProfileZoneFunc(EnterZone);
  btSetCustomLeaveProfileZoneFunc(LeaveZone);
  std::map<std::string, KindTotal> kinds;
  int done = 0;
  for (const fs::path& dir : dirs) {
    if (!only.empty() && dir.filename() != only) continue;
    if (!fs::exists(dir / "robot_runs.json") || done >= max_runs) continue;
    const SceneData data = LoadScene(dir.string(), GtMode::kDirect, false);
    const Json runs = Json::parse(ReadTextFile((dir / "robot_runs.json").string()))["runs"];
    for (const auto& [key, r] : runs.items()) {
      const std::string outcome = r.value("outcome", "");
      if (key.rfind("unaided|", 0) == 0 || key.find("@perceived") != std::string::npos ||
          (outcome == "unreachable" && !unreachable) || outcome == "error" ||
          outcome == "refused") {
        continue;
      }
      if (done++ >= max_runs) break;
      const bool safe = key.find("|safe:") != std::string::npos;
      Profile(data, key, r, options,
              &kinds[std::string(safe ? "Algorithm 1" : "one hand") +
                     (outcome == "unreachable" ? " (unreachable: planning only)" : "")]);
    }
  }
  btSetCustomEnterProfileZoneFunc(enter_before);
  btSetCustomLeaveProfileZoneFunc(leave_before);
  g_profile = nullptr;
  for (const auto& [name, k] : kinds) Print(name, k);
  return 0;
}

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) { return supportbench::Main(argc, argv); }
