// Static equilibrium analysis on held-out-style cases, built inline: top-down support
// (the paper's Fig. 3b), its shifted-mass twin, a stack, boxes side by side, a leaning board,
// a loaded bridge and a cylinder cradle; plus bad input, a solver failure, and samples on
// several threads.
#include "core/sea.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/extractor.h"
#include "tests/core/test_scenes.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

using testing::AxisAngleDeg;
using testing::MakeBox;
using testing::MakeObject;
using testing::MakeTable;

struct SeaRun {
  SeaAnalysis analysis;
  SupportGraph all;
  SupportGraph certain;
};

SeaRun Analyze(const Scene& scene, const SeaOptions& options = SeaOptions{}) {
  SeaRun r;
  r.analysis = AnalyzeEquilibrium(scene, ComputeContacts(scene, ContactOptions{0.01}), options);
  r.all = SeaGraph(scene, r.analysis, false);
  r.certain = SeaGraph(scene, r.analysis, true);
  return r;
}

// "certain", "uncertain" or "none" for the edge from -> to.
std::string KindOf(const Scene& scene, const SupportGraph& g, const std::string& from,
                   const std::string& to) {
  const int a = scene.IndexOf(from), b = scene.IndexOf(to);
  if (!g.HasEdge(a, b)) return "none";
  return EdgeKindName(g.Kind(a, b));
}

// The paper's Fig. 3b: board A on box C, 3/4 overhanging, held down by box B.
Scene Fig3b() {
  Scene s;
  s.name = "fig3b";
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("C", {0.1, 0.1, 0.1}, {-0.1, 0, 0.05}));
  s.objects.push_back(MakeBox("A", {0.4, 0.1, 0.02}, {0.05, 0, 0.11}));
  s.objects.push_back(MakeBox("B", {0.1, 0.1, 0.1}, {-0.1, 0, 0.17}));
  return s;
}

TEST(Sea, TopDownSupportIsUncertainBecauseTheMassIsUnknown) {
  const Scene s = Fig3b();
  const SeaRun r = Analyze(s);
  ASSERT_FALSE(r.analysis.failed) << r.analysis.lp_status;
  EXPECT_EQ(KindOf(s, r.all, "table", "C"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "C", "A"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "A", "B"), "certain");
  // Nominally the board tips without B; with its centre of mass a quarter length toward C
  // it would not: an uncertain edge, dropped by sea-certain.
  EXPECT_EQ(KindOf(s, r.all, "B", "A"), "uncertain");
  EXPECT_EQ(KindOf(s, r.certain, "B", "A"), "none");
  // It fails in the three samples that shift A's centre of mass toward C (com+135, +180 and
  // +225 deg) and holds in the other 8.
  bool found = false;
  for (const SeaEdgeSamples& e : r.analysis.edges) {
    if (e.from != s.IndexOf("B") || e.to != s.IndexOf("A")) continue;
    found = true;
    EXPECT_EQ(e.held, 8);
    EXPECT_EQ(e.samples, 11);
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(KindOf(s, r.all, "A", "C"), "none");
  EXPECT_EQ(KindOf(s, r.all, "B", "C"), "none");
  EXPECT_EQ(r.all.num_edges(), 4);
  // Nominal removal of B: A falls (it tips), C stands.
  const SeaRemoval& rb = r.analysis.removals.at(s.IndexOf("B"));
  EXPECT_EQ(rb.falls, std::vector<int>{s.IndexOf("A")});
  // Under uniform density B (volume 1e-3 m^3) cannot hold the board (8e-4 m^3, centroid
  // 0.1 m past C's edge) down: the nominal model leaves A a slack, and says so; removals are
  // judged against it.
  EXPECT_GT(r.analysis.object_slack[s.IndexOf("A")], 0.1);
  EXPECT_LE(r.analysis.object_slack[s.IndexOf("B")], 1e-6);
  EXPECT_LE(r.analysis.object_slack[s.IndexOf("C")], 1e-6);
  ASSERT_EQ(r.analysis.warnings.size(), 1u);
  EXPECT_EQ(r.analysis.warnings[0].rfind("A: cannot balance", 0), 0u) << r.analysis.warnings[0];
}

TEST(Sea, ShiftedMassTwinGivesTheSameUncertainEdge) {
  // The real mass and centre of mass are not known to SEA: the twin whose board would not
  // tip (mass over C) gets the same uncertain edge.
  Scene twin = Fig3b();
  Object& board = twin.objects[twin.IndexOf("A")];
  board.mass_kg = 3.0;
  board.p_BoBcm_B = Eigen::Vector3d(-0.17, 0, 0);
  const SeaRun r = Analyze(twin);
  EXPECT_EQ(KindOf(twin, r.all, "B", "A"), "uncertain");
  EXPECT_EQ(r.all, Analyze(Fig3b()).all);
}

TEST(Sea, StackIsCertainAndOnlyBottomUp) {
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("low", {0.1, 0.1, 0.1}, {0, 0, 0.05}));
  s.objects.push_back(MakeBox("high", {0.08, 0.08, 0.08}, {0.005, 0, 0.14}));
  const SeaRun r = Analyze(s);
  EXPECT_EQ(KindOf(s, r.all, "table", "low"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "low", "high"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "high", "low"), "none");
  EXPECT_EQ(r.all.num_edges(), 2);
}

