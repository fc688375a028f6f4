// The Plan stage (robot/motion_plan.h): acting candidates clear of the heap, the push's swept
// volume, whole-body collision-free plans on the validation scenes, and failures named by
// their stage.
#include "robot/motion_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/contacts.h"
#include "robot/base_placement.h"
#include "robot/manipulation_geometry.h"
#include "scenes/scene_io.h"
#include "tests/robot/heap_crops.h"
#include "tests/robot/robot_fixtures.h"

namespace supportbench {
namespace {

using testing::BundledScene;     // tests/robot/robot_fixtures.h
using testing::HandBoxShape;     // tests/robot/robot_fixtures.h
using testing::MakeBox;          // tests/core/test_scenes.h
using testing::RobotKinematics;  // tests/robot/robot_fixtures.h
using testing::TaskOf;           // tests/robot/robot_fixtures.h

// A table and a 6 cm cube T at (0.1, 0, 0.03).
Scene TableAndCube() {
  Scene s;
  s.name = "cube";
  s.objects = {testing::MakeTable(),
               MakeBox("T", Eigen::Vector3d::Constant(0.06), Eigen::Vector3d(0.1, 0, 0.03))};
  return s;
}

TEST(ActingCandidates, AFreeCubeHasTopSideAndOffsetGrasps) {
  const Scene s = TableAndCube();
  const auto c = ActingCandidates(s, TaskOf(s, ActionType::kLift, "T", "table"), {});
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().name, "top yaw 0.00");
  int top = 0, side = 0, offset = 0;
  for (const ActingCandidate& a : c) {
    top += a.name.rfind("top yaw", 0) == 0;
    offset += a.name.rfind("top offset", 0) == 0;
    side += a.name.rfind("side", 0) == 0;
    // Top grasps: palm down 2 mm above T; the prepose above; the end 10 cm up.
    if (a.name.rfind("top", 0) == 0) {
      EXPECT_NEAR(a.p_T.translation().z(), 0.062, 1e-9) << a.name;
      EXPECT_NEAR(a.p_T.linear().col(2).z(), -1, 1e-9) << a.name;
      EXPECT_GT(a.p_pre.translation().z(), a.p_T.translation().z()) << a.name;
    }
    EXPECT_NEAR(a.p_end.translation().z() - a.p_T.translation().z(), 0.10, 1e-9) << a.name;
  }
  EXPECT_EQ(top, 7);
  EXPECT_EQ(offset, 8);
  // Side grasps stand at T's centre height, whose hand would reach below the table top: only
  // those at 57 mm (lower edge 12 mm above T's bottom) remain, the hand clear of the table.
  EXPECT_EQ(side, 8);
}

// The sensor rides behind the hand's heel in every arm posture: a static bead (r 2 mm) inside
// the sensor box of the best grasp, 12 mm from the hand box, rules that grasp out; beside the
// sensor (20 mm from it, 19 mm from the hand box) it does not.
TEST(ActingCandidates, TheSensorBehindTheHeelCountsLikeTheHand) {
  const Scene s = TableAndCube();
  const ManipulationTask task = TaskOf(s, ActionType::kLift, "T", "table");
  const std::vector<ActingCandidate> free = ActingCandidates(s, task, {});
  ASSERT_FALSE(free.empty());
  const ActingCandidate best = free.front();
  auto has = [&](const std::vector<ActingCandidate>& c) {
    for (const ActingCandidate& a : c) {
      if (a.name == best.name) return true;
    }
    return false;
  };
  for (const auto& [p_P, ruled_out] :
       {std::make_pair(Eigen::Vector3d(-0.08, 0, -0.04), true),
        std::make_pair(Eigen::Vector3d(-0.08, 0.06, -0.04), false)}) {
    Scene with = s;
    Object bead;
    bead.id = "bead";
    bead.shape = Sphere{0.002};
    bead.position_WB = best.p_T * p_P;
    bead.is_static = true;
    with.objects.push_back(bead);
    const int j = with.IndexOf("bead");
    const double hand_m = ComputeSeparation(HandBoxShape(), manipulation::HandBoxPose(best.p_T),
                                            bead.shape, bead.X_WB())
                              .distance_m;
    EXPECT_GT(hand_m, 0.01) << j;
    EXPECT_EQ(has(ActingCandidates(with, task, {})), !ruled_out) << p_P.transpose();
  }
}

TEST(ActingCandidates, ANeighbourRulesOutTheSideItStandsOn) {
  Scene s = TableAndCube();
  // A tall box touching T's +x face.
  s.objects.push_back(MakeBox("N", Eigen::Vector3d(0.04, 0.2, 0.2), Eigen::Vector3d(0.15, 0, 0.1)));
  const auto c = ActingCandidates(s, TaskOf(s, ActionType::kLift, "T", "table"), {});
  for (const ActingCandidate& a : c) EXPECT_NE(a.name, "side 0.00 deg");
  // The top grasp at yaw 0 puts the fingers over N's top? N is 20 cm tall: the hand 2 mm above
  // T's top would pass through N wherever it overhangs +x.
  for (const ActingCandidate& a : c) {
    EXPECT_LT(manipulation::HandBoxPose(a.p_T).translation().x(), 0.13 + 0.07) << a.name;
  }
}

// The hand's own push stroke is checked with the candidates: a low block beside T's path
// (T's sweep misses it by 1 cm) is in the way of a hand 9 cm across pushing T's rear face
// (fingers across, or fingertips palm down), not of the hand rolled onto its side. Every
// candidate kept keeps 5 mm from the block at every 5 mm of its stroke, and some are kept.
TEST(ActingCandidates, TheHandsPushStrokeIsClear) {
  Scene s = TableAndCube();
  const Eigen::Vector3d size(0.03, 0.02, 0.04), at(0.095, 0.05, 0.02);
  s.objects.push_back(MakeBox("N", size, at));
  const ManipulationTask push = TaskOf(s, ActionType::kPush, "T", "table");
  EXPECT_EQ(PushSweepObstacle(s, push, {}, {}), -1);
  const auto c = ActingCandidates(s, push, {});
  ASSERT_FALSE(c.empty());
  const Object& N = s.objects[s.IndexOf("N")];
  const Shape hand = HandBoxShape();
  bool rolled = false;
  for (const ActingCandidate& a : c) {
    rolled = rolled || a.name.find("roll") != std::string::npos;
    for (int k = 0; k <= 11; ++k) {
      Eigen::Isometry3d X = a.p_T;
      X.translation() += (a.p_end.translation() - a.p_T.translation()) * (k / 11.0);
      EXPECT_FALSE(WithinDistance(hand, manipulation::HandBoxPose(X), N.shape, N.X_WB(), 0.005))
          << a.name << " at " << k << "/11";
    }
  }
  EXPECT_TRUE(rolled);
  // Without the block, the hands across T's rear face are candidates too.
  bool across = false;
  for (const ActingCandidate& a : ActingCandidates(TableAndCube(), push, {})) {
    across = across || a.name.rfind("push palm h+", 0) == 0;
  }
  EXPECT_TRUE(across);
}

// Every push style's hand box meets T's rear face: its leading face push_clearance_m short of
// the face, centred across d on the candidate's lateral offset (the line it pushes along), its
// lower edge push_floor_m above T's bottom (and the candidate's raise; fingertips palm down, a
// hand thickness more). Before, the rolled fingertip styles' box sat a hand thickness (3 cm)
// beside that line, so such a push struck T off its centre and turned it. The edge styles
// (fingers down, palm sideways) lead with the hand's 3 cm edge and need 9 cm behind T.
TEST(ActingCandidates, PushHandBoxesMeetTheRearFaceOnTheirLine) {
  const Scene s = TableAndCube();
  const ManipulationOptions options;
  const Object& T = s.objects[1];
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(-0.6, 0.8, 0)}) {
    const ManipulationTask push = TaskOf(s, ActionType::kPush, "T", "table", d);
    const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(d);
    const auto c = ActingCandidates(s, push, options);
    int edge = 0;
    for (const ActingCandidate& a : c) {
      SCOPED_TRACE(a.name);
      edge += a.name.rfind("push edge palm ", 0) == 0;
      const Eigen::Isometry3d X_WH = manipulation::HandBoxPose(a.p_T);
      const Eigen::Vector3d half(0.07, 0.045, 0.015);
      auto reach = [&](const Eigen::Vector3d& u) {
        return std::abs(X_WH.linear().col(0).dot(u)) * half.x() +
               std::abs(X_WH.linear().col(1).dot(u)) * half.y() +
               std::abs(X_WH.linear().col(2).dot(u)) * half.z();
      };
      const Eigen::Vector3d c_W = X_WH.translation() - T.position_WB;
      EXPECT_NEAR(c_W.dot(d) + reach(d), -manipulation::Extent(T, -d) - options.push_clearance_m,
                  1e-9);
      const double lateral = std::stod(a.name.substr(a.name.rfind(' ') + 1));
      EXPECT_NEAR(c_W.dot(side), lateral, 0.005 + 1e-9);
      // A 6 cm cube: the floor rule sets the height (then raised by the candidate's h+).
      const double raise = std::stod(a.name.substr(a.name.find(" h+") + 3, 4));
      // Fingertips palm down, the hand box stands a hand thickness higher (its palm face half
      // that above the contact height).
      const double up = a.name.rfind("push fingertips h+", 0) == 0 ? 0.03 : 0.0;
      EXPECT_NEAR(X_WH.translation().z() - reach(Eigen::Vector3d::UnitZ()),
                  options.push_floor_m + raise + up, 1e-9);
    }
    EXPECT_GE(edge, 8) << "two edge styles at four heights";
  }
}

