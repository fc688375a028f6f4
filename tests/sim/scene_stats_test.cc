// Scene statistics on hand-made scenes with hand-made ground truths (no physics): each count
// of the SceneStats contract worked out by hand, the 10 degree side-support boundary, "up"
// taken from gravity, the stats.json round trip and its errors, and the set summary.
#include "sim/scene_stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "tests/expect_throws.h"

namespace supportbench {
namespace {

constexpr double kDeg = M_PI / 180.0;

// An object of `scene` at p_WB (a 0.1 m box; only is_static and the position matter here).
void Add(Scene* scene, const std::string& id, const Eigen::Vector3d& p_WB, bool is_static) {
  Object o;
  o.id = id;
  o.shape = Box{Eigen::Vector3d(0.1, 0.1, 0.1)};
  o.position_WB = p_WB;
  o.mass_kg = is_static ? 0 : 1;
  o.is_static = is_static;
  scene->objects.push_back(o);
}

// A contact pair (a < b) with its unit normal from a toward b, world frame.
Contact Touch(int a, int b, const Eigen::Vector3d& normal_W) {
  Contact c;
  c.a = a;
  c.b = b;
  c.normal_W = normal_W.normalized();
  return c;
}

// A ground truth holding only what ComputeSceneStats reads: the direct graph (certain edges
// (from, to)) and the contact pairs.
GroundTruth MakeGt(const Scene& scene, const std::vector<std::pair<int, int>>& direct,
                   std::vector<Contact> contacts) {
  GroundTruth gt;
  for (const Object& o : scene.objects) gt.ids.push_back(o.id);
  gt.direct = SupportGraph(gt.ids);
  for (const auto& [from, to] : direct) gt.direct.AddEdge(from, to, EdgeKind::kCertain);
  gt.contacts = std::move(contacts);
  return gt;
}

// The pile every count below is worked out on (z up, gravity -z):
//   0 table (static); A on the table, B on A, C on B; D beside A, held sideways by A through a
//   vertical contact plane; E alone on the table; G and H on C leaning on each other (mutual
//   support); K hanging below H (supported from above).
struct Pile {
  Scene scene;
  GroundTruth gt;
};
Pile HandPile() {
  Pile p;
  Add(&p.scene, "table", {0, 0, -0.05}, true);  // 0
  Add(&p.scene, "A", {0, 0, 0.05}, false);      // 1
  Add(&p.scene, "B", {0, 0, 0.15}, false);      // 2
  Add(&p.scene, "C", {0, 0, 0.25}, false);      // 3
  Add(&p.scene, "D", {0.1, 0, 0.06}, false);    // 4
  Add(&p.scene, "E", {0.5, 0.5, 0.05}, false);  // 5
  Add(&p.scene, "G", {-0.03, 0, 0.35}, false);  // 6
  Add(&p.scene, "H", {0.03, 0, 0.35}, false);   // 7
  Add(&p.scene, "K", {0.03, 0, 0.30}, false);   // 8
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), side = Eigen::Vector3d::UnitX();
  p.gt = MakeGt(
      p.scene,
      {{0, 1}, {1, 2}, {2, 3}, {0, 4}, {1, 4}, {0, 5}, {3, 6}, {3, 7}, {6, 7}, {7, 6}, {7, 8}},
      {Touch(0, 1, up), Touch(1, 2, up), Touch(2, 3, up), Touch(0, 4, up), Touch(1, 4, side),
       Touch(0, 5, up), Touch(3, 6, up), Touch(3, 7, up), Touch(6, 7, side), Touch(7, 8, -up)});
  return p;
}

// Every field of the contract on the hand pile, counted by hand:
//   layers: A 1, B 2, C 3, D 2 (over A), E 1, {G, H} 4 (once: mutual support), K 5;
//   multi_supported: D (table, A), G (C, H), H (C, G);
//   side support: A->D, G->H and H->G go through a vertical plane;
//   top-down: H->K only (G and H are level: not above);
//   touching among dynamic objects (the table's contacts do not count): C touches B, G, H and
//   H touches C, G, K; A touches only B and D; the group {A, B, C, D, G, H, K} holds 7;
//   11 direct edges, 8 of them without the table.
TEST(SceneStats, CountsOnAHandPile) {
  const Pile p = HandPile();
  const SceneStats s = ComputeSceneStats(p.scene, p.gt);
  EXPECT_EQ(s.family, "");
  EXPECT_TRUE(s.recipes.empty());
  EXPECT_EQ(s.dynamic_objects, 8);
  EXPECT_EQ(s.layers, 5);
  EXPECT_EQ(s.multi_supported, 3);
  EXPECT_EQ(s.side_support_edges, 3);
  EXPECT_EQ(s.top_down_edges, 1);
  EXPECT_EQ(s.touching_three, 2);
  EXPECT_EQ(s.largest_touching_group, 7);
  EXPECT_EQ(s.direct_edges, 11);
  EXPECT_EQ(s.direct_edges_between_dynamic, 8);
}

// A static object in the middle of a chain (a shelf on the table) is no layer, but it is a
// supporter: B on A and on the shelf has two.
TEST(SceneStats, StaticObjectsAreSupportersButNoLayers) {
  Scene scene;
  Add(&scene, "table", {0, 0, -0.05}, true);  // 0
  Add(&scene, "shelf", {0, 0, 0.05}, true);   // 1
  Add(&scene, "A", {0, 0, 0.15}, false);      // 2
  Add(&scene, "B", {0.05, 0, 0.25}, false);   // 3
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const GroundTruth gt =
      MakeGt(scene, {{0, 1}, {1, 2}, {2, 3}, {1, 3}},
             {Touch(0, 1, up), Touch(1, 2, up), Touch(1, 3, up), Touch(2, 3, up)});
  const SceneStats s = ComputeSceneStats(scene, gt);
  EXPECT_EQ(s.dynamic_objects, 2);
  EXPECT_EQ(s.layers, 2);
  EXPECT_EQ(s.multi_supported, 1);
  EXPECT_EQ(s.direct_edges, 4);
  EXPECT_EQ(s.direct_edges_between_dynamic, 1);
  EXPECT_EQ(s.largest_touching_group, 2);
  EXPECT_EQ(s.touching_three, 0);
}

// Side support is a contact plane within 10 degrees of vertical: a normal 9 degrees above the
// horizontal counts (either way up), one 11 degrees above does not.
TEST(SceneStats, SideSupportWithinTenDegreesOfVertical) {
  for (const auto& [tilt_deg, sign, side] : std::vector<std::tuple<double, double, bool>>{
           {0, 1, true}, {9, 1, true}, {9, -1, true}, {11, 1, false}, {11, -1, false}}) {
    SCOPED_TRACE("normal " + std::to_string(sign * tilt_deg) + " deg above the horizontal");
    Scene scene;
    Add(&scene, "table", {0, 0, -0.05}, true);
    Add(&scene, "A", {0, 0, 0.05}, false);
    Add(&scene, "B", {0.1, 0, 0.05}, false);
    const Eigen::Vector3d n(std::cos(tilt_deg * kDeg), 0, sign * std::sin(tilt_deg * kDeg));
    const GroundTruth gt = MakeGt(scene, {{0, 1}, {0, 2}, {1, 2}},
                                  {Touch(0, 1, Eigen::Vector3d::UnitZ()),
                                   Touch(0, 2, Eigen::Vector3d::UnitZ()), Touch(1, 2, n)});
    EXPECT_EQ(ComputeSceneStats(scene, gt).side_support_edges, side ? 1 : 0);
  }
}

// "Up" is against gravity, not +z. With gravity along -x (the wall is the floor): A on the
// wall, B on A through a plane normal to z (a side contact in this world), C on the wall and
// above B along +x, holding B from above. Under -z gravity the same contacts read the other way.
TEST(SceneStats, UpIsAgainstGravity) {
  Scene scene;
  scene.gravity_W = Eigen::Vector3d(-9.81, 0, 0);
  Add(&scene, "wall", {-0.05, 0, 0}, true);  // 0
  Add(&scene, "A", {0.05, 0, 0}, false);     // 1
  Add(&scene, "B", {0.05, 0, 0.1}, false);   // 2
  Add(&scene, "C", {0.15, 0, 0.1}, false);   // 3
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  const GroundTruth gt = MakeGt(scene, {{0, 1}, {1, 2}, {0, 3}, {3, 2}},
                                {Touch(0, 1, x), Touch(1, 2, z), Touch(0, 3, x), Touch(2, 3, x)});
  const SceneStats s = ComputeSceneStats(scene, gt);
  EXPECT_EQ(s.side_support_edges, 1);  // A -> B
  EXPECT_EQ(s.top_down_edges, 1);      // C -> B
  EXPECT_EQ(s.layers, 2);
  EXPECT_EQ(s.multi_supported, 1);

  // Under -z gravity the x-normal planes are vertical (wall -> A, wall -> C, C -> B) and no
  // supporter's origin is higher in z than what it supports.
  Scene flat = scene;
  flat.gravity_W = Eigen::Vector3d(0, 0, -9.81);
  const SceneStats f = ComputeSceneStats(flat, gt);
  EXPECT_EQ(f.side_support_edges, 3);
  EXPECT_EQ(f.top_down_edges, 0);
}

// No objects: every count is zero.
TEST(SceneStats, EmptySceneCountsNothing) {
  const Scene scene;
  const SceneStats s = ComputeSceneStats(scene, MakeGt(scene, {}, {}));
  EXPECT_EQ(s.dynamic_objects, 0);
  EXPECT_EQ(s.layers, 0);
  EXPECT_EQ(s.largest_touching_group, 0);
  EXPECT_EQ(s.direct_edges, 0);
}

// A generated pile's stats carry its family and recipe names, in layout order.
TEST(SceneStats, GeneratedPileAddsFamilyAndRecipes) {
  const Pile p = HandPile();
  GeneratedPile pile;
  pile.scene = p.scene;
  pile.gt = p.gt;
  pile.family = Family::kGroups;
  pile.recipes = {Recipe::kStack, Recipe::kBridge, Recipe::kStack};
  SceneStats s = GeneratedSceneStats(pile);
  EXPECT_EQ(s.family, "groups");
  EXPECT_EQ(s.recipes, (std::vector<std::string>{"stack", "bridge", "stack"}));
  EXPECT_EQ(s.layers, 5);
  EXPECT_EQ(s.direct_edges, 11);
  pile.family = Family::kHeap;
  pile.recipes.clear();
  s = GeneratedSceneStats(pile);
  EXPECT_EQ(s.family, "heap");
  EXPECT_TRUE(s.recipes.empty());
}

// A SceneStats with a distinct value in every field.
SceneStats Distinct() {
  SceneStats s;
  s.family = "groups";
  s.recipes = {"stack", "leaning"};
  s.dynamic_objects = 12;
  s.layers = 4;
  s.multi_supported = 3;
  s.side_support_edges = 2;
  s.top_down_edges = 1;
  s.touching_three = 5;
  s.largest_touching_group = 9;
  s.direct_edges = 17;
  s.direct_edges_between_dynamic = 11;
  return s;
}

// stats.json: format and version, every field under its name, keys sorted, and back.
TEST(SceneStats, JsonRoundTrip) {
  const SceneStats s = Distinct();
  const std::string text = SceneStatsJson(s);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto ordered = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys;
  for (const auto& item : ordered.items()) keys.push_back(item.key());
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end())) << text;
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("format"), "supportbench.scene_stats");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(j.at("family"), "groups");
  EXPECT_EQ(j.at("recipes"), nlohmann::json({"stack", "leaning"}));
  EXPECT_EQ(j.at("dynamic_objects"), 12);
  EXPECT_EQ(j.at("layers"), 4);
  EXPECT_EQ(j.at("multi_supported"), 3);
  EXPECT_EQ(j.at("side_support_edges"), 2);
  EXPECT_EQ(j.at("top_down_edges"), 1);
  EXPECT_EQ(j.at("touching_three"), 5);
  EXPECT_EQ(j.at("largest_touching_group"), 9);
  EXPECT_EQ(j.at("direct_edges"), 17);
  EXPECT_EQ(j.at("direct_edges_between_dynamic"), 11);
  EXPECT_EQ(j.size(), 13u);

  const SceneStats back = ParseSceneStats(text, "stats.json");
  EXPECT_EQ(SceneStatsJson(back), text);
  EXPECT_EQ(back.recipes, s.recipes);
  EXPECT_EQ(back.direct_edges_between_dynamic, 11);
}

