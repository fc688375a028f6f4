#include "core/graph.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

namespace supportbench {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using Pairs = std::set<std::pair<int, int>>;

SupportGraph Chain() {
  // table -> A -> B -> C
  SupportGraph g({"table", "A", "B", "C"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kCertain);
  g.AddEdge(2, 3, EdgeKind::kUncertain);
  return g;
}

TEST(SupportGraph, AddEdgeKeepsTheMoreCertainKindAndIgnoresSelfLoops) {
  SupportGraph g({"a", "b"});
  g.AddEdge(0, 1, EdgeKind::kUncertain);
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(0, 1, EdgeKind::kUnknown);
  g.AddEdge(1, 1, EdgeKind::kCertain);
  EXPECT_EQ(g.Kind(0, 1), EdgeKind::kCertain);
  EXPECT_EQ(g.num_edges(), 1);
  EXPECT_THROW(g.AddEdge(0, 5, EdgeKind::kCertain), std::out_of_range);
}

TEST(SupportGraph, ClosureOfAChain) {
  EXPECT_EQ(Chain().ClosurePairs(), (Pairs{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(SupportGraph, ClosureThroughACycleReachesEveryMemberButNotItself) {
  // Mutual support A <-> B, both on the table, B holds C.
  SupportGraph g({"table", "A", "B", "C"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kCertain);
  g.AddEdge(2, 1, EdgeKind::kUncertain);
  g.AddEdge(2, 3, EdgeKind::kCertain);
  EXPECT_EQ(g.ClosurePairs(), (Pairs{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 1}, {2, 3}}));
}

TEST(SupportGraph, ReductionDropsShortcutsOnly) {
  SupportGraph g = Chain();
  g.AddEdge(0, 2, EdgeKind::kCertain);  // implied by 0->1->2
  g.AddEdge(0, 3, EdgeKind::kCertain);  // implied
  const SupportGraph r = g.TransitiveReduction();
  EXPECT_EQ(r, Chain());
  EXPECT_EQ(r.Kind(2, 3), EdgeKind::kUncertain);
}

TEST(SupportGraph, ReductionKeepsEdgesInsideCyclesAndReducesAcrossThem) {
  // table -> A, table -> B, A <-> B, A -> C, B -> C, table -> C.
  SupportGraph g({"table", "A", "B", "C"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(0, 2, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kCertain);
  g.AddEdge(2, 1, EdgeKind::kCertain);
  g.AddEdge(1, 3, EdgeKind::kCertain);
  g.AddEdge(2, 3, EdgeKind::kCertain);
  g.AddEdge(0, 3, EdgeKind::kCertain);
  const SupportGraph r = g.TransitiveReduction();
  // {A, B} is one component: both its inner edges stay, and so do the parallel edges
  // from the table into it and out of it to C; table -> C is implied through {A, B}.
  EXPECT_TRUE(r.HasEdge(1, 2));
  EXPECT_TRUE(r.HasEdge(2, 1));
  EXPECT_TRUE(r.HasEdge(0, 1));
  EXPECT_TRUE(r.HasEdge(0, 2));
  EXPECT_TRUE(r.HasEdge(1, 3));
  EXPECT_TRUE(r.HasEdge(2, 3));
  EXPECT_FALSE(r.HasEdge(0, 3));
  // Reduction keeps the closure.
  EXPECT_EQ(r.ClosurePairs(), g.ClosurePairs());
}

TEST(SupportGraph, ReductionPreservesClosureOnRandomGraphs) {
  // Seeded random graphs with cycles: the reduction never changes reachability and
  // never keeps an edge between components that a longer path implies.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 9);
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back("n" + std::to_string(i));
    SupportGraph g(names);
    const int m = static_cast<int>(rng() % (n * n));
    for (int k = 0; k < m; ++k) g.AddEdge(rng() % n, rng() % n, EdgeKind::kCertain);
    const SupportGraph r = g.TransitiveReduction();
    ASSERT_EQ(r.ClosurePairs(), g.ClosurePairs()) << "trial " << trial;
    // Minimality across components: removing any kept cross-component edge loses reachability
    // unless a parallel edge between the same two components remains.
    int k = 0;
    const std::vector<int> comp = g.StronglyConnectedComponents(&k);
    for (const Edge& e : r.Edges()) {
      if (comp[e.from] == comp[e.to]) continue;
      SupportGraph without = r;
      for (const Edge& f : r.Edges()) {
        if (comp[f.from] == comp[e.from] && comp[f.to] == comp[e.to]) {
          without.RemoveEdge(f.from, f.to);
        }
      }
      EXPECT_NE(without.ClosurePairs(), g.ClosurePairs()) << "trial " << trial;
    }
  }
}

TEST(SupportGraph, ComponentsAreTopologicallyOrdered) {
  SupportGraph g({"a", "b", "c", "d"});
  g.AddEdge(3, 2, EdgeKind::kCertain);
  g.AddEdge(2, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kCertain);
  g.AddEdge(1, 0, EdgeKind::kCertain);
  int k = 0;
  const std::vector<int> comp = g.StronglyConnectedComponents(&k);
  EXPECT_EQ(k, 3);
  EXPECT_EQ(comp[1], comp[2]);
  for (const Edge& e : g.Edges()) EXPECT_LE(comp[e.from], comp[e.to]);
}

TEST(SupportGraph, DotUsesThePaperColours) {
  SupportGraph g({"table", "A", "B"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kUnknown);
  g.AddEdge(2, 1, EdgeKind::kUncertain);
  const std::string dot = g.ToDot("fig");
  EXPECT_THAT(dot, HasSubstr("\"table\" -> \"A\" [color=black"));
  EXPECT_THAT(dot, HasSubstr("\"A\" -> \"B\" [color=blue"));
  EXPECT_THAT(dot, HasSubstr("\"B\" -> \"A\" [color=red"));
  EXPECT_THAT(dot, HasSubstr("label=\"fig\""));
  // Only the doubtful edges carry their kind as a label.
  EXPECT_THAT(dot, HasSubstr("\"table\" -> \"A\" [color=black];"));
  EXPECT_THAT(dot, HasSubstr("label=\"unknown\""));
  EXPECT_THAT(dot, Not(HasSubstr("label=\"certain\"")));
}

TEST(SupportGraph, EdgeKindNamesRoundTrip) {
  for (EdgeKind k : {EdgeKind::kCertain, EdgeKind::kUnknown, EdgeKind::kUncertain}) {
    EXPECT_EQ(ParseEdgeKind(EdgeKindName(k)), k);
  }
  try {
    ParseEdgeKind("maybe");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'maybe'"));
  }
}

}  // namespace
}  // namespace supportbench
