// The wrist sensor: joint feedback weighs what hangs from the wrist, samples come at the
// configured rate with seeded noise and drift, and the calibration separates a caught object
// from an empty hand moving.
#include "robot/wrist_sensor.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <gtest/gtest.h>

#include <cmath>

#include "robot/median_filter.h"
#include "robot/trajectory.h"

namespace supportbench {
namespace {

constexpr double kDt = 1.0 / 240.0;
constexpr double kG = 9.81;

// Hip upright, left forearm forward and the palm facing down (sensor frame tilted).
Eigen::VectorXd Holding(const RobotDescription& d) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(d.num_joints());
  q(d.JointIndex("left_shoulder_pitch")) = -0.4;
  q(d.JointIndex("left_elbow")) = -1.2;
  q(d.JointIndex("left_wrist_pitch")) = 0.3;
  q(d.JointIndex("right_shoulder_pitch")) = -0.4;
  q(d.JointIndex("right_elbow")) = -1.2;
  return q;
}

// A box body of `mass_kg` welded to the left palm, 4 cm in front of it.
struct HeldBox {
  HeldBox(btMultiBodyDynamicsWorld* world, RobotModel& robot, double mass_kg)
      : world(world), shape(btVector3(0.04, 0.04, 0.04)) {
    const Eigen::Isometry3d X_WP = robot.PalmPose(Hand::kLeft);
    const Eigen::Vector3d p_W = X_WP * Eigen::Vector3d(0, 0, 0.04);
    btVector3 inertia;
    shape.calculateLocalInertia(mass_kg, inertia);
    body = std::make_unique<btRigidBody>(mass_kg, nullptr, &shape, inertia);
    body->setWorldTransform(
        btTransform(btQuaternion::getIdentity(), btVector3(p_W.x(), p_W.y(), p_W.z())));
    body->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(body.get(), 0, 0);  // touches nothing; held by the weld only
    // Weld: pivots in the hand link's inertial frame and in the box frame, at the box centre.
    const int link = robot.LinkIndex("left_hand");
    const btTransform X_WI = robot.multibody()->getLink(link).m_cachedWorldTransform;
    const btVector3 pivot_I = X_WI.inverse() * btVector3(p_W.x(), p_W.y(), p_W.z());
    const btMatrix3x3 frame_I = X_WI.getBasis().inverse();
    weld = std::make_unique<btMultiBodyFixedConstraint>(robot.multibody(), link, body.get(),
                                                        pivot_I, btVector3(0, 0, 0), frame_I,
                                                        btMatrix3x3::getIdentity());
    weld->setMaxAppliedImpulse(100.0);
    world->addMultiBodyConstraint(weld.get());
  }
  ~HeldBox() {
    world->removeMultiBodyConstraint(weld.get());
    world->removeRigidBody(body.get());
  }
  btMultiBodyDynamicsWorld* world;
  btBoxShape shape;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btMultiBodyFixedConstraint> weld;
};

// Mean force along gravity over `seconds` of simulation, noise-free.
double MeanDownForce(btMultiBodyDynamicsWorld* world, const RobotModel& robot, double seconds) {
  double sum = 0;
  const int steps = static_cast<int>(seconds / kDt);
  for (int i = 0; i < steps; ++i) {
    world->stepSimulation(kDt, 0);
    const Eigen::Vector3d f_W =
        robot.SensorPose(Hand::kLeft).linear() * robot.SensorForce_S(Hand::kLeft);
    sum += -f_W.z();
  }
  return sum / steps;
}

TEST(WristSensor, EmptyHandReadsItsOwnWeight) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  robot.ResetJointPositions(Holding(robot.description()));
  MeanDownForce(world->get(), robot, 0.5);
  const double down_N = MeanDownForce(world->get(), robot, 0.5);
  const double expected_N = robot.MassBelowSensor(Hand::kLeft) * kG;
  EXPECT_NEAR(down_N, expected_N, 0.01 * expected_N);
  // The force is in the sensor frame: tilted by the wrist, it is not along S's axes alone.
  const Eigen::Vector3d f_S = robot.SensorForce_S(Hand::kLeft);
  EXPECT_NEAR(f_S.norm(), expected_N, 0.02 * expected_N);
  const Eigen::Vector3d g_S =
      robot.SensorPose(Hand::kLeft).linear().transpose() * Eigen::Vector3d(0, 0, -1);
  EXPECT_GT(f_S.normalized().dot(g_S), 0.999);
}

