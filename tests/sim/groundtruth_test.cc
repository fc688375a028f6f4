// Ground truth by removal on hand-built physical cases, the bundled scenes, determinism and
// the rest check.
#include "sim/groundtruth.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <string>
#include <utility>

#include "scenes/scene_io.h"
#include "tests/expect_throws.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

using testing::EdgeSet;
using testing::Names;

GroundTruthOptions Fast() {
  GroundTruthOptions o;
  o.threads = 2;
  return o;
}

// Stack of three: direct edges only along the chain; closure has the transitive ones.
TEST(GroundTruthTest, StackOfThree) {
  const GroundTruth gt = ComputeGroundTruth(testing::Stack3(), Fast());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_EQ(Names(gt.direct), (EdgeSet{{"table", "A"}, {"A", "B"}, {"B", "C"}}));
  EXPECT_EQ(Names(gt.reduced), Names(gt.direct));
  EXPECT_EQ(
      Names(gt.closure),
      (EdgeSet{
          {"table", "A"}, {"table", "B"}, {"table", "C"}, {"A", "B"}, {"A", "C"}, {"B", "C"}}));
}

// A board bridging two boxes needs both.
TEST(GroundTruthTest, Bridge) {
  const GroundTruth gt = ComputeGroundTruth(testing::Bridge(), Fast());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_EQ(Names(gt.direct),
            (EdgeSet{{"table", "S1"}, {"table", "S2"}, {"S1", "board"}, {"S2", "board"}}));
}

// Counterweight on an overhanging board: top-down support both ways. The shifted-mass twin
// has the same geometry but the board needs no counterweight.
TEST(GroundTruthTest, CounterweightVersusShiftedMass) {
  const GroundTruth held = ComputeGroundTruth(testing::Counterweight(false), Fast());
  ASSERT_TRUE(held.at_rest());
  EXPECT_EQ(
      Names(held.direct),
      (EdgeSet{
          {"table", "support"}, {"support", "board"}, {"board", "weight"}, {"weight", "board"}}));
  // Reduced keeps the cycle between board and weight.
  EXPECT_TRUE(Names(held.reduced).count({"weight", "board"}));
  EXPECT_TRUE(Names(held.reduced).count({"board", "weight"}));

  const GroundTruth twin = ComputeGroundTruth(testing::Counterweight(true), Fast());
  ASSERT_TRUE(twin.at_rest());
  EXPECT_EQ(Names(twin.direct),
            (EdgeSet{{"table", "support"}, {"support", "board"}, {"board", "weight"}}));
}

// A leaning board rests on the table and on the box: direct keeps both, reduced drops
// table -> board (implied by table -> box -> board). The board does not hold the box up.
TEST(GroundTruthTest, LeaningBoard) {
  const GroundTruth gt = ComputeGroundTruth(testing::LeaningBoard(), Fast());
  ASSERT_TRUE(gt.at_rest()) << GroundTruthDetailsJson(gt, Fast());
  EXPECT_EQ(Names(gt.direct), (EdgeSet{{"table", "box"}, {"table", "board"}, {"box", "board"}}));
  EXPECT_EQ(Names(gt.reduced), (EdgeSet{{"table", "box"}, {"box", "board"}}));
}

// Side by side: touching, but neither supports the other.
TEST(GroundTruthTest, SideBySide) {
  const GroundTruth gt = ComputeGroundTruth(testing::SideBySide(), Fast());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_EQ(Names(gt.direct), (EdgeSet{{"table", "L"}, {"table", "R"}}));
  EXPECT_EQ(Names(gt.closure), Names(gt.direct));
}

// An upright cylinder carries a box.
TEST(GroundTruthTest, CylinderPedestal) {
  const GroundTruth gt = ComputeGroundTruth(testing::CylinderPedestal(), Fast());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_EQ(Names(gt.direct), (EdgeSet{{"table", "cyl"}, {"cyl", "top"}}));
}

// A sphere in a cradle of two bars needs both bars.
TEST(GroundTruthTest, SphereCradle) {
  const GroundTruth gt = ComputeGroundTruth(testing::SphereCradle(), Fast());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_EQ(Names(gt.direct),
            (EdgeSet{{"table", "barL"}, {"table", "barR"}, {"barL", "ball"}, {"barR", "ball"}}));
}

