// The removal ensemble (sim/ensemble.h): draws within their ranges and replayable by seed,
// a plain stack that every member agrees on, a box held on a slope near its friction limit
// whose edge is contested, identical output for any thread count, and the files it adds to.
#include "sim/ensemble.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/expect_throws.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

GroundTruthOptions Options(int threads) {
  GroundTruthOptions o;
  o.threads = threads;
  return o;
}

EnsembleOptions Members(int k) {
  EnsembleOptions e;
  e.members = k;
  return e;
}

// Box Y on a static slope at 20 degrees whose pair friction (geometric mean, 0.38) is just
// above tan 20 deg = 0.364 (measured: Bullet's limit is sharp there, 0.36 slides, 0.37 holds);
// a grippy stopper X sits downhill against it. Nominally Y stays when X goes; in members
// whose friction draws bring the pair below the limit it slides.
Scene HeldOnSlope() {
  const double theta = 20.0 * M_PI / 180.0;
  const Eigen::Quaterniond R_WS(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d p_WSo(0, 0, 0.5);
  const auto place = [&](const Object& o, const Eigen::Vector3d& p_S) {
    return testing::OnSlab(o, R_WS, p_WSo, p_S);
  };
  Object slope = testing::MakeBox("slope", 1.0, 0.4, 0.05, 0, 0, 0, 0, 1.0);
  slope.is_static = true;
  Scene s;
  s.name = "held_on_slope";
  // The table below: an object on a slope hangs below the slope's top, and objects below
  // the lowest static top by more than 10 cm count as fallen off (sim/groundtruth.h).
  s.objects = {
      testing::MakeTable(2.0, 2.0), place(slope, {0, 0, -0.025}),
      place(testing::MakeBox("Y", 0.1, 0.1, 0.05, 0, 0, 0, 0.5, 0.38 * 0.38), {0, 0, 0.025}),
      place(testing::MakeBox("X", 0.04, 0.1, 0.04, 0, 0, 0, 0.2, 1.0), {0.0701, 0, 0.02})};
  s.seed = 28;
  return s;
}

const PairConfidence* Find(const std::vector<PairConfidence>& pairs, const Scene& s,
                           const std::string& from, const std::string& to) {
  for (const PairConfidence& c : pairs) {
    if (c.from == s.IndexOf(from) && c.to == s.IndexOf(to)) return &c;
  }
  return nullptr;
}

// Every draw lies in its range, static objects keep mass and centre of mass, the same
// (seed, index) gives the same draw and another index another one.
TEST(EnsembleTest, DrawsStayInRangeAndReplay) {
  const Scene s = testing::Stack3();
  const EnsembleOptions o = Members(8);
  for (int k = 0; k < 8; ++k) {
    const MemberDraw d = DrawMember(s, 5, k, o);
    EXPECT_GE(d.solver_iterations, o.solver_iterations_lo);
    EXPECT_LE(d.solver_iterations, o.solver_iterations_hi);
    EXPECT_GE(d.time_step_s, o.time_step_lo_s);
    EXPECT_LE(d.time_step_s, o.time_step_hi_s);
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      EXPECT_GE(d.friction_scale[i], 0.8);
      EXPECT_LE(d.friction_scale[i], 1.25);
      if (s.objects[i].is_static) {
        EXPECT_EQ(d.mass_scale[i], 1.0);
        EXPECT_TRUE(d.com_shift_B_m[i].isZero(0));
      } else {
        EXPECT_GE(d.mass_scale[i], 0.8);
        EXPECT_LE(d.mass_scale[i], 1.25);
        EXPECT_LE(d.com_shift_B_m[i].norm(), 0.005 + 1e-15);
      }
    }
    const MemberDraw again = DrawMember(s, 5, k, o);
    EXPECT_EQ(again.friction_scale, d.friction_scale);
    EXPECT_EQ(again.time_step_s, d.time_step_s);
    EXPECT_NE(DrawMember(s, 5, k + 1, o).friction_scale, d.friction_scale);
  }
  // The scene seed decides; a scene without one is hashed from its text.
  Scene unseeded = s;
  unseeded.seed.reset();
  EXPECT_EQ(EnsembleSeed(unseeded), EnsembleSeed(unseeded));
  Scene moved = unseeded;
  moved.objects[1].position_WB.x() += 1e-9;
  EXPECT_NE(EnsembleSeed(moved), EnsembleSeed(unseeded));
  Scene seeded = s;
  seeded.seed = 77;
  EXPECT_EQ(EnsembleSeed(seeded), 77u);
}

TEST(EnsembleTest, PerturbedSceneAppliesEachPart) {
  const Scene s = testing::Stack3();
  const MemberDraw d = DrawMember(s, 1, 0, Members(1));
  const Scene all = PerturbedScene(s, d);
  const Scene friction = PerturbedScene(s, d, PerturbationPart::kFriction);
  const Scene solver = PerturbedScene(s, d, PerturbationPart::kSolver);
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_DOUBLE_EQ(all.objects[i].friction, s.objects[i].friction * d.friction_scale[i]);
    EXPECT_DOUBLE_EQ(all.objects[i].mass_kg, s.objects[i].mass_kg * d.mass_scale[i]);
    EXPECT_EQ(all.objects[i].p_BoBcm_B, s.objects[i].p_BoBcm_B + d.com_shift_B_m[i]);
    EXPECT_EQ(friction.objects[i].mass_kg, s.objects[i].mass_kg);
    EXPECT_EQ(solver.objects[i].friction, s.objects[i].friction);
  }
  const GroundTruthOptions o = PerturbedOptions(GroundTruthOptions{}, d);
  EXPECT_EQ(o.world.solver_iterations, d.solver_iterations);
  EXPECT_EQ(o.world.time_step_s, d.time_step_s);
}

