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

std::shared_ptr<RobotExecutor> MakeTableRobotExecutor(double grasp_force_limit_N) {
  RobotTaskOptions options;
  std::string identity = kGitCommit;
  if (grasp_force_limit_N != options.manipulation.grasp_force_limit_N) {
    identity += " grasp-force-limit " + NumberText(grasp_force_limit_N);
  }
  options.manipulation.grasp_force_limit_N = grasp_force_limit_N;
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

}  // namespace supportbench::cli
