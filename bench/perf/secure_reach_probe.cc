// A debug harness for the securing hand's reach: for every hazard of a scored set
// (a task whose one-hand run in SCENE/robot_runs.json is a support fall) whose ground-truth
// securing run was unreachable, it re-plans the task and tabulates why the securing hand
// fails: how many securing pose candidates there are, how many are clear of the heap and
// what blocks the others, whether the securing palm alone reaches a clear pose (IK with many
// restarts, the other palm free), and whether that solution is collision-free and what it
// hits. Nothing here changes a plan; it reads the set and prints.
//
//   bench_secure_reach_probe SET_DIR [--restarts N] [--blockers]
//
// --blockers adds, per hazard, S's kind and per hand how many candidates are blocked, how
// deep the hand would sink into the nearest blocker (median), which neighbours block, and how
// many of the edge-on braces (EdgeOnCandidates, the plan's fallback) are clear.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/perf/probe_robot.h"
#include "core/contacts.h"
#include "robot/hazard_kind.h"
#include "robot/manipulation_geometry.h"
#include "robot/motion_plan.h"
#include "robot/secure_pose.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using probe::Tally;
using probe::TaskOf;
using Json = nlohmann::json;

// What the hand box at X_WP first meets (other than S) within margin_m: "table", "T", "other"
// or "" when clear.
std::string Blocker(const Scene& scene, const Eigen::Isometry3d& X_WP, int S, int T,
                    double margin_m) {
  const Shape hand =
      Box{Eigen::Vector3d(2 * manipulation::kHandHalfLength_m, 2 * manipulation::kHandHalfWidth_m,
                          manipulation::kHandThickness_m)};
  const Eigen::Isometry3d X_WH = manipulation::HandBoxPose(X_WP);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == S) continue;
    const Object& o = scene.objects[j];
    if (WithinDistance(hand, X_WH, o.shape, o.X_WB(), margin_m)) {
      return o.is_static ? "table" : j == T ? "T" : "other";
    }
  }
  return "";
}

// The nearest object (other than S) the hand box at X_WP comes within margin_m of: its index
// and signed distance (negative: the depth the hand box would sink into it), or index -1.
std::pair<int, double> NearestBlocker(const Scene& scene, const Eigen::Isometry3d& X_WP, int S,
                                      double margin_m) {
  const Shape hand =
      Box{Eigen::Vector3d(2 * manipulation::kHandHalfLength_m, 2 * manipulation::kHandHalfWidth_m,
                          manipulation::kHandThickness_m)};
  const Eigen::Isometry3d X_WH = manipulation::HandBoxPose(X_WP);
  std::pair<int, double> out{-1, margin_m};
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    const Object& o = scene.objects[j];
    if (j == S || !WithinDistance(hand, X_WH, o.shape, o.X_WB(), margin_m)) continue;
    const double d = ComputeSeparation(hand, X_WH, o.shape, o.X_WB()).distance_m;
    if (out.first < 0 || d < out.second) out = {j, d};
  }
  return out;
}

// A signed distance's bin: how deep the hand would sink into what blocks it.
std::string DepthBin(double d_m) {
  if (d_m >= 0) return "gap 0-5 mm";
  if (d_m > -0.01) return "sunk 0-1 cm";
  if (d_m > -0.03) return "sunk 1-3 cm";
  return "sunk > 3 cm";
}

// The securing hand's links that may touch S at the grasp (as motion_plan.cc allows them).
std::vector<int> SecuringLinks(const RobotCollisionModel& collision, Hand H_S) {
  const std::string side = HandName(H_S);
  std::vector<int> out = {collision.HandLink(H_S)};
  for (const std::string& link : {"ft_" + side, side + "_wrist_link1", side + "_wrist_link3"}) {
    if (const int l = collision.LinkIndex(link); l >= 0) out.push_back(l);
  }
  return out;
}

// The robot of one scene (probe_robot.h), the scene and the probe's IK restarts.
struct ProbeRobot : probe::SceneRobot {
  const Scene& scene;
  int restarts = 60;

  ProbeRobot(const Scene& s, int r) : SceneRobot(s), scene(s), restarts(r) {}

  // The whole-body check at q with the securing hand's links allowed to touch S.
  CollisionResult Check(const Eigen::VectorXd& q, Hand H_S, int S) const {
    CollisionQuery query;
    query.margin_m = options.approach_clearance_m;
    for (int l : SecuringLinks(collision, H_S)) query.allowed.push_back({l, S});
    return collision.Check(q, query);
  }
};