// Bundled scenes: at rest, and the edges their descriptions state.
TEST(GroundTruthTest, BundledScenes) {
  const std::string dir = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";
  const GroundTruth a = ComputeGroundTruth(ReadSceneFile(dir + "fig3a.json"), Fast());
  ASSERT_TRUE(a.at_rest());
  EXPECT_TRUE(Names(a.direct).count({"A", "B"}));
  EXPECT_TRUE(Names(a.direct).count({"C", "A"}));
  EXPECT_TRUE(Names(a.direct).count({"D", "A"}));
  const GroundTruth b = ComputeGroundTruth(ReadSceneFile(dir + "fig3b.json"), Fast());
  ASSERT_TRUE(b.at_rest());
  EXPECT_TRUE(Names(b.direct).count({"B", "A"}));  // top-down support
  EXPECT_TRUE(Names(b.direct).count({"A", "B"}));
  for (const char* name : {"fig3c.json", "fig4.json"}) {
    EXPECT_TRUE(ComputeGroundTruth(ReadSceneFile(dir + name), Fast()).at_rest()) << name;
  }
}

// The same scene gives bit-identical details for 1 and 2 threads and for repeated runs.
TEST(GroundTruthTest, DeterministicAcrossThreads) {
  const Scene scene = testing::Counterweight(false);
  GroundTruthOptions one = Fast();
  one.threads = 1;
  GroundTruthOptions two = Fast();
  two.threads = 2;
  const std::string d1 = GroundTruthDetailsJson(ComputeGroundTruth(scene, one), one);
  const std::string d2 = GroundTruthDetailsJson(ComputeGroundTruth(scene, two), one);
  const std::string d3 = GroundTruthDetailsJson(ComputeGroundTruth(scene, two), one);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(d2, d3);
}

// A box floating above the table is not at rest and gets no removal runs.
TEST(GroundTruthTest, NotAtRest) {
  Scene s = testing::Stack3();
  s.objects[3].position_WB.z() += 0.05;
  const GroundTruth gt = ComputeGroundTruth(s, Fast());
  EXPECT_FALSE(gt.at_rest());
  ASSERT_EQ(gt.not_at_rest.size(), 1u);
  EXPECT_EQ(gt.ids[gt.not_at_rest[0]], "C");
  EXPECT_TRUE(gt.removals.empty());
  EXPECT_EQ(gt.direct.num_edges(), 0);
  // The message names the source, the thresholds and what moved, with its motion.
  const std::string message = NotAtRestMessage(s, gt, Fast(), "stack.json");
  const std::string head = "stack.json: scene is not at rest: with nothing removed, within ";
  EXPECT_EQ(message.rfind(head, 0), 0u) << message;
  EXPECT_NE(message.find(": C (moved "), std::string::npos) << message;
  EXPECT_NE(message.find(" mm, turned "), std::string::npos) << message;
  EXPECT_EQ(message.find(", B"), std::string::npos) << message;
}

// A large scene that is not at rest costs the rest check alone: one run, not one per object
// (counted through on_run_done). 40 boxes 5 cm above the table: more than the 32 objects past
// which the rest check runs first.
TEST(GroundTruthTest, ALargeSceneNotAtRestTakesOneRun) {
  Scene s;
  s.objects = {testing::MakeTable(3.0, 3.0)};
  for (int k = 0; k < 40; ++k) {
    s.objects.push_back(testing::MakeBox("b" + std::to_string(k), 0.05, 0.05, 0.05,
                                         0.3 * (k % 8) - 1.05, 0.3 * (k / 8) - 0.6, 0.075, 0.2));
  }
  GroundTruthOptions options = Fast();
  options.t_gt_s = 0.5;
  std::atomic<int> runs{0};
  const GroundTruth gt = ComputeGroundTruth(s, options, [&runs] { ++runs; });
  EXPECT_EQ(runs.load(), 1);
  EXPECT_EQ(gt.not_at_rest.size(), 40u);
  EXPECT_TRUE(gt.removals.empty());
}

