// Bounded removals (sim/removal_scope.h): the scope of a removal on hand-built scenes, the
// reach bound, and equivalence with full-world removals (R, direct and reduced graphs equal)
// on the bundled scenes, hand-built cases and a few generated heaps.
#include "sim/removal_scope.h"

#include <dirent.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "sim/pile.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

using testing::EdgeSet;
using testing::Names;

GroundTruthOptions Options(bool bounded) {
  GroundTruthOptions o;
  o.threads = 2;
  o.bounded_removals = bounded;
  return o;
}

RemovalScope ScopeOf(const Scene& scene) {
  const GroundTruthOptions o;
  return RemovalScope(scene, ComputeContacts(scene, ContactOptions{o.contact_margin_m}), o.t_gt_s,
                      o.contact_margin_m);
}

std::set<std::string> Ids(const Scene& scene, const std::vector<int>& indices) {
  std::set<std::string> out;
  for (int i : indices) out.insert(scene.objects[i].id);
  return out;
}

// Two stacks of three (testing::Stack3, 0.2 m boxes at the bottom), 3 m apart on one table,
// and a lone 5 cm cube 0.5 m from the second (centre to centre).
Scene TwoFarStacks() {
  Scene s;
  s.name = "two_far_stacks";
  s.objects = {testing::MakeTable(6.0, 2.0)};
  for (const auto& [suffix, x] : {std::pair<std::string, double>{"1", -1.5}, {"2", 1.5}}) {
    for (Object o : testing::Stack3().objects) {
      if (o.is_static) continue;
      o.id += suffix;
      o.position_WB.x() += x;
      s.objects.push_back(o);
    }
  }
  s.objects.push_back(testing::MakeBox("lone", 0.05, 0.05, 0.05, 2.0, 0, 0.025, 0.2));
  return s;
}

// The bounded ground truth equals the full one: R, direct and reduced graphs.
void ExpectEquivalent(const Scene& scene, const std::string& what) {
  const GroundTruth bounded = ComputeGroundTruth(scene, Options(true));
  const GroundTruth full = ComputeGroundTruth(scene, Options(false));
  ASSERT_TRUE(full.at_rest()) << what;
  ASSERT_TRUE(bounded.at_rest()) << what;
  EXPECT_EQ(Names(bounded.removal), Names(full.removal)) << what;
  EXPECT_EQ(Names(bounded.direct), Names(full.direct)) << what;
  EXPECT_EQ(Names(bounded.reduced), Names(full.reduced)) << what;
}

// The reach bound: 2 H in the air + H / mu sliding, or rolling at sqrt(2 g H) for t_gt, plus
// twice the radius and the margin; infinite without a floor or without friction.
TEST(RemovalScopeTest, ReachBound) {
  EXPECT_NEAR(ReachOf_m(0.1, 0.5, false, 0.05, 9.81, 2.0, 0.01), 0.2 + 0.2 + 0.1 + 0.01, 1e-12);
  EXPECT_NEAR(ReachOf_m(0.1, 0.5, true, 0.05, 9.81, 2.0, 0.01),
              std::sqrt(2 * 9.81 * 0.1) * 2.0 + 0.1 + 0.01, 1e-12);
  EXPECT_TRUE(std::isinf(ReachOf_m(INFINITY, 0.5, false, 0.05, 9.81, 2.0, 0.01)));
  EXPECT_TRUE(std::isinf(ReachOf_m(0.1, 0.0, false, 0.05, 9.81, 2.0, 0.01)));
}

