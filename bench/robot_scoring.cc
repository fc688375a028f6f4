// Registry of the robot layer's executor (see robot_scoring.h).
#include "bench/robot_scoring.h"

namespace supportbench {

RobotScore& RobotScore::operator+=(const RobotScore& o) {
  tasks += o.tasks;
  done_clean += o.done_clean;
  falls_caused += o.falls_caused;
  falls_caught += o.falls_caught;
  unneeded_securing += o.unneeded_securing;
  feasible_refused += o.feasible_refused;
  gcorr_checked += o.gcorr_checked;
  gcorr_matches += o.gcorr_matches;
  return *this;
}

// One process-wide slot, set during static initialisation.
static RobotExecutorFactory& Slot() {
  static RobotExecutorFactory factory;
  return factory;
}

bool RegisterRobotExecutor(RobotExecutorFactory factory) {
  Slot() = std::move(factory);
  return true;
}

const RobotExecutorFactory& RobotExecutorFactoryOrNull() { return Slot(); }

}  // namespace supportbench
