// The robot executor `supportbench table` passes to the scoring (no process-wide registry).
#pragma once

#include <memory>

#include "bench/robot_scoring.h"

namespace supportbench::cli {

// The simulated ARMAR-III executor over a fresh run cache for this build's commit.
std::shared_ptr<RobotExecutor> MakeTableRobotExecutor();

}  // namespace supportbench::cli
