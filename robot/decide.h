// The Decide stage of a manipulation (robot/safe_manipulation.h runs Decide -> Plan ->
// Execute -> Assess): the action check on the strategy's support graph and the mode settle
// whether the task is refused, run one-handed, or run with Algorithm 1 securing one object.
// Nothing is simulated.
#pragma once

#include <string>
#include <vector>

#include "core/actions.h"
#include "core/graph.h"
#include "robot/safe_manipulation.h"

namespace supportbench {

// What Decide settles.
struct Decision {
  enum class Kind {
    kRefused,     // auto mode and the check refuses: nothing moves
    kOneHand,     // the acting hand alone
    kAlgorithm1,  // the other hand secures `secured`
  };
  Kind kind = Kind::kOneHand;
  int secured = -1;              // kAlgorithm1: scene index of S
  std::vector<int> not_secured;  // kAlgorithm1: further objects_to_secure left unsecured
  ActionCheck check;             // CheckAction on the graph
  // False when S is static: Algorithm 1 cannot secure it, nothing runs.
  bool feasible = true;
  std::string why;  // the check's verdict and reasons, and what the mode made of them

  // Whether the task goes on to the Plan stage.
  bool act() const { return kind != Kind::kRefused && feasible; }
};

// CheckAction for the task on `graph` (nodes in scene order), the scene's static objects as
// static.
ActionCheck CheckTask(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task);

// Decide: kAuto refuses what the check refuses, runs Algorithm 1 when the check is unsafe and
// names objects to secure, else one hand; kSafe always runs Algorithm 1, kNaive always one
// hand. Algorithm 1 secures task.secure, else the check's first object to secure.
// @pre task.target is a scene index (Manipulate checks the task first).
// @throws std::invalid_argument when the object to secure is no scene object, and for kSafe
// when neither task.secure nor the check names one.
Decision Decide(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task,
                ManipulationMode mode);

// @throws std::invalid_argument "Manipulate: <what> index must be within a scene of N
// objects, got I" unless 0 <= index < N.
void CheckSceneIndex(const Scene& scene, int index, const char* what);

}  // namespace supportbench
