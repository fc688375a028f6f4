// A debug harness for the executor's share of `unreachable`: for every candidate task of a
// scored set whose one-hand run in SCENE/robot_runs.json is unreachable at "no IK" or
// "no plan", it re-derives the acting candidates the plan tried (ActingCandidates, the first
// ten) and asks, per arm and candidate:
//   - kinematic reach, collisions ignored: IK of the acting palm alone at the prepose and at
//     the contact pose, from the ready pose and mid-range with many restarts (the best
//     remaining position error says how far out of reach);
//   - when reached, what every IK solution hits: seeded random starts, each solution checked
//     as the plan's key pose is (whole body, 5 mm), the first hit named by kind (arm link vs
//     the heap, vs the table, vs the other arm, self) and link.
// It then re-plans the task (PlanManipulation, the planner of this build) and prints the
// outcome. Nothing here changes a plan; it reads the set and prints.
//
//   bench_acting_reach_probe SET_DIR [--restarts N] [--samples N] [--scene NAME]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/perf/probe_robot.h"
#include "bench/scoring_io.h"
#include "robot/manipulation_geometry.h"
#include "robot/motion_plan.h"
#include "robot/push_direction.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using probe::Tally;
using probe::TaskOf;
using Json = nlohmann::json;

// The kind of a collision pair: "<link> vs heap", "<link> vs table", "arm vs arm" or "self".
std::string HitKind(const RobotCollisionModel& collision, const Scene& scene,
                    const CollisionPair& p) {
  const std::string link = collision.LinkName(p.link);
  if (p.obstacle >= 0) {
    return link + (scene.objects[p.obstacle].is_static ? " vs table" : " vs heap");
  }
  const std::string other = collision.LinkName(p.other_link);
  const bool a_left = link.find("left") != std::string::npos;
  const bool b_left = other.find("left") != std::string::npos;
  const bool a_arm = a_left || link.find("right") != std::string::npos;
  const bool b_arm = b_left || other.find("right") != std::string::npos;
  if (a_arm && b_arm && a_left != b_left) return "arm vs arm (" + link + ", " + other + ")";
  return "self (" + link + ", " + other + ")";
}

// The robot of one scene (probe_robot.h) and the probe's IK budgets.
struct ProbeRobot : probe::SceneRobot {
  int restarts = 60, samples = 30;

  explicit ProbeRobot(const Scene& scene) : SceneRobot(scene) {}

  // The acting palm alone at X (the other free): the best of the ready and mid-range starts.
  IkResult Reach(Hand h, const Eigen::Isometry3d& X) const {
    std::optional<Eigen::Isometry3d> T[2];
    T[static_cast<int>(h)] = X;
    IkOptions ik = options.ik;
    ik.max_restarts = restarts;
    IkResult best;
    for (const Eigen::VectorXd& q0 : {q_ready, kin.description().MidRange()}) {
      IkResult r = kin.SolveBimanual(T[0], T[1], q0, ik);
      if (r.success) return r;
      if (best.q.size() == 0 ||
          r.position_error_m[static_cast<int>(h)] < best.position_error_m[static_cast<int>(h)]) {
        best = std::move(r);
      }
    }
    return best;
  }
};

// One arm and candidate: reach at the prepose and the contact, and the hits of sampled IK
// solutions at the prepose ("free" counts the collision-free ones).
struct CandidateProbe {
  bool reached = false;
  double error_m = 0;  // the acting palm's best remaining position error (0: reached)
  std::map<std::string, int> hits;
  int free = 0;
};
CandidateProbe ProbeCandidate(const ProbeRobot& r, const Scene& scene, Hand h,
                              const ActingCandidate& c, std::uint64_t seed) {
  CandidateProbe out;
  const int i = static_cast<int>(h);
  for (const Eigen::Isometry3d* X : {&c.p_pre, &c.p_T}) {
    const IkResult ik = r.Reach(h, *X);
    if (!ik.success) {
      out.error_m = std::max(out.error_m, ik.position_error_m[i]);
      return out;
    }
  }
  out.reached = true;
  const RobotDescription& d = r.kin.description();
  std::mt19937_64 gen(seed);
  std::optional<Eigen::Isometry3d> T[2];
  T[i] = c.p_pre;
  CollisionQuery free;
  free.margin_m = free.static_margin_m = r.options.approach_clearance_m;
  free.hand_static_margin_m = 0;
  IkOptions ik = r.options.ik;
  ik.max_restarts = 2;
  for (int k = 0; k < r.samples; ++k) {
    Eigen::VectorXd q0 = d.MidRange();
    for (Eigen::Index j = 0; j < q0.size(); ++j) {
      const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;
      q0[j] = d.lower[j] + u * (d.upper[j] - d.lower[j]);
    }
    ik.seed = seed + k;
    const IkResult s = r.kin.SolveBimanual(T[0], T[1], q0, ik);
    if (!s.success) continue;
    const CollisionResult hit = r.collision.Check(s.q, free);
    hit.free ? ++out.free : ++out.hits[HitKind(r.collision, scene, hit.hit)];
  }
  return out;
}