// Removal in one stack simulates that stack only: never the other stack or the lone cube.
// Removing the table simulates everything; removing the lone cube, nothing.
TEST(RemovalScopeTest, FarApartStacksAreNotSimulated) {
  const Scene scene = TwoFarStacks();
  const RemovalScope scope = ScopeOf(scene);
  using Set = std::set<std::string>;
  EXPECT_EQ(Ids(scene, scope.Simulated(scene.IndexOf("A1"))), (Set{"B1", "C1"}));
  EXPECT_EQ(Ids(scene, scope.Simulated(scene.IndexOf("C1"))), (Set{"A1", "B1"}));
  // The lone cube is 0.375 m from stack 2's AABB: within the reach of a 0.3 m stack.
  EXPECT_EQ(Ids(scene, scope.Simulated(scene.IndexOf("A2"))), (Set{"B2", "C2", "lone"}));
  EXPECT_TRUE(scope.Simulated(scene.IndexOf("lone")).empty());
  EXPECT_EQ(scope.Simulated(scene.IndexOf("table")).size(), scene.objects.size() - 1);
  const std::vector<bool> mask = scope.IncludeMask(scene.IndexOf("A1"));
  EXPECT_TRUE(mask[scene.IndexOf("table")]);
  EXPECT_FALSE(mask[scene.IndexOf("A1")]);
  EXPECT_FALSE(mask[scene.IndexOf("A2")]);
  EXPECT_FALSE(scope.IncludeMask(scene.IndexOf("table"))[scene.IndexOf("table")]);

  // The runs themselves left the other stack out, and the graphs equal the full ones.
  const GroundTruth gt = ComputeGroundTruth(scene, Options(true));
  ASSERT_TRUE(gt.at_rest());
  EXPECT_EQ(Ids(scene, gt.removals[scene.IndexOf("A1")].simulated), (Set{"B1", "C1"}));
  ExpectEquivalent(scene, scene.name);
}

// A falling board hits C, which touches nothing that moves: C is in the scope by reach
// alone, and the knock-on fall stays in R.
TEST(RemovalScopeTest, ReachHoldsTheKnockOnFall) {
  const Scene scene = testing::KnockOn();
  EXPECT_TRUE(Ids(scene, ScopeOf(scene).Simulated(scene.IndexOf("A"))).count("C"));
  const GroundTruth gt = ComputeGroundTruth(scene, Options(true));
  EXPECT_TRUE(Names(gt.removal).count({"A", "C"}));
  ExpectEquivalent(scene, scene.name);
}

// Hand-built cases and the bundled scenes: bounded equals full.
TEST(RemovalScopeTest, EquivalentOnHandBuiltAndBundledScenes) {
  for (const Scene& scene : {testing::Stack3(), testing::Bridge(), testing::Counterweight(false),
                             testing::LeaningBoard(), testing::SphereCradle()}) {
    ExpectEquivalent(scene, scene.name);
  }
  const std::string dir = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";
  DIR* d = opendir(dir.c_str());
  ASSERT_NE(d, nullptr) << dir;
  std::vector<std::string> files;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() > 5 && name.substr(name.size() - 5) == ".json") files.push_back(name);
  }
  closedir(d);
  ASSERT_GE(files.size(), 8u);
  for (const std::string& name : files) ExpectEquivalent(ReadSceneFile(dir + name), name);
}

// Generated heaps (small, to keep the test fast): bounded equals full.
TEST(RemovalScopeTest, EquivalentOnGeneratedHeaps) {
  PileOptions options;
  options.family = FamilyChoice::kHeap;
  options.min_objects = 6;
  options.max_objects = 10;
  options.gt = Options(true);
  for (std::uint64_t seed = 300; seed < 303; ++seed) {
    const GeneratedPile pile = GeneratePile(seed, options);
    ASSERT_TRUE(pile.gt.at_rest());
    const GroundTruth full = ComputeGroundTruth(pile.scene, Options(false));
    EXPECT_EQ(Names(pile.gt.removal), Names(full.removal)) << pile.scene.name;
    EXPECT_EQ(Names(pile.gt.direct), Names(full.direct)) << pile.scene.name;
    EXPECT_EQ(Names(pile.gt.reduced), Names(full.reduced)) << pile.scene.name;
  }
}

}  // namespace
}  // namespace supportbench