// Rest forces: the table carries the whole stack's weight, B carries C's.
TEST(GroundTruthTest, RestForcesMatchWeights) {
  const GroundTruth gt = ComputeGroundTruth(testing::Stack3(), Fast());
  double table_a = 0, b_c = 0;
  for (const RestForce& f : gt.rest_forces) {
    if (gt.ids[f.a] == "table" && gt.ids[f.b] == "A") table_a = f.force_N;
    if (gt.ids[f.a] == "B" && gt.ids[f.b] == "C") b_c = f.force_N;
  }
  EXPECT_NEAR(table_a, 1.8 * 9.81, 0.05 * 1.8 * 9.81);
  EXPECT_NEAR(b_c, 0.3 * 9.81, 0.05 * 0.3 * 9.81);
}

// Knock-on falls are recorded however the timing goes: removing A lets B topple onto C,
// which starts to move only after the others were decided. R(A) holds C, exactly as when
// every removal runs its full t_GT.
TEST(GroundTruthTest, KnockOnFallIsRecorded) {
  const Scene scene = testing::KnockOn();
  const GroundTruth gt = ComputeGroundTruth(scene, Fast());
  ASSERT_TRUE(gt.at_rest());
  const EdgeSet removal = Names(gt.removal);
  EXPECT_TRUE(removal.count({"A", "B"}));
  EXPECT_TRUE(removal.count({"A", "C"})) << "the knock-on fall of C was not recorded";
  EXPECT_FALSE(Names(gt.direct).count({"A", "C"}));  // A and C never touch
  // C starts to move late: not within the first 0.4 s (when B is decided and C has been
  // quiet for the whole 0.3 s window), yet the run goes on until it has.
  const int a = scene.IndexOf("A"), c = scene.IndexOf("C");
  GroundTruthOptions short_run = Fast();
  short_run.t_gt_s = 0.4;
  short_run.force_window_s = 0.1;
  short_run.early_end = false;
  EXPECT_FALSE(SimulateRun(scene, a, short_run, false).MotionOf(c).moved);
  EXPECT_GT(gt.removals[a].simulated_s, 0.4);

  GroundTruthOptions full = Fast();
  full.early_end = false;
  EXPECT_EQ(Names(ComputeGroundTruth(scene, full).removal), removal);
}

// Early end never changes R on the hand-built cases.
TEST(GroundTruthTest, EarlyEndKeepsTheRemovalRelation) {
  GroundTruthOptions full = Fast();
  full.early_end = false;
  for (const Scene& scene : {testing::Stack3(), testing::Bridge(), testing::Counterweight(false),
                             testing::LeaningBoard(), testing::SphereCradle()}) {
    EXPECT_EQ(Names(ComputeGroundTruth(scene, Fast()).removal),
              Names(ComputeGroundTruth(scene, full).removal))
        << scene.name;
  }
}

// testing::TiltedSlabWithPost: B sits 15 cm below the slab's top corner, so the old early
// end, which took an object 10 cm below the lowest static top for fallen and stopped watching
// it, ended the removal of P at 0.3 s with B "not moved". The lowest point of the static
// objects is what counts now (LowestStaticPoint).
TEST(GroundTruthTest, EarlyEndWatchesObjectsLowOnATiltedSlab) {
  const double theta = 10.0 * M_PI / 180.0;
  const Scene s = testing::TiltedSlabWithPost();
  const double up_B = s.objects[1].position_WB.z();
  ASSERT_LT(up_B, LowestStaticTop(s) - kFellOff_m);    // where the old rule gave up on B
  ASSERT_GT(up_B, LowestStaticPoint(s) - kFellOff_m);  // still above every static object
  EXPECT_NEAR(LowestStaticPoint(s), 0.5 - 0.5 * std::sin(theta) - 0.05 * std::cos(theta), 1e-12);

  GroundTruthOptions full = Fast();
  full.early_end = false;
  const GroundTruth reference = ComputeGroundTruth(s, full);
  const GroundTruth gt = ComputeGroundTruth(s, Fast());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_TRUE(reference.removal.HasEdge(2, 1));
  EXPECT_EQ(Names(gt.removal), Names(reference.removal));
  EXPECT_TRUE(gt.removals[2].MotionOf(1).moved);
  EXPECT_GT(gt.removals[2].simulated_s, 0.3);
}

