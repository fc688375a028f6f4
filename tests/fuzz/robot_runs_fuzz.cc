// Fuzz target: the robot-runs cache reader (ParseRobotRuns). An accepted cache re-written
// by its writer (RobotRunsToJson) reads back to the same file, text for text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "bench/robot_runs_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const auto file = ParseRobotRuns(text, "robot_runs.json", "fuzzcommit", "fuzzhash");
    if (!file) return;
    const std::string written = RobotRunsToJson(*file);
    const auto again = ParseRobotRuns(written, "again.json", "fuzzcommit", "fuzzhash");
    if (!again || again->runs.size() != file->runs.size() ||
        again->tasks.size() != file->tasks.size() || RobotRunsToJson(*again) != written) {
      fuzz::Finding("cache does not round-trip");
    }
  });
  return 0;
}
