#include "sim/scene_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace supportbench {
namespace {

constexpr double kSideSupportDeg = 10.0;

// SceneStats::layers of `graph`: levels of the longest chain of dynamic objects, a dynamic
// object without dynamic supporters being level 1 and a strongly connected component (mutual
// support) one level.
int Layers(const Scene& scene, const SupportGraph& graph) {
  int num_components = 0;
  const std::vector<int> component = graph.StronglyConnectedComponents(&num_components);
  std::vector<std::vector<int>> members(num_components);
  for (int v = 0; v < graph.num_nodes(); ++v) members[component[v]].push_back(v);
  // Components come in topological order: every supporter's level is known before use.
  std::vector<int> level(num_components, 0);
  int layers = 0;
  for (int c = 0; c < num_components; ++c) {
    bool dynamic = false;
    int below = 0;
    for (int v : members[c]) {
      if (scene.objects[v].is_static) continue;
      dynamic = true;
      for (int u : graph.Predecessors(v)) {
        if (component[u] != c && !scene.objects[u].is_static)
          below = std::max(below, level[component[u]]);
      }
    }
    if (!dynamic) continue;
    level[c] = below + 1;
    layers = std::max(layers, level[c]);
  }
  return layers;
}

// Union-find root with path halving.
int Root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

SceneStats ComputeSceneStats(const Scene& scene, const GroundTruth& gt) {
  SceneStats s;
  const int n = static_cast<int>(scene.objects.size());
  for (const Object& o : scene.objects) s.dynamic_objects += o.is_static ? 0 : 1;
  const SupportGraph& direct = gt.direct;
  s.layers = Layers(scene, direct);
  for (int v = 0; v < n; ++v) {
    if (!scene.objects[v].is_static && direct.Predecessors(v).size() >= 2) ++s.multi_supported;
  }

  // Edges: side support through a near-vertical contact plane, support from above.
  std::map<std::pair<int, int>, const Contact*> contact_of;
  for (const Contact& c : gt.contacts) contact_of[{c.a, c.b}] = &c;
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  const double max_normal_up = std::sin(kSideSupportDeg * M_PI / 180.0);
  for (const Edge& e : direct.Edges()) {
    ++s.direct_edges;
    const Object& from = scene.objects[e.from];
    const Object& to = scene.objects[e.to];
    if (!from.is_static && !to.is_static) ++s.direct_edges_between_dynamic;
    const auto it = contact_of.find({std::min(e.from, e.to), std::max(e.from, e.to)});
    if (it != contact_of.end() && std::abs(it->second->normal_W.dot(up_W)) < max_normal_up) {
      ++s.side_support_edges;
    }
    if (up_W.dot(from.position_WB - to.position_WB) > 0) ++s.top_down_edges;
  }

  // Touching dynamic objects: degrees and the largest connected group.
  std::vector<int> degree(n, 0), parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Contact& c : gt.contacts) {
    if (scene.objects[c.a].is_static || scene.objects[c.b].is_static) continue;
    ++degree[c.a];
    ++degree[c.b];
    parent[Root(parent, c.a)] = Root(parent, c.b);
  }
  std::vector<int> group_size(n, 0);
  for (int v = 0; v < n; ++v) {
    if (scene.objects[v].is_static) continue;
    if (degree[v] >= 3) ++s.touching_three;
    s.largest_touching_group = std::max(s.largest_touching_group, ++group_size[Root(parent, v)]);
  }
  return s;
}

SceneStats GeneratedSceneStats(const GeneratedPile& pile) {
  SceneStats s = ComputeSceneStats(pile.scene, pile.gt);
  s.family = FamilyName(pile.family);
  for (Recipe r : pile.recipes) s.recipes.push_back(RecipeName(r));
  return s;
}