TEST(Sea, ObjectsCutOffFromTheTableFallWithoutAnLp) {
  // A stack of three: removing the table cuts everything off from anything static, so the
  // whole stack falls at once; removing the top box disturbs nothing. Only the removals of
  // the two lower boxes solve LPs (once and a confirming solve at most, per sample).
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("low", {0.1, 0.1, 0.1}, {0, 0, 0.05}));
  s.objects.push_back(MakeBox("mid", {0.1, 0.1, 0.1}, {0, 0, 0.15}));
  s.objects.push_back(MakeBox("top", {0.1, 0.1, 0.1}, {0, 0, 0.25}));
  const SeaRun r = Analyze(s);
  ASSERT_FALSE(r.analysis.failed) << r.analysis.lp_status;
  EXPECT_EQ(r.analysis.removals[0].falls, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(r.analysis.removals[1].falls, (std::vector<int>{2, 3}));
  EXPECT_TRUE(r.analysis.removals[3].falls.empty());
  const int samples = static_cast<int>(r.analysis.samples.size());
  // Per sample: the rest solve, and at most two solves for each of low and mid.
  EXPECT_LE(r.analysis.lp_solves, samples * (1 + 2 + 2));
  EXPECT_EQ(KindOf(s, r.all, "table", "low"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "low", "mid"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "mid", "top"), "certain");
  EXPECT_EQ(r.all.num_edges(), 3);
}

TEST(Sea, SeaAndSeaCertainShareOneAnalysis) {
  const Scene s = Fig3b();
  const std::vector<Contact> contacts = ComputeContacts(s, ContactOptions{0.01});
  ExtractorOptions options;
  std::optional<SeaAnalysis> shared;
  options.strategy = Strategy::Parse("sea");
  const Extraction all = ExtractSupport(s, options, contacts, &shared);
  ASSERT_TRUE(shared.has_value());
  const int solves = shared->lp_solves;
  options.strategy = Strategy::Parse("sea-certain");
  const Extraction certain = ExtractSupport(s, options, contacts, &shared);
  EXPECT_EQ(shared->lp_solves, solves);  // not analysed again
  EXPECT_EQ(all.graph, Analyze(s).all);
  EXPECT_EQ(certain.graph, Analyze(s).certain);
}

