// STRIPS push and lift (paper §IV-A, Listing 1): preconditions, effects, safety check.
#include "core/actions.h"

#include <algorithm>
#include <stdexcept>

#include "core/enum_names.h"

namespace supportbench {
namespace {

// Rejects node indices outside the graph and target == from, naming the values.
void CheckNodes(const SupportGraph& graph, int target, int from, const char* where) {
  auto check = [&](int node, const char* what) {
    if (node < 0 || node >= graph.num_nodes()) {
      throw std::invalid_argument(std::string(where) + ": " + what + " " + std::to_string(node) +
                                  " outside a graph of " + std::to_string(graph.num_nodes()) +
                                  " nodes");
    }
  };
  check(target, "target");
  check(from, "from");
  if (target == from) {
    throw std::invalid_argument(std::string(where) + ": target and from are both node " +
                                std::to_string(target) + " (\"" + graph.nodes()[target] + "\")");
  }
}

// "(A, B)" with node names.
std::string Pair(const SupportGraph& graph, int from, int to) {
  return "(" + graph.nodes()[from] + ", " + graph.nodes()[to] + ")";
}

}  // namespace

// The names of ActionType, one table both ways (core/enum_names.h).
constexpr EnumNames<ActionType, 2> kActionTypeNames{
    "action type",
    {{{ActionType::kPush, "push"}, {ActionType::kLift, "lift"}}},
    NameCase::kAnyCase};

const char* ActionTypeName(ActionType type) { return kActionTypeNames.Name(type); }

ActionType ParseActionType(const std::string& name) { return kActionTypeNames.Parse(name); }

// The names of ActionVerdict, one table both ways (core/enum_names.h).
constexpr EnumNames<ActionVerdict, 3> kActionVerdictNames{"action verdict",
                                                          {{{ActionVerdict::kAllowed, "allowed"},
                                                            {ActionVerdict::kRefused, "refused"},
                                                            {ActionVerdict::kUnsafe, "unsafe"}}}};

const char* ActionVerdictName(ActionVerdict verdict) { return kActionVerdictNames.Name(verdict); }

ActionCheck CheckAction(const SupportGraph& graph, ActionType type, int target, int from,
                        const std::vector<bool>& is_static) {
  CheckNodes(graph, target, from, "CheckAction");
  // Nodes past the end of is_static (e.g. hands added by lift) count as movable.
  if (static_cast<int>(is_static.size()) > graph.num_nodes()) {
    throw std::invalid_argument("CheckAction: is_static has " + std::to_string(is_static.size()) +
                                " entries for a graph of " + std::to_string(graph.num_nodes()) +
                                " nodes");
  }
  const std::string& a = graph.nodes()[target];
  const std::string& b = graph.nodes()[from];
  const std::string action = std::string(ActionTypeName(type)) + "(" + a + ", " + b + ")";
  ActionCheck out;
  bool refused = false, unsafe = false;
  // A doubtful edge (A, x) of `kind`: A may hold x up, so the action is unsafe unless x is
  // secured.
  const auto secure = [&](int x, EdgeKind kind) {
    const std::string& name = graph.nodes()[x];
    unsafe = true;
    out.uncertain_edges.push_back({target, x, kind});
    out.objects_to_secure.push_back(x);
    out.reasons.push_back(action + ": edge " + Pair(graph, target, x) + " is " +
                          EdgeKindName(kind) + ": " + a + " may support " + name +
                          (kind == EdgeKind::kUncertain ? " from above" : "") + "; secure " + name);
  };

  // The robot cannot move a static object at all.
  if (target < static_cast<int>(is_static.size()) && is_static[target]) {
    refused = true;
    out.reasons.push_back(action + ": target " + a + " is static and cannot be moved");
  }

  // Precondition SUPP(B, A): A must rest on B.
  if (!graph.HasEdge(from, target)) {
    refused = true;
    out.reasons.push_back(action + ": precondition SUPP(" + b + ", " + a + ") fails: no edge " +
                          Pair(graph, from, target) + ", " + a + " does not rest on " + b);
  } else if (graph.Kind(from, target) != EdgeKind::kCertain) {
    // Uncertain or unknown: A may not rest on B after all; nothing extra to secure.
    const EdgeKind kind = graph.Kind(from, target);
    unsafe = true;
    out.uncertain_edges.push_back({from, target, kind});
    out.reasons.push_back(action + ": edge " + Pair(graph, from, target) + " is " +
                          EdgeKindName(kind) + ": precondition SUPP(" + b + ", " + a +
                          ") is not certain");
  }

  // Precondition not SUPP(A, B): A must not hold B up.
  if (graph.HasEdge(target, from)) {
    const EdgeKind kind = graph.Kind(target, from);
    if (kind == EdgeKind::kCertain) {
      refused = true;
      out.violating_edges.push_back({target, from, kind});
      out.reasons.push_back(action + ": precondition not SUPP(" + a + ", " + b +
                            ") fails: certain edge " + Pair(graph, target, from) + ", " + a +
                            " supports " + b);
    } else {
      secure(from, kind);
    }
  }

  // Everything else the target supports: doubtful edges need securing, certain ones move.
  for (int x : graph.Successors(target)) {
    if (x == from) continue;
    const EdgeKind kind = graph.Kind(target, x);
    const std::string& name = graph.nodes()[x];
    if (kind == EdgeKind::kCertain) {
      out.other_supported.push_back(x);
      out.reasons.push_back(action + ": " + name + " rests on " + a + " (certain edge " +
                            Pair(graph, target, x) + ") and moves with it");
    } else {
      secure(x, kind);
    }
  }

  // Certain violations win over doubts; sorted, unique object lists.
  out.verdict = refused  ? ActionVerdict::kRefused
                : unsafe ? ActionVerdict::kUnsafe
                         : ActionVerdict::kAllowed;
  for (std::vector<int>* list : {&out.objects_to_secure, &out.other_supported}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  return out;
}

SupportGraph ApplyEffects(const SupportGraph& graph, ActionType type, int target, int from,
                          const std::string& hand) {
  CheckNodes(graph, target, from, "ApplyEffects");
  if (hand.empty()) throw std::invalid_argument("ApplyEffects: hand name must not be empty");
  if (hand == graph.nodes()[target] || hand == graph.nodes()[from]) {
    throw std::invalid_argument("ApplyEffects: hand \"" + hand +
                                "\" names the target or the object it rests on");
  }
  SupportGraph out = graph;
  // push: no effects, the graph (and its node list) stays as it is.
  if (type == ActionType::kPush) return out;
  // lift: not SUPP(B, A), SUPP(H, A).
  out.RemoveEdge(from, target);
  const int h = out.AddNode(hand);
  out.AddEdge(h, target, EdgeKind::kCertain);
  return out;
}

}  // namespace supportbench
