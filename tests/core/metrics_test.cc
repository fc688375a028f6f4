// Tests for core/metrics: named edge sets and precision/recall (paper eq. 6).
#include "core/metrics.h"

#include <gtest/gtest.h>

namespace supportbench {
namespace {

// Edges of every kind become (from name, to name) pairs.
TEST(NamedEdges, AllKinds) {
  SupportGraph g({"table", "A", "B"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kUnknown);
  g.AddEdge(2, 1, EdgeKind::kUncertain);
  const std::set<NamedEdge> expected{{"table", "A"}, {"A", "B"}, {"B", "A"}};
  EXPECT_EQ(NamedEdges(g), expected);
  EXPECT_TRUE(NamedEdges(SupportGraph({"x"})).empty());
}

// Graphs over differently ordered node lists compare by name.
TEST(ScoreEdges, ByNameAcrossNodeOrders) {
  SupportGraph hyp({"A", "B", "table"});
  hyp.AddEdge(2, 0, EdgeKind::kCertain);    // table -> A
  hyp.AddEdge(0, 1, EdgeKind::kCertain);    // A -> B
  hyp.AddEdge(1, 0, EdgeKind::kUncertain);  // B -> A (wrong)
  SupportGraph gt({"table", "A", "B", "C"});
  gt.AddEdge(0, 1, EdgeKind::kCertain);  // table -> A
  gt.AddEdge(1, 2, EdgeKind::kCertain);  // A -> B
  gt.AddEdge(0, 3, EdgeKind::kCertain);  // table -> C (missed)
  gt.AddEdge(3, 2, EdgeKind::kCertain);  // C -> B (missed)
  const EdgeScore s = ScoreEdges(NamedEdges(hyp), NamedEdges(gt));
  EXPECT_EQ(s.true_positives, 2);
  EXPECT_EQ(s.hypothesis_edges, 3);
  EXPECT_EQ(s.ground_truth_edges, 4);
  EXPECT_DOUBLE_EQ(s.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall(), 0.5);
  EXPECT_DOUBLE_EQ(s.f1(), 2 * (2.0 / 3.0) * 0.5 / (2.0 / 3.0 + 0.5));
}

// Empty denominators score 1; no overlap scores 0 with f1 0.
TEST(ScoreEdges, EdgeCases) {
  const EdgeScore empty = ScoreEdges(std::set<NamedEdge>{}, {});
  EXPECT_EQ(empty.precision(), 1.0);
  EXPECT_EQ(empty.recall(), 1.0);
  EXPECT_EQ(empty.f1(), 1.0);
  const EdgeScore nothing_claimed = ScoreEdges({}, {{"a", "b"}});
  EXPECT_EQ(nothing_claimed.precision(), 1.0);
  EXPECT_EQ(nothing_claimed.recall(), 0.0);
  EXPECT_DOUBLE_EQ(nothing_claimed.f1(), 0.0);
  const EdgeScore disjoint = ScoreEdges({{"a", "b"}}, {{"b", "a"}});
  EXPECT_EQ(disjoint.precision(), 0.0);
  EXPECT_EQ(disjoint.recall(), 0.0);
  EXPECT_EQ(disjoint.f1(), 0.0);
  const EdgeScore perfect = ScoreEdges({{"a", "b"}}, {{"a", "b"}});
  EXPECT_EQ(perfect.f1(), 1.0);
  EXPECT_EQ(EdgeScore{}.f1(), 1.0);
}

// By index: the same counts as by name for graphs on one node list; kinds do not matter.
TEST(ScoreEdges, ByIndex) {
  SupportGraph g({"table", "a", "b"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kUncertain);
  EXPECT_EQ(IndexEdges(g), (std::set<IndexEdge>{{0, 1}, {1, 2}}));
  EXPECT_TRUE(IndexEdges(SupportGraph({"x"})).empty());
  const EdgeScore s = ScoreEdges(IndexEdges(g), std::set<IndexEdge>{{0, 1}, {0, 2}, {2, 1}});
  EXPECT_EQ(s.true_positives, 1);
  EXPECT_EQ(s.hypothesis_edges, 2);
  EXPECT_EQ(s.ground_truth_edges, 3);
}

}  // namespace
}  // namespace supportbench