// A 0.5 kg body welded to the hand, settled with the motors holding the pose: the sensor reads
// its weight within 5 % (above the empty-hand reading), through the sampled sensor too.
TEST(WristSensor, ReadsAHeldObjectsWeight) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  robot.ResetJointPositions(Holding(robot.description()));
  MeanDownForce(world->get(), robot, 0.5);
  const double empty_N = MeanDownForce(world->get(), robot, 0.5);

  HeldBox box(world->get(), robot, 0.5);
  MeanDownForce(world->get(), robot, 1.0);  // settle
  const double held_N = MeanDownForce(world->get(), robot, 1.0);
  const double weight_N = 0.5 * kG;
  EXPECT_NEAR(held_N - empty_N, weight_N, 0.05 * weight_N);
  EXPECT_NEAR(held_N, (robot.MassBelowSensor(Hand::kLeft) + 0.5) * kG, 0.05 * weight_N);
  EXPECT_LT((robot.JointPositions() - robot.JointTargets()).cwiseAbs().maxCoeff(), 5e-3);

  // Sampled at 33 Hz with noise: the mean of the samples agrees as well.
  WristSensor sensor(robot, Hand::kLeft);
  double t = 0, sum = 0;
  while (t < 2.0) {
    world->get()->stepSimulation(kDt, 0);
    t += kDt;
    if (const auto s = sensor.Update(t)) sum += s->force_down_N;
  }
  ASSERT_NEAR(static_cast<double>(sensor.samples().size()), 66, 1);
  EXPECT_NEAR(sum / sensor.samples().size(), held_N, 0.05 * weight_N);
  std::printf("held 0.5 kg: empty %.4f N, held %.4f N, difference %.4f N (weight %.4f N)\n",
              empty_N, held_N, held_N - empty_N, weight_N);
}

// Mean torque about the sensor origin in the world frame over `seconds`, noise-free.
Eigen::Vector3d MeanTorque_W(btMultiBodyDynamicsWorld* world, const RobotModel& robot,
                             double seconds) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const int steps = static_cast<int>(seconds / kDt);
  for (int i = 0; i < steps; ++i) {
    world->stepSimulation(kDt, 0);
    sum += robot.SensorPose(Hand::kLeft).linear() * robot.SensorTorque_S(Hand::kLeft);
  }
  return sum / steps;
}

// The torque channel: a 0.5 kg body welded 4 cm in front of the palm adds the moment of its
// weight about the sensor origin, (p_body - p_sensor) x m g (within 5 % of m g times the
// lever); sampled, it carries its own seeded noise, so the force samples are the same
// whatever the torque noise.
TEST(WristSensor, TorqueChannelReadsAHeldObjectsMoment) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  robot.ResetJointPositions(Holding(robot.description()));
  MeanTorque_W(world->get(), robot, 0.5);
  const Eigen::Vector3d empty_Nm = MeanTorque_W(world->get(), robot, 0.5);
  HeldBox box(world->get(), robot, 0.5);
  MeanTorque_W(world->get(), robot, 1.0);  // settle
  const Eigen::Vector3d held_Nm = MeanTorque_W(world->get(), robot, 1.0);
  const btVector3 p_box = box.body->getWorldTransform().getOrigin();
  const Eigen::Vector3d lever_W = Eigen::Vector3d(p_box.x(), p_box.y(), p_box.z()) -
                                  robot.SensorPose(Hand::kLeft).translation();
  const Eigen::Vector3d expected_Nm = lever_W.cross(Eigen::Vector3d(0, 0, -0.5 * kG));
  ASSERT_GT(expected_Nm.norm(), 0.3);
  EXPECT_LT((held_Nm - empty_Nm - expected_Nm).norm(), 0.05 * expected_Nm.norm());

  WristSensorConfig quiet;
  quiet.noise_sigma_Nm = 0;
  WristSensor a(robot, Hand::kLeft), b(robot, Hand::kLeft, quiet);
  double t = 0;
  for (int i = 0; i < 240; ++i) {
    world->get()->stepSimulation(kDt, 0);
    t += kDt;
    a.Update(t);
    b.Update(t);
  }
  ASSERT_EQ(a.samples().size(), b.samples().size());
  double force_diff = 0, torque_diff = 0;
  for (size_t k = 0; k < a.samples().size(); ++k) {
    force_diff += (a.samples()[k].force_S_N - b.samples()[k].force_S_N).norm();
    torque_diff += (a.samples()[k].torque_S_Nm - b.samples()[k].torque_S_Nm).norm();
  }
  EXPECT_EQ(force_diff, 0.0);
  EXPECT_GT(torque_diff, 0.0);
}

