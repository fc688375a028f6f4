#include "core/graph_on_scene.h"

#include <string>
#include <vector>

namespace supportbench {

SupportGraph OnSceneIndices(const SupportGraph& graph, const Scene& scene) {
  std::vector<std::string> ids;
  ids.reserve(scene.objects.size());
  for (const Object& o : scene.objects) ids.push_back(o.id);
  SupportGraph out(ids);
  for (const Edge& e : graph.Edges()) {
    const int u = scene.IndexOf(graph.nodes()[e.from]);
    const int v = scene.IndexOf(graph.nodes()[e.to]);
    if (u >= 0 && v >= 0) out.AddEdge(u, v, e.kind);
  }
  return out;
}

}  // namespace supportbench