// The reader names the source and the field; counts must be integers in [0, 10^7].
TEST(SceneStats, ParseRefusesBadFilesNamingTheField) {
  const nlohmann::json good = nlohmann::json::parse(SceneStatsJson(Distinct()));
  auto with = [&](const char* field, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[field] = value;
    return j.dump();
  };
  auto without = [&](const char* field) {
    nlohmann::json j = good;
    j.erase(field);
    return j.dump();
  };
  EXPECT_THROWS_WITH(ParseSceneStats("{", "s.json"), std::invalid_argument,
                     "s.json: not valid JSON");
  EXPECT_THROWS_WITH(ParseSceneStats("[]", "s.json"), std::invalid_argument,
                     "s.json: not a supportbench.scene_stats version 1 file");
  EXPECT_THROWS_WITH(ParseSceneStats(with("format", "supportbench.graph"), "s.json"),
                     std::invalid_argument, "not a supportbench.scene_stats version 1 file");
  EXPECT_THROWS_WITH(ParseSceneStats(with("version", 2), "s.json"), std::invalid_argument,
                     "not a supportbench.scene_stats version 1 file");
  for (const nlohmann::json& bad :
       {nlohmann::json(-1), nlohmann::json(1.5), nlohmann::json("3"), nlohmann::json(10000001)}) {
    SCOPED_TRACE(bad.dump());
    EXPECT_THROWS_WITH(ParseSceneStats(with("layers", bad), "s.json"), std::invalid_argument,
                       "s.json: field 'layers' must be a non-negative integer");
  }
  EXPECT_THROWS_WITH(ParseSceneStats(without("touching_three"), "s.json"), std::invalid_argument,
                     "s.json: field 'touching_three'");
  EXPECT_THROWS_WITH(ParseSceneStats(without("family"), "s.json"), std::invalid_argument,
                     "s.json: fields 'family' (string) and 'recipes' (strings) are required");
  EXPECT_THROWS_WITH(ParseSceneStats(with("recipes", {1, 2}), "s.json"), std::invalid_argument,
                     "fields 'family' (string) and 'recipes' (strings) are required");
  EXPECT_EQ(ParseSceneStats(with("direct_edges", 10000000), "s.json").direct_edges, 10000000);
  EXPECT_EQ(ParseSceneStats(with("layers", 0), "s.json").layers, 0);
}

