// STRIPS push and lift (paper §IV-A, Listing 1): preconditions, effects, safety check.
#pragma once

#include <string>
#include <vector>

#include "core/graph.h"

namespace supportbench {

enum class ActionType { kPush, kLift };
const char* ActionTypeName(ActionType type);
ActionType ParseActionType(const std::string& name);  // throws std::invalid_argument

// Outcome of checking an action against a support graph.
enum class ActionVerdict {
  kAllowed,  // every precondition holds on certain edges: one hand suffices
  kRefused,  // a precondition fails on certain knowledge
  kUnsafe,   // preconditions rest on uncertain or unknown edges: use Algorithm 1
};
const char* ActionVerdictName(ActionVerdict verdict);

struct ActionCheck {
  ActionVerdict verdict = ActionVerdict::kAllowed;
  std::vector<std::string> reasons;       // human-readable, one per finding
  std::vector<Edge> violating_edges;      // certain edges that violate a precondition
  std::vector<Edge> uncertain_edges;      // uncertain/unknown edges the action relies on
  std::vector<int> objects_to_secure;     // objects that may fall (sorted, unique)
  std::vector<int> other_supported;       // other objects the target supports directly
};

// Checks push(A, B, H) / lift(A, B, H) for target A resting on B: preconditions
// SUPP(B, A) and not SUPP(A, B). `is_static[i]` marks objects the robot cannot move.
ActionCheck CheckAction(const SupportGraph& graph, ActionType type, int target, int from,
                        const std::vector<bool>& is_static);

// Effects of lift (not SUPP(B, A), SUPP(H, A)); push has none. Adds the hand node if needed.
SupportGraph ApplyEffects(const SupportGraph& graph, ActionType type, int target, int from,
                          const std::string& hand);

}  // namespace supportbench
