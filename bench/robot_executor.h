// The robot layer's executor for the robot-scoring table (issue 6, item 2): each scene gets a
// fixed, seeded task list, every strategy's graph decides refuse / one hand / Algorithm 1
// (CheckAction, as Manipulate's auto mode), and the simulated ARMAR-III executes.
//
// Task list (seeded by the scene's seed, else by its name): up to `max_lifts` lifts of
// top-most objects (dynamic, nothing rests on them in the ground truth) and up to `pushes`
// pushes of a sampled dynamic object along one of +x, -x, +y, -y. Each task's `from` is the
// target's supporter in the ground truth. Candidates are drawn in seeded order and kept only
// if the robot can reach them (the one-hand execution is feasible).
//
// A decision does not depend on which strategy made it, so executions are cached by (task,
// decision): "naive" (one hand) or "safe:S" (Algorithm 1 securing S); each runs once and
// every strategy is scored from the cache. The cache is persisted in SCENE_DIR/robot_runs.json
// (atomic write, with the project commit and a hash of scene.json; a mismatch discards it).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "bench/robot_runs_io.h"
#include "bench/robot_scoring.h"
#include "robot/safe_manipulation.h"

namespace supportbench {

struct RobotTaskOptions {
  int max_lifts = 2;  // lifts of top-most objects per scene
  int pushes = 1;     // pushes per scene
  ManipulationOptions manipulation;
};

// Process-wide runs of every scene: memory cache over the on-disk cache. Thread-safe; scenes
// are independent, calls for one scene are serialised.
class RobotRunCache {
 public:
  RobotRunCache(std::string commit, RobotTaskOptions options);
  ~RobotRunCache();
  // Scores one strategy's graph on one scene.
  RobotScore Score(const SceneData& scene, const SupportGraph& hypothesis);
  // Executions run (not read from a cache) so far.
  int executions() const;

 private:
  struct SceneState;
  SceneState& State(const SceneData& scene);
  std::string commit_;
  RobotTaskOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<SceneState>> scenes_;
  int executions_ = 0;
  friend struct RobotSceneRunner;
};

// A factory for RegisterRobotExecutor: every executor it makes shares `cache`.
RobotExecutorFactory SimRobotExecutorFactory(std::shared_ptr<RobotRunCache> cache);

}  // namespace supportbench
