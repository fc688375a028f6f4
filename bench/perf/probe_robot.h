// What the reach probes (bench_acting_reach_probe, bench_secure_reach_probe) share: a cached
// task key read back into a task, a tally, and the robot as the Plan stage has it for one
// scene (standing where Manipulate stands it, robot/base_placement.h; the planner's ready
// pose, motion_plan.cc PlanReady: both palms down above the pile).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "robot/base_placement.h"
#include "robot/collision_model.h"
#include "robot/kinematics.h"
#include "robot/manipulation_geometry.h"
#include "robot/push_direction.h"
#include "robot/robot_description.h"
#include "robot/safe_manipulation.h"

namespace supportbench::probe {

inline std::vector<std::string> Split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, c);) out.push_back(part);
  return out;
}

// The task of a cache key "lift:T:FROM" or "push:T:FROM:DIRECTION" (robot_runs.json).
inline ManipulationTask TaskOf(const Scene& scene, const std::string& key) {
  const auto f = Split(key, ':');
  ManipulationTask t;
  t.action = f[0] == "push" ? ActionType::kPush : ActionType::kLift;
  t.target = scene.IndexOf(f[1]);
  t.from = scene.IndexOf(f[2]);
  if (f.size() > 3) t.direction_W = ParsePushDirection(f[3]);
  return t;
}

// The scene folders of SET (SET/scenes/*) that hold a robot_runs.json, sorted; only the one
// named `only` when it is not empty.
inline std::vector<std::filesystem::path> SceneDirs(const std::filesystem::path& set,
                                                    const std::string& only = "") {
  std::vector<std::filesystem::path> dirs;
  for (const auto& e : std::filesystem::directory_iterator(set / "scenes")) {
    if (!only.empty() && e.path().filename() != only) continue;
    if (std::filesystem::exists(e.path() / "robot_runs.json")) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

struct Tally {
  std::map<std::string, int> counts;
  void Add(const std::string& k, int n = 1) { counts[k] += n; }
};

// The options with the robot placed for `scene` as Manipulate places it.
inline ManipulationOptions PlacedOptions(const Scene& scene) {
  ManipulationOptions o;
  o.X_WB = StandBehind(scene, o.X_WB);
  return o;
}

// The robot of one scene: options (placed), kinematics, whole-body checker with the scene's
// obstacles, and the planner's ready configuration.
struct SceneRobot {
  ManipulationOptions options;
  Kinematics kin;
  RobotCollisionModel collision;
  Eigen::VectorXd q_ready;

  explicit SceneRobot(const Scene& scene)
      : options(PlacedOptions(scene)),
        kin(LoadRobotDescription(DefaultRobotUrdfPath()), options.X_WB),
        collision(kin) {
    collision.SetObstacles(scene);
    std::optional<Eigen::Isometry3d> X_ready[2];
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      const double side = h == Hand::kLeft ? 1.0 : -1.0;
      Eigen::Vector3d p_W =
          options.X_WB * Eigen::Vector3d(options.ready_forward_m, side * options.ready_side_m, 0);
      p_W.z() = options.ready_height_m;
      X_ready[static_cast<int>(h)] = manipulation::PalmFrame(
          p_W, -Eigen::Vector3d::UnitZ(), options.X_WB.linear() * Eigen::Vector3d::UnitX());
    }
    q_ready = kin.SolveBimanual(X_ready[0], X_ready[1], kin.description().MidRange(), options.ik).q;
  }
};

}  // namespace supportbench::probe