TEST(Sea, BoxesSideBySideDoNotSupportEachOther) {
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("left", {0.1, 0.1, 0.1}, {-0.05, 0, 0.05}));
  s.objects.push_back(MakeBox("right", {0.1, 0.1, 0.1}, {0.05, 0, 0.05}));
  const SeaRun r = Analyze(s);
  EXPECT_EQ(KindOf(s, r.all, "left", "right"), "none");
  EXPECT_EQ(KindOf(s, r.all, "right", "left"), "none");
  EXPECT_EQ(KindOf(s, r.all, "table", "left"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "table", "right"), "certain");
}

// The leaning recipe of sim/pile.cc: a board at 30 degrees, foot on the table, resting on
// the top edge of a box at 80 % of its length.
Scene Leaning() {
  const double theta = 30 * M_PI / 180, frac = 0.8, h = 0.12, t = 0.015;
  const double L = h / (std::sin(theta) * frac), sx = 0.1;
  const Eigen::Vector3d u(std::cos(theta), 0, std::sin(theta));
  const Eigen::Vector3d n(-std::sin(theta), 0, std::cos(theta));
  const double xe = h / std::tan(theta);
  const double x0 = -0.5 * (xe + sx);
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("box", {sx, 0.2, h}, {x0 + xe + 0.5 * sx, 0, 0.5 * h}));
  s.objects.push_back(MakeBox("board", {L, 0.1, t},
                              Eigen::Vector3d(x0, 0, 0) + 0.5 * L * u + 0.5 * t * n,
                              AxisAngleDeg(Eigen::Vector3d::UnitY(), -30)));
  return s;
}

TEST(Sea, LeaningBoardIsHeldSidewaysByTheBox) {
  const Scene s = Leaning();
  const SeaRun r = Analyze(s);
  ASSERT_FALSE(r.analysis.failed) << r.analysis.lp_status;
  EXPECT_NE(KindOf(s, r.all, "box", "board"), "none");
  EXPECT_NE(KindOf(s, r.all, "table", "board"), "none");
  EXPECT_EQ(KindOf(s, r.all, "board", "box"), "none");
  EXPECT_EQ(KindOf(s, r.all, "table", "box"), "certain");
  // The board-edge region is a segment across the board.
  bool segment = false;
  for (const ContactRegion& reg : r.analysis.regions) {
    if ((reg.a == 1 && reg.b == 2) || (reg.a == 2 && reg.b == 1)) {
      segment = reg.kind == RegionKind::kSegment;
    }
  }
  EXPECT_TRUE(segment);
}

TEST(Sea, LoadedBridgeIsHeldByBothPillars) {
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("left", {0.1, 0.1, 0.1}, {-0.15, 0, 0.05}));
  s.objects.push_back(MakeBox("right", {0.1, 0.1, 0.1}, {0.15, 0, 0.05}));
  s.objects.push_back(MakeBox("board", {0.4, 0.1, 0.02}, {0, 0, 0.11}));
  s.objects.push_back(MakeBox("load", {0.1, 0.1, 0.1}, {0, 0, 0.17}));
  const SeaRun r = Analyze(s);
  EXPECT_EQ(KindOf(s, r.all, "left", "board"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "right", "board"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "board", "load"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "load", "board"), "none");
  EXPECT_EQ(KindOf(s, r.all, "board", "left"), "none");
}

TEST(Sea, CylinderCradleNeedsBothSides) {
  const double r_cyl = 0.04, gap = 0.05, h = 0.05, bx = 0.08;
  Scene s;
  s.objects.push_back(MakeTable());
  for (int side : {-1, 1}) {
    s.objects.push_back(MakeBox(side < 0 ? "left" : "right", {bx, 0.2, h},
                                {side * (0.5 * gap + 0.5 * bx), 0, 0.5 * h}));
  }
  const double zc = h + std::sqrt(r_cyl * r_cyl - 0.25 * gap * gap);
  s.objects.push_back(MakeObject("cyl", Cylinder{r_cyl, 0.15}, {0, 0, zc},
                                 AxisAngleDeg(Eigen::Vector3d::UnitX(), 90)));
  const SeaRun r = Analyze(s);
  ASSERT_FALSE(r.analysis.failed) << r.analysis.lp_status;
  EXPECT_EQ(KindOf(s, r.all, "left", "cyl"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "right", "cyl"), "certain");
  EXPECT_EQ(KindOf(s, r.all, "cyl", "left"), "none");
  EXPECT_EQ(KindOf(s, r.all, "table", "cyl"), "none");  // not touching
  for (const ContactRegion& reg : r.analysis.regions) {
    if (reg.b == 3) {
      EXPECT_EQ(reg.kind, RegionKind::kSegment) << reg.a;
    }
  }
}

