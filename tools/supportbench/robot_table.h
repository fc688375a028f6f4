// The robot executor `supportbench table` passes to the scoring (no process-wide registry).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>

#include "bench/robot_scoring.h"
#include "robot/safe_manipulation.h"

namespace supportbench::cli {

// The simulated ARMAR-III executor over a fresh run cache for this build's commit and, when
// it is not the default, the securing grasp's force limit (part of the cache's identity, so
// runs with another limit are never read back as these).
std::shared_ptr<RobotExecutor> MakeTableRobotExecutor(
    double grasp_force_limit_N = ManipulationOptions{}.grasp_force_limit_N);

// --grasp-force-limit N: the securing grasp's force limit (ManipulationOptions).
void AddGraspForceLimitOption(CLI::App& sub, double* grasp_force_limit_N);
// The limit itself; a UsageError (exit 2) naming the flag and value when it is <= 0 or not
// finite.
double CheckedGraspForceLimit(double grasp_force_limit_N);

}  // namespace supportbench::cli