// A small T between a tall wall 1 cm beyond it (+x) and a low one 1 cm before it: no grasp
// centred on T is clear (the hand, 9 cm across, reaches the tall wall at every yaw; side
// grasps meet one wall or the other), so the fingers rest on T's top (its centre 2 cm inside
// their end) with the palm and the wrist over the low wall, toward the robot; the plan lifts
// T with it.
TEST(ActingCandidates, ASmallTBesideATallWallIsGraspedOverhanging) {
  Scene s = TableAndCube();
  s.objects[1] = MakeBox("T", Eigen::Vector3d::Constant(0.04), Eigen::Vector3d(0.1, 0, 0.02));
  s.objects.push_back(
      MakeBox("tall", Eigen::Vector3d(0.04, 0.3, 0.12), Eigen::Vector3d(0.15, 0, 0.06)));
  s.objects.push_back(
      MakeBox("low", Eigen::Vector3d(0.04, 0.3, 0.025), Eigen::Vector3d(0.05, 0, 0.0125)));
  const ManipulationTask lift = TaskOf(s, ActionType::kLift, "T", "table");
  const auto c = ActingCandidates(s, lift, {});
  ASSERT_FALSE(c.empty());
  for (const ActingCandidate& a : c) {
    EXPECT_EQ(a.name, "top overhang yaw 0.00") << a.name;  // fingers along +x, over T
    EXPECT_NEAR(a.p_T.translation().z(), 0.042, 1e-9) << a.name;
    EXPECT_NEAR(a.p_T.translation().x(), 0.05, 1e-9) << a.name;
  }
  const Kinematics kin = RobotKinematics();
  RobotCollisionModel model(kin);
  model.SetObstacles(s);
  const PlanStageResult r = PlanManipulation(kin, model, s, lift, -1, {}, {});
  ASSERT_TRUE(r.plan) << PlanFailureName(r.failure) << ": " << r.why;
  EXPECT_EQ(r.plan->acting_candidate.rfind("top overhang", 0), 0u);
}

