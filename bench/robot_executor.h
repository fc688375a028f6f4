// The robot layer's executor for the robot-scoring table: each scene gets a fixed, seeded task
// list, every strategy's graph (and the two bound rows) decides refuse / one hand / Algorithm 1
// (CheckAction, as Manipulate's auto mode), and the simulated ARMAR-III executes.
//
// Task list (seeded by the scene's seed, else by its name; independent of the strategies
// scored), in this order of kinds, each target's `from` being its ground-truth supporter:
//   top-down  lifts of a top-most T with SUPP(T, S) in the direct ground truth for an S below
//             T (T holds S down: Algorithm 1 should secure S);
//   shifted   lifts of a top-most T where the reference extractor (a10N+UD, default options,
//             true shapes) has an uncertain edge (T, S) that is not in R (securing S is
//             unneeded);
//   lift      lifts of other top-most objects (nothing rests on them);
//   push      pushes of a sampled dynamic object along one of +x, -x, +y, -y.
// Candidates of each kind are tried in seeded order; each is executed one-handed, and kept
// when that run is clean or a support fall (a hazard), else dropped as infeasible and
// recorded with its outcome (the executor cannot do it whatever the decision).
//
// A decision does not depend on which row made it, so executions are cached by (task,
// decision), a RobotDecision (one hand, or Algorithm 1 securing S; robot_runs_io.h names it in
// the cache key, RunKey); each runs once. The cache
// and the task list are persisted in SCENE_DIR/robot_runs.json (atomic write, with the project
// commit and a hash of scene.json; a mismatch discards it).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bench/robot_runs_io.h"
#include "bench/robot_scoring.h"
#include "robot/safe_manipulation.h"

namespace supportbench {

struct RobotTaskOptions {
  int top_down = 1;          // top-down lifts per scene
  int shifted = 1;           // shifted-mass lifts per scene
  int max_lifts = 2;         // further lifts of top-most objects per scene
  int pushes = 1;            // pushes per scene
  int extra_candidates = 2;  // candidates tried per kind beyond its count
  // Simulated seconds of the scene's control run (the task world without the robot;
  // robot/safe_manipulation.h UnaidedMotionTimes): longer than the task runs (median 6.7 s,
  // longest 15.7 s on the default set). An object that moved there before a run ended is
  // charged to nobody in that run, and a task on it, or on a target whose R(T) holds it, is
  // dropped.
  double unaided_s = 16.0;
  // No task runs shorter than this (a lift: settle, descent, approach, raise, observation):
  // candidates whose target or R(target) moves unaided within it are dropped before running;
  // the others are judged against their runs' own durations.
  double min_task_s = 5.0;
  ManipulationOptions manipulation;
};

// The detection samples (robot_scoring.h DetectionSample) of SCENE_DIR/robot_runs.json: its
// executed Algorithm 1 runs whose task's one-hand run was executed too, in key order; none if
// the file is absent, damaged, or not the cache of `commit` and `scene_hash` (the checks of
// the executor's own cache read, robot_runs_io.h ReadRobotRuns).
std::vector<DetectionSample> ReadDetectionSamples(const std::string& scene_dir,
                                                  const std::string& commit,
                                                  const std::string& scene_hash);

struct RobotSceneRunner;  // robot_executor.cc: the work done with a scene's lock held

// Runs of every scene: memory cache over the on-disk cache. Thread-safe; scenes are
// independent, calls for one scene are serialised.
class RobotRunCache {
 public:
  RobotRunCache(std::string commit, RobotTaskOptions options);
  ~RobotRunCache();
  // Scores one strategy's graph, or a bound, on one scene.
  // `decision_scene`: the perceived scene the hypothesis came from (null or &scene.truth:
  // true shapes); its Algorithm 1 runs secure S as that scene shows it.
  RobotScore Score(const SceneData& scene, const SupportGraph& hypothesis,
                   const Scene* decision_scene = nullptr);
  RobotScore ScoreBound(const SceneData& scene, RobotBound bound);
  // ReadDetectionSamples of the scene's folder, as this cache's commit and the scene's hash
  // (SceneData::scene_hash) key it.
  std::vector<DetectionSample> DetectionSamples(const SceneData& scene) const;
  // Executions run (not read from a cache) so far.
  int executions() const;

 private:
  struct SceneState;
  SceneState& State(const SceneData& scene);
  void Prepare(SceneState& st, const SceneData& scene);
  RobotScore ScoreWith(const SceneData& scene,
                       const std::function<RobotScore(RobotSceneRunner&)>& score);
  std::string commit_;
  RobotTaskOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<SceneState>> scenes_;
  int executions_ = 0;
  friend struct RobotSceneRunner;
};

// The executor over `cache`, to pass in TableOptions::robot.
std::shared_ptr<RobotExecutor> MakeSimRobotExecutor(std::shared_ptr<RobotRunCache> cache);

}  // namespace supportbench
