// The robot as described by its URDF: links, movable joints in a fixed order, limits and the
// named frames (palms, wrist sensors) the rest of supportbench talks about.
//
// This is the immutable description shared by the Bullet model (robot_model.h) and the
// kinematics (kinematics.h); neither holds any state of its own about the URDF.
#pragma once

#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// The two end-effectors.
enum class Hand { kLeft = 0, kRight = 1 };

// "left" or "right".
const char* HandName(Hand hand);

// One <collision> primitive of a link: a Box, a Cylinder (axis along the shape's z) or a
// Sphere of core/geometry.h, centred at X_LS, its pose in the link frame L (metres).
struct CollisionShape {
  Shape shape;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
};

// The collision primitives of one link, in the order the URDF lists them.
struct LinkCollision {
  std::string link;
  std::vector<CollisionShape> shapes;
};

// The robot model loaded from a URDF file.
struct RobotDescription {
  // Parsed URDF (never null once loaded).
  std::shared_ptr<const urdf::ModelInterface> urdf;
  // The file the description came from (or "<string>"), for messages.
  std::string source;
  // Movable (revolute/continuous/prismatic) joints in depth-first order from the root, with
  // children in alphabetical order: this is the order of every joint vector q.
  std::vector<std::string> joint_names;
  // Per joint of joint_names: position limits (rad or m), effort (N m or N), velocity (rad/s).
  Eigen::VectorXd lower, upper, effort, velocity;
  // Frame links: palm_left/palm_right, ft_left/ft_right.
  std::string palm_link[2] = {"palm_left", "palm_right"};
  std::string sensor_link[2] = {"ft_left", "ft_right"};
  // Links with at least one <collision>, in the depth-first link order of joint_names (never
  // empty once loaded).
  std::vector<LinkCollision> collisions;

  int num_joints() const { return static_cast<int>(joint_names.size()); }
  // Index of a joint in q, or -1 when the name is not a movable joint.
  int JointIndex(const std::string& name) const;
  const std::string& PalmLink(Hand hand) const { return palm_link[static_cast<int>(hand)]; }
  const std::string& SensorLink(Hand hand) const { return sensor_link[static_cast<int>(hand)]; }
  // q clamped into [lower, upper].
  Eigen::VectorXd Clamp(const Eigen::VectorXd& q) const;
  // q at the middle of every joint's range.
  Eigen::VectorXd MidRange() const;
  // The collision primitives of a link, or null when it has none.
  const std::vector<CollisionShape>* CollisionShapes(const std::string& link) const;
};

// Default pose of the robot's root link in the world: 0.6 m behind the table centre (0.1 m
// behind the edge of the 1 m table), on the table-top plane z = 0, facing +x. From there each
// hand reaches the table up to about x = +0.45 m (robot/README.md). Manipulate moves it back
// for a larger table, and to the table's other sides for a task out of reach from here
// (robot/base_placement.h StandBehind, Stands).
Eigen::Isometry3d DefaultRobotBasePose();

// Path of the bundled ARMAR-like URDF: $SUPPORTBENCH_ROBOT_DIR/armar.urdf, where the environment
// variable, when set, overrides the compiled-in SUPPORTBENCH_ROBOT_DIR.
std::string DefaultRobotUrdfPath();

// Loads and validates a URDF file. Throws std::invalid_argument (bad input: the command line
// exits 2) naming the file and the offending element: parse errors as urdfdom reports them,
// and supportbench's own checks (palm and sensor links present, limits on every revolute
// joint, lower <= upper, positive effort and velocity, non-negative masses, at least one
// <collision>, collision geometry a box, cylinder or sphere of positive size). urdfdom's
// console_bridge messages are captured for the message while the parse runs (a process-wide handler
// swap: do not parse concurrently with other console_bridge users).
RobotDescription LoadRobotDescription(const std::string& urdf_path);

// The same from URDF text; `source` names it in messages.
RobotDescription ParseRobotDescription(const std::string& urdf_xml, const std::string& source);

// Pose of a URDF joint's origin (parent link -> joint frame) as an Eigen isometry.
Eigen::Isometry3d ToIsometry(const urdf::Pose& pose);

}  // namespace supportbench
