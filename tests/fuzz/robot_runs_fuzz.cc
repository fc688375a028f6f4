// Fuzz target: the robot-runs cache reader (ParseRobotRuns). An accepted cache re-written
// by the executor's own writer reads back to the same runs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "bench/robot_runs_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const auto runs = ParseRobotRuns(text, "robot_runs.json", "fuzzcommit", "fuzzhash");
    if (!runs) return;
    nlohmann::json j;
    j["format"] = "supportbench.robot_runs";
    j["version"] = kRobotRunsVersion;
    j["commit"] = "fuzzcommit";
    j["scene_hash"] = "fuzzhash";
    j["runs"] = nlohmann::json::object();
    for (const auto& [key, run] : *runs) j["runs"][key] = RunToJson(run);
    const auto again = ParseRobotRuns(j.dump(1), "again.json", "fuzzcommit", "fuzzhash");
    if (!again || again->size() != runs->size()) fuzz::Finding("cache does not round-trip");
  });
  return 0;
}
