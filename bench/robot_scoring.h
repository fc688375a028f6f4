// The seam for the robot-scoring table (Algorithm 1 lives in robot/, the executor in
// bench/robot_executor.h).
//
// The comparison table prints a second table, "robot scoring per strategy", only when the
// caller passes an executor in TableOptions::robot. Nothing in bench/ invents these numbers.
// The executor receives each scene and each strategy's hypothesis graph and returns counts;
// it also scores two bound rows that no strategy produces (RobotBound).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/graph.h"
#include "robot/hazard_kind.h"

namespace supportbench {

struct SceneData;
struct Scene;

// What one execution of a task ended as. Only kSupportFall (and falls the securing hand
// caught, counted apart) are the decision's doing; the others are the executor's.
enum class RobotOutcome {
  kClean,        // done: nothing fell, the robot touched nothing it should not have
  kSupportFall,  // an object of the target's removal set R(T) fell, not caught
  kCollateral,   // another object moved: the robot touched it, or it fell without being in R(T)
  kUnreachable,  // IK or planning failed (or a clearance check refused the path)
  kNotAchieved,  // executed, but the lift did not rise or the push fell short
  kError,        // the simulation threw; the message is kept
  kRefused,      // the decision was to refuse (never executed)
};
// The names of RobotOutcome, one table both ways (core/enum_names.h), in enumerator order.
inline constexpr EnumNames<RobotOutcome, 7> kRobotOutcomeNames{
    "robot outcome",
    {{{RobotOutcome::kClean, "clean"},
      {RobotOutcome::kSupportFall, "support fall"},
      {RobotOutcome::kCollateral, "collateral"},
      {RobotOutcome::kUnreachable, "unreachable"},
      {RobotOutcome::kNotAchieved, "not achieved"},
      {RobotOutcome::kError, "error"},
      {RobotOutcome::kRefused, "refused"}}}};
inline constexpr int kRobotOutcomeCount = static_cast<int>(kRobotOutcomeNames.entries.size());
inline const char* RobotOutcomeName(RobotOutcome outcome) {
  return kRobotOutcomeNames.Name(outcome);
}
// Inverse of RobotOutcomeName. @throws std::invalid_argument naming the text.
inline RobotOutcome ParseRobotOutcome(const std::string& name) {
  return kRobotOutcomeNames.Parse(name);
}

// Counts for one row (a strategy or a bound) on one scene, or summed over scenes.
//
// A task is a hazard when its one-hand execution ends in a support fall. Tasks whose one-hand
// execution is unreachable, collateral, not achieved or an error are dropped before scoring
// (the executor cannot do them cleanly whatever the decision) and only counted in `dropped`.
struct RobotScore {
  int tasks = 0;    // kept tasks
  int dropped = 0;  // candidate tasks dropped as infeasible (the same for every row)
  // Of those: on objects that move in the control run without the robot; and those whose
  // run with the ground-truth decision is not clean (Algorithm 1 could not catch the fall
  // even when told what to secure: the executor's limit).
  int dropped_unaided = 0, dropped_truth_unclean = 0;
  std::array<int, kRobotOutcomeCount> outcomes{};  // per RobotOutcome, sums to tasks
  int objects_fallen = 0;  // objects of R(T) that fell uncaught (support falls), summed
  int falls_caught = 0;    // secured objects that fell into the securing hand
  // Hazards: Algorithm 1 chosen and nothing of R(T) fell uncaught / refused / executed and
  // something of R(T) fell.
  // Unexecuted: the decision's execution was unreachable or failed (nothing fell).
  int hazards = 0, hazards_caught = 0, hazards_refused = 0, hazards_missed = 0,
      hazards_unexecuted = 0;
  // Safe tasks: one hand / Algorithm 1 although nothing would fall / refused.
  int safe_tasks = 0, safe_one_hand = 0, safe_secured_needlessly = 0, safe_refused_needlessly = 0;
  // Algorithm 1 executions whose G_corr keeps (T, S) exactly when (T, S) is in R.
  int gcorr_checked = 0, gcorr_matches = 0;
  // Dropped hazards: candidates dropped because not even the ground-truth decision runs clean
  // (or it refuses) although their one-hand run is a support fall: real hazards the executor
  // cannot catch. Of those, the ones this row's decision flags (secures or refuses) rather
  // than doing one-handed: the graph's prediction alone, no execution.
  int dropped_hazards = 0, dropped_hazards_flagged = 0;
  // Dropped candidates whose one-hand run is unreachable, by the Plan stage that failed (no
  // grasp, contact or securing pose clear of the heap / no collision-free IK solution / no
  // collision-free motion), and those whose one-hand run is collateral.
  int dropped_no_clear_pose = 0, dropped_no_ik = 0, dropped_no_plan = 0, dropped_collateral = 0;
  // This row's executions of kept tasks: executed (not refused, reached), Algorithm 1 among
  // them; their summed planning time (s) and disturbance of the heap (m, objects other than T).
  int executed = 0, secured = 0;
  double planning_s = 0, disturbance_m = 0;
  // Hazards by kind (robot/hazard_kind.h, in HazardKind order; S is the first object of R(T)
  // that fell in the task's one-hand run, classified in the true scene): kept hazards and
  // those this row catches; dropped hazards and those this row flags.
  std::array<int, kHazardKindCount> hazards_by_kind{}, hazards_caught_by_kind{},
      dropped_hazards_by_kind{}, dropped_hazards_flagged_by_kind{};
  // Hazards whose support fall is contested in the ground-truth ensemble (the pair (T, S) in
  // groundtruth_closure.json's confidences has a fraction in (0.1, 0.9) or no vote,
  // sim/ensemble.h), reported apart (they are in the figures above too): kept and caught,
  // dropped and flagged; and the scenes whose ground truth carries confidences at all.
  int hazards_contested = 0, hazards_contested_caught = 0, dropped_hazards_contested = 0,
      dropped_hazards_contested_flagged = 0, confidence_scenes = 0;
  // What securing cost this row, over its executed Algorithm 1 runs of kept tasks: runs whose
  // S did not fall in the task's one-hand run (the support did not exist: needless securing);
  // and the securing phase's disturbance of the heap, per run the largest displacement of an
  // object other than T and S when the securing grasp had closed (robot/execute.h
  // Execution), summed and the largest (m), and the runs where it exceeded 1 cm.
  int secured_without_support = 0, securing_disturbed = 0;
  double securing_disturbance_m = 0, securing_disturbance_max_m = 0;

