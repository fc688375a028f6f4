// The robot in Bullet: a fixed-base btMultiBody built from the URDF, with position-tracking
// joint motors, joint-limit constraints, colliders for every link with <collision> (arms, hands,
// hip, torso, pedestal; self-collision between the pairs RobotCollisionModel checks) and joint
// feedback at the wrist force-torque sensors.
//
// The model is ADDED to a btMultiBodyDynamicsWorld that the caller owns (the scene world of
// sim/), and removes itself from it when destroyed; MakeMultiBodyWorld() gives a world of its
// own for tests. Joint vectors q follow RobotDescription::joint_names.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "robot/kinematics.h"
#include "robot/robot_description.h"

class btMultiBody;
class btMultiBodyJointMotor;
class btMultiBodyLinkCollider;
class btMultiBodyConstraint;
struct btMultiBodyJointFeedback;
class btCollisionShape;

namespace supportbench {

// How the robot is built and controlled.
struct RobotConfig {
  // URDF to load; empty means DefaultRobotUrdfPath().
  std::string urdf_path;
  // Pose of the root link in the world (default DefaultRobotBasePose(): x = -0.6 on the
  // table-top plane, facing +x).
  Eigen::Isometry3d X_WB = DefaultRobotBasePose();
  // The fixed physics step the world is stepped with (s; must equal the world's step, e.g.
  // WorldOptions::time_step_s); motor impulses are limited to effort * step.
  double step_dt_s = 1.0 / 240.0;
  // btMultiBodyJointMotor gains: the motor drives the joint velocity towards
  // kp * (q_target - q) / step + qd_target (kd weighs the velocity error).
  double position_gain = 0.2;
  double velocity_gain = 1.0;
  // Collision margin (m) and friction of the link colliders.
  double collision_margin_m = 0.001;
  double friction = 0.8;
  // Broadphase group and mask of the robot's colliders.
  int collision_group = 64;
  int collision_mask = -1;
  // Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

class RobotModel {
 public:
  // Loads the URDF, builds the multibody at q = 0 (clamped into the limits) and adds it, its
  // colliders, motors and limits to `world` (not owned; must outlive the model).
  RobotModel(btMultiBodyDynamicsWorld* world, const RobotConfig& config = {});
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const RobotConfig& config() const { return config_; }
  const RobotDescription& description() const { return kinematics_.description(); }
  // KDL kinematics of the same URDF at the same X_WB.
  const Kinematics& kinematics() const { return kinematics_; }
  btMultiBody* multibody() const { return multibody_; }
  int num_joints() const { return description().num_joints(); }

  // Teleports the joints to q (zero velocity) and sets the motor targets to hold it there.
  // Throws std::invalid_argument when q has the wrong size or leaves the joint limits.
  void ResetJointPositions(const Eigen::VectorXd& q);
  // Motor targets: positions q_target and, optionally, velocities qd_target (default zero).
  void SetJointTargets(const Eigen::VectorXd& q_target,
                       const Eigen::VectorXd& qd_target = Eigen::VectorXd());
  Eigen::VectorXd JointPositions() const;
  Eigen::VectorXd JointVelocities() const;
  Eigen::VectorXd JointTargets() const { return q_target_; }

  // Current world pose of a URDF link frame, from Bullet's own forward kinematics.
  Eigen::Isometry3d LinkPose(const std::string& link) const;
  Eigen::Isometry3d PalmPose(Hand hand) const { return LinkPose(description().PalmLink(hand)); }
  Eigen::Isometry3d SensorPose(Hand hand) const { return LinkPose(description().SensorLink(hand)); }
  // btMultiBody link index of a URDF link (-1 is the base). Throws for unknown names.
  int LinkIndex(const std::string& link) const;
  // The collider of a link, or null when the link has no <collision>.
  btMultiBodyLinkCollider* Collider(const std::string& link) const;
  btMultiBodyLinkCollider* HandCollider(Hand hand) const;
  // Mass hanging from a wrist sensor (the hand and its palm), kg.
  double MassBelowSensor(Hand hand) const;

  // Force (N) and torque (N m, about the sensor origin) that everything below the wrist sensor
  // exerts on it, in the sensor frame S, from the joint feedback of the last physics step.
  // A still, empty hand reads its own weight: F_S = -m g expressed in S.
  Eigen::Vector3d SensorForce_S(Hand hand) const;
  Eigen::Vector3d SensorTorque_S(Hand hand) const;

 private:
  struct Link;
  // Adds colliders, motors, limits and feedback; removes everything again (also on failure).
  void AttachToWorld();
  // The parts of AttachToWorld, in its order.
  void MarkSelfCheckedPairs();
  void AddLinkColliders();
  void AddMotorsAndLimits();
  void AttachSensorFeedback();
  void DetachFromWorld();
  void UpdateKinematics() const;

  RobotConfig config_;
  Kinematics kinematics_;
  btMultiBodyDynamicsWorld* world_;
  btMultiBody* multibody_ = nullptr;
  std::vector<Link> links_;      // URDF links in multibody order; links_[0] is the base
  std::vector<int> joint_link_;  // multibody link index of each joint of q
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btMultiBodyJointFeedback> feedback_[2];
  // Robot link pairs that collide, (multibody link + 1) x (multibody link + 1), row-major.
  std::vector<char> self_checked_;
  int sensor_child_[2] = {-1, -1};  // multibody link carrying the feedback, per hand
  Eigen::VectorXd q_target_;
};

// A btMultiBodyDynamicsWorld with its broadphase, dispatcher and solver, for tests and tools
// that have no scene world. Destroy models added to it first.
struct MultiBodyWorld {
  MultiBodyWorld(const Eigen::Vector3d& gravity_W, int solver_iterations);
  ~MultiBodyWorld();
  btMultiBodyDynamicsWorld* get() const { return world.get(); }

  std::unique_ptr<btCollisionConfiguration> collision_configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
};

std::unique_ptr<MultiBodyWorld> MakeMultiBodyWorld(
    const Eigen::Vector3d& gravity_W = Eigen::Vector3d(0, 0, -9.81), int solver_iterations = 50);

}  // namespace supportbench
