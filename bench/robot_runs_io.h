// robot_runs.json, the on-disk cache of robot executions of one scene folder (made by
// bench/robot_executor.cc, written and read only here, RobotRunsFile): {"format":
// "supportbench.robot_runs", "version": kRobotRunsVersion, "commit", "scene_hash", "runs":
// {"TASK|DECISION" (RunKey): {outcome, message, safe, fall_detected, peak_filtered_force_N,
// secured_moved, objects_fallen, falls_caught, collateral, wall_s, planning_s,
// candidates_tried, acting_candidate, extraction, unreachable_stage, plan_attempts, disturbance_m,
// securing_disturbance_m}}, "tasks": [...], "moving_unaided_s": {id: s}}. The run
// "unaided|hold" is the scene's control run (no robot): its moved_at_s gives when each object
// that moved unaided first moved. Only nlohmann_json, scenes/ and the outcome names
// (bench/robot_scoring) are needed, so the reader can be fuzzed on its own (tests/fuzz).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/robot_scoring.h"
#include "core/geometry.h"
#include "scenes/folder_layout.h"

namespace supportbench {

// 11: the robot stands behind the table (robot/base_placement.h); the executor's reach fixes
// (motion_plan.cc); transits at the joint velocity limits; the securing hand falls back to the
// edge-on brace where no palm-face pose is clear.
// 12: the mobile base plans from the table's other sides when a task is out of reach from
// behind (robot/base_placement.h Stands); acting candidates filtered with the wrist parts too;
// Algorithm 1's lines planned from the contact where the key posture leads nowhere, and
// securing poses that close on air left out.
// 13: a lift's extraction tries slides that drag what T rests on last (robot/extraction.h);
// the detection threshold 0.472 (fall_detected and the graphs' updates follow it).
inline constexpr int kRobotRunsVersion = 13;
inline constexpr int kMaxPlanAttemptsKept = 40;
// The key of a scene's control run in "runs": its moved_at_s says when each object that moved
// unaided first moved.
inline constexpr const char* kControlRunKey = "unaided|hold";

// What a support graph decides for one robot task (bench/robot_executor.cc, CheckAction as
// Manipulate's auto mode): refuse, one hand, or Algorithm 1 securing scene object `secured`.
// An Algorithm 1 decision of a perceived strategy chooses its securing pose and S's weight in
// the perceived scene (`perceived`), so its run is another execution than the true-shape
// decision's; a one-hand run does not depend on what the decision source saw.
struct RobotDecision {
  enum class Kind { kRefused, kOneHand, kAlgorithm1 };
  Kind kind = Kind::kOneHand;
  int secured = -1;        // kAlgorithm1: scene index of the object secured; else -1
  bool perceived = false;  // kAlgorithm1: decided on perceived shapes