// What the securing palm's IK at a clear pose's grasp gives from the planner's seed (the ready
// pose): not reached, free, or what it hits, and which way the shoulder rolled.
std::string FromReady(const ProbeRobot& r, Hand H_S, int S, const SecurePose& p) {
  std::optional<Eigen::Isometry3d> X[2];
  X[static_cast<int>(H_S)] = p.X_WP_grasp;
  const IkResult sol = r.kin.SolveBimanual(X[0], X[1], r.q_ready, r.options.ik);
  if (!sol.success) return "from the ready pose: not reached";
  const CollisionResult c = r.Check(sol.q, H_S, S);
  const int roll = r.kin.description().JointIndex(std::string(HandName(H_S)) + "_shoulder_roll");
  const double outward = (H_S == Hand::kLeft ? 1.0 : -1.0) * sol.q[roll];
  return std::string("from the ready pose: ") +
         (c.free ? "free" : r.collision.Describe(c.hit, &r.scene)) +
         (outward < 0 ? " (shoulder rolled inward)" : " (shoulder rolled outward)");
}

// One hand's securing poses of S for task: what blocks them, the IK from the ready pose, and
// whether the arm alone reaches them collision-free from mid-range with many restarts.
void ProbeHand(const ProbeRobot& r, const ManipulationTask& task, int S, Hand H_S,
               const std::string& which, Tally* tally) {
  const std::vector<double> yaws = {0.0, 0.5, -0.5, 1.0, -1.0, M_PI / 2, -M_PI / 2};
  const auto cands = SecurePoseCandidates(r.scene, S, task.target, H_S, yaws, r.options);
  std::map<std::string, int> blocked, hit, seeded;
  int clear = 0, reached = 0, free = 0;
  const double margin = r.options.approach_clearance_m;
  for (const SecurePose& p : cands) {
    std::string b = Blocker(r.scene, p.X_WP_grasp, S, task.target, margin);
    if (b.empty()) b = Blocker(r.scene, p.X_WP, S, task.target, margin);
    if (!b.empty()) {
      ++blocked[p.how + " by " + b];
      continue;
    }
    ++clear;
    ++seeded[FromReady(r, H_S, S, p)];
    IkOptions ik = r.options.ik;
    ik.max_restarts = r.restarts;
    std::optional<Eigen::Isometry3d> X[2];
    X[static_cast<int>(H_S)] = p.X_WP_grasp;
    const IkResult sol = r.kin.SolveBimanual(X[0], X[1], r.kin.description().MidRange(), ik);
    if (!sol.success) continue;
    ++reached;
    const CollisionResult c = r.Check(sol.q, H_S, S);
    c.free ? ++free : ++hit[r.collision.Describe(c.hit, &r.scene)];
  }
  std::printf(
      "  %s hand: %zu candidates, %d pose clear, %d reached alone (%d restarts), "
      "%d of those collision-free\n",
      HandName(H_S), cands.size(), clear, reached, r.restarts, free);
  for (const auto& [k, v] : blocked) std::printf("    blocked %d: %s\n", v, k.c_str());
  for (const auto& [k, v] : hit) std::printf("    IK in collision %d: %s\n", v, k.c_str());
  for (const auto& [k, v] : seeded) {
    std::printf("    %d: %s\n", v, k.c_str());
    tally->Add("clear poses, IK " + k, v);
  }
  tally->Add("clear poses", clear);
  tally->Add("clear poses the arm alone reaches (IK from mid-range)", reached);
  tally->Add("clear poses the arm alone reaches collision-free (IK from mid-range)", free);
  tally->Add(which + ": " +
             (clear == 0     ? "no clear pose"
              : reached == 0 ? "clear, none reached"
              : free == 0    ? "reached, all collide"
                             : "a free IK pose exists"));
}