// A brick grid: `layers` layers of side x side boxes, every other layer shifted by half a
// box, so each box rests on up to four below and its edge boxes overhang by half.
Scene BrickGrid(int side, int layers) {
  Scene s;
  s.name = "brick-grid";
  s.objects.push_back(MakeTable());
  for (int layer = 0; layer < layers; ++layer) {
    const double shift = (layer % 2) * 0.05;
    for (int i = 0; i < side * side; ++i) {
      s.objects.push_back(
          MakeBox("b" + std::to_string(s.objects.size() - 1), {0.1, 0.1, 0.05},
                  {(i % side) * 0.1 + shift, (i / side) * 0.1 + shift, 0.025 + 0.05 * layer}));
    }
  }
  return s;
}

TEST(Sea, LocalLpsAgreeWithTheWholeSceneLp) {
  // Large scenes first try local LPs around the removed object; a local LP can only settle a
  // removal (nothing falls), never drop an object, so on scenes that balance at rest the
  // graphs are those of the whole-scene LP. On the grid a local LP settles most removals, and the
  // rest (edge boxes that do fall, and the table) go to the whole-scene LP.
  SeaOptions local;
  local.local_test_above_objects = 0;
  SeaOptions tight = local;
  tight.local_widenings = 0;
  for (const Scene& s : {Fig3b(), Leaning(), BrickGrid(3, 2)}) {
    const SeaRun whole = Analyze(s);
    EXPECT_EQ(whole.analysis.local_settled, 0) << s.name;
    for (const SeaOptions& options : {local, tight}) {
      const SeaRun r = Analyze(s, options);
      ASSERT_FALSE(r.analysis.failed) << r.analysis.lp_status;
      EXPECT_EQ(r.all, whole.all) << s.name << ", widenings " << options.local_widenings;
    }
  }
  const Scene grid = BrickGrid(3, 2);
  const SeaRun r = Analyze(grid, local);
  EXPECT_GT(r.analysis.local_settled, 0);
  EXPECT_GT(r.all.num_edges(), 0);  // some removals drop objects: decided by the whole LP
  EXPECT_GT(r.analysis.local_settled, Analyze(grid, tight).analysis.local_settled);
}

