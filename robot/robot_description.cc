#include "robot/robot_description.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "scenes/scene_io.h"

#ifndef SUPPORTBENCH_ROBOT_DIR
#define SUPPORTBENCH_ROBOT_DIR "."
#endif

namespace supportbench {
namespace {

// Collects urdfdom's console_bridge messages while a parse runs, so they end up in the exception
// rather than on stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages_ += (messages_.empty() ? "" : "; ") + text;
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

// A robot file that cannot be used is bad input (the command line exits 2 on it).
[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::invalid_argument("robot: URDF '" + source + "': " + what);
}

bool IsMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

}  // namespace

const char* HandName(Hand hand) { return hand == Hand::kLeft ? "left" : "right"; }

int RobotDescription::JointIndex(const std::string& name) const {
  const auto it = std::find(joint_names.begin(), joint_names.end(), name);
  return it == joint_names.end() ? -1 : static_cast<int>(it - joint_names.begin());
}

Eigen::VectorXd RobotDescription::Clamp(const Eigen::VectorXd& q) const {
  return q.cwiseMax(lower).cwiseMin(upper);
}

Eigen::VectorXd RobotDescription::MidRange() const { return 0.5 * (lower + upper); }

const std::vector<CollisionShape>* RobotDescription::CollisionShapes(
    const std::string& link) const {
  for (const LinkCollision& c : collisions) {
    if (c.link == link) return &c.shapes;
  }
  return nullptr;
}

Eigen::Isometry3d DefaultRobotBasePose() {
  return Eigen::Isometry3d(Eigen::Translation3d(-0.6, 0, 0));
}

std::string DefaultRobotUrdfPath() {
  const char* env = std::getenv("SUPPORTBENCH_ROBOT_DIR");
  const std::string dir = (env && *env) ? env : SUPPORTBENCH_ROBOT_DIR;
  return dir + "/armar.urdf";
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

RobotDescription LoadRobotDescription(const std::string& urdf_path) {
  // The project's one file rule (scenes/file_io): a regular file, at most 256 MiB, no NUL.
  std::string text;
  try {
    text = ReadTextFile(urdf_path);
  } catch (const std::exception& e) {
    Fail(urdf_path, e.what());
  }
  return ParseRobotDescription(text, urdf_path);
}

namespace {

// The URDF model, parsed with urdfdom whose messages are captured for the error.
urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& urdf_xml, const std::string& source) {
  CapturingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    console_bridge::useOutputHandler(previous);
    Fail(source, std::string("parse error: ") + e.what());
  }
  console_bridge::useOutputHandler(previous);
  if (!model) {
    Fail(source, "parse error: " +
                     (handler.messages().empty() ? std::string("unknown") : handler.messages()));
  }
  if (!model->getRoot()) Fail(source, "no root link");
  return model;
}

// A movable joint's limits (a continuous joint's position range is [-pi, pi]).
struct JointLimits {
  double lower = -M_PI, upper = M_PI, effort = 0, velocity = 0;
};

// The limits of a movable joint, checked: a unit axis, a <limit> with lower <= upper and
// positive effort and velocity.
JointLimits CheckedLimits(const urdf::Joint& joint, const std::string& source) {
  const double axis_norm = std::sqrt(joint.axis.x * joint.axis.x + joint.axis.y * joint.axis.y +
                                     joint.axis.z * joint.axis.z);
  if (std::abs(axis_norm - 1.0) > 1e-6) {
    Fail(source,
         "joint '" + joint.name + "': <axis> has length " + std::to_string(axis_norm) + ", want 1");
  }
  JointLimits l;
  if (joint.limits) {
    l.effort = joint.limits->effort;
    l.velocity = joint.limits->velocity;
    if (joint.type != urdf::Joint::CONTINUOUS) {
      l.lower = joint.limits->lower;
      l.upper = joint.limits->upper;
    }
  }
  if (!joint.limits) Fail(source, "joint '" + joint.name + "': missing <limit>");
  if (!(l.lower <= l.upper)) {
    Fail(source, "joint '" + joint.name + "': <limit lower=\"" + std::to_string(l.lower) +
                     "\" upper=\"" + std::to_string(l.upper) + "\"> has lower > upper");
  }
  if (!(l.effort > 0) || !(l.velocity > 0)) {
    Fail(source, "joint '" + joint.name + "': <limit effort=\"" + std::to_string(l.effort) +
                     "\" velocity=\"" + std::to_string(l.velocity) + "\"> must both be > 0");
  }
  return l;
}

// A size attribute of a collision primitive, checked positive and finite.
double PositiveSize(double value, const std::string& what, const urdf::Link& link,
                    const std::string& source) {
  if (!(value > 0) || !std::isfinite(value)) {
    Fail(source, "link '" + link.name + "': <collision> " + what + " = " + std::to_string(value) +
                     " must be > 0");
  }
  return value;
}

// A link's <collision> primitives as value types, checked: box, cylinder or sphere of positive
// size (meshes and other geometry are refused, naming the link).
LinkCollision LinkCollisionShapes(const urdf::Link& link, const std::string& source) {
  LinkCollision out;
  out.link = link.name;
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) {
      Fail(source, "link '" + link.name + "': <collision> without <geometry>");
    }
    CollisionShape c;
    c.X_LS = ToIsometry(collision->origin);
    const urdf::Geometry& g = *collision->geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& dim = static_cast<const urdf::Box&>(g).dim;
        c.shape = Box{Eigen::Vector3d(PositiveSize(dim.x, "box size x", link, source),
                                      PositiveSize(dim.y, "box size y", link, source),
                                      PositiveSize(dim.z, "box size z", link, source))};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(g);
        c.shape = Cylinder{PositiveSize(cyl.radius, "cylinder radius", link, source),
                           PositiveSize(cyl.length, "cylinder length", link, source)};
        break;
      }
      case urdf::Geometry::SPHERE:
        c.shape = Sphere{PositiveSize(static_cast<const urdf::Sphere&>(g).radius, "sphere radius",
                                      link, source)};
        break;
      default:
        Fail(source, "link '" + link.name +
                         "': <collision> geometry must be a box, cylinder or sphere (got " +
                         (g.type == urdf::Geometry::MESH ? "a mesh" : "another type") + ")");
    }
    out.shapes.push_back(c);
  }
  return out;
}

}  // namespace