TEST(PushSweep, FindsWhatThePushedTargetWouldHit) {
  Scene s = TableAndCube();
  s.objects.push_back(
      MakeBox("ahead", Eigen::Vector3d::Constant(0.05), Eigen::Vector3d(0.16, 0, 0.025)));
  const int ahead = s.IndexOf("ahead");
  EXPECT_EQ(PushSweepObstacle(s, TaskOf(s, ActionType::kPush, "T", "table"), {}, {}), ahead);
  // Pushing the other way sweeps into nothing; an object that rides on T is not an obstacle.
  EXPECT_EQ(PushSweepObstacle(
                s, TaskOf(s, ActionType::kPush, "T", "table", -Eigen::Vector3d::UnitX()), {}, {}),
            -1);
  EXPECT_EQ(PushSweepObstacle(s, TaskOf(s, ActionType::kPush, "T", "table"), {ahead}, {}), -1);
  // Resting on the table is not a hit.
  EXPECT_EQ(PushSweepObstacle(TableAndCube(),
                              TaskOf(TableAndCube(), ActionType::kPush, "T", "table"), {}, {}),
            -1);
}

// A lift's way up: T (shrunk by 1 mm) sliding along a neighbour that touches its side is
// clear; T pressing into what rests on it is a hit unless that rides on T; a shelf right
// above T blocks every raise direction.
TEST(LiftSweep, SlidingAlongIsClearPloughingIntoIsAHit) {
  Scene s = TableAndCube();
  // A tall box touching T's +x face, and a lid resting on T's top.
  s.objects.push_back(MakeBox("N", Eigen::Vector3d(0.04, 0.2, 0.2), Eigen::Vector3d(0.15, 0, 0.1)));
  const ManipulationTask lift = TaskOf(s, ActionType::kLift, "T", "table");
  EXPECT_EQ(LiftSweepObstacle(s, lift, {}, {}), -1);
  s.objects.push_back(
      MakeBox("lid", Eigen::Vector3d(0.04, 0.04, 0.01), Eigen::Vector3d(0.1, 0, 0.065)));
  const int lid = s.IndexOf("lid");
  EXPECT_EQ(LiftSweepObstacle(s, lift, {}, {}), lid);
  EXPECT_EQ(LiftSweepObstacle(s, lift, {lid}, {}), -1);
  // A static shelf 3 mm above T's top, wider than any tilt can escape.
  Scene shelf = TableAndCube();
  Object board = MakeBox("shelf", Eigen::Vector3d(0.6, 0.6, 0.01), Eigen::Vector3d(0.1, 0, 0.068));
  board.is_static = true;
  shelf.objects.push_back(board);
  EXPECT_EQ(LiftSweepObstacle(shelf, TaskOf(shelf, ActionType::kLift, "T", "table"), {}, {}),
            shelf.IndexOf("shelf"));
}

