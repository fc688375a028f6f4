// The Assess stage (robot/assess.h): motion and falls by the shared thresholds, the outcome of
// a simulated run read through the world's touch query, and Algorithm 1's graph updates.
#include "robot/assess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "robot/robot_model.h"
#include "tests/robot/robot_fixtures.h"

namespace supportbench {
namespace {

using testing::BundledScene;  // tests/robot/robot_fixtures.h
using testing::TaskOf;        // tests/robot/robot_fixtures.h

bool Has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Carried sideways an object moves without falling; dropped, or turned past the threshold,
// it falls; raised it neither falls nor (below the threshold) moves. The thresholds are the
// options' (ManipulationOptions::motion_thresholds()).
TEST(Assess, MeasureMotionMovedAndFell) {
  Object box;
  box.shape = Box{Eigen::Vector3d(0.1, 0.1, 0.1)};
  box.position_WB = Eigen::Vector3d(0.1, 0.2, 0.05);
  const Eigen::Vector3d g_hat(0, 0, -1);
  const MotionThresholds t = ManipulationOptions{}.motion_thresholds();
  auto moved_by = [&](const Eigen::Isometry3d& X_BoBe) {
    return MeasureMotion(box, box.X_WB() * X_BoBe, g_hat, t);
  };
  const ObjectOutcome carried = moved_by(Eigen::Isometry3d(Eigen::Translation3d(0.02, 0, 0)));
  EXPECT_NEAR(carried.displacement_m, 0.02, 1e-12);
  EXPECT_TRUE(carried.moved);
  EXPECT_FALSE(carried.fell);
  const ObjectOutcome dropped = moved_by(Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.02)));
  EXPECT_NEAR(dropped.drop_m, 0.02, 1e-12);
  EXPECT_TRUE(dropped.moved && dropped.fell);
  const ObjectOutcome turned =
      moved_by(Eigen::Isometry3d(Eigen::AngleAxisd(6 * M_PI / 180, Eigen::Vector3d::UnitX())));
  EXPECT_NEAR(turned.rotation_deg, 6.0, 1e-9);
  EXPECT_TRUE(turned.moved && turned.fell);
  const ObjectOutcome raised = moved_by(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.005)));
  EXPECT_NEAR(raised.drop_m, -0.005, 1e-12);
  EXPECT_FALSE(raised.moved || raised.fell);
  // Wider thresholds: the 2 cm carry no longer counts.
  ManipulationOptions wide;
  wide.moved_m = 0.03;
  const Eigen::Isometry3d X_WBe = box.X_WB() * Eigen::Translation3d(0.02, 0, 0);
  EXPECT_FALSE(MeasureMotion(box, X_WBe, g_hat, wide.motion_thresholds()).moved);
}

// A run with the robot standing far off: B, lifted 1.5 cm off A, drops back onto it. It moved
// and fell, lies on B, and no robot part touched anything; an unexecuted run has no success.
TEST(Assess, AssessOutcomeOfARun) {
  Scene scene = BundledScene("vl_shifted");
  const int B = scene.IndexOf("B"), A = scene.IndexOf("A");
  scene.objects[B].position_WB.z() += 0.015;
  ManipulationOptions options;
  options.X_WB.translation().x() -= 5.0;
  supportbench::Run run(scene, options);  // qualified: gtest's Test::Run shadows it
  run.Reset(run.robot().JointPositions());
  run.Hold(0.5);
  const ManipulationTask task = TaskOf(scene, ActionType::kLift, "B", "A");
  const Assessment a =
      AssessOutcome(run, scene, task, -1, Hand::kRight, std::nullopt, false, options);
  ASSERT_EQ(a.objects.size(), scene.objects.size());
  EXPECT_NEAR(a.simulated_s, 0.5, 1e-9);
  EXPECT_FALSE(a.action_succeeded);
  const ObjectOutcome& b = a.objects[B];
  EXPECT_NEAR(b.drop_m, 0.015, 0.002);
  EXPECT_TRUE(b.moved && b.fell);
  EXPECT_TRUE(Has(b.touches, "A")) << b.touches.size();
  EXPECT_FALSE(Has(b.touches, "table"));
  EXPECT_TRUE(Has(a.objects[A].touches, "B"));
  for (const ObjectOutcome& o : a.objects) {
    EXPECT_FALSE(o.robot_contact);
    for (const std::string& t : o.touches) EXPECT_EQ(t.rfind("hand_", 0), std::string::npos);
  }
  EXPECT_FALSE(a.objects[A].moved);
}

// G_new gains (H_S, S) on a detected fall, G_corr loses (T, S) without one; an unexecuted run
// changes nothing. A lift's effects take T off what it rested on.
TEST(Assess, UpdateGraphsByDetection) {
  SupportGraph estimate({"table", "A", "B"});
  estimate.AddEdge(0, 1, EdgeKind::kCertain);
  estimate.AddEdge(1, 2, EdgeKind::kCertain);
  estimate.AddEdge(2, 1, EdgeKind::kUncertain);
  ManipulationTask lift;
  lift.target = 2;
  lift.from = 1;
  const GraphUpdate fall =
      UpdateGraphs(estimate, lift, 1, Hand::kRight, Hand::kLeft, /*executed=*/true, true);
  const int h = fall.graph_new.IndexOf("hand_left");
  ASSERT_GE(h, 0);
  EXPECT_TRUE(fall.graph_new.HasEdge(h, 1));
  EXPECT_EQ(fall.graph_corrected, estimate);
  EXPECT_FALSE(fall.graph_after_action.HasEdge(1, 2));
  EXPECT_TRUE(fall.graph_after_action.HasEdge(fall.graph_after_action.IndexOf("hand_right"), 2));
  const GraphUpdate none = UpdateGraphs(estimate, lift, 1, Hand::kRight, Hand::kLeft, true, false);
  EXPECT_EQ(none.graph_new, estimate);
  EXPECT_FALSE(none.graph_corrected.HasEdge(2, 1));
  EXPECT_TRUE(none.graph_corrected.HasEdge(1, 2));
  const GraphUpdate idle = UpdateGraphs(estimate, lift, 1, Hand::kRight, Hand::kLeft, false, true);
  EXPECT_EQ(idle.graph_new, estimate);
  EXPECT_EQ(idle.graph_corrected, estimate);
  EXPECT_EQ(idle.graph_after_action, estimate);
}

}  // namespace
}  // namespace supportbench
