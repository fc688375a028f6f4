// The robot executor for `supportbench table --robot on` (bench/robot_executor.h): one run
// cache per call, keyed by this build's commit, passed in through TableOptions::robot.
#include "tools/supportbench/robot_table.h"

#include "bench/robot_executor.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {

std::shared_ptr<RobotExecutor> MakeTableRobotExecutor() {
  return MakeSimRobotExecutor(std::make_shared<RobotRunCache>(kGitCommit, RobotTaskOptions{}));
}

}  // namespace supportbench::cli
