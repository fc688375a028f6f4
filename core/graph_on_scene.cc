#include "core/graph_on_scene.h"

#include <string>
#include <vector>

namespace supportbench {

// The scene's object ids in scene order.
static std::vector<std::string> IdsOf(const Scene& scene) {
  std::vector<std::string> ids;
  ids.reserve(scene.objects.size());
  for (const Object& o : scene.objects) ids.push_back(o.id);
  return ids;
}

SupportGraph OnSceneIndices(const SupportGraph& graph, const Scene& scene) {
  SupportGraph out(IdsOf(scene));
  for (const Edge& e : graph.Edges()) {
    const int u = scene.IndexOf(graph.nodes()[e.from]);
    const int v = scene.IndexOf(graph.nodes()[e.to]);
    if (u >= 0 && v >= 0) out.AddEdge(u, v, e.kind);
  }
  return out;
}

SupportGraph OnTrueIndices(const SupportGraph& seen_graph, const SceneCorrespondence& match,
                           const Scene& truth) {
  SupportGraph out(IdsOf(truth));
  for (const Edge& e : seen_graph.Edges()) {
    const int u = match.TrueOf(e.from);
    const int v = match.TrueOf(e.to);
    if (u >= 0 && v >= 0) out.AddEdge(u, v, e.kind);
  }
  return out;
}

}  // namespace supportbench
