// core/graph_on_scene.h: a named graph re-indexed onto a scene keeps its edges by name and
// kind, in scene order, and drops edges to names the scene does not have.
#include "core/graph_on_scene.h"

#include <gtest/gtest.h>

namespace supportbench {
namespace {

Scene ThreeObjects() {
  Scene scene;
  for (const char* id : {"table", "a", "b"}) {
    scene.objects.push_back(MakeObject(id, Sphere{0.01}, Eigen::Vector3d::Zero()));
  }
  return scene;
}

TEST(GraphOnScene, EdgesKeepTheirNamesAndKindsInSceneOrder) {
  SupportGraph named({"b", "unmatched_0", "a", "table"});
  named.AddEdge(3, 2, EdgeKind::kCertain);    // table -> a
  named.AddEdge(2, 0, EdgeKind::kUncertain);  // a -> b
  named.AddEdge(1, 0, EdgeKind::kCertain);    // unmatched_0 -> b: not an object of the scene
  const SupportGraph on = OnSceneIndices(named, ThreeObjects());
  EXPECT_EQ(on.nodes(), (std::vector<std::string>{"table", "a", "b"}));
  EXPECT_EQ(on.Edges(),
            (std::vector<Edge>{{0, 1, EdgeKind::kCertain}, {1, 2, EdgeKind::kUncertain}}));
}

TEST(GraphOnScene, AGraphAlreadyOnTheSceneIsUnchanged) {
  SupportGraph g({"table", "a", "b"});
  g.AddEdge(0, 1, EdgeKind::kCertain);
  g.AddEdge(1, 2, EdgeKind::kUnknown);
  EXPECT_EQ(OnSceneIndices(g, ThreeObjects()), g);
  EXPECT_EQ(OnSceneIndices(SupportGraph(), ThreeObjects()).num_edges(), 0);
}

// A graph on a seen scene's indices reaches the truth's through the correspondence alone (the
// seen graph's names are not read); edges with an unmatched end are dropped.
TEST(GraphOnScene, OnTrueIndicesFollowsTheCorrespondence) {
  SupportGraph seen({"p0", "p1", "p2", "p3"});
  seen.AddEdge(2, 1, EdgeKind::kCertain);  // table -> a
  seen.AddEdge(1, 0, EdgeKind::kUnknown);  // a -> b
  seen.AddEdge(3, 0, EdgeKind::kCertain);  // unmatched -> b
  SceneCorrespondence match;
  match.true_of_seen = {2, 1, 0, -1};
  match.seen_of_true = {2, 1, 0};
  const SupportGraph on = OnTrueIndices(seen, match, ThreeObjects());
  EXPECT_EQ(on.nodes(), (std::vector<std::string>{"table", "a", "b"}));
  EXPECT_EQ(on.Edges(),
            (std::vector<Edge>{{0, 1, EdgeKind::kCertain}, {1, 2, EdgeKind::kUnknown}}));
}

}  // namespace
}  // namespace supportbench