TEST(GroundTruthTest, ValidateNamesField) {
  GroundTruthOptions o;
  o.t_gt_s = -1;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t_gt_s"), std::string::npos);
  }
  EXPECT_THROWS_WITH(
      ParseGtMode("transitive"), std::invalid_argument,
      "unknown ground truth mode 'transitive' (expected direct, reduced or closure)");
  EXPECT_EQ(ParseGtMode("reduced"), GtMode::kReduced);
}

}  // namespace
}  // namespace supportbench

namespace supportbench {
namespace {

// A deadline that has already passed.
Deadline PassedDeadline() {
  const Deadline d = Deadline::After(1e-6);
  while (!d.Passed()) {
  }
  return d;
}

// Twelve stacks of two 5 cm cubes on one table, 0.6 m apart (as bench/perf's large-scene
// bench builds them): 25 objects, 26 runs.
Scene StackGrid() {
  Scene s;
  s.name = "stack_grid";
  s.objects = {testing::MakeTable(3.0, 3.0)};
  for (int k = 0; k < 24; ++k) {
    const int stack = k / 2, level = k % 2;
    s.objects.push_back(testing::MakeBox("c" + std::to_string(k), 0.05, 0.05, 0.05,
                                         0.6 * (stack % 4) - 0.9, 0.6 * (stack / 4) - 0.6,
                                         0.025 + 0.05 * level, 0.2));
  }
  return s;
}

// Past the time limit no run starts, the runs under way stop at their next step, and the
// exception says how many finished.
TEST(GroundTruthTest, APassedDeadlineStopsWithWhatFinished) {
  GroundTruthOptions options = Fast();
  options.deadline = PassedDeadline();
  EXPECT_THROWS_WITH(ComputeGroundTruth(StackGrid(), options), DeadlineExceeded,
                     "stopped at the time limit of 1e-06 s after 0 of 26 runs",
                     "the rest check not done, 0 of 25 removals");
}

// A limit that is not reached changes no byte of the graph or the details.
TEST(GroundTruthTest, AGenerousDeadlineChangesNothing) {
  GroundTruthOptions limited = Fast();
  limited.deadline = Deadline::After(1e5);
  const Scene scene = StackGrid();
  const GroundTruth free = ComputeGroundTruth(scene, Fast());
  const GroundTruth bounded = ComputeGroundTruth(scene, limited);
  ASSERT_TRUE(free.at_rest());
  EXPECT_EQ(GroundTruthGraphJson(bounded, GtMode::kDirect),
            GroundTruthGraphJson(free, GtMode::kDirect));
  EXPECT_EQ(GroundTruthDetailsJson(bounded, limited), GroundTruthDetailsJson(free, Fast()));
}

// Local removals (forced on every removal here) agree with the bounded ones on the hand-built
// stacks and bridge, are marked in the graph file, and are off by default.
TEST(GroundTruthTest, LocalRemovalsAreMarkedAndAgreeOnSmallScenes) {
  GroundTruthOptions local = Fast();
  local.local_removals = true;
  local.local_above_objects = 0;
  for (const Scene& scene : {testing::Stack3(), testing::Bridge(), StackGrid()}) {
    const GroundTruth exact = ComputeGroundTruth(scene, Fast());
    const GroundTruth approx = ComputeGroundTruth(scene, local);
    EXPECT_EQ(Names(approx.removal), Names(exact.removal)) << scene.name;
    EXPECT_EQ(Names(approx.direct), Names(exact.direct)) << scene.name;
    EXPECT_GT(approx.LocalRemovals(), 0) << scene.name;
    EXPECT_EQ(exact.LocalRemovals(), 0) << scene.name;
    EXPECT_NE(GroundTruthGraphJson(approx, GtMode::kDirect).find("\"local_removals\": "),
              std::string::npos);
    EXPECT_EQ(GroundTruthGraphJson(exact, GtMode::kDirect).find("local_removals"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace supportbench