RobotDescription ParseRobotDescription(const std::string& urdf_xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = ParseUrdf(urdf_xml, source);
  RobotDescription d;
  d.urdf = model;
  d.source = source;

  // Named frames must exist.
  for (int h = 0; h < 2; ++h) {
    for (const std::string& name : {d.palm_link[h], d.sensor_link[h]}) {
      if (!model->getLink(name)) Fail(source, "missing link '" + name + "'");
    }
  }

  // Depth-first walk, children by joint name, collecting movable joints and checking limits.
  std::vector<double> lower, upper, effort, velocity;
  std::function<void(const urdf::Link&)> walk = [&](const urdf::Link& link) {
    if (link.inertial && link.inertial->mass < 0) {
      Fail(source, "link '" + link.name + "': <mass value=\"" +
                       std::to_string(link.inertial->mass) + "\"> is negative");
    }
    if (!link.collision_array.empty()) d.collisions.push_back(LinkCollisionShapes(link, source));
    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    std::sort(joints.begin(), joints.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& joint : joints) {
      if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR) {
        Fail(source, "joint '" + joint->name + "': floating and planar joints are not supported");
      }
      if (IsMovable(*joint)) {
        const JointLimits l = CheckedLimits(*joint, source);
        d.joint_names.push_back(joint->name);
        lower.push_back(l.lower);
        upper.push_back(l.upper);
        effort.push_back(l.effort);
        velocity.push_back(l.velocity);
      }
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      if (!child) Fail(source, "joint '" + joint->name + "': child link missing");
      walk(*child);
    }
  };
  walk(*model->getRoot());
  if (d.collisions.empty()) {
    Fail(source,
         "no link has a <collision> shape: whole-body collision checking needs box, cylinder or "
         "sphere <collision> elements on the robot's links");
  }

  const auto to_vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  d.lower = to_vec(lower);
  d.upper = to_vec(upper);
  d.effort = to_vec(effort);
  d.velocity = to_vec(velocity);
  return d;
}

}  // namespace supportbench
