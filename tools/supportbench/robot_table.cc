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
                                                      double load_threshold) {
  RobotTaskOptions options;
  std::string identity = kGitCommit;
  if (grasp_force_limit_N != options.manipulation.grasp_force_limit_N) {
    identity += " grasp-force-limit " + NumberText(grasp_force_limit_N);
  }
  if (load_threshold != options.manipulation.load_fraction_threshold) {
    identity += " load-threshold " + NumberText(load_threshold);
  }
  options.manipulation.grasp_force_limit_N = grasp_force_limit_N;
  options.manipulation.load_fraction_threshold = load_threshold;
  return MakeSimRobotExecutor(std::make_shared<RobotRunCache>(identity, options));
}

void AddGraspForceLimitOption(CLI::App& sub, double* grasp_force_limit_N) {
  AddNumberOption(sub, "--grasp-force-limit", grasp_force_limit_N,
                  "Grip force of the securing hand's grasp of S in newtons (> 0); with friction "
                  "0.8 it holds at most 0.8 times this, then S slips");
}

double CheckedGraspForceLimit(double grasp_force_limit_N) {
  if (!(grasp_force_limit_N > 0 && std::isfinite(grasp_force_limit_N))) {
    throw UsageError("--grasp-force-limit " + QuotedValue(NumberText(grasp_force_limit_N)) +
                     ": must be finite and > 0 (newtons)");
  }
  return grasp_force_limit_N;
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
  if (!(load_threshold > 0 && std::isfinite(load_threshold))) {
    throw UsageError("--load-threshold " + QuotedValue(NumberText(load_threshold)) +
                     ": must be finite and > 0 (a fraction of S's weight)");
  }
  return load_threshold;
}

}  // namespace supportbench::cli
