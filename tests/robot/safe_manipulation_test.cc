// Algorithm 1 in simulation (robot/safe_manipulation.h) on the validation scenes: the fall is
// detected exactly when the removal ground truth has the top-down edge, a fallen object ends on
// the securing hand and not on the table, G_corr drops the uncertain edge when nothing fell;
// one-handed execution lets the object fall; unreachable targets are reported infeasible.
#include "robot/safe_manipulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

#include "core/extractor.h"
#include "robot/force_trace.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"

namespace supportbench {
namespace {

Scene Bundled(const std::string& name) {
  return ReadSceneFile(std::string(SUPPORTBENCH_BUNDLED_SCENES_DIR) + "/" + name + ".json");
}

SupportGraph Estimate(const Scene& scene) {
  return ExtractSupport(scene, ExtractorOptions{}).graph;  // a10N+UD
}

bool Has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The validation task of each scene: target, the object it rests on, action and direction.
struct Case {
  std::string scene;
  ActionType action;
  std::string target, secured;
  Eigen::Vector3d direction_W;
};

// gtest prints a parameter by its scene name.
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene; }

ManipulationTask TaskOf(const Scene& scene, const Case& c) {
  ManipulationTask task;
  task.action = c.action;
  task.target = scene.IndexOf(c.target);
  task.from = scene.IndexOf(c.secured);
  task.direction_W = c.direction_W;
  return task;
}

class ValidationScene : public ::testing::TestWithParam<Case> {};

TEST_P(ValidationScene, DetectionMatchesGroundTruthAndFallsAreCaught) {
  const Case& c = GetParam();
  const Scene scene = Bundled(c.scene);
  const int T = scene.IndexOf(c.target), S = scene.IndexOf(c.secured);

  // The removal ground truth says whether T holds S (top-down support).
  GroundTruthOptions gt_options;
  gt_options.threads = 2;
  const GroundTruth gt = ComputeGroundTruth(scene, gt_options);
  ASSERT_TRUE(gt.at_rest()) << c.scene;
  const bool top_down = gt.removal.HasEdge(T, S);

  // The estimate has the uncertain edge (T, S), so auto mode runs Algorithm 1 securing S.
  const SupportGraph graph = Estimate(scene);
  ASSERT_TRUE(graph.HasEdge(T, S)) << c.scene;
  EXPECT_EQ(graph.Kind(T, S), EdgeKind::kUncertain);
  const ManipulationResult r = Manipulate(scene, graph, TaskOf(scene, c), ManipulationMode::kAuto);
  std::printf(
      "%s: GT top-down %d, peak f_hat %.3f, detected %d, %s moved %.4f m %.2f deg, "
      "touches %zu, %.1f s simulated in %.2f s\n",
      c.scene.c_str(), top_down, r.peak_filtered_force_units, r.fall_detected, c.secured.c_str(),
      r.objects[S].displacement_m, r.objects[S].rotation_deg, r.objects[S].touches.size(),
      r.simulated_s, r.wall_s);
  ASSERT_TRUE(r.executed) << r.why;
  EXPECT_TRUE(r.safe_strategy);
  EXPECT_EQ(r.secured_object, S);
  ASSERT_TRUE(r.securing.has_value());
  EXPECT_EQ(*r.securing, Hand::kLeft);  // targets lie right of the base
  EXPECT_EQ(r.acting, Hand::kRight);
  EXPECT_TRUE(r.action_succeeded) << r.why;

  // Detection exactly when the ground truth has the edge.
  EXPECT_EQ(r.fall_detected, top_down) << "peak " << r.peak_filtered_force_units;
  const std::string hand = HandNodeName(Hand::kLeft);
  const std::vector<std::string>& touches = r.objects[S].touches;
  if (top_down) {
    // S fell into the securing hand, not onto the table; G_new gains (H_S, S).
    EXPECT_TRUE(r.objects[S].moved);
    EXPECT_TRUE(Has(touches, hand));
    EXPECT_FALSE(Has(touches, "table"));
    EXPECT_TRUE(r.graph_new.HasEdge(r.graph_new.IndexOf(hand), S));
    EXPECT_TRUE(r.graph_corrected.HasEdge(T, S));
  } else {
    // Nothing fell: S stayed, untouched by the hand, and G_corr drops (T, S).
    EXPECT_FALSE(r.objects[S].moved);
    EXPECT_FALSE(Has(touches, hand));
    EXPECT_FALSE(r.graph_corrected.HasEdge(T, S));
    EXPECT_EQ(r.graph_new, graph);
    EXPECT_LT(r.peak_filtered_force_units, 0.2);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, ValidationScene,
    ::testing::Values(Case{"vl_counterweight", ActionType::kLift, "B", "A", {1, 0, 0}},
                      Case{"vl_shifted", ActionType::kLift, "B", "A", {1, 0, 0}},
                      Case{"vp_counterweight", ActionType::kPush, "T", "S", {0, 1, 0}},
                      Case{"vp_shifted", ActionType::kPush, "T", "S", {0, 1, 0}}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.scene; });

TEST(SafeManipulation, NaiveLiftOnCounterweightSceneLetsTheBoardFall) {
  const Scene scene = Bundled("vl_counterweight");
  const Case c{"vl_counterweight", ActionType::kLift, "B", "A", {1, 0, 0}};
  const ManipulationResult r =
      Manipulate(scene, Estimate(scene), TaskOf(scene, c), ManipulationMode::kNaive);
  ASSERT_TRUE(r.executed) << r.why;
  EXPECT_FALSE(r.safe_strategy);
  EXPECT_FALSE(r.securing.has_value());
  EXPECT_TRUE(r.action_succeeded);
  const ObjectOutcome& a = r.objects[scene.IndexOf("A")];
  std::printf("naive: A moved %.3f m, %.1f deg\n", a.displacement_m, a.rotation_deg);
  EXPECT_TRUE(a.moved);
  EXPECT_TRUE(Has(a.touches, "table"));
  EXPECT_GT(a.rotation_deg, 10.0);
}

TEST(SafeManipulation, UnreachableTargetIsInfeasible) {
  // A box at the far corner of the table, 1.1 m in front of the base: out of reach.
  Scene scene = Bundled("vl_shifted");
  Object far;
  far.id = "far";
  far.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
  far.position_WB = Eigen::Vector3d(0.45, -0.45, 0.03);
  far.mass_kg = 0.2;
  scene.objects.push_back(far);
  const SupportGraph graph = Estimate(scene);
  ManipulationTask task;
  task.target = scene.IndexOf("far");
  task.from = scene.IndexOf("table");
  for (ManipulationMode mode : {ManipulationMode::kNaive, ManipulationMode::kAuto}) {
    const ManipulationResult r = Manipulate(scene, graph, task, mode);
    EXPECT_FALSE(r.feasible);
    EXPECT_FALSE(r.executed);
    EXPECT_FALSE(r.action_succeeded);
    EXPECT_NE(r.why.find("unreachable"), std::string::npos) << r.why;
    EXPECT_LT(r.objects[task.target].displacement_m, 0.005);
  }
}

TEST(SafeManipulation, RefusedActionIsNotExecuted) {
  // Lifting the static table is refused by the action check; nothing is simulated.
  const Scene scene = Bundled("vl_shifted");
  ManipulationTask task;
  task.target = scene.IndexOf("table");
  task.from = scene.IndexOf("C");
  const ManipulationResult r = Manipulate(scene, Estimate(scene), task, ManipulationMode::kAuto);
  EXPECT_EQ(r.check.verdict, ActionVerdict::kRefused);
  EXPECT_FALSE(r.executed);
  EXPECT_NE(r.why.find("refused"), std::string::npos) << r.why;
  EXPECT_EQ(r.simulated_s, 0);
}

TEST(SafeManipulation, ChooseHandsBySideOfTheBase) {
  const Eigen::Isometry3d X_WB(Eigen::Translation3d(-0.65, 0, 0));
  EXPECT_EQ(ChooseHands(X_WB, {0, -0.1, 0.1}).first, Hand::kRight);
  EXPECT_EQ(ChooseHands(X_WB, {0, -0.1, 0.1}).second, Hand::kLeft);
  EXPECT_EQ(ChooseHands(X_WB, {0, 0.1, 0.1}).first, Hand::kLeft);
}

TEST(SafeManipulation, SecurePoseIsPalmUpUnderTheOverhang) {
  const Scene scene = Bundled("vl_counterweight");
  const ManipulationOptions options;
  const int A = scene.IndexOf("A"), B = scene.IndexOf("B");
  const SecurePose p = CalculateSecurePose(scene, A, B, Hand::kLeft, 0.0, options);
  EXPECT_EQ(p.how, "under the overhang");
  EXPECT_NEAR(p.X_WP.linear().col(2).dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-12);
  // A's bottom is at z = 0.12; its overhang is y in [-0.05, 0.23] (C ends at y = -0.05).
  EXPECT_NEAR(p.X_WP.translation().z(), 0.12 - options.secure_gap_m, 1e-9);
  EXPECT_GT(p.X_WP.translation().y() - 0.045, -0.05 + 0.01);
  EXPECT_LT(p.X_WP.translation().y(), 0.23);
  // First approach: from the robot's side (-x), out of A's footprint (x >= -0.2) by 2 cm.
  ASSERT_FALSE(p.approaches_W.empty());
  EXPECT_LT(p.approaches_W[0].x(), -0.2 - 0.02 - 0.07 + 1e-9);
  EXPECT_NEAR(p.approaches_W[0].y(), p.X_WP.translation().y(), 1e-9);
  // Nothing overhangs a box standing on the table: beside it.
  const SecurePose q = CalculateSecurePose(scene, scene.IndexOf("C"), B, Hand::kLeft, 0.0, options);
  EXPECT_EQ(q.how, "beside");
}

TEST(SafeManipulation, TargetPoseAndPrepose) {
  const Scene scene = Bundled("vp_counterweight");
  const ManipulationOptions options;
  ManipulationTask push;
  push.action = ActionType::kPush;
  push.target = scene.IndexOf("T");
  push.from = scene.IndexOf("S");
  push.direction_W = Eigen::Vector3d(0, 2, 0);
  const Eigen::Isometry3d p_T = CalculateTargetPose(scene, push, Hand::kRight, 0.0, options);
  // T's back face is at y = -0.15; the palm faces +y just short of it.
  EXPECT_NEAR(p_T.translation().y(), -0.15 - options.push_clearance_m, 1e-9);
  EXPECT_NEAR(p_T.linear().col(2).y(), 1.0, 1e-12);
  const Eigen::Isometry3d pre = CalculatePrepose(push, p_T, options);
  EXPECT_NEAR(pre.translation().y(), p_T.translation().y() - options.push_prepose_m, 1e-12);
  ManipulationTask lift = push;
  lift.action = ActionType::kLift;
  const Eigen::Isometry3d g = CalculateTargetPose(scene, lift, Hand::kRight, 0.0, options);
  EXPECT_NEAR(g.translation().z(), 0.26 + options.grasp_clearance_m, 1e-9);
  EXPECT_NEAR(g.linear().col(2).z(), -1.0, 1e-12);
  EXPECT_THROW(HorizontalDirection({0, 0, 1}), std::invalid_argument);
}

TEST(ForceTrace, CsvAndSvg) {
  const std::vector<ForceTraceSample> trace{{0.0, 6.0, 0.0}, {0.03, 6.1, 0.05}, {0.06, 8.0, 1.3}};
  EXPECT_EQ(ForceTraceCsv(trace), "t_s,raw_N,filtered_units\n0,6,0\n0.03,6.1,0.05\n0.06,8,1.3\n");
  const std::string svg = ForceTraceSvg(trace, 0.2, 1.5, 0.03, "a <test>");
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("F_max = 0.2 (0.30 N)"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;test&gt;"), std::string::npos);
}

}  // namespace
}  // namespace supportbench
