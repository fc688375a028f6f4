// Registers the robot layer's executor for `supportbench table` (bench/robot_executor.h).
// It lives in the binary because a static initialiser inside the static library is dropped.
#include <memory>
#include <mutex>

#include "bench/robot_executor.h"
#include "tools/supportbench/version.h"

namespace supportbench::cli {
namespace {

// The shared run cache, made on first use and keyed by this build's commit.
std::unique_ptr<RobotExecutor> MakeExecutor() {
  static std::once_flag once;
  static RobotExecutorFactory factory;
  std::call_once(once, [] {
    factory =
        SimRobotExecutorFactory(std::make_shared<RobotRunCache>(kGitCommit, RobotTaskOptions{}));
  });
  return factory();
}

const bool kRobotRegistered = RegisterRobotExecutor(MakeExecutor);

}  // namespace
}  // namespace supportbench::cli
