// What kind of pile a scene is, from its direct ground truth and its contacts: how deep the
// support chains go, how many objects rest on several others, how much support comes through
// near-vertical contacts or from above, and how connected the pile is. Written per scene as
// stats.json (format "supportbench.scene_stats", version 1) and summed over sets.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "sim/groundtruth.h"
#include "sim/pile.h"

namespace supportbench {

struct SceneStats {
  std::string family;                // "heap" or "groups" ("" when not generated)
  std::vector<std::string> recipes;  // groups: the recipes used, in layout order
  int dynamic_objects = 0;
  // Levels of the longest chain of dynamic objects in the direct ground truth: a dynamic
  // object without a dynamic supporter (on the table, or with no supporter the graph shows) is
  // level 1, one on it level 2 (a box on a box on the table is 2); objects supporting each
  // other (a strongly connected component) make one level together.
  int layers = 0;
  // Dynamic objects with >= 2 direct supporters (static ones included).
  int multi_supported = 0;
  // Direct ground-truth edges whose contact plane is within 10 degrees of vertical.
  int side_support_edges = 0;
  // Direct ground-truth edges whose supporter's origin lies above the supported object's.
  int top_down_edges = 0;
  // Dynamic objects touching >= 3 other dynamic objects (within the contact margin).
  int touching_three = 0;
  // Dynamic objects in the largest group of mutually touching dynamic objects.
  int largest_touching_group = 0;
  int direct_edges = 0;
  int direct_edges_between_dynamic = 0;  // neither end static
};

// Statistics of a scene with its ground truth (direct graph and contacts within δc).
SceneStats ComputeSceneStats(const Scene& scene, const GroundTruth& gt);

// Adds the family and recipes of a generated pile.
SceneStats GeneratedSceneStats(const GeneratedPile& pile);

// stats.json text (sorted keys) and back; the reader throws std::invalid_argument naming
// `source` and the field.
std::string SceneStatsJson(const SceneStats& stats);
SceneStats ParseSceneStats(const std::string& text, const std::string& source);

// Totals over a set of scenes, as fractions where the criteria ask for them.
struct SceneStatsSummary {
  int scenes = 0;
  int dynamic_objects = 0;
  double mean_layers = 0;
  double multi_supported_fraction = 0;     // of dynamic objects
  double scenes_with_side_support = 0;     // fraction of scenes
  double scenes_with_top_down = 0;         // fraction of scenes
  double touching_three_fraction = 0;      // of dynamic objects
  double mean_largest_group_fraction = 0;  // mean over scenes of largest group / dynamic
};
SceneStatsSummary SummarizeSceneStats(const std::vector<SceneStats>& stats);
nlohmann::json SceneStatsSummaryJson(const SceneStatsSummary& summary);
// One line for people: "layers 2.7, >=2 supporters 34%, side support in 41% of scenes, ...".
std::string SceneStatsSummaryLine(const SceneStatsSummary& summary);

}  // namespace supportbench