// --blockers: for every securing pose candidate blocked at its grasp or its standoff, the pose
// kind (SecurePose::how), the nearest blocker (T, the table, or which neighbour) and how deep
// the hand box would sink into it; tallied as "blocked: KIND by WHAT, DEPTH" and, per S,
// the neighbours that block most.
void ProbeBlockers(const ProbeRobot& r, const ManipulationTask& task, int S, Hand H_S,
                   Tally* tally) {
  const std::vector<double> yaws = {0.0, 0.5, -0.5, 1.0, -1.0, M_PI / 2, -M_PI / 2};
  const auto cands = SecurePoseCandidates(r.scene, S, task.target, H_S, yaws, r.options);
  std::map<std::string, int> by_neighbour;
  std::vector<double> depths;
  int blocked = 0, beside_blocked = 0;
  for (const SecurePose& p : cands) {
    std::pair<int, double> b =
        NearestBlocker(r.scene, p.X_WP_grasp, S, r.options.approach_clearance_m);
    if (b.first < 0) b = NearestBlocker(r.scene, p.X_WP, S, r.options.approach_clearance_m);
    if (b.first < 0) continue;
    ++blocked;
    const Object& o = r.scene.objects[b.first];
    const std::string what = o.is_static ? "table" : b.first == task.target ? "T" : "neighbour";
    std::string how = p.how.substr(0, p.how.find(','));
    tally->Add("blocked: " + how + " by " + what + ", " + DepthBin(b.second));
    if (what == "neighbour") ++by_neighbour[o.id];
    depths.push_back(b.second);
    if (how == "beside") ++beside_blocked;
  }
  // The edge-on braces the plan falls back to (EdgeOnCandidates: the tip side only), clear at
  // their grasp and their standoff.
  const auto edge = EdgeOnCandidates(r.scene, S, task.target, yaws, r.options);
  int edge_clear = 0;
  for (const SecurePose& p : edge) {
    const double margin = r.options.approach_clearance_m;
    if (Blocker(r.scene, p.X_WP_grasp, S, task.target, margin).empty() &&
        Blocker(r.scene, p.X_WP, S, task.target, margin).empty()) {
      ++edge_clear;
    }
  }
  tally->Add("blocked beside poses", beside_blocked);
  tally->Add("edge-on braces", static_cast<int>(edge.size()));
  tally->Add("edge-on braces clear at grasp and standoff", edge_clear);
  std::sort(depths.begin(), depths.end());
  std::string top;
  for (const auto& [id, n] : by_neighbour) top += " " + id + " " + std::to_string(n);
  std::printf(
      "    %s hand blockers: %d of %zu blocked, depth median %.1f mm, neighbours:%s; "
      "%d blocked beside; edge-on braces clear %d of %zu\n",
      HandName(H_S), blocked, cands.size(), depths.empty() ? 0.0 : 1000 * depths[depths.size() / 2],
      top.c_str(), beside_blocked, edge_clear, edge.size());
}

// Every hazard of the scene folder whose ground-truth securing run was unreachable, both hands.
void Probe(const fs::path& dir, int restarts, bool blockers, Tally* tally) {
  const Json runs = Json::parse(std::ifstream(dir / "robot_runs.json"));
  const Scene scene = ReadSceneFile((dir / "scene.json").string());
  const ProbeRobot robot(scene, restarts);
  for (const Json& t : runs["tasks"]) {
    const std::string key = t["key"];
    const Json& naive = runs["runs"][key + "|naive"];
    if (naive["outcome"] != "support fall") continue;
    for (const std::string S_id : naive["fallen"]) {
      const std::string gt = key + "|safe:" + S_id;
      if (!runs["runs"].contains(gt)) continue;
      const Json& r = runs["runs"][gt];
      if (r["outcome"] != "unreachable") continue;
      const ManipulationTask task = TaskOf(scene, key);
      const int S = scene.IndexOf(S_id);
      const auto hands = ChooseHands(robot.options.X_WB, scene.objects[task.target].position_WB);
      std::printf("%s %s [%s]\n", dir.filename().c_str(), gt.c_str(),
                  r["unreachable_stage"].get<std::string>().c_str());
      tally->Add("hazards unreachable: " + r["unreachable_stage"].get<std::string>());
      ProbeHand(robot, task, S, hands.second, "heuristic hand", tally);
      ProbeHand(robot, task, S, hands.first, "other hand", tally);
      if (blockers) {
        std::printf("    S %s: %s\n", S_id.c_str(),
                    HazardKindName(ClassifyHazard(scene, S, task.target)));
        ProbeBlockers(robot, task, S, hands.second, tally);
        ProbeBlockers(robot, task, S, hands.first, tally);
      }
    }
  }
}

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SET_DIR [--restarts N]\n", argv[0]);
    return 2;
  }
  int restarts = 60;
  bool blockers = false;
  for (int i = 2; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--restarts" && i + 1 < argc) {
      restarts = std::atoi(argv[++i]);
    } else if (flag == "--blockers") {
      blockers = true;
    } else {
      std::fprintf(stderr, "%s: unknown flag '%s'\n", argv[0], flag.c_str());
      return 2;
    }
  }
  supportbench::Tally tally;
  for (const auto& d : supportbench::probe::SceneDirs(argv[1]))
    supportbench::Probe(d, restarts, blockers, &tally);
  for (const auto& [k, v] : tally.counts) std::printf("%4d  %s\n", v, k.c_str());
  return 0;
}
