// The robot executor for `supportbench table --robot on` (bench/robot_executor.h): one run
// cache per call, keyed by this build's commit, passed in through TableOptions::robot.
#include "tools/supportbench/robot_table.h"

#include <cmath>
#include <string>

#include "bench/robot_executor.h"
#include "tools/supportbench/commands.h"
#include "tools/supportbench/flag_values.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {

std::shared_ptr<RobotExecutor> MakeTableRobotExecutor(double grasp_force_limit_N,
                                                      double load_threshold,
                                                      double approach_clearance_m) {
  RobotTaskOptions options;
  std::string identity = kGitCommit;
  if (grasp_force_limit_N != options.manipulation.grasp_force_limit_N) {
    identity += " grasp-force-limit " + NumberText(grasp_force_limit_N);
  }
  if (load_threshold != options.manipulation.load_fraction_threshold) {
    identity += " load-threshold " + NumberText(load_threshold);
  }
  if (approach_clearance_m != options.manipulation.approach_clearance_m) {
    identity += " approach-clearance " + NumberText(approach_clearance_m);
  }
  options.manipulation.grasp_force_limit_N = grasp_force_limit_N;
  options.manipulation.load_fraction_threshold = load_threshold;
  options.manipulation.approach_clearance_m = approach_clearance_m;
  return MakeSimRobotExecutor(std::make_shared<RobotRunCache>(identity, options));
}

namespace {

// The value of a flag that must be finite and > 0; a UsageError naming the flag, the value
// and `unit` otherwise.
double CheckedPositive(const char* flag, double value, const char* unit) {
  if (!(value > 0 && std::isfinite(value))) {
    throw UsageError(std::string(flag) + " " + QuotedValue(NumberText(value)) +
                     ": must be finite and > 0 (" + unit + ")");
  }
  return value;
}

}  // namespace

void AddGraspForceLimitOption(CLI::App& sub, double* grasp_force_limit_N) {
  AddNumberOption(sub, "--grasp-force-limit", grasp_force_limit_N,
                  "Grip force of the securing hand's grasp of S in newtons (> 0); with friction "
                  "0.8 it holds at most 0.8 times this, then S slips");
}

double CheckedGraspForceLimit(double grasp_force_limit_N) {
  return CheckedPositive("--grasp-force-limit", grasp_force_limit_N, "newtons");
}

void AddLoadThresholdOption(CLI::App& sub, double* load_threshold) {
  AddNumberOption(sub, "--load-threshold", load_threshold,
                  "Support detection threshold (> 0) on the securing wrist's signal, a "
                  "fraction: the larger of its wrench change that stays at the run's end "
                  "(force / S's weight, torque / (S's weight x 4.5 cm)) and its force change "
                  "along the hand load the scene expects (robot/README.md, 'The detection "
                  "signal')");
}

double CheckedLoadThreshold(double load_threshold) {
  return CheckedPositive("--load-threshold", load_threshold, "a fraction of S's weight");
}

void AddApproachClearanceOption(CLI::App& sub, double* approach_clearance_m) {
  AddNumberOption(sub, "--approach-clearance", approach_clearance_m,
                  "Clearance in metres (> 0) every robot link keeps from every object in every "
                  "planned configuration (the acting hand from all but T), else the task is "
                  "unreachable; also how near T an object counts as touching it (T's swept "
                  "volume ignores those at rest against it)");
}

double CheckedApproachClearance(double approach_clearance_m) {
  return CheckedPositive("--approach-clearance", approach_clearance_m, "metres");
}

}  // namespace supportbench::cli
