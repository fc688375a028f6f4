// The Bullet multibody of armar.urdf: added to a caller's world, agreeing with the KDL model,
// holding poses with its motors, and tracking trajectories.
#include "robot/robot_model.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include "robot/trajectory.h"
#include "tests/robot/robot_postures.h"

namespace supportbench {
namespace {

using testing::RandomQ;
using testing::Ready;

constexpr double kDt = 1.0 / 240.0;

TEST(RobotModel, AddsItselfToTheWorldAndRemovesItself) {
  auto world = MakeMultiBodyWorld();
  {
    RobotModel robot(world->get());
    EXPECT_EQ(world->get()->getNumMultibodies(), 1);
    EXPECT_EQ(robot.num_joints(), 16);
    EXPECT_TRUE(robot.multibody()->hasFixedBase());
    // One collider per link below the base and the pedestal's; the 15 links with <collision>
    // touch things, the 8 placeholders never do.
    EXPECT_EQ(world->get()->getNumCollisionObjects(), 23);
    int touching = 0;
    for (int i = 0; i < world->get()->getNumCollisionObjects(); ++i) {
      touching += world->get()
                      ->getCollisionObjectArray()[i]
                      ->getBroadphaseHandle()
                      ->m_collisionFilterMask != 0;
    }
    EXPECT_EQ(touching, 15);
    ASSERT_NE(robot.HandCollider(Hand::kLeft), nullptr);
    EXPECT_EQ(robot.HandCollider(Hand::kLeft), robot.Collider("left_hand"));
    EXPECT_NE(robot.Collider("torso_link"), nullptr);
    EXPECT_EQ(robot.Collider("left_shoulder_link2"), nullptr);  // the placeholder is not reported
    EXPECT_NEAR(robot.MassBelowSensor(Hand::kLeft), 0.61, 1e-9);
  }
  EXPECT_EQ(world->get()->getNumMultibodies(), 0);
  EXPECT_EQ(world->get()->getNumCollisionObjects(), 0);
  EXPECT_EQ(world->get()->getNumMultiBodyConstraints(), 0);
}

// Bullet's forward kinematics and KDL's agree on every link at random configurations.
TEST(RobotModel, BulletLinkPosesMatchKdl) {
  auto world = MakeMultiBodyWorld();
  RobotConfig config;
  config.X_WB =
      Eigen::Translation3d(-0.65, 0.1, 0.02) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  RobotModel robot(world->get(), config);
  const RobotDescription& d = robot.description();
  std::mt19937_64 rng(11);
  double worst_m = 0, worst_rad = 0;
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = RandomQ(d, rng);
    robot.ResetJointPositions(q);
    EXPECT_LT((robot.JointPositions() - q).norm(), 1e-12);
    std::vector<urdf::LinkSharedPtr> links;
    d.urdf->getLinks(links);
    for (const auto& link : links) {
      const Eigen::Isometry3d X_bullet = robot.LinkPose(link->name);
      const Eigen::Isometry3d X_kdl = robot.kinematics().LinkPose(link->name, q);
      worst_m = std::max(worst_m, (X_bullet.translation() - X_kdl.translation()).norm());
      worst_rad = std::max(
          worst_rad, Eigen::AngleAxisd(X_bullet.linear().transpose() * X_kdl.linear()).angle());
    }
  }
  EXPECT_LT(worst_m, 1e-6);
  EXPECT_LT(worst_rad, 1e-6);
  std::printf("Bullet vs KDL over 20 configurations: %.3g m, %.3g rad\n", worst_m, worst_rad);
}

// The collider sits where the URDF puts the hand box.
TEST(RobotModel, HandColliderFollowsTheHand) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  robot.ResetJointPositions(Ready(robot.description()));
  const btTransform T = robot.HandCollider(Hand::kRight)->getWorldTransform();
  const Eigen::Isometry3d X_WH = robot.LinkPose("right_hand");
  const Eigen::Vector3d box_centre_W = X_WH * Eigen::Vector3d(0, 0, -0.07);
  // The compound's only child is the box at the hand's centre of mass, (0, 0, -0.07).
  EXPECT_NEAR(
      (Eigen::Vector3d(T.getOrigin().x(), T.getOrigin().y(), T.getOrigin().z()) - box_centre_W)
          .norm(),
      0, 1e-9);
}

// Pairs of collision objects with a contact point closer than 1 mm after a collision pass.
std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>> TouchingPairs(
    btMultiBodyDynamicsWorld* world) {
  world->performDiscreteCollisionDetection();
  std::vector<std::pair<const btCollisionObject*, const btCollisionObject*>> out;
  btDispatcher* dispatcher = world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      if (manifold->getContactPoint(c).getDistance() < 1e-3) {
        out.push_back({manifold->getBody0(), manifold->getBody1()});
        break;
      }
    }
  }
  return out;
}