// A shelf 3 cm above T that overhangs T's -x edge by 1 cm: straight up T would hit it, so
// every candidate leaves at the first clear tilt, 30 degrees toward +x, and still rises
// lift_height_m.
TEST(LiftSweep, ABlockedWayUpTiltsTheRaise) {
  Scene s = TableAndCube();
  Object shelf =
      MakeBox("shelf", Eigen::Vector3d(0.28, 0.6, 0.01), Eigen::Vector3d(-0.06, 0, 0.095));
  shelf.is_static = true;
  s.objects.push_back(shelf);
  const ManipulationTask lift = TaskOf(s, ActionType::kLift, "T", "table");
  EXPECT_EQ(LiftSweepObstacle(s, lift, {}, {}), -1);
  const auto c = ActingCandidates(s, lift, {});
  ASSERT_FALSE(c.empty());
  const double tan30 = std::tan(30 * M_PI / 180);
  for (const ActingCandidate& a : c) {
    const std::string suffix = ", raised 30 deg toward +x";
    ASSERT_GT(a.name.size(), suffix.size());
    EXPECT_EQ(a.name.substr(a.name.size() - suffix.size()), suffix) << a.name;
    const Eigen::Vector3d rise = a.p_end.translation() - a.p_T.translation();
    EXPECT_NEAR(rise.z(), 0.10, 1e-9) << a.name;
    EXPECT_NEAR(rise.x(), 0.10 * tan30, 1e-9) << a.name;
    EXPECT_NEAR(rise.y(), 0.0, 1e-9) << a.name;
  }
}

// A securing pose whose palm closes 10 cm from its standoff onto S, and a 1 cm cube between
// the two: the standoff and the grasp pose are clear of it, the closing is not, and the pose
// is refused; without the cube it is clear.
TEST(SecurePoseClear, TheClosingOntoSIsChecked) {
  Scene s = TableAndCube();  // T, the 6 cm cube, stands in for S here
  SecurePose p;
  p.X_WP = manipulation::PalmFrame(Eigen::Vector3d(0.1, 0.2, 0.06), -Eigen::Vector3d::UnitY(),
                                   manipulation::Fingers(-Eigen::Vector3d::UnitY(), 0.0));
  p.X_WP_grasp = p.X_WP;
  p.X_WP_grasp.translation().y() = 0.1;
  const Eigen::Vector3d a = p.X_WP.translation() + 0.08 * Eigen::Vector3d::UnitY();
  EXPECT_TRUE(SecurePoseClear(s, 1, p, a, 0.005));
  s.objects.push_back(
      MakeBox("N", Eigen::Vector3d::Constant(0.01), Eigen::Vector3d(0.1, 0.15, 0.06)));
  EXPECT_FALSE(SecurePoseClear(s, 1, p, a, 0.005));
}

// A 12 cm tall, 12 cm wide T lifted 10 cm by a top grasp, and three securing hands: far to
// the side (apart); beside T's upper half, 4 mm off its face and 7 mm above its top at rest,
// which the raised T meets (not apart); palm down 3 mm beyond the acting hand's prepose,
// which the acting hand meets on its way down (not apart).
TEST(HandsApart, TheActingHandAndTheRaisedTargetKeepClearOfTheSecuringHand) {
  Scene s = TableAndCube();
  s.objects[1].shape = supportbench::Box{Eigen::Vector3d(0.06, 0.12, 0.12)};
  s.objects[1].position_WB = Eigen::Vector3d(0.1, 0, 0.06);
  const Object& T = s.objects[1];
  const ManipulationOptions options;
  const std::vector<ActingCandidate> acting =
      ActingCandidates(s, TaskOf(s, ActionType::kLift, "T", "table"), options);
  ASSERT_FALSE(acting.empty());
  const ActingCandidate& top = acting.front();
  ASSERT_EQ(top.name, "top yaw 0.00");
  auto beside = [](const Eigen::Vector3d& p) {
    SecurePose out;
    out.X_WP = manipulation::PalmFrame(p, -Eigen::Vector3d::UnitY(),
                                       manipulation::Fingers(-Eigen::Vector3d::UnitY(), 0.0));
    out.X_WP_grasp = out.X_WP;
    return out;
  };
  EXPECT_TRUE(HandsApart(T, top, beside(Eigen::Vector3d(0.1, 0.25, 0.1)), 0.005));
  EXPECT_FALSE(HandsApart(T, top, beside(Eigen::Vector3d(0.1, 0.064, 0.172)), 0.005));
  SecurePose above;
  above.X_WP = manipulation::PalmFrame(top.p_pre.translation() + Eigen::Vector3d(0.143, 0, 0),
                                       -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  above.X_WP_grasp = above.X_WP;
  EXPECT_FALSE(HandsApart(T, top, above, 0.005));
  above.X_WP_grasp.translation().x() += 0.02;
  EXPECT_TRUE(HandsApart(T, top, above, 0.005));
}

class PlanStage : public ::testing::Test {
 protected:
  PlanStage() : kin_(RobotKinematics()) {}
  // Every configuration of every segment is collision-free under the free-motion margins
  // with the allowances of its stage (checked again here, independently of the planner): the
  // acting hand may touch T (carried or pushed) from the approach on; with a securing hand
  // (S >= 0) its hand, sensor and wrist may touch S from the securing grasp on.
  static void ExpectCollisionFree(const RobotCollisionModel& model, const Scene& scene,
                                  const ManipulationTask& task, const MotionPlan& plan,
                                  int S = -1) {
    const Hand H_S = plan.acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
    const std::vector<int> securing_links = SecuringLinks(model, H_S);
    bool grasping = false;
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      const Segment& seg = plan.segments[k];
      grasping = grasping || (S >= 0 && seg.what == "MoveBody (securing grasp)");
      CollisionQuery q;
      q.margin_m = 0.004;  // a little under the planner's 5 mm
      q.static_margin_m = 0.004;
      if (grasping) {
        for (int l : securing_links) q.allowed.push_back({l, S});
      }
      if (static_cast<int>(k) >= plan.move_body) {
        q.allowed.push_back({model.HandLink(plan.acting), task.target});
        q.ignored_obstacles = {task.target};  // carried or pushed
      }
      for (const Eigen::VectorXd& c : seg.q) {
        const CollisionResult r = model.Check(c, q);
        EXPECT_TRUE(r.free) << seg.what << ": " << model.Describe(r.hit, &scene);
      }
    }
  }
  // A second plan of the same inputs (again) is the first one, configuration by configuration.
  static void ExpectSamePlan(const MotionPlan& plan, const PlanStageResult& again) {
    ASSERT_TRUE(again.plan);
    ASSERT_EQ(again.plan->segments.size(), plan.segments.size());
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      EXPECT_EQ(again.plan->segments[k].q, plan.segments[k].q);
    }
  }
  // The securing hand's links that may touch S once it grasps S: the hand, its sensor and
  // wrist links (as the planner allows them).
  static std::vector<int> SecuringLinks(const RobotCollisionModel& model, Hand H_S) {
    const std::string side = HandName(H_S);
    std::vector<int> links = {model.HandLink(H_S)};
    for (const std::string& link : {"ft_" + side, side + "_wrist_link1", side + "_wrist_link3"}) {
      if (const int l = model.LinkIndex(link); l >= 0) links.push_back(l);
    }
    return links;
  }
  Kinematics kin_;
};

