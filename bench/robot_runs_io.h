// robot_runs.json, the on-disk cache of robot executions of one scene folder (written by
// bench/robot_executor.cc): {"format": "supportbench.robot_runs", "version": 1, "commit",
// "scene_hash", "runs": {"TASK|DECISION": {feasible, executed, succeeded, fall_detected,
// falls_caused, falls_caught, wall_s}}}. Only nlohmann_json and scenes/ are needed, so the
// reader can be fuzzed on its own (tests/fuzz).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace supportbench {

inline constexpr const char* kRobotRunsFile = "robot_runs.json";

// What the scoring needs of one execution.
struct RobotRun {
  bool feasible = false;
  bool executed = false;
  bool succeeded = false;      // the action's own success criterion
  bool fall_detected = false;  // the securing hand's sensor (Algorithm 1 only)
  int falls_caused = 0;        // non-target objects moved past the thresholds, not caught
  int falls_caught = 0;        // the secured object moved onto the securing hand
  double wall_s = 0;
};

// One run as stored in the cache, and back; RunFromJson throws InputError or a
// nlohmann::json::exception on a malformed run.
nlohmann::json RunToJson(const RobotRun& r);
RobotRun RunFromJson(const nlohmann::json& j);

// Reads robot_runs.json text: the cached runs if it belongs to `commit` and `scene_hash`,
// nullopt if it is a valid cache of another commit or scene. Throws InputError naming
// `source` if the text is not a well-formed robot_runs v1 document.
std::optional<std::map<std::string, RobotRun>> ParseRobotRuns(const std::string& text,
                                                              const std::string& source,
                                                              const std::string& commit,
                                                              const std::string& scene_hash);

}  // namespace supportbench