// A plain stack: every member finds the nominal edges, nothing else, nothing contested.
TEST(EnsembleTest, PlainStackHasConfidenceOne) {
  const Scene s = testing::Stack3();
  const GroundTruth gt = ComputeGroundTruth(s, Options(2));
  ASSERT_TRUE(gt.at_rest());
  const Ensemble ens = ComputeEnsemble(s, gt, Options(2), Members(8));
  ASSERT_EQ(ens.members.size(), 8u);
  for (GtMode mode : {GtMode::kDirect, GtMode::kReduced, GtMode::kClosure}) {
    const std::vector<PairConfidence> pairs = ens.Confidences(gt, mode);
    EXPECT_EQ(static_cast<int>(pairs.size()), gt.Graph(mode).num_edges()) << GtModeName(mode);
    for (const PairConfidence& c : pairs) {
      EXPECT_TRUE(c.nominal);
      EXPECT_EQ(c.voting, 8);
      EXPECT_EQ(c.fraction(), 1.0);
      EXPECT_FALSE(c.contested());
    }
  }
  EXPECT_TRUE(ens.flips.empty());
}

// Near the friction limit the members part: the edge X -> Y (removing the stopper lets Y
// slide) holds in some members and not in others, and each flip names what alone did it.
TEST(EnsembleTest, FrictionLimitGivesContestedEdge) {
  const Scene s = HeldOnSlope();
  const GroundTruth gt = ComputeGroundTruth(s, Options(2));
  ASSERT_TRUE(gt.at_rest()) << NotAtRestMessage(s, gt, Options(2), "slope");
  EXPECT_FALSE(gt.removal.HasEdge(s.IndexOf("X"), s.IndexOf("Y")));
  const Ensemble ens = ComputeEnsemble(s, gt, Options(2), Members(8));
  const std::vector<PairConfidence> pairs = ens.Confidences(gt, GtMode::kClosure);
  const PairConfidence* xy = Find(pairs, s, "X", "Y");
  ASSERT_NE(xy, nullptr);
  EXPECT_FALSE(xy->nominal);
  EXPECT_TRUE(xy->contested()) << xy->holds << " of " << xy->voting;
  // The slope holds both in every member.
  const PairConfidence* slope_y = Find(pairs, s, "slope", "Y");
  ASSERT_NE(slope_y, nullptr);
  EXPECT_EQ(slope_y->fraction(), 1.0);
  bool by_friction = false;
  for (const EnsembleFlip& f : ens.flips) {
    if (f.from != s.IndexOf("X") || f.to != s.IndexOf("Y")) continue;
    EXPECT_TRUE(f.attributed);
    for (PerturbationPart p : f.flipped_by) by_friction |= p == PerturbationPart::kFriction;
  }
  EXPECT_TRUE(by_friction);
}

// Any thread count writes the same bytes; the graph file keeps the nominal edges and adds
// the confidences; an empty ensemble adds nothing.
TEST(EnsembleTest, FilesAreIdenticalForAnyThreadCount) {
  const Scene s = HeldOnSlope();
  std::string graph[2], details[2];
  for (int threads : {1, 2}) {
    const GroundTruth gt = ComputeGroundTruth(s, Options(threads));
    const Ensemble ens = ComputeEnsemble(s, gt, Options(threads), Members(4));
    graph[threads - 1] = GroundTruthGraphJson(gt, GtMode::kDirect, ens);
    details[threads - 1] = GroundTruthDetailsJson(gt, Options(threads), ens);
    if (threads == 1) {
      EXPECT_EQ(GroundTruthGraphJson(gt, GtMode::kDirect, Ensemble{}),
                GroundTruthGraphJson(gt, GtMode::kDirect));
      const nlohmann::json plain = nlohmann::json::parse(GroundTruthGraphJson(gt, GtMode::kDirect));
      const nlohmann::json with = nlohmann::json::parse(graph[0]);
      EXPECT_EQ(with["edges"], plain["edges"]);
      EXPECT_EQ(with["ensemble"]["members"], 4);
      EXPECT_TRUE(with["confidence"].is_array());
      const nlohmann::json d = nlohmann::json::parse(details[0]);
      EXPECT_EQ(d["ensemble"]["member_runs"].size(), 4u);
    }
  }
  EXPECT_EQ(graph[0], graph[1]);
  EXPECT_EQ(details[0], details[1]);
}

TEST(EnsembleTest, BadOptionsNameTheField) {
  const Scene s = testing::Stack3();
  const GroundTruth gt = ComputeGroundTruth(s, Options(2));
  EnsembleOptions o = Members(kMaxEnsembleMembers + 1);
  EXPECT_THROWS_WITH(ComputeEnsemble(s, gt, Options(2), o), std::invalid_argument,
                     "ensemble: members");
  o = Members(2);
  o.friction_scale_lo = 0;
  EXPECT_THROWS_WITH(ComputeEnsemble(s, gt, Options(2), o), std::invalid_argument,
                     "friction_scale_lo");
}

}  // namespace
}  // namespace supportbench