TEST_F(PlanStage, LiftsTheValidationTargetWithEveryConfigurationFree) {
  for (const char* name : {"vl_counterweight", "fig3a"}) {
    SCOPED_TRACE(name);
    const Scene scene = BundledScene(name);
    RobotCollisionModel model(kin_);
    model.SetObstacles(scene);
    // fig3a: B off the board A; vl_counterweight: B off A (as the validation task).
    const ManipulationTask task = TaskOf(scene, ActionType::kLift, "B", "A");
    ASSERT_GE(task.target, 0);
    const PlanStageResult r = PlanManipulation(kin_, model, scene, task, -1, {}, {});
    ASSERT_TRUE(r.plan) << PlanFailureName(r.failure) << ": " << r.why;
    EXPECT_EQ(r.failure, PlanFailure::kNone);
    EXPECT_GE(r.plan->segments.size(), 3u);
    ExpectCollisionFree(model, scene, task, *r.plan);
    // The same inputs give the same plan.
    ExpectSamePlan(*r.plan, PlanManipulation(kin_, model, scene, task, -1, {}, {}));
  }
}

TEST_F(PlanStage, FailuresNameTheirStage) {
  RobotCollisionModel model(kin_);
  // Out of reach: a cube far beyond the table's far edge.
  Scene far = TableAndCube();
  far.objects[1].position_WB = Eigen::Vector3d(1.2, 0, 0.03);
  model.SetObstacles(far);
  const PlanStageResult unreachable =
      PlanManipulation(kin_, model, far, TaskOf(far, ActionType::kLift, "T", "table"), -1, {}, {});
  EXPECT_FALSE(unreachable.plan);
  EXPECT_EQ(unreachable.failure, PlanFailure::kNoIk) << unreachable.why;
  // Boxed in: four tall walls around T leave no grasp clear of the heap.
  Scene boxed = TableAndCube();
  for (const auto& [id, p, size] :
       {std::tuple{"w1", Eigen::Vector3d(0.16, 0, 0.1), Eigen::Vector3d(0.04, 0.3, 0.2)},
        std::tuple{"w2", Eigen::Vector3d(0.04, 0, 0.1), Eigen::Vector3d(0.04, 0.3, 0.2)},
        std::tuple{"w3", Eigen::Vector3d(0.1, 0.06, 0.1), Eigen::Vector3d(0.08, 0.04, 0.2)},
        std::tuple{"w4", Eigen::Vector3d(0.1, -0.06, 0.1), Eigen::Vector3d(0.08, 0.04, 0.2)}}) {
    boxed.objects.push_back(MakeBox(id, size, p));
  }
  model.SetObstacles(boxed);
  const PlanStageResult none = PlanManipulation(
      kin_, model, boxed, TaskOf(boxed, ActionType::kLift, "T", "table"), -1, {}, {});
  EXPECT_FALSE(none.plan);
  EXPECT_EQ(none.failure, PlanFailure::kNoClearPose) << none.why;
  // The message names the least blocked grasp: where its hand meets which wall, how closely.
  EXPECT_NE(none.why.find("; least blocked grasp: "), std::string::npos) << none.why;
  // The hand 9 cm across T's 6 cm between walls 1 cm off each side: 5 mm into one of them.
  EXPECT_NE(none.why.find("top yaw 1.57 at the pose, 5.0 mm into w"), std::string::npos)
      << none.why;
  // Pushed, T would hit a wall whichever way it goes: the message says so for all 16
  // directions a task list may pick (no robot pushes it clean).
  const PlanStageResult walled = PlanManipulation(
      kin_, model, boxed, TaskOf(boxed, ActionType::kPush, "T", "table"), -1, {}, {});
  EXPECT_EQ(walled.failure, PlanFailure::kNoClearPose);
  EXPECT_NE(walled.why.find("pushed, T would hit w1; of 16 push directions: T's sweep blocked in "
                            "16, no push contact clear in 0, clear in 0"),
            std::string::npos)
      << walled.why;
  // One wall taken away: T could go along -x, but the hand finds no room behind it (1 cm to
  // w1): geometry of this hand, not of T's way. The palm, 3 cm thick, would sit 2.5 cm in w1.
  boxed.objects.erase(boxed.objects.begin() + boxed.IndexOf("w2"));
  model.SetObstacles(boxed);
  const PlanStageResult one_way = PlanManipulation(
      kin_, model, boxed, TaskOf(boxed, ActionType::kPush, "T", "table"), -1, {}, {});
  EXPECT_NE(one_way.why.find("; of 16 push directions: T's sweep blocked in 15, no push contact "
                             "clear in 1, clear in 0; least blocked contact: -x push palm h+0.00 "
                             "lateral 0.00 at the pose, 25.0 mm into w1 (5 mm needed)"),
            std::string::npos)
      << one_way.why;
}

