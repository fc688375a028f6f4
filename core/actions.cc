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

namespace {

// The checks of one action A = target on B = from, collected into an ActionCheck: each
// failed certain precondition refuses the action, each doubtful edge makes it unsafe.
class ActionChecker {
 public:
  ActionChecker(const SupportGraph& graph, ActionType type, int target, int from)
      : graph_(graph),
        target_(target),
        from_(from),
        a_(graph.nodes()[target]),
        b_(graph.nodes()[from]),
        action_(std::string(ActionTypeName(type)) + "(" + a_ + ", " + b_ + ")") {}

  // The robot cannot move a static object at all (nodes past the end of is_static count as
  // movable).
  void CheckMovable(const std::vector<bool>& is_static) {
    if (target_ < static_cast<int>(is_static.size()) && is_static[target_]) {
      refused_ = true;
      out_.reasons.push_back(action_ + ": target " + a_ + " is static and cannot be moved");
    }
  }

  // Precondition SUPP(B, A): A must rest on B. An uncertain or unknown edge: A may not rest
  // on B after all; nothing extra to secure.
  void CheckRestsOnFrom() {
    if (!graph_.HasEdge(from_, target_)) {
      refused_ = true;
      out_.reasons.push_back(action_ + ": precondition SUPP(" + b_ + ", " + a_ +
                             ") fails: no edge " + Pair(graph_, from_, target_) + ", " + a_ +
                             " does not rest on " + b_);
    } else if (graph_.Kind(from_, target_) != EdgeKind::kCertain) {
      const EdgeKind kind = graph_.Kind(from_, target_);
      unsafe_ = true;
      out_.uncertain_edges.push_back({from_, target_, kind});
      out_.reasons.push_back(action_ + ": edge " + Pair(graph_, from_, target_) + " is " +
                             EdgeKindName(kind) + ": precondition SUPP(" + b_ + ", " + a_ +
                             ") is not certain");
    }
  }

  // Precondition not SUPP(A, B): A must not hold B up; a doubtful edge asks to secure B.
  void CheckNotHoldingFrom() {
    if (!graph_.HasEdge(target_, from_)) return;
    const EdgeKind kind = graph_.Kind(target_, from_);
    if (kind == EdgeKind::kCertain) {
      refused_ = true;
      out_.violating_edges.push_back({target_, from_, kind});
      out_.reasons.push_back(action_ + ": precondition not SUPP(" + a_ + ", " + b_ +
                             ") fails: certain edge " + Pair(graph_, target_, from_) + ", " + a_ +
                             " supports " + b_);
    } else {
      Secure(from_, kind);
    }
  }

  // Everything else the target supports: doubtful edges need securing, certain ones move.
  void CheckOthersSupported() {
    for (int x : graph_.Successors(target_)) {
      if (x == from_) continue;
      const EdgeKind kind = graph_.Kind(target_, x);
      if (kind == EdgeKind::kCertain) {
        out_.other_supported.push_back(x);
        out_.reasons.push_back(action_ + ": " + graph_.nodes()[x] + " rests on " + a_ +
                               " (certain edge " + Pair(graph_, target_, x) +
                               ") and moves with it");
      } else {
        Secure(x, kind);
      }
    }
  }

  // The verdict (certain violations win over doubts) and sorted, unique object lists.
  ActionCheck Finish() {
    out_.verdict = refused_  ? ActionVerdict::kRefused
                   : unsafe_ ? ActionVerdict::kUnsafe
                             : ActionVerdict::kAllowed;
    for (std::vector<int>* list : {&out_.objects_to_secure, &out_.other_supported}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    return std::move(out_);
  }

 private:
  // A doubtful edge (A, x) of `kind`: A may hold x up, so the action is unsafe unless x is
  // secured.
  void Secure(int x, EdgeKind kind) {
    const std::string& name = graph_.nodes()[x];
    unsafe_ = true;
    out_.uncertain_edges.push_back({target_, x, kind});
    out_.objects_to_secure.push_back(x);
    out_.reasons.push_back(action_ + ": edge " + Pair(graph_, target_, x) + " is " +
                           EdgeKindName(kind) + ": " + a_ + " may support " + name +
                           (kind == EdgeKind::kUncertain ? " from above" : "") + "; secure " +
                           name);
  }

  const SupportGraph& graph_;
  const int target_, from_;
  const std::string& a_;
  const std::string& b_;
  const std::string action_;
  ActionCheck out_;
  bool refused_ = false, unsafe_ = false;
};

}  // namespace

ActionCheck CheckAction(const SupportGraph& graph, ActionType type, int target, int from,
                        const std::vector<bool>& is_static) {
  CheckNodes(graph, target, from, "CheckAction");
  // Nodes past the end of is_static (e.g. hands added by lift) count as movable.
  if (static_cast<int>(is_static.size()) > graph.num_nodes()) {
    throw std::invalid_argument("CheckAction: is_static has " + std::to_string(is_static.size()) +
                                " entries for a graph of " + std::to_string(graph.num_nodes()) +
                                " nodes");
  }
  ActionChecker checker(graph, type, target, from);
  checker.CheckMovable(is_static);
  checker.CheckRestsOnFrom();
  checker.CheckNotHoldingFrom();
  checker.CheckOthersSupported();
  return checker.Finish();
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
