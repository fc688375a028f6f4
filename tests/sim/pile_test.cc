// Randomized piles: portable random numbers, replay by seed, recipe coverage, and the
// ground truth of the recipes that carry the paper's cases.
#include "sim/pile.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>

#include "scenes/json_archive.h"
#include "scenes/scene_io.h"
#include "sim/heap.h"

namespace supportbench {
namespace {

// FNV-1a hashes of SceneToJson of the drawn (unsettled) scenes of seed 5000 (see below).
constexpr std::uint64_t kGroupsDraw5000 = 13177759201924681839ull;
constexpr std::uint64_t kHeapDraw5000 = 15197344336986975352ull;

// Raw mt19937_64 output is standardised: the 10000th draw from the default seed is fixed (the
// piles' draws map it to values through core/random.h, tested there).
TEST(PileTest, RngIsPortable) {
  std::mt19937_64 engine;  // default seed 5489
  for (int i = 1; i < 10000; ++i) engine();
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

// FNV-1a, 64 bit: a hash with no dependence on the standard library's implementation.
std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The draws of a seed are fixed to the bit, whatever compiler built this: C++ leaves the order
// of a call's arguments unspecified, so two draws in one call (GCC evaluates them last first,
// Clang first first) made scenes depend on the compiler. The hashes are of the drawn scenes of
// seed 5000 in both families as this commit's GCC build draws them; a change of the scene
// writer changes them too (then recompute them, and check that generated sets are unchanged).
TEST(PileTest, DrawsAreTheSameWithAnyCompiler) {
  PileOptions groups;
  groups.family = FamilyChoice::kGroups;
  std::mt19937_64 a(5000);
  EXPECT_EQ(Fnv1a(SceneToJson(DrawPile(a, groups).scene)), kGroupsDraw5000);
  PileOptions heap;
  heap.family = FamilyChoice::kHeap;
  std::mt19937_64 b(5000);
  EXPECT_EQ(Fnv1a(SceneToJson(DrawHeap(b, heap).scene)), kHeapDraw5000);
}

// The same seed draws the same pile and different seeds draw different piles (a draw that
// ignored its seed, or reused a stream, would pass the first check alone); counts stay in
// range; ids are unique.
TEST(PileTest, DrawIsAFunctionOfTheSeed) {
  PileOptions options;
  options.min_objects = 4;
  options.max_objects = 9;
  std::set<std::string> distinct;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    std::mt19937_64 r1(seed), r2(seed);
    const PileDraw a = DrawPile(r1, options);
    const PileDraw b = DrawPile(r2, options);
    EXPECT_EQ(SceneToJson(a.scene), SceneToJson(b.scene));
    distinct.insert(SceneToJson(a.scene));
    const int dynamic = static_cast<int>(a.scene.objects.size()) - 1;
    EXPECT_GE(dynamic, 4);
    EXPECT_LE(dynamic, 9);
    std::set<std::string> ids;
    for (const Object& o : a.scene.objects) {
      EXPECT_TRUE(ids.insert(o.id).second) << o.id;
      if (!o.is_static) {
        EXPECT_GE(o.mass_kg, 0.05) << o.id;
        EXPECT_LE(o.mass_kg, 2.0) << o.id;
      }
    }
    EXPECT_TRUE(a.scene.objects[0].is_static);
  }
  EXPECT_EQ(distinct.size(), 30u);
}

// Over a few dozen seeds every recipe appears.
TEST(PileTest, EveryRecipeAppears) {
  std::set<Recipe> seen;
  PileOptions options;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    for (Recipe r : DrawPile(rng, options).recipes) seen.insert(r);
  }
  EXPECT_EQ(seen.size(), 10u);
}

// Generated piles: counterweight groups hold their board (edges both ways), shifted-mass
// twins do not need the weight; every scene is at rest and replays.
TEST(PileTest, GeneratedCounterweightAndTwin) {
  PileOptions options;
  options.min_objects = 6;
  options.max_objects = 9;
  options.gt.threads = 2;
  int held = 0, twins = 0;
  for (std::uint64_t seed = 0; seed < 12 && (held == 0 || twins == 0); ++seed) {
    const GeneratedPile p = GeneratePile(seed, options);
    ASSERT_TRUE(p.gt.at_rest());
    EXPECT_EQ(p.scene.seed, seed);
    for (std::size_t k = 0; k < p.recipes.size(); ++k) {
      const std::string g = "g" + std::to_string(k);
      const int board = p.scene.IndexOf(g + "_board");
      const int weight = p.scene.IndexOf(g + "_weight");
      if (p.recipes[k] == Recipe::kCounterweight) {
        ++held;
        EXPECT_TRUE(p.gt.direct.HasEdge(weight, board)) << "seed " << seed << " " << g;
        EXPECT_TRUE(p.gt.direct.HasEdge(board, weight)) << "seed " << seed << " " << g;
      } else if (p.recipes[k] == Recipe::kShiftedMass) {
        ++twins;
        EXPECT_FALSE(p.gt.direct.HasEdge(weight, board)) << "seed " << seed << " " << g;
        EXPECT_TRUE(p.gt.direct.HasEdge(board, weight)) << "seed " << seed << " " << g;
      }
    }
  }
  EXPECT_GT(held, 0);
  EXPECT_GT(twins, 0);
}

TEST(PileTest, ValidateNamesField) {
  PileOptions options;
  options.min_objects = 5;
  options.max_objects = 3;
  try {
    options.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("objects MIN:MAX must be 1 <= MIN <= MAX <= 500, got \"5:3\""),
        std::string::npos)
        << e.what();
  }
}

// The manifest's parameters: every recorded field of the pile, heap, ground-truth and world
// options, read back equal (the one Serialize list drives both directions).
TEST(PileOptionsJsonTest, ParametersRoundTrip) {
  PileOptions o;
  o.family = FamilyChoice::kMixed;
  o.max_objects = 19;
  o.heap.fill = 1.7;
  o.heap.rest_rounds = 5;
  o.gt.quiet_deg = 0.75;
  o.gt.early_end = false;
  o.gt.world.solver_iterations = 80;
  o.gt.world.erp2 = 0.6;
  const nlohmann::json j = nlohmann::json::parse(PileOptionsJson(o));
  EXPECT_EQ(j["family"], "mixed");
  EXPECT_EQ(j["heap"]["rest_rounds"], 5);
  EXPECT_EQ(j["groundtruth"]["early_end"], false);
  EXPECT_EQ(j["world"]["solver_iterations"], 80);
  EXPECT_FALSE(j["groundtruth"].contains("world"));  // the world is recorded beside it
  const PileOptions back = FromJson<PileOptions>(j, "manifest.json: parameters");
  EXPECT_EQ(PileOptionsJson(back), PileOptionsJson(o));
  EXPECT_EQ(back.family, FamilyChoice::kMixed);
  EXPECT_EQ(back.heap.fill, 1.7);
  EXPECT_EQ(back.gt.world.erp2, 0.6);
  nlohmann::json bad = j;
  bad["heap"]["fill"] = "full";
  EXPECT_THROW(FromJson<PileOptions>(bad, "manifest.json: parameters"), InputError);
}

}  // namespace
}  // namespace supportbench