// Same seed, same samples; different seed, different noise.
TEST(WristSensor, SeededNoiseAndDrift) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  robot.ResetJointPositions(Holding(robot.description()));
  WristSensorConfig config;
  config.drift_N_per_s = 0.1;
  WristSensor a(robot, Hand::kLeft, config), b(robot, Hand::kLeft, config);
  config.seed = 2;
  WristSensor c(robot, Hand::kLeft, config);
  double t = 0;
  for (int i = 0; i < 2400; ++i) {
    world->get()->stepSimulation(kDt, 0);
    t += kDt;
    a.Update(t);
    b.Update(t);
    c.Update(t);
  }
  ASSERT_EQ(a.samples().size(), b.samples().size());
  ASSERT_EQ(a.samples().size(), 330u);
  double same = 0, diff = 0;
  for (size_t k = 0; k < a.samples().size(); ++k) {
    same += (a.samples()[k].force_S_N - b.samples()[k].force_S_N).norm();
    diff += (a.samples()[k].force_S_N - c.samples()[k].force_S_N).norm();
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(diff, 0.0);
  // After 10 s the drift has moved the reading by 1 N (0.1 N/s), noise aside.
  const WristSample& last = a.samples().back();
  EXPECT_NEAR((last.force_S_N - last.true_force_S_N).norm(), 1.0, 0.2);
}

// Runs the sensor and the filter over `seconds`, calling `control(t)` before every step.
template <typename Control>
MedianDerivativeFilter RunFiltered(btMultiBodyDynamicsWorld* world, const RobotModel& robot,
                                   double seconds, Control control, WristSensor* sensor_out,
                                   double* t_event = nullptr) {
  WristSensor sensor(robot, Hand::kLeft);
  MedianDerivativeFilter filter;
  double t = 0;
  while (t < seconds) {
    control(t);
    world->stepSimulation(kDt, 0);
    t += kDt;
    if (const auto s = sensor.Update(t)) {
      filter.Push(s->value);
      if (t_event && filter.detected() && *t_event < 0) *t_event = t;
    }
  }
  if (sensor_out) *sensor_out = sensor;
  return filter;
}

// Calibration, empty hand: after 3.5 s at rest (a full long window) the left hand moves through
// a 0.4 rad shoulder and elbow swing (the palm rises and travels ~0.2 m) at half the joint
// velocity limits, as MoveBody would. The filtered force stays below F_max_units.
TEST(WristSensor, EmptyHandMovingStaysBelowThreshold) {
  auto world = MakeMultiBodyWorld();
  RobotModel robot(world->get());
  const RobotDescription& d = robot.description();
  const Eigen::VectorXd q0 = Holding(d);
  Eigen::VectorXd q1 = q0;
  q1(d.JointIndex("left_shoulder_pitch")) -= 0.4;
  q1(d.JointIndex("left_elbow")) += 0.4;
  q1(d.JointIndex("left_wrist_yaw")) += 0.4;
  robot.ResetJointPositions(q0);
  const double duration = MinJerkTrajectory::Duration(q0, q1, d.velocity, 0.5, 1.0);
  const MinJerkTrajectory there(q0, q1, 3.5, duration);
  const MinJerkTrajectory back(q1, q0, 3.5 + duration + 0.5, duration);
  const auto control = [&](double t) {
    const MinJerkTrajectory& traj = t < there.end_time_s() + 0.25 ? there : back;
    robot.SetJointTargets(traj.Position(t + kDt), traj.Velocity(t + kDt));
  };
  const MedianDerivativeFilter filter =
      RunFiltered(world->get(), robot, back.end_time_s() + 1.0, control, nullptr);
  EXPECT_FALSE(filter.detected());
  EXPECT_LT(filter.peak(), filter.config().F_max_units);
  std::printf("empty hand moving (%.2f s each way): peak f_hat %.4f (F_max_units %.2f)\n", duration,
              filter.peak(), filter.config().F_max_units);
}

