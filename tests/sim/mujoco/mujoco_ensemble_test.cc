// The removal ensemble with MuJoCo among its engines (sim/ensemble.h, other_engines): a plain
// stack every member of both engines agrees on, and a cylinder on a shallow slope near its
// rolling limit whose edge is contested.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/ensemble.h"
#include "sim/mujoco/mujoco_world.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

// A cylinder C lying across a static slope tilted theta_deg (its axis along the slope's
// level direction, so it would roll downhill), held by a box X downhill of it. Both grippy
// (friction 1: nothing slides); what holds C when X goes is rolling friction alone, Bullet's
// 0.002 m, the same in MuJoCo's condim-6 pairs: it rolls once tan(theta) exceeds about
// 0.002 / r.
Scene CylinderOnSlope(double theta_deg, double radius_m) {
  const double theta = theta_deg * M_PI / 180.0;
  const Eigen::Quaterniond R_WS(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d p_WSo(0, 0, 0.3);
  Object slope = testing::MakeBox("slope", 1.0, 0.4, 0.05, 0, 0, 0, 0, 1.0);
  slope.is_static = true;
  slope.position_WB = p_WSo + R_WS * Eigen::Vector3d(0, 0, -0.025);
  slope.orientation_WB = R_WS;
  Object cyl;
  cyl.id = "C";
  cyl.shape = Cylinder{radius_m, 0.1};
  cyl.mass_kg = 0.3;
  cyl.friction = 1.0;
  cyl.position_WB = p_WSo + R_WS * Eigen::Vector3d(0, 0, radius_m);
  cyl.orientation_WB =
      R_WS * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  // X downhill (slope +x is downhill for a positive turn about y), touching C.
  Object stop = testing::MakeBox("X", 0.04, 0.14, 0.04, 0, 0, 0, 0.3, 1.0);
  stop.position_WB = p_WSo + R_WS * Eigen::Vector3d(radius_m + 0.02 + 0.0002, 0, 0.02);
  stop.orientation_WB = R_WS;
  Scene s;
  s.name = "cylinder_on_slope";
  s.objects = {testing::MakeTable(2.0, 2.0), slope, cyl, stop};
  s.seed = 2828;
  return s;
}

GroundTruthOptions Options() {
  GroundTruthOptions o;
  o.threads = 2;
  return o;
}

EnsembleOptions BulletAndMujoco(int k) {
  EnsembleOptions e;
  e.members = k;
  e.other_engines = {MujocoEngine()};
  return e;
}

// The confidence entry of (from, to) in a graph file's JSON, or null.
nlohmann::json Confidence(const nlohmann::json& doc, const std::string& from,
                          const std::string& to) {
  for (const nlohmann::json& c : doc["confidence"]) {
    if (c["from"] == from && c["to"] == to) return c;
  }
  return nullptr;
}

// A plain stack: every pair every member of either engine finds, it finds in all of them.
TEST(MujocoEnsembleTest, PlainStackHasConfidenceOneInBothEngines) {
  const Scene s = testing::Stack3();
  const GroundTruth gt = ComputeGroundTruth(s, Options());
  ASSERT_TRUE(gt.at_rest());
  const Ensemble ens = ComputeEnsemble(s, gt, Options(), BulletAndMujoco(4));
  ASSERT_EQ(ens.members.size(), 5u);
  EXPECT_EQ(ens.members.back().engine, "mujoco");
  EXPECT_FALSE(ens.members.back().perturbed);
  for (GtMode mode : {GtMode::kDirect, GtMode::kClosure}) {
    const nlohmann::json doc = nlohmann::json::parse(GroundTruthGraphJson(gt, mode, ens));
    EXPECT_EQ(doc["ensemble"]["engines"], (nlohmann::json{{"bullet", 4}, {"mujoco", 1}}));
    EXPECT_EQ(doc["ensemble"]["contested_pairs"], 0);
    EXPECT_EQ(doc["confidence"].size(), static_cast<std::size_t>(gt.Graph(mode).num_edges()));
    for (const nlohmann::json& c : doc["confidence"]) {
      EXPECT_EQ(c["fraction"], 1.0) << c;
      EXPECT_EQ(c["engines"]["bullet"]["fraction"], 1.0) << c;
      EXPECT_EQ(c["engines"]["bullet"]["members"], 4) << c;
      EXPECT_EQ(c["engines"]["mujoco"]["fraction"], 1.0) << c;
      EXPECT_EQ(c["engines"]["mujoco"]["members"], 1) << c;
    }
  }
  EXPECT_TRUE(ens.flips.empty());
}

// The cylinder at 3 degrees: in nominal Bullet its rolling friction holds it when X goes (its
// limit is near 3.8 degrees: it rolls at 4 and above, measured), in MuJoCo it rolls (MuJoCo's
// soft rolling constraint lets it go from below 3 degrees), and the Bullet members whose
// centre-of-mass draw sits downhill roll too: X -> C is contested, the engines disagree, and
// the MuJoCo member's flip is put down to the engine.
TEST(MujocoEnsembleTest, CylinderNearItsRollingLimitIsContested) {
  const Scene s = CylinderOnSlope(3.0, 0.03);
  const GroundTruth gt = ComputeGroundTruth(s, Options());
  ASSERT_TRUE(gt.at_rest());
  EXPECT_FALSE(gt.removal.HasEdge(s.IndexOf("X"), s.IndexOf("C")));
  const Ensemble ens = ComputeEnsemble(s, gt, Options(), BulletAndMujoco(4));
  const nlohmann::json doc = nlohmann::json::parse(GroundTruthGraphJson(gt, GtMode::kClosure, ens));
  const nlohmann::json c = Confidence(doc, "X", "C");
  ASSERT_FALSE(c.is_null()) << doc.dump(2);
  EXPECT_TRUE(c["contested"].get<bool>()) << c;
  EXPECT_EQ(c["engines"]["mujoco"]["holds"], 1) << c;
  EXPECT_EQ(c["engines"]["mujoco"]["members"], 1) << c;
  EXPECT_LT(c["engines"]["bullet"]["fraction"].get<double>(), 1.0) << c;
  // The slope holds both up in every member of both engines.
  for (const char* to : {"C", "X"}) {
    const nlohmann::json held = Confidence(doc, "slope", to);
    ASSERT_FALSE(held.is_null()) << to;
    EXPECT_EQ(held["fraction"], 1.0) << held;
    EXPECT_FALSE(held["contested"].get<bool>()) << held;
  }
  bool engine_flip = false;
  for (const EnsembleFlip& f : ens.flips) {
    if (ens.members[f.member].engine != "mujoco") continue;
    EXPECT_EQ(f.flipped_by, std::vector<PerturbationPart>{PerturbationPart::kEngine});
    engine_flip = engine_flip || (f.from == s.IndexOf("X") && f.to == s.IndexOf("C"));
  }
  EXPECT_TRUE(engine_flip);
  const nlohmann::json details = nlohmann::json::parse(GroundTruthDetailsJson(gt, Options(), ens));
  EXPECT_EQ(details["ensemble"]["member_runs"][4]["perturbed"], false);
  EXPECT_EQ(details["ensemble"]["member_runs"][4]["engine"], "mujoco");
}

// Both files are byte-identical for one thread and two.
TEST(MujocoEnsembleTest, FilesDoNotDependOnThreads) {
  const Scene s = CylinderOnSlope(3.0, 0.03);
  std::string texts[2];
  for (int threads : {1, 2}) {
    GroundTruthOptions o = Options();
    o.threads = threads;
    const GroundTruth gt = ComputeGroundTruth(s, o);
    const Ensemble ens = ComputeEnsemble(s, gt, o, BulletAndMujoco(4));
    texts[threads - 1] =
        GroundTruthGraphJson(gt, GtMode::kDirect, ens) + GroundTruthDetailsJson(gt, o, ens);
  }
  EXPECT_EQ(texts[0], texts[1]);
}

// Another engine given twice, or the nominal engine given again, is refused.
TEST(MujocoEnsembleTest, EnginesAreChecked) {
  const Scene s = testing::Stack3();
  const GroundTruth gt = ComputeGroundTruth(s, Options());
  EnsembleOptions twice = BulletAndMujoco(2);
  twice.other_engines.push_back(MujocoEngine());
  EXPECT_THROW(ComputeEnsemble(s, gt, Options(), twice), std::invalid_argument);
  EnsembleOptions nominal = BulletAndMujoco(2);
  nominal.other_engines = {RemovalEngine{}};
  EXPECT_THROW(ComputeEnsemble(s, gt, Options(), nominal), std::invalid_argument);
}

}  // namespace
}  // namespace supportbench