// A free cube on the table is pushed in every one of the 16 directions a task list may pick
// (robot/push_direction.h), toward the robot too: some hand style (palm flat with the fingers
// across either way or hanging down, fingertips first at three rolls about the push) is
// reached by one of the arms. With the fingers across one way only and the fingertips palm
// down only (before), pushes toward the robot and across the body had no IK solution.
// What no planner fixes is named as such: a target beyond both arms (no IK start reaches a
// key pose: "out of reach"), and an object inside the robot's hip at its ready pose, where no
// motion can start (no plan, "the heap reaches into the robot's body"), found before any IK.
TEST_F(PlanStage, OutOfReachAndAHeapInTheRobotAreNamed) {
  RobotCollisionModel model(kin_);
  Scene far = TableAndCube();
  far.objects[1].position_WB = Eigen::Vector3d(1.2, 0, 0.03);
  model.SetObstacles(far);
  const PlanStageResult out =
      PlanManipulation(kin_, model, far, TaskOf(far, ActionType::kLift, "T", "table"), -1, {}, {});
  EXPECT_EQ(out.failure, PlanFailure::kNoIk);
  EXPECT_FALSE(out.key_pose_reached);
  EXPECT_NE(out.why.find("collisions aside: out of reach"), std::string::npos) << out.why;
  // The pedestal's hip ring (r 9.5 cm at x = -0.6 m) with a ball against it on the table.
  Scene heap = TableAndCube();
  Object ball;
  ball.id = "ball";
  ball.shape = Sphere{0.05};
  ball.position_WB = Eigen::Vector3d(-0.47, 0.0, 0.05);
  ball.mass_kg = 0.2;
  heap.objects.push_back(ball);
  model.SetObstacles(heap);
  const PlanStageResult blocked = PlanManipulation(
      kin_, model, heap, TaskOf(heap, ActionType::kLift, "T", "table"), -1, {}, {});
  EXPECT_EQ(blocked.failure, PlanFailure::kNoPlan);
  EXPECT_EQ(blocked.candidates_tried, 0);
  EXPECT_NE(blocked.why.find("the robot at its ready pose: hip_link vs ball (the heap reaches "
                             "into the robot's body)"),
            std::string::npos)
      << blocked.why;
  // The push direction's reach check is skipped there: the first clear direction is taken.
  const PushDirectionChoice c = ChoosePushDirection(
      kin_, model, heap, TaskOf(heap, ActionType::kPush, "T", "table"), 0, {}, {});
  EXPECT_TRUE(c.clear);
  EXPECT_FALSE(c.reached);
  EXPECT_EQ(c.reach_ik_checked, 0);
}

// One hand in a heap: the approach from the prepose's IK posture runs the wrist into a
// neighbour; planned from a collision-free posture at the contact (ContactFirstLines), the
// lift plans, every configuration free, the same plan twice.
TEST_F(PlanStage, TheApproachIsPlannedFromTheContactWhenThePreposePostureMeetsTheHeap) {
  const Scene scene = ParseScene(test_scenes::kHeap5010, "heap_crops.h");
  RobotCollisionModel model(kin_);
  model.SetObstacles(scene);
  const ManipulationTask task = TaskOf(scene, ActionType::kLift, "brick04", "table");
  const PlanStageResult r = PlanManipulation(kin_, model, scene, task, -1, {}, {});
  ASSERT_TRUE(r.plan) << PlanFailureName(r.failure) << ": " << r.why;
  EXPECT_EQ(r.plan->acting_candidate, "side 315.00 deg");
  ExpectCollisionFree(model, scene, task, *r.plan);
  // The approach ends at the grasp pose.
  const Segment& approach = r.plan->segments[r.plan->move_body];
  EXPECT_EQ(approach.what, "ExecuteAction (approach)");
  const Eigen::Isometry3d X = kin_.PalmPose(r.plan->acting, approach.q.back());
  const auto c = ActingCandidates(scene, task, {});
  ASSERT_FALSE(c.empty());
  EXPECT_LT(PositionError(X, c.front().p_T), 1e-3);
  ExpectSamePlan(*r.plan, PlanManipulation(kin_, model, scene, task, -1, {}, {}));
}

