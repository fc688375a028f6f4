// The heap family: draws are a function of the seed, the walls come and go, and what the
// drop produces is a connected heap at rest with layers; mixed sets keep each family's scenes.
#include "sim/heap.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scenes/scene_io.h"
#include "sim/scene_stats.h"

namespace supportbench {
namespace {

PileOptions HeapOptionsFor(int min_objects, int max_objects) {
  PileOptions options;
  options.family = FamilyChoice::kHeap;
  options.min_objects = min_objects;
  options.max_objects = max_objects;
  options.gt.threads = 2;
  return options;
}

// The same seed draws the same heap: table, four walls, then the objects in drop order with
// unique ids; every object starts inside the walls and above the table.
TEST(HeapTest, DrawIsAFunctionOfTheSeed) {
  const PileOptions options = HeapOptionsFor(8, 20);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 a(seed), b(seed);
    const PileDraw da = DrawHeap(a, options), db = DrawHeap(b, options);
    EXPECT_EQ(SceneToJson(da.scene), SceneToJson(db.scene));
    EXPECT_EQ(da.family, Family::kHeap);
    EXPECT_TRUE(da.recipes.empty());
    const auto& objects = da.scene.objects;
    ASSERT_GE(objects.size(), 5u + 8u);
    ASSERT_LE(objects.size(), 5u + 20u);
    EXPECT_EQ(objects[0].id, "table");
    const double wall_x = objects[2].position_WB.x();  // wall_xp
    std::set<std::string> ids;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      ids.insert(objects[i].id);
      EXPECT_EQ(objects[i].is_static, i < 5) << objects[i].id;
      if (i < 5) continue;
      EXPECT_GT(objects[i].position_WB.z(), 0.0);
      EXPECT_LT(std::abs(objects[i].position_WB.x()), wall_x) << objects[i].id;
      EXPECT_LT(std::abs(objects[i].position_WB.y()), wall_x) << objects[i].id;
      EXPECT_GT(objects[i].mass_kg, 0.0);
    }
    EXPECT_EQ(ids.size(), objects.size());
  }
}

// Generated heaps: walls gone, at rest (the ground truth ran its removals), replayable, and
// heaps rather than scattered objects: over a few seeds there are layers, objects on several
// supporters and one large touching group.
TEST(HeapTest, GeneratedHeapsAreConnectedAndLayered) {
  const PileOptions options = HeapOptionsFor(8, 12);
  std::vector<SceneStats> stats;
  for (std::uint64_t seed = 100; seed < 104; ++seed) {
    const GeneratedPile pile = GeneratePile(seed, options);
    EXPECT_EQ(pile.family, Family::kHeap);
    EXPECT_EQ(pile.scene.name, "heap-" + std::to_string(seed));
    ASSERT_TRUE(pile.gt.at_rest());
    EXPECT_EQ(pile.gt.removals.size(), pile.scene.objects.size());
    for (const Object& o : pile.scene.objects) {
      EXPECT_EQ(o.id.rfind(kHeapWallPrefix, 0), std::string::npos) << o.id;
    }
    stats.push_back(GeneratedSceneStats(pile));
    EXPECT_EQ(stats.back().family, "heap");
    if (seed == 100) {
      EXPECT_EQ(SceneToJson(GeneratePile(seed, options).scene), SceneToJson(pile.scene));
    }
  }
  const SceneStatsSummary summary = SummarizeSceneStats(stats);
  EXPECT_GE(summary.mean_layers, 2.0) << SceneStatsSummaryLine(summary);
  EXPECT_GT(summary.multi_supported_fraction, 0.1) << SceneStatsSummaryLine(summary);
  EXPECT_GE(summary.mean_largest_group_fraction, 0.6) << SceneStatsSummaryLine(summary);
}

// A mixed set draws the family per scene from a stream of its own: its groups scenes are
// byte-identical to the groups scenes of the same seeds, and both families occur.
TEST(HeapTest, MixedKeepsEachFamilysScenes) {
  int heaps = 0, groups = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Family f = SceneFamily(seed, FamilyChoice::kMixed);
    (f == Family::kHeap ? heaps : groups)++;
    EXPECT_EQ(SceneFamily(seed, FamilyChoice::kHeap), Family::kHeap);
    EXPECT_EQ(SceneFamily(seed, FamilyChoice::kGroups), Family::kGroups);
  }
  EXPECT_GT(heaps, 10);
  EXPECT_GT(groups, 10);
  PileOptions mixed;
  mixed.family = FamilyChoice::kMixed;
  mixed.min_objects = 3;
  mixed.max_objects = 5;
  PileOptions grouped = mixed;
  grouped.family = FamilyChoice::kGroups;
  std::uint64_t seed = 0;
  while (SceneFamily(seed, FamilyChoice::kMixed) != Family::kGroups) ++seed;
  EXPECT_EQ(SceneToJson(GeneratePile(seed, mixed).scene),
            SceneToJson(GeneratePile(seed, grouped).scene));
}

// Families parse by name; a heap's object range is checked; bad heap options name the field.
TEST(HeapTest, ValidateNamesField) {
  EXPECT_EQ(ParseFamilyChoice("heap"), FamilyChoice::kHeap);
  EXPECT_EQ(ParseFamilyChoice("mixed"), FamilyChoice::kMixed);
  try {
    ParseFamilyChoice("pyramid");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'pyramid'"), std::string::npos) << e.what();
  }
  PileOptions options = HeapOptionsFor(1, 70);
  try {
    options.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "objects MIN:MAX of a heap must be within 2 to 60, got \"1:70\""),
              std::string::npos)
        << e.what();
  }
  options = HeapOptionsFor(8, 20);
  options.heap.fill = 0;
  try {
    options.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("heap.fill must be in [0.2, 10], got 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace supportbench