std::string SceneStatsJson(const SceneStats& s) {
  const nlohmann::json j = {{"format", "supportbench.scene_stats"},
                            {"version", 1},
                            {"family", s.family},
                            {"recipes", s.recipes},
                            {"dynamic_objects", s.dynamic_objects},
                            {"layers", s.layers},
                            {"multi_supported", s.multi_supported},
                            {"side_support_edges", s.side_support_edges},
                            {"top_down_edges", s.top_down_edges},
                            {"touching_three", s.touching_three},
                            {"largest_touching_group", s.largest_touching_group},
                            {"direct_edges", s.direct_edges},
                            {"direct_edges_between_dynamic", s.direct_edges_between_dynamic}};
  return j.dump(2) + "\n";
}

SceneStats ParseSceneStats(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", "") != "supportbench.scene_stats" ||
      j.value("version", 0) != 1) {
    throw std::invalid_argument(source + ": not a supportbench.scene_stats version 1 file");
  }
  SceneStats s;
  auto count = [&](const char* field, int* out) {
    if (!j.contains(field) || !j[field].is_number_integer() || j[field].get<long long>() < 0 ||
        j[field].get<long long>() > 10000000) {
      throw std::invalid_argument(source + ": field '" + field +
                                  "' must be a non-negative integer");
    }
    *out = j[field].get<int>();
  };
  try {
    s.family = j.at("family").get<std::string>();
    s.recipes = j.at("recipes").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(source +
                                ": fields 'family' (string) and 'recipes' (strings) "
                                "are required");
  }
  count("dynamic_objects", &s.dynamic_objects);
  count("layers", &s.layers);
  count("multi_supported", &s.multi_supported);
  count("side_support_edges", &s.side_support_edges);
  count("top_down_edges", &s.top_down_edges);
  count("touching_three", &s.touching_three);
  count("largest_touching_group", &s.largest_touching_group);
  count("direct_edges", &s.direct_edges);
  count("direct_edges_between_dynamic", &s.direct_edges_between_dynamic);
  return s;
}

SceneStatsSummary SummarizeSceneStats(const std::vector<SceneStats>& stats) {
  SceneStatsSummary m;
  m.scenes = static_cast<int>(stats.size());
  if (stats.empty()) return m;
  int multi = 0, three = 0, side = 0, top = 0;
  double layers = 0, group = 0;
  for (const SceneStats& s : stats) {
    m.dynamic_objects += s.dynamic_objects;
    layers += s.layers;
    multi += s.multi_supported;
    three += s.touching_three;
    side += s.side_support_edges > 0 ? 1 : 0;
    top += s.top_down_edges > 0 ? 1 : 0;
    group += s.dynamic_objects > 0
                 ? static_cast<double>(s.largest_touching_group) / s.dynamic_objects
                 : 0.0;
  }
  const double scenes = m.scenes, objects = std::max(1, m.dynamic_objects);
  m.mean_layers = layers / scenes;
  m.multi_supported_fraction = multi / objects;
  m.touching_three_fraction = three / objects;
  m.scenes_with_side_support = side / scenes;
  m.scenes_with_top_down = top / scenes;
  m.mean_largest_group_fraction = group / scenes;
  return m;
}

nlohmann::json SceneStatsSummaryJson(const SceneStatsSummary& m) {
  return {{"scenes", m.scenes},
          {"dynamic_objects", m.dynamic_objects},
          {"mean_layers", m.mean_layers},
          {"multi_supported_fraction", m.multi_supported_fraction},
          {"scenes_with_side_support", m.scenes_with_side_support},
          {"scenes_with_top_down", m.scenes_with_top_down},
          {"touching_three_fraction", m.touching_three_fraction},
          {"mean_largest_group_fraction", m.mean_largest_group_fraction}};
}

std::string SceneStatsSummaryLine(const SceneStatsSummary& m) {
  return fmt::format(
      "{} scenes: mean layers {:.2f}; >= 2 supporters {:.0f}% of objects; touching >= 3 "
      "{:.0f}%; side support in {:.0f}% of scenes; top-down support in {:.0f}%; largest "
      "touching group {:.0f}% of a scene's objects on average",
      m.scenes, m.mean_layers, 100 * m.multi_supported_fraction, 100 * m.touching_three_fraction,
      100 * m.scenes_with_side_support, 100 * m.scenes_with_top_down,
      100 * m.mean_largest_group_fraction);
}

}  // namespace supportbench