TEST(Sea, SamplesAreExplicitAndDeterministic) {
  const std::vector<SeaSample> s = SeaSamples(SeaOptions{}, Eigen::Vector3d(0, 0, -9.81));
  ASSERT_EQ(s.size(), 11u);
  EXPECT_EQ(s[0].name, "nominal");
  EXPECT_EQ(s[1].name, "mu=0.3");
  EXPECT_EQ(s[2].name, "mu=0.9");
  EXPECT_EQ(s[3].name, "com+0deg");
  EXPECT_EQ(s[10].name, "com+315deg");
  // Along the ground axes exactly: a box's face centre, not a corner (a direction 6e-17 off
  // the axis would pick the corner, and com+90deg would repeat com+45deg).
  EXPECT_EQ(s[5].direction_W, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(s[7].direction_W, Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(s[9].direction_W, Eigen::Vector3d(0, -1, 0));
  for (const SeaSample& x : s) {
    if (x.shift_com) {
      EXPECT_NEAR(x.direction_W.norm(), 1, 1e-12);
    }
    if (x.shift_com) {
      EXPECT_NEAR(x.direction_W.z(), 0, 1e-12);
    }
  }
}

TEST(Sea, DegeneratePairIsSkippedWithAWarning) {
  Scene s = Fig3b();
  s.objects.push_back(MakeBox("flat", {0.1, 0.1, 0.0}, {0.3, 0.3, 0.0}));
  const SeaRun r = Analyze(s);
  ASSERT_FALSE(r.analysis.failed) << r.analysis.lp_status;
  bool warned = false;
  for (const std::string& w : r.analysis.warnings)
    warned = warned || w.find("flat") != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_EQ(KindOf(s, r.all, "B", "A"), "uncertain");
}

TEST(Sea, SolverFailureMarksTheResultFailed) {
  SeaOptions o;
  o.lp_iteration_limit = 0;
  const SeaRun r = Analyze(Fig3b(), o);
  EXPECT_TRUE(r.analysis.failed);
  EXPECT_NE(r.analysis.lp_status.find("Clp status"), std::string::npos) << r.analysis.lp_status;
  EXPECT_EQ(r.all.num_edges(), 0);

  ExtractorOptions ex;
  ex.strategy = Strategy::Parse("sea");
  ex.sea = o;
  const Extraction e = ExtractSupport(Fig3b(), ex);
  EXPECT_TRUE(e.failed);
  EXPECT_FALSE(e.failure.empty());
}

TEST(Sea, StrategyNamesParseAndTheDefaultTableAddsThem) {
  EXPECT_EQ(Strategy::Parse("sea").Name(), "sea");
  EXPECT_EQ(Strategy::Parse("SEA-Certain").Name(), "sea-certain");
  EXPECT_FALSE(Strategy::Parse("sea") == Strategy::Parse("sea-certain"));
  EXPECT_THROW(Strategy::Parse("sea-maybe"), std::invalid_argument);
  const std::vector<Strategy> d = DefaultTableStrategies();
  ASSERT_EQ(d.size(), 8u);
  EXPECT_EQ(d[6].Name(), "sea");
  EXPECT_EQ(d[7].Name(), "sea-certain");
}

TEST(Sea, BadOptionsNameTheField) {
  SeaOptions o;
  o.mu_max = 0.1;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("sea options: mu_max must be >= mu_min = ", 0), 0u) << what;
    EXPECT_NE(what.find(", got 0.10000000000000001"), std::string::npos) << what;
  }
}

// Everything the analysis reports, for comparing runs.
void ExpectSameAnalysis(const SeaAnalysis& a, const SeaAnalysis& b, const std::string& what) {
  EXPECT_EQ(a.failed, b.failed) << what;
  EXPECT_EQ(a.lp_status, b.lp_status) << what;
  EXPECT_EQ(a.lp_solves, b.lp_solves) << what;
  EXPECT_EQ(a.lp_iterations, b.lp_iterations) << what;
  EXPECT_EQ(a.local_settled, b.local_settled) << what;
  EXPECT_EQ(a.object_slack, b.object_slack) << what;
  ASSERT_EQ(a.edges.size(), b.edges.size()) << what;
  for (size_t k = 0; k < a.edges.size(); ++k) {
    EXPECT_EQ(a.edges[k].from, b.edges[k].from) << what;
    EXPECT_EQ(a.edges[k].to, b.edges[k].to) << what;
    EXPECT_EQ(a.edges[k].held, b.edges[k].held) << what;
  }
  ASSERT_EQ(a.removals.size(), b.removals.size()) << what;
  for (size_t k = 0; k < a.removals.size(); ++k) {
    EXPECT_EQ(a.removals[k].falls, b.removals[k].falls) << what;
  }
}