// Arm links collide in Bullet: with a box through the forearm and with the other arm when the
// forearms cross (collision_model_test's crossing pose); at q = 0 no robot pair touches,
// although the shapes of adjacent links overlap at their joints.
TEST(RobotModel, ArmLinksCollideWithObjectsAndTheOtherArm) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  const RobotDescription& d = robot.description();
  EXPECT_TRUE(robot.multibody()->hasSelfCollision());
  EXPECT_TRUE(TouchingPairs(world->get()).empty());

  // A static 2 cm cube centred on the left forearm's axis.
  btBoxShape cube_shape(btVector3(0.01, 0.01, 0.01));
  btRigidBody cube(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &cube_shape));
  const Eigen::Vector3d p_W = robot.LinkPose("left_forearm") * Eigen::Vector3d(0, 0, -0.06);
  cube.setWorldTransform(
      btTransform(btQuaternion::getIdentity(), btVector3(p_W.x(), p_W.y(), p_W.z())));
  world->get()->addRigidBody(&cube);
  const auto touching = TouchingPairs(world->get());
  world->get()->removeRigidBody(&cube);
  ASSERT_EQ(touching.size(), 1u);
  const btCollisionObject* forearm = robot.Collider("left_forearm");
  EXPECT_TRUE((touching[0].first == &cube && touching[0].second == forearm) ||
              (touching[0].second == &cube && touching[0].first == forearm));

  // Forearms crossing in front of the torso.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(d.num_joints());
  for (const std::string s : {"left", "right"}) {
    q(d.JointIndex(s + "_shoulder_pitch")) = -M_PI / 2;
    q(d.JointIndex(s + "_elbow")) = -M_PI / 2;
    const double sign = s == "left" ? 1.0 : -1.0;
    q(d.JointIndex(s + "_shoulder_yaw")) = M_PI / 2;
    const double y_plus = robot.kinematics().LinkPose(s + "_wrist_link2", q).translation().y();
    if (sign * y_plus > sign * 0.0) q(d.JointIndex(s + "_shoulder_yaw")) = -M_PI / 2;
  }
  robot.ResetJointPositions(q);
  std::map<const btCollisionObject*, std::string> names;
  for (const LinkCollision& c : d.collisions) names[robot.Collider(c.link)] = c.link;
  int arm_pairs = 0;
  for (const auto& [a, b] : TouchingPairs(world->get())) {
    ASSERT_TRUE(names.count(a) && names.count(b));
    const bool left_a = names[a].find("left") != std::string::npos;
    const bool left_b = names[b].find("left") != std::string::npos;
    EXPECT_NE(left_a, left_b) << names[a] << " vs " << names[b];
    arm_pairs += left_a != left_b;
  }
  EXPECT_GT(arm_pairs, 0);
}

// Under gravity the motors hold a pose, and they track a minimum-jerk move.
TEST(RobotModel, MotorsHoldAndTrack) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  const RobotDescription& d = robot.description();
  const Eigen::VectorXd q0 = Ready(d);
  robot.ResetJointPositions(q0);
  for (int i = 0; i < 480; ++i) world->get()->stepSimulation(kDt, 0);
  const double hold_err = (robot.JointPositions() - q0).cwiseAbs().maxCoeff();
  EXPECT_LT(hold_err, 2e-3) << "joint error after 2 s of holding";

  Eigen::VectorXd q1 = q0;
  q1(d.JointIndex("hip_yaw")) = 0.3;
  q1(d.JointIndex("left_shoulder_pitch")) = -1.2;
  q1(d.JointIndex("right_elbow")) = -0.5;
  const double duration = MinJerkTrajectory::Duration(q0, q1, d.velocity, 0.5, 0.5);
  const MinJerkTrajectory traj(q0, q1, 0.0, duration);
  double t = 0, track_err = 0;
  while (t < duration + 0.5) {
    robot.SetJointTargets(traj.Position(t + kDt), traj.Velocity(t + kDt));
    world->get()->stepSimulation(kDt, 0);
    t += kDt;
    track_err =
        std::max(track_err, (robot.JointPositions() - traj.Position(t)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(track_err, 0.01);
  EXPECT_LT((robot.JointPositions() - q1).cwiseAbs().maxCoeff(), 2e-3);
  std::printf("motors: hold error %.2g rad, tracking error %.2g rad over %.2f s\n", hold_err,
              track_err, duration);
}

// A URDF whose sensor frame weighs nothing fails after the multibody joined the world; the
// world is left as it was.
TEST(RobotModel, FailedConstructionLeavesTheWorldUntouched) {
  const std::string path = std::string(SUPPORTBENCH_BINARY_DIR) + "/robot_leaf_sensor.urdf";
  {
    std::ofstream out(path);
    out << R"(<robot name="leaf">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="ft_left"/><link name="ft_right"/><link name="palm_left"/><link name="palm_right"/>
  <joint name="a" type="fixed"><parent link="arm"/><child link="ft_left"/></joint>
  <joint name="b" type="fixed"><parent link="arm"/><child link="ft_right"/></joint>
  <joint name="c" type="fixed"><parent link="arm"/><child link="palm_left"/></joint>
  <joint name="d" type="fixed"><parent link="arm"/><child link="palm_right"/></joint>
</robot>)";
  }
  auto world = MakeMultiBodyWorld();
  RobotConfig config;
  config.urdf_path = path;
  try {
    RobotModel robot(world->get(), config);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sensor link 'ft_left' has no child link"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(world->get()->getNumMultibodies(), 0);
  EXPECT_EQ(world->get()->getNumCollisionObjects(), 0);
  EXPECT_EQ(world->get()->getNumMultiBodyConstraints(), 0);
}

TEST(RobotModel, RejectsBadInput) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16);
  q(robot.description().JointIndex("left_elbow")) = 0.5;
  try {
    robot.ResetJointPositions(q);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'left_elbow' = 0.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(robot.ResetJointPositions(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(robot.LinkPose("nope"), std::invalid_argument);
  RobotConfig bad;
  bad.step_dt_s = 0;
  EXPECT_THROW(RobotModel(world->get(), bad), std::invalid_argument);
  EXPECT_THROW(RobotModel(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace supportbench