TEST_F(PlanStage, AFreeCubeIsPushedInEveryDirection) {
  RobotCollisionModel model(kin_);
  for (const Eigen::Vector3d& at :
       {Eigen::Vector3d(0.1, 0, 0.03), Eigen::Vector3d(0.2, 0.2, 0.03),
        Eigen::Vector3d(0.2, -0.2, 0.03), Eigen::Vector3d(-0.1, 0.2, 0.03),
        Eigen::Vector3d(-0.1, -0.2, 0.03)}) {
    Scene s = TableAndCube();
    s.objects[1].position_WB = at;
    model.SetObstacles(s);
    for (int k = 0; k < 16; ++k) {
      const double a = k * 3.14159265358979323846 / 8;
      const ManipulationTask task =
          TaskOf(s, ActionType::kPush, "T", "table", Eigen::Vector3d(std::cos(a), std::sin(a), 0));
      const PlanStageResult r = PlanManipulation(kin_, model, s, task, -1, {}, {});
      if (!r.plan) {
        ADD_FAILURE() << "T at " << at.transpose() << ", direction " << k * 22.5
                      << " deg: " << PlanFailureName(r.failure) << ": " << r.why;
        continue;
      }
      ExpectCollisionFree(model, s, task, *r.plan);
    }
  }
}

// A push's direction is the robot's choice (ChoosePushDirection): in the seeded order, the
// first direction whose acting path is clear and that an arm reaches. A cube at the table's
// far edge pushed toward the robot (-x, the seeded axis here) needs the hand behind it, out
// of reach; the choice goes on to a direction an arm reaches, and that push plans. Out of
// every arm's reach, the first clear direction is kept.
TEST_F(PlanStage, APushGoesTheWayAnArmReaches) {
  RobotCollisionModel model(kin_);
  Scene edge = TableAndCube();
  edge.objects[1].position_WB = Eigen::Vector3d(0.44, 0, 0.03);
  model.SetObstacles(edge);
  ManipulationTask task = TaskOf(edge, ActionType::kPush, "T", "table", -Eigen::Vector3d::UnitX());
  EXPECT_EQ(ActingReach(kin_, model, edge, task, ActingCandidates(edge, task, {}), {}, {}), "");
  const PushDirectionChoice c = ChoosePushDirection(kin_, model, edge, task, 1, {}, {});
  EXPECT_TRUE(c.clear);
  ASSERT_TRUE(c.reached);
  EXPECT_NE(c.direction.name, "-x");
  EXPECT_GE(c.reach_checked, 2);
  EXPECT_NE(c.reach.find(" hand at push "), std::string::npos) << c.reach;
  task.direction_W = c.direction.d_W;
  const PlanStageResult r = PlanManipulation(kin_, model, edge, task, -1, {}, {});
  ASSERT_TRUE(r.plan) << c.direction.name << ": " << PlanFailureName(r.failure) << ": " << r.why;
  ExpectCollisionFree(model, edge, task, *r.plan);

  // Far beyond the table between two walls 3 cm off its sides: T's way is clear only within
  // about 36 degrees of +-x, and no arm reaches any of those pushes.
  Scene far = TableAndCube();
  far.objects[1].position_WB = Eigen::Vector3d(1.2, 0, 0.03);
  far.objects.push_back(
      MakeBox("wl", Eigen::Vector3d(0.3, 0.02, 0.1), Eigen::Vector3d(1.2, 0.07, 0.05)));
  far.objects.push_back(
      MakeBox("wr", Eigen::Vector3d(0.3, 0.02, 0.1), Eigen::Vector3d(1.2, -0.07, 0.05)));
  model.SetObstacles(far);
  ManipulationTask away = TaskOf(far, ActionType::kPush, "T", "table");
  int clear = 0;
  for (const PushDirection& d : PushDirectionsFrom(2)) {
    away.direction_W = d.d_W;
    clear += ActingPathClear(far, away);
  }
  EXPECT_GE(clear, 2);
  EXPECT_LE(clear, 8);
  const PushDirectionChoice none = ChoosePushDirection(kin_, model, far, away, 2, {}, {});
  EXPECT_TRUE(none.clear);
  EXPECT_FALSE(none.reached);
  EXPECT_EQ(none.reach, "");
  EXPECT_EQ(none.direction.name, "+x") << "+y and -y are blocked: the first clear direction";
  EXPECT_EQ(none.reach_checked, clear);
  EXPECT_GE(none.choice_s, 0);
}