TEST(Sea, ThreadsDoNotChangeTheAnalysis) {
  // Samples run on several threads, each from the nominal rest basis: same answer, same LP
  // work, for any thread count, with large-scene local LPs too.
  for (const auto& [s, above] : {std::pair{Fig3b(), 150}, {Fig3b(), 0}, {BrickGrid(3, 2), 0}}) {
    SeaOptions one;
    one.local_test_above_objects = above;
    const SeaRun base = Analyze(s, one);
    ASSERT_FALSE(base.analysis.failed) << base.analysis.lp_status;
    for (int threads : {3, 0}) {
      SeaOptions o = one;
      o.threads = threads;
      ExpectSameAnalysis(base.analysis, Analyze(s, o).analysis,
                         s.name + ", threads " + std::to_string(threads));
    }
  }
}

TEST(Sea, AFailureInALaterSampleIsTheSameOnAnyThreadCount) {
  // At this limit the 12-box grid's nominal sample solves and two later ones stop
  // (com+45deg and com+90deg with Debian 12's Clp 1.17; limits 100-120 do, found by
  // scanning): the first failing sample is reported, with the LP work up to it, whichever
  // thread finished first.
  SeaOptions one;
  one.lp_iteration_limit = 110;
  const Scene grid = BrickGrid(2, 3);
  const SeaRun base = Analyze(grid, one);
  ASSERT_TRUE(base.analysis.failed);
  EXPECT_EQ(base.analysis.lp_status.rfind("sample nominal", 0), std::string::npos)
      << base.analysis.lp_status;
  EXPECT_NE(base.analysis.lp_status.find("Clp status 3"), std::string::npos)
      << base.analysis.lp_status;
  for (int threads : {2, 3, 0}) {
    SeaOptions o = one;
    o.threads = threads;
    ExpectSameAnalysis(base.analysis, Analyze(grid, o).analysis,
                       "threads " + std::to_string(threads));
  }
}

}  // namespace
}  // namespace supportbench

namespace supportbench {
namespace {

// A deadline that has already passed.
Deadline Passed() {
  const Deadline d = Deadline::After(1e-6);
  while (!d.Passed()) {
  }
  return d;
}

// Past the time limit the analysis stops before its next LP solve and says how far it got;
// the table's callers (no limit) are unaffected.
TEST(Sea, APassedDeadlineStopsWithWhatFinished) {
  SeaOptions options;
  options.deadline = Passed();
  const Scene grid = BrickGrid(3, 2);
  EXPECT_THROWS_WITH(Analyze(grid, options), DeadlineExceeded,
                     "stopped at the time limit of 1e-06 s after 0 of 11 samples",
                     "sample nominal after its rest LP unsolved, 0 of 19 removals");
}

// A limit that is not reached changes nothing: the same edges, slacks and LP work.
TEST(Sea, AGenerousDeadlineChangesNothing) {
  SeaOptions limited;
  limited.deadline = Deadline::After(1e5);
  for (const Scene& s : {Fig3b(), BrickGrid(3, 2)}) {
    const SeaRun free = Analyze(s);
    const SeaRun bounded = Analyze(s, limited);
    EXPECT_EQ(bounded.all, free.all) << s.name;
    EXPECT_EQ(bounded.certain, free.certain) << s.name;
    EXPECT_EQ(bounded.analysis.object_slack, free.analysis.object_slack) << s.name;
    EXPECT_EQ(bounded.analysis.lp_iterations, free.analysis.lp_iterations) << s.name;
  }
}

// Deadlines are validated: 0 is none, anything but (0, 1e6] seconds is refused by name.
TEST(Sea, DeadlineLimitsAreValidated) {
  EXPECT_FALSE(Deadline::After(0).limited());
  EXPECT_FALSE(Deadline().Passed());
  for (double bad : {-1.0, 2e6, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    EXPECT_THROWS_WITH(Deadline::After(bad), std::invalid_argument, "time limit must be");
  }
  const Deadline d = Deadline::After(60);
  EXPECT_TRUE(d.limited());
  EXPECT_FALSE(d.Passed());
  EXPECT_EQ(d.Describe(), "the time limit of 60 s");
  EXPECT_LE(d.Remaining_s(), 60);
}

}  // namespace
}  // namespace supportbench