// Two scenes, summed by hand: 15 objects, 5 on >= 2 supporters (1/3), 1 touching >= 3
// (1/15), side support in one scene, top-down in one, largest groups 8/10 and 5/5 (0.9).
TEST(SceneStats, SummaryOverTwoScenes) {
  SceneStats a, b;
  a.dynamic_objects = 10;
  a.layers = 3;
  a.multi_supported = 2;
  a.touching_three = 1;
  a.side_support_edges = 4;
  a.largest_touching_group = 8;
  b.dynamic_objects = 5;
  b.layers = 2;
  b.multi_supported = 3;
  b.top_down_edges = 2;
  b.largest_touching_group = 5;
  const SceneStatsSummary m = SummarizeSceneStats({a, b});
  EXPECT_EQ(m.scenes, 2);
  EXPECT_EQ(m.dynamic_objects, 15);
  EXPECT_DOUBLE_EQ(m.mean_layers, 2.5);
  EXPECT_DOUBLE_EQ(m.multi_supported_fraction, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.touching_three_fraction, 1.0 / 15.0);
  EXPECT_DOUBLE_EQ(m.scenes_with_side_support, 0.5);
  EXPECT_DOUBLE_EQ(m.scenes_with_top_down, 0.5);
  EXPECT_DOUBLE_EQ(m.mean_largest_group_fraction, 0.9);

  const nlohmann::json j = SceneStatsSummaryJson(m);
  EXPECT_EQ(j.at("scenes"), 2);
  EXPECT_EQ(j.at("dynamic_objects"), 15);
  EXPECT_DOUBLE_EQ(j.at("mean_layers").get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j.at("multi_supported_fraction").get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(j.at("touching_three_fraction").get<double>(), 1.0 / 15.0);
  EXPECT_DOUBLE_EQ(j.at("scenes_with_side_support").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("scenes_with_top_down").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("mean_largest_group_fraction").get<double>(), 0.9);
  EXPECT_EQ(j.size(), 8u);

  EXPECT_EQ(SceneStatsSummaryLine(m),
            "2 scenes: mean layers 2.50; >= 2 supporters 33% of objects; touching >= 3 7%; side "
            "support in 50% of scenes; top-down support in 50%; largest touching group 90% of a "
            "scene's objects on average");
}

// No scenes: all zero (no division by zero); a scene without dynamic objects adds nothing to
// the object fractions and 0 to the group mean.
TEST(SceneStats, SummaryOfNothing) {
  const SceneStatsSummary none = SummarizeSceneStats({});
  EXPECT_EQ(none.scenes, 0);
  EXPECT_EQ(none.mean_layers, 0);
  EXPECT_EQ(none.mean_largest_group_fraction, 0);
  SceneStats full;
  full.dynamic_objects = 4;
  full.largest_touching_group = 4;
  full.multi_supported = 1;
  const SceneStatsSummary m = SummarizeSceneStats({full, SceneStats{}});
  EXPECT_EQ(m.scenes, 2);
  EXPECT_DOUBLE_EQ(m.multi_supported_fraction, 0.25);
  EXPECT_DOUBLE_EQ(m.mean_largest_group_fraction, 0.5);
  EXPECT_TRUE(std::isfinite(m.touching_three_fraction));
}

}  // namespace
}  // namespace supportbench
