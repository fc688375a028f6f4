// Tests for core/actions: names, every verdict path of CheckAction, and ApplyEffects.
#include "core/actions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace supportbench {
namespace {

// True if some reason contains `text`.
bool HasReason(const ActionCheck& check, const std::string& text) {
  return std::any_of(check.reasons.begin(), check.reasons.end(),
                     [&](const std::string& r) { return r.find(text) != std::string::npos; });
}

std::string Reasons(const ActionCheck& check) {
  std::string out;
  for (const std::string& r : check.reasons) out += r + "\n";
  return out;
}

// Nodes: 0 table (static), 1 A, 2 B, 3 C, 4 D.
struct Pile {
  SupportGraph graph{{"table", "A", "B", "C", "D"}};
  std::vector<bool> is_static{true, false, false, false, false};
};

// Names round-trip; parsing ignores case and names a bad value.
TEST(Actions, Names) {
  EXPECT_STREQ(ActionTypeName(ActionType::kPush), "push");
  EXPECT_STREQ(ActionTypeName(ActionType::kLift), "lift");
  EXPECT_EQ(ParseActionType("push"), ActionType::kPush);
  EXPECT_EQ(ParseActionType("LiFt"), ActionType::kLift);
  try {
    ParseActionType("throw");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'throw'"), std::string::npos) << e.what();
  }
  EXPECT_STREQ(ActionVerdictName(ActionVerdict::kAllowed), "allowed");
  EXPECT_STREQ(ActionVerdictName(ActionVerdict::kRefused), "refused");
  EXPECT_STREQ(ActionVerdictName(ActionVerdict::kUnsafe), "unsafe");
}

// A rests on the table with certain knowledge and supports nothing: allowed.
TEST(CheckAction, Allowed) {
  Pile p;
  p.graph.AddEdge(0, 1, EdgeKind::kCertain);
  for (ActionType type : {ActionType::kPush, ActionType::kLift}) {
    const ActionCheck c = CheckAction(p.graph, type, 1, 0, p.is_static);
    EXPECT_EQ(c.verdict, ActionVerdict::kAllowed) << Reasons(c);
    EXPECT_TRUE(c.reasons.empty());
    EXPECT_TRUE(c.objects_to_secure.empty());
  }
}

// SUPP(B, A) missing: refused.
TEST(CheckAction, RefusedWithoutSupport) {
  Pile p;
  p.graph.AddEdge(0, 1, EdgeKind::kCertain);
  const ActionCheck c = CheckAction(p.graph, ActionType::kLift, 1, 2, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kRefused);
  EXPECT_TRUE(HasReason(c, "no edge (B, A)")) << Reasons(c);
}

// A certainly supports B as well (a cycle): not SUPP(A, B) fails, refused.
TEST(CheckAction, RefusedOnCertainReverseEdge) {
  Pile p;
  p.graph.AddEdge(2, 1, EdgeKind::kCertain);
  p.graph.AddEdge(1, 2, EdgeKind::kCertain);
  const ActionCheck c = CheckAction(p.graph, ActionType::kPush, 1, 2, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kRefused);
  ASSERT_EQ(c.violating_edges.size(), 1u);
  EXPECT_EQ(c.violating_edges[0], (Edge{1, 2, EdgeKind::kCertain}));
  EXPECT_TRUE(HasReason(c, "certain edge (A, B)")) << Reasons(c);
}

// Static targets cannot be moved, whatever the graph says.
TEST(CheckAction, RefusedStaticTarget) {
  Pile p;
  p.graph.AddEdge(1, 0, EdgeKind::kCertain);
  const ActionCheck c = CheckAction(p.graph, ActionType::kLift, 0, 1, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kRefused);
  EXPECT_TRUE(HasReason(c, "target table is static")) << Reasons(c);
}

// Refusal wins over doubts found at the same time.
TEST(CheckAction, RefusedBeatsUnsafe) {
  Pile p;
  p.graph.AddEdge(1, 3, EdgeKind::kUncertain);
  const ActionCheck c = CheckAction(p.graph, ActionType::kLift, 1, 2, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kRefused);
  EXPECT_EQ(c.objects_to_secure, std::vector<int>{3});
  EXPECT_EQ(c.reasons.size(), 2u) << Reasons(c);
}

// Paper Fig. 3b: C supports A, A supports B, UD adds uncertain (B, A). Lifting B from A
// relies on not SUPP(B, A): unsafe, secure A.
TEST(CheckAction, Fig3bLiftTopIsUnsafe) {
  Pile p;
  p.graph.AddEdge(3, 1, EdgeKind::kCertain);    // C -> A
  p.graph.AddEdge(1, 2, EdgeKind::kCertain);    // A -> B
  p.graph.AddEdge(2, 1, EdgeKind::kUncertain);  // B -> A (UD)
  const ActionCheck c = CheckAction(p.graph, ActionType::kLift, 2, 1, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kUnsafe) << Reasons(c);
  EXPECT_EQ(c.objects_to_secure, std::vector<int>{1});
  ASSERT_EQ(c.uncertain_edges.size(), 1u);
  EXPECT_EQ(c.uncertain_edges[0], (Edge{2, 1, EdgeKind::kUncertain}));
  EXPECT_TRUE(HasReason(c, "edge (B, A) is uncertain: B may support A from above; secure A"))
      << Reasons(c);
  // Lifting A from C instead: A certainly supports B, which moves with it; the cycle
  // A <-> B does not involve C, so it is allowed.
  const ActionCheck under = CheckAction(p.graph, ActionType::kLift, 1, 3, p.is_static);
  EXPECT_EQ(under.verdict, ActionVerdict::kAllowed) << Reasons(under);
  EXPECT_EQ(under.other_supported, std::vector<int>{2});
  EXPECT_TRUE(HasReason(under, "B rests on A (certain edge (A, B))")) << Reasons(under);
}

// (A, B) unknown: unsafe, secure B.
TEST(CheckAction, UnsafeUnknownReverseEdge) {
  Pile p;
  p.graph.AddEdge(2, 1, EdgeKind::kCertain);
  p.graph.AddEdge(1, 2, EdgeKind::kUnknown);
  const ActionCheck c = CheckAction(p.graph, ActionType::kPush, 1, 2, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kUnsafe);
  EXPECT_EQ(c.objects_to_secure, std::vector<int>{2});
  EXPECT_TRUE(HasReason(c, "edge (A, B) is unknown")) << Reasons(c);
}

// SUPP(B, A) only unknown: unsafe, nothing to secure.
TEST(CheckAction, UnsafeUnknownSupport) {
  Pile p;
  p.graph.AddEdge(2, 1, EdgeKind::kUnknown);
  const ActionCheck c = CheckAction(p.graph, ActionType::kLift, 1, 2, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kUnsafe);
  EXPECT_TRUE(c.objects_to_secure.empty());
  ASSERT_EQ(c.uncertain_edges.size(), 1u);
  EXPECT_EQ(c.uncertain_edges[0], (Edge{2, 1, EdgeKind::kUnknown}));
}

// Another doubtful edge (A, X): X may fall, secure it; certain ones are listed as moving.
TEST(CheckAction, UnsafeOtherUncertainEdges) {
  Pile p;
  p.graph.AddEdge(0, 1, EdgeKind::kCertain);
  p.graph.AddEdge(1, 4, EdgeKind::kUncertain);
  p.graph.AddEdge(1, 3, EdgeKind::kUnknown);
  p.graph.AddEdge(1, 2, EdgeKind::kCertain);
  const ActionCheck c = CheckAction(p.graph, ActionType::kLift, 1, 0, p.is_static);
  EXPECT_EQ(c.verdict, ActionVerdict::kUnsafe);
  EXPECT_EQ(c.objects_to_secure, (std::vector<int>{3, 4}));
  EXPECT_EQ(c.other_supported, std::vector<int>{2});
  EXPECT_EQ(c.uncertain_edges.size(), 2u);
  EXPECT_TRUE(HasReason(c, "edge (A, D) is uncertain: A may support D from above; secure D"))
      << Reasons(c);
  EXPECT_TRUE(HasReason(c, "edge (A, C) is unknown")) << Reasons(c);
}

// Out-of-range nodes, target == from and oversize is_static are rejected.
TEST(CheckAction, Validation) {
  Pile p;
  EXPECT_THROW(CheckAction(p.graph, ActionType::kPush, 7, 0, p.is_static), std::invalid_argument);
  EXPECT_THROW(CheckAction(p.graph, ActionType::kPush, 1, 1, p.is_static), std::invalid_argument);
  EXPECT_THROW(CheckAction(p.graph, ActionType::kPush, 1, 0, std::vector<bool>(9)),
               std::invalid_argument);
  // A shorter is_static is fine: missing entries (hands) count as movable.
  p.graph.AddEdge(0, 1, EdgeKind::kCertain);
  EXPECT_EQ(CheckAction(p.graph, ActionType::kPush, 1, 0, {}).verdict, ActionVerdict::kAllowed);
}

// lift removes (B, A) and adds (H, A); push changes nothing; the hand is added once.
TEST(ApplyEffects, LiftAndPush) {
  Pile p;
  p.graph.AddEdge(0, 1, EdgeKind::kCertain);
  p.graph.AddEdge(1, 2, EdgeKind::kCertain);
  EXPECT_EQ(ApplyEffects(p.graph, ActionType::kPush, 1, 0, "right_hand"), p.graph);
  const SupportGraph lifted = ApplyEffects(p.graph, ActionType::kLift, 1, 0, "right_hand");
  ASSERT_EQ(lifted.num_nodes(), 6);
  const int h = lifted.IndexOf("right_hand");
  EXPECT_EQ(h, 5);
  EXPECT_FALSE(lifted.HasEdge(0, 1));
  EXPECT_TRUE(lifted.HasEdge(h, 1));
  EXPECT_EQ(lifted.Kind(h, 1), EdgeKind::kCertain);
  EXPECT_TRUE(lifted.HasEdge(1, 2));
  // Lifting B off A with the same hand afterwards reuses the hand node.
  const SupportGraph again = ApplyEffects(lifted, ActionType::kLift, 2, 1, "right_hand");
  EXPECT_EQ(again.num_nodes(), 6);
  EXPECT_TRUE(again.HasEdge(h, 2));
  EXPECT_FALSE(again.HasEdge(1, 2));
  EXPECT_THROW(ApplyEffects(p.graph, ActionType::kLift, 1, 0, ""), std::invalid_argument);
  EXPECT_THROW(ApplyEffects(p.graph, ActionType::kLift, 1, 0, "A"), std::invalid_argument);
  EXPECT_THROW(ApplyEffects(p.graph, ActionType::kLift, 1, 9, "h"), std::invalid_argument);
}

}  // namespace
}  // namespace supportbench