  static RobotDecision Refused() { return {Kind::kRefused, -1, false}; }
  static RobotDecision OneHand() { return {Kind::kOneHand, -1, false}; }
  static RobotDecision Algorithm1(int secured, bool perceived = false) {
    return {Kind::kAlgorithm1, secured, perceived};
  }
  friend bool operator==(const RobotDecision& a, const RobotDecision& b) {
    return a.kind == b.kind && a.secured == b.secured && a.perceived == b.perceived;
  }
  friend bool operator!=(const RobotDecision& a, const RobotDecision& b) { return !(a == b); }
};

// The decision as robot_runs.json names it, in run keys and messages: "refused", "naive",
// "safe:<id of the secured object>", or for a perceived decision "safe:<id>@perceived".
// @throws std::invalid_argument when an Algorithm 1 decision's object is not in `scene`.
std::string RobotDecisionName(const RobotDecision& decision, const Scene& scene);

// The key of one execution in robot_runs.json's "runs": "<task key>|<decision name>".
std::string RunKey(const std::string& task_key, const RobotDecision& decision, const Scene& scene);

// One execution, as cached.
struct RobotRun {
  RobotOutcome outcome = RobotOutcome::kError;
  std::string message;         // the error, or why it was unreachable
  bool safe = false;           // Algorithm 1
  bool fall_detected = false;  // the detection signal exceeded its threshold
  double peak_filtered_force_N = 0;
  bool secured_moved = false;  // the secured object moved
  // The detection signal with a held S: the securing wrist's peak load change as a fraction
  // of S's weight in the decision source's scene (robot/execute.h SensorReading).
  double peak_load_fraction = 0;
  // Its part along gravity (the hand taking up load), as a fraction of S's weight.
  double peak_load_down_fraction = 0;
  // Along the pull of T's support, and without a push's share (robot/execute.h
  // LoadDirections), as fractions of S's weight.
  double peak_load_support_fraction = 0;
  double peak_load_off_push_fraction = 0;
  // The change that stays at the run's end, as a fraction of S's weight.
  double end_load_fraction = 0;
  // The detection signal (robot/safe_manipulation.h SensorReading::detection_fraction): the
  // wrench change that stays at the end or the change along the load the scene model
  // expects, whichever is larger.
  double detection_fraction = 0;
  // The candidate readings of the securing wrist (robot/safe_manipulation.h
  // SensorReading::candidates), by name; empty for one-hand runs.
  std::map<std::string, double> candidates;
  // Ids of the objects that fell in this run (uncaught, other than T, not moving unaided):
  // a one-hand run's tell whether the support an Algorithm 1 run secured existed.
  std::vector<std::string> fallen;
  int objects_fallen = 0;               // objects of R(T) that fell uncaught
  int falls_caught = 0;                 // the secured object lying on the securing hand
  std::vector<std::string> collateral;  // ids of objects moved by the executor
  // The control run only: simulated time at which each object that moved unaided first moved.
  std::map<std::string, double> moved_at_s;
  double simulated_s = 0;  // simulated time of the run
  double wall_s = 0;
  // The Plan stage: its wall time, the acting candidates it took to IK, the one executed, and
  // for an unreachable run the stage that failed ("no clear pose", "no IK", "no plan").
  double planning_s = 0;
  int candidates_tried = 0;
  std::string acting_candidate;
  // Algorithm 1: how T left the held S when the task's own motion would have moved it into
  // S (robot/extraction.h; empty: the task's motion).
  std::string extraction;
  std::string unreachable_stage;
  // Every failed plan attempt ("<stage>: <why>"), at most kMaxPlanAttemptsKept of them.
  std::vector<std::string> plan_attempts;
  // Summed displacement of the objects other than T (and other than those moving unaided)
  // from their scene poses at the end of the run (m): how much the run disturbed the heap.
  double disturbance_m = 0;
  // Algorithm 1 only: the largest displacement of an object other than T and S (and other
  // than those moving unaided) when the securing grasp had closed (m): what securing did.
  double securing_disturbance_m = 0;
};

// One run as stored in the cache, and back; RunFromJson throws InputError or a
// nlohmann::json::exception on a malformed run.
nlohmann::json RunToJson(const RobotRun& r);
RobotRun RunFromJson(const nlohmann::json& j);

// One entry of robot_runs.json's "tasks": a kept task {key, kind, kept: true, hazard}, or a
// dropped candidate {key, kind, kept: false, one_hand_outcome?, message?, reason?}.
struct RobotTaskRecord {
  std::string key;   // "lift:B:A", "push:C:table:+x"
  std::string kind;  // "top-down", "shifted", "lift", "push"
  bool kept = false;
  bool hazard = false;  // kept only: the one-hand run is a support fall
  // Dropped only: the one-hand run's outcome, when it ran; its message and why the task was
  // dropped when it is not that outcome (empty: not stored).
  std::optional<RobotOutcome> one_hand_outcome;
  std::string message;
  std::string reason;
};

// The whole robot_runs.json of one scene folder, as written and read back (format and
// version are constants of this file; "moving_unaided_s" is the control run's moved_at_s).
struct RobotRunsFile {
  std::string commit;                    // identity of the build and run options that made the runs
  std::string scene_hash;                // SceneFileHash of the scene.json the runs were made on
  std::map<std::string, RobotRun> runs;  // by RunKey, the control run kControlRunKey included
  std::vector<RobotTaskRecord> tasks;    // the kept tasks, then the dropped candidates
};

// The 64-bit hash of robot_runs.json: FNV-1a's loop with the offset basis 1469598103934665603
// (FNV's own is 14695981039346656037; existing caches and the task seeds of scenes without a
// seed were made with this one). The same on every platform, unlike std::hash.
std::uint64_t RobotRunsHash(const std::string& text);
// robot_runs.json's "scene_hash" of scene.json's bytes: RobotRunsHash in decimal.
std::string SceneFileHash(const std::string& scene_json_text);

// The file's text: sorted keys, one-space indent, a final newline.
std::string RobotRunsToJson(const RobotRunsFile& file);
// Writes RobotRunsToJson atomically to `path`. @throws OutputError as WriteFileAtomic.
void WriteRobotRuns(const std::string& path, const RobotRunsFile& file);

// Reads robot_runs.json text: the file if it belongs to `commit` and `scene_hash`, nullopt if
// it is a valid cache of another version, commit or scene. @throws InputError naming `source`
// if the text is not a well-formed robot_runs document.
std::optional<RobotRunsFile> ParseRobotRuns(const std::string& text, const std::string& source,
                                            const std::string& commit,
                                            const std::string& scene_hash);
// ParseRobotRuns of the file at `path`; nullopt also when there is no file.
// @throws InputError naming the path if it cannot be read or is not well formed.
std::optional<RobotRunsFile> ReadRobotRuns(const std::string& path, const std::string& commit,
                                           const std::string& scene_hash);

}  // namespace supportbench
