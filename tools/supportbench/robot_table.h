// The robot executor `supportbench table` passes to the scoring (no process-wide registry).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>

#include "bench/robot_scoring.h"
#include "robot/safe_manipulation.h"

namespace supportbench::cli {

// The simulated ARMAR-III executor over a fresh run cache for this build's commit and, when
// they are not the defaults, the securing grasp's force limit, the support-detection
// threshold and the approach clearance (part of the cache's identity, so runs with another
// value are never read back as these).
std::shared_ptr<RobotExecutor> MakeTableRobotExecutor(
    double grasp_force_limit_N = ManipulationOptions{}.grasp_force_limit_N,
    double load_threshold = ManipulationOptions{}.load_fraction_threshold,
    double approach_clearance_m = ManipulationOptions{}.approach_clearance_m);

// --grasp-force-limit N: the securing grasp's force limit (ManipulationOptions).
void AddGraspForceLimitOption(CLI::App& sub, double* grasp_force_limit_N);
// The limit itself; a UsageError (exit 2) naming the flag and value when it is <= 0 or not
// finite.
double CheckedGraspForceLimit(double grasp_force_limit_N);

// --load-threshold X: the support-detection threshold on the wrist's wrench change, a
// fraction of S's weight (ManipulationOptions::load_fraction_threshold).
void AddLoadThresholdOption(CLI::App& sub, double* load_threshold);
// The threshold itself; a UsageError (exit 2) naming the flag and value when it is <= 0 or
// not finite.
double CheckedLoadThreshold(double load_threshold);

// --approach-clearance M: the clearance of every planned configuration from the heap, in metres
// (ManipulationOptions::approach_clearance_m).
void AddApproachClearanceOption(CLI::App& sub, double* approach_clearance_m);
// The clearance itself; a UsageError (exit 2) naming the flag and value when it is <= 0 or
// not finite.
double CheckedApproachClearance(double approach_clearance_m);

}  // namespace supportbench::cli