// The securing arm reaches S in a heap (tests/robot/heap_crops.h: three cut heaps whose
// securing palm the planner at 0866a67 could not bring in: its straight way in swung the
// upper arm into the table or the torso, or left the securing sensor in the acting hand's
// way). Now each plans: the securing poses the securing arm reaches by itself are tried first,
// from that arm's own posture, and a way in that the upper arm cannot follow in a straight
// line is planned in joint space. Every configuration is collision-free (the securing hand
// and wrist may touch S only from the securing grasp on, the acting hand T from the
// approach on), and the plan repeats exactly.
TEST_F(PlanStage, TheSecuringArmReachesSInAHeap) {
  struct Case {
    const char* json;
    const char *target, *from, *secured;
    bool in_joint_space;  // the way in that plans is the joint-space one
  };
  for (const Case& c : {Case{test_scenes::kHeap5069, "sphere09", "table", "cylinder03", false},
                        Case{test_scenes::kHeap5065, "cube06", "brick02", "cylinder18", false},
                        Case{test_scenes::kHeap5096, "brick04", "board03", "board03", true}}) {
    const Scene scene = ParseScene(c.json, "heap_crops.h");
    SCOPED_TRACE(scene.name);
    RobotCollisionModel model(kin_);
    model.SetObstacles(scene);
    const ManipulationTask task = TaskOf(scene, ActionType::kLift, c.target, c.from);
    const int S = scene.IndexOf(c.secured);
    ASSERT_GE(S, 0);
    const PlanStageResult r = PlanManipulation(kin_, model, scene, task, S, {}, {});
    ASSERT_TRUE(r.plan) << PlanFailureName(r.failure) << ": " << r.why;
    const MotionPlan& plan = *r.plan;
    const Hand H_S = plan.acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
    ExpectCollisionFree(model, scene, task, plan, S);
    bool grasping = false, joint_space = false;
    for (const Segment& seg : plan.segments) {
      grasping = grasping || seg.what == "MoveBody (securing grasp)";
      joint_space = joint_space || seg.what == "MoveBody (securing palm in) in joint space";
    }
    EXPECT_TRUE(grasping);
    EXPECT_EQ(joint_space, c.in_joint_space);
    // The securing palm ends its grasp at the pose the plan names.
    const Segment& grasp = plan.segments[plan.move_body - 1];
    EXPECT_EQ(grasp.what, "MoveBody (securing grasp)");
    EXPECT_LT(PositionError(kin_.PalmPose(H_S, grasp.q.back()), plan.X_WP_secure), 1e-3);
    ExpectSamePlan(plan, PlanManipulation(kin_, model, scene, task, S, {}, {}));
  }
}

}  // namespace
// Where every key pose's posture leads an arm into the torso, the table or a neighbour on the
// securing palm's way in or the acting approach (a heap crop that 410de32's planner could not
// plan), the lines are planned backward from a posture at the contact with the securing palm at
// its grasp: the plan exists, says so, runs the securing phase before the acting lines, every
// configuration is collision-free and it repeats exactly.
TEST_F(PlanStage, TheSecuredLinesArePlannedFromTheContactWhereTheKeyPosturesFail) {
  const Scene scene = ParseScene(test_scenes::kHeap5017, "heap_crops.h");
  // The robot stands where the table run puts it: behind this 1.06 m table.
  const Kinematics kin = RobotKinematics(StandBehind(scene, DefaultRobotBasePose()));
  RobotCollisionModel model(kin);
  model.SetObstacles(scene);
  const ManipulationTask task = TaskOf(scene, ActionType::kLift, "board17", "cube05");
  const int S = scene.IndexOf("board07");
  ASSERT_GE(S, 0);
  const PlanStageResult r = PlanManipulation(kin, model, scene, task, S, {}, {});
  ASSERT_TRUE(r.plan) << PlanFailureName(r.failure) << ": " << r.why;
  const MotionPlan& plan = *r.plan;
  EXPECT_TRUE(plan.planned_from_contact);
  ASSERT_GE(plan.move_body, 2);
  EXPECT_EQ(plan.segments[plan.move_body - 2].what, "MoveBody (securing palm in)");
  EXPECT_EQ(plan.segments[plan.move_body - 1].what, "MoveBody (securing grasp)");
  ASSERT_EQ(plan.segments.size(), static_cast<std::size_t>(plan.move_body + 2));
  EXPECT_EQ(plan.segments[plan.move_body].what, "ExecuteAction (approach)");
  const Hand H_S = plan.acting == Hand::kLeft ? Hand::kRight : Hand::kLeft;
  // Consecutive segments join, and each configuration is free under the motion's rules.
  for (std::size_t k = 1; k < plan.segments.size(); ++k) {
    EXPECT_LT((plan.segments[k].q.front() - plan.segments[k - 1].q.back()).norm(), 1e-9)
        << plan.segments[k].what;
  }
  ExpectCollisionFree(model, scene, task, plan, S);
  // The securing palm ends its grasp at the pose the plan names, and holds it after.
  EXPECT_LT(PositionError(kin.PalmPose(H_S, plan.segments[plan.move_body - 1].q.back()),
                          plan.X_WP_secure),
            1e-3);
  EXPECT_LT(PositionError(kin.PalmPose(H_S, plan.segments.back().q.back()), plan.X_WP_secure),
            1e-3);
  ExpectSamePlan(plan, PlanManipulation(kin, model, scene, task, S, {}, {}));
}

}  // namespace supportbench