// For a push: every direction of the task list (PushDirectionsFrom(0)) whose sweep is clear
// and that has clear contacts, and how many of its first ten contacts an arm reaches
// (collisions ignored), as "az45 3/10".
std::string DirectionSurvey(const ProbeRobot& r, const Scene& scene, ManipulationTask task,
                            const std::vector<int>& rides) {
  std::string out;
  for (const PushDirection& d : PushDirectionsFrom(0)) {
    task.direction_W = d.d_W;
    if (PushSweepObstacle(scene, task, rides, r.options) >= 0) continue;
    std::vector<ActingCandidate> c = ActingCandidates(scene, task, r.options, rides);
    if (c.empty()) continue;
    if (c.size() > 10) c.resize(10);
    int reached = 0;
    for (const ActingCandidate& a : c) {
      for (Hand h : {Hand::kLeft, Hand::kRight}) {
        if (r.Reach(h, a.p_pre).success && r.Reach(h, a.p_T).success) {
          ++reached;
          break;
        }
      }
    }
    out += " " + d.name + " " + std::to_string(reached) + "/" + std::to_string(c.size());
  }
  return out;
}

// Every executor-unreachable one-hand run of a scene folder.
void Probe(const fs::path& dir, int restarts, int samples, Tally* tally) {
  const Json runs = Json::parse(std::ifstream(dir / "robot_runs.json"));
  const SceneData data = LoadScene(dir.string(), GtMode::kDirect, false, false);
  const Scene& scene = data.truth;
  ProbeRobot robot(scene);
  robot.restarts = restarts;
  robot.samples = samples;
  const SupportGraph closure = data.gt_direct.Closure();
  for (const Json& t : runs["tasks"]) {
    const std::string key = t["key"];
    if (!runs["runs"].contains(key + "|naive")) continue;
    const Json& naive = runs["runs"][key + "|naive"];
    const std::string stage = naive.value("unreachable_stage", "");
    if (naive["outcome"] != "unreachable" || (stage != "no IK" && stage != "no plan")) continue;
    const ManipulationTask task = TaskOf(scene, key);
    std::vector<int> rides;
    for (int j : closure.Successors(task.target)) {
      if (!scene.objects[j].is_static) rides.push_back(j);
    }
    std::vector<ActingCandidate> cands = ActingCandidates(scene, task, robot.options, rides);
    if (cands.size() > 10) cands.resize(10);
    std::printf("%s %s [%s] %zu candidates\n", dir.filename().c_str(), key.c_str(), stage.c_str(),
                cands.size());
    int reached = 0, with_free = 0;
    double nearest_m = 1e9;
    std::map<std::string, int> hits;
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      for (std::size_t k = 0; k < cands.size(); ++k) {
        const CandidateProbe p = ProbeCandidate(robot, scene, h, cands[k], 1000 + k);
        if (!p.reached) {
          nearest_m = std::min(nearest_m, p.error_m);
          continue;
        }
        ++reached;
        if (p.free > 0) ++with_free;
        for (const auto& [what, n] : p.hits) hits[what] += n;
        std::printf("    %s %-44s free %2d/%d", HandName(h), cands[k].name.c_str(), p.free,
                    samples);
        for (const auto& [what, n] : p.hits) std::printf("; %s %d", what.c_str(), n);
        std::printf("\n");
      }
    }
    std::string cls = reached == 0     ? "out of reach of both arms"
                      : with_free == 0 ? "reached, every sampled IK collides"
                                       : "a collision-free key pose exists";
    if (task.action == ActionType::kPush) {
      std::printf("  clear directions, contacts reached:%s\n",
                  DirectionSurvey(robot, scene, task, rides).c_str());
    }
    std::printf("  => %s", cls.c_str());
    if (reached == 0) std::printf(" (nearest %.0f mm)", 1000 * nearest_m);
    std::printf("\n");
    if (reached > 0 && with_free == 0) {
      const auto top = std::max_element(hits.begin(), hits.end(),
                                        [](auto& a, auto& b) { return a.second < b.second; });
      if (top != hits.end()) cls += ": mostly " + top->first.substr(0, top->first.find(" ("));
    }
    tally->Add(stage + ": " + cls);
    // The planner of this build on the same task.
    const PlanStageResult plan =
        PlanManipulation(robot.kin, robot.collision, scene, task, -1, rides, robot.options);
    std::printf("  this build: %s in %.3f s%s%s\n",
                plan.plan ? "planned" : PlanFailureName(plan.failure), plan.planning_s,
                plan.plan ? "" : ": ", plan.plan ? "" : plan.why.substr(0, 160).c_str());
    tally->Add(std::string("this build: ") +
               (plan.plan ? "planned" : PlanFailureName(plan.failure)));
  }
}

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SET_DIR [--restarts N] [--samples N] [--scene NAME]\n",
                 argv[0]);
    return 2;
  }
  int restarts = 60, samples = 30;
  std::string only;
  for (int i = 2; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--restarts" && i + 1 < argc) {
      restarts = std::atoi(argv[++i]);
    } else if (flag == "--samples" && i + 1 < argc) {
      samples = std::atoi(argv[++i]);
    } else if (flag == "--scene" && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "%s: unknown flag '%s'\n", argv[0], flag.c_str());
      return 2;
    }
  }
  supportbench::Tally tally;
  for (const auto& d : supportbench::probe::SceneDirs(argv[1], only))
    supportbench::Probe(d, restarts, samples, &tally);
  for (const auto& [k, v] : tally.counts) std::printf("%4d  %s\n", v, k.c_str());
  return 0;
}