// Calibration, caught object: a box dropped from 2 cm onto the upturned left palm is detected,
// for the lightest and the heaviest object of the benchmark's range.
TEST(WristSensor, CaughtObjectClearsThreshold) {
  for (double mass_kg : {0.05, 2.0}) {
    auto world = MakeMultiBodyWorld();
    RobotModel robot(world->get());
    const RobotDescription& d = robot.description();
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  // palm up: z_P = z_W
    X_WP.translation() = Eigen::Vector3d(-0.2, 0.2, 0.15);
    const IkResult ik = robot.kinematics().SolveBimanual(X_WP, std::nullopt, Holding(d));
    ASSERT_TRUE(ik.success) << ik.message;
    robot.ResetJointPositions(ik.q);

    // The box: 6 cm cube, released at t = 3.5 s 2 cm above the palm.
    btBoxShape shape(btVector3(0.03, 0.03, 0.03));
    shape.setMargin(0.001);
    btVector3 inertia;
    shape.calculateLocalInertia(mass_kg, inertia);
    btRigidBody box(mass_kg, nullptr, &shape, inertia);
    box.setFriction(0.8);
    box.setActivationState(DISABLE_DEACTIVATION);
    const Eigen::Vector3d p = X_WP.translation() + Eigen::Vector3d(0, 0, 0.03 + 0.02);
    box.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(p.x(), p.y(), p.z())));
    const auto control = [&](double t) {
      if (t < 3.5) {  // held still above the palm until released
        box.setWorldTransform(
            btTransform(btQuaternion::getIdentity(), btVector3(p.x(), p.y(), p.z())));
        box.setLinearVelocity(btVector3(0, 0, 0));
        box.setAngularVelocity(btVector3(0, 0, 0));
        box.setGravity(btVector3(0, 0, 0));
      } else {
        box.setGravity(btVector3(0, 0, -kG));
      }
    };
    world->get()->addRigidBody(&box);
    double t_detect = -1;
    WristSensor sensor(robot, Hand::kLeft);
    const MedianDerivativeFilter filter =
        RunFiltered(world->get(), robot, 5.0, control, &sensor, &t_detect);
    world->get()->removeRigidBody(&box);
    EXPECT_TRUE(filter.detected()) << mass_kg << " kg: peak " << filter.peak();
    EXPECT_GT(t_detect, 3.5);
    // The box rests on the palm at the end.
    EXPECT_NEAR(box.getWorldTransform().getOrigin().z(), X_WP.translation().z() + 0.03, 0.01);
    const double rise_N = sensor.samples().back().force_down_N - sensor.samples()[50].force_down_N;
    EXPECT_NEAR(rise_N, mass_kg * kG, 0.05 * mass_kg * kG + 0.15);
    std::printf("caught %.2f kg: peak f_hat %.3f, detected %.3f s after release, rise %.3f N\n",
                mass_kg, filter.peak(), t_detect - 3.5, rise_N);
  }
}

TEST(WristSensor, ConfigIsValidated) {
  WristSensorConfig config;
  config.rate_Hz = 0;
  try {
    config.Validate();
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rate_Hz must be > 0, got 0"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace supportbench