  int outcome(RobotOutcome o) const { return outcomes[static_cast<int>(o)]; }
  // Falls charged to the decision: support falls plus caught falls.
  int charged_falls() const { return objects_fallen + falls_caught; }
  RobotScore& operator+=(const RobotScore& o);
};

// The bound rows of every robot table.
enum class RobotBound {
  kGroundTruth,    // decisions from the direct ground-truth graph through the same check
  kAlwaysOneHand,  // no check at all: every task one-handed
};
inline constexpr EnumNames<RobotBound, 2> kRobotBoundNames{
    "robot bound",
    {{{RobotBound::kGroundTruth, "ground truth"},
      {RobotBound::kAlwaysOneHand, "always one hand"}}}};
inline const char* RobotBoundName(RobotBound bound) { return kRobotBoundNames.Name(bound); }

// One Algorithm 1 execution's detection: the detection signal (SensorReading::
// detection_fraction: the securing wrist's wrench change that stays at the run's end, or its
// change along the load the scene model expects, whichever is larger), the force change at
// the end and at its peak over the run as fractions of S's weight, the paper's peak filtered
// force (N), and whether the support existed: S fell in the same task's one-hand run.
struct DetectionSample {
  double peak_load_fraction = 0;
  double peak_filtered_force_N = 0;
  bool fell = false;
  double peak_load_down_fraction = 0;  // the peak load change along gravity, / S's weight
  double end_load_fraction = 0;        // the force change at the end, / S's weight
  bool perceived = false;              // the decision was made on perceived shapes
  double detection_fraction = 0;       // the detection signal
};

// Runs a scene's tasks with the decisions a hypothesis graph (or a bound) implies. Must be
// deterministic (seeded by the scene) and thread-safe for distinct scenes.
class RobotExecutor {
 public:
  virtual ~RobotExecutor() = default;
  // Short name for the table caption, e.g. "ARMAR-III sim, Algorithm 1".
  virtual std::string Name() const = 0;
  // `decision_scene`: the scene the hypothesis was extracted from when it is not the true one
  // (perceived shapes); Algorithm 1 then chooses its securing pose and S's weight there.
  virtual RobotScore Run(const SceneData& scene, const SupportGraph& hypothesis,
                         const std::string& strategy, const Scene* decision_scene = nullptr) = 0;
  virtual RobotScore RunBound(const SceneData& scene, RobotBound bound) = 0;
  // The detection samples of the scene's executed Algorithm 1 runs whose one-hand run was
  // executed too, as this executor recorded them (by run key); none for an executor that
  // records no runs.
  virtual std::vector<DetectionSample> DetectionSamples(const SceneData& /*scene*/) { return {}; }
};

}  // namespace supportbench
