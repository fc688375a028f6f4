#include "robot/robot_model.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointFeedback.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <functional>
#include <stdexcept>

#include "core/check.h"
#include "robot/collision_model.h"
#include "sim/bullet_convert.h"
#include "sim/bullet_shapes.h"

namespace supportbench {
namespace {

// Smallest mass and inertia given to links without <inertial> (pure frames), so that the
// articulated-body algorithm never sees a massless link.
constexpr double kFrameMass = 1e-3;
constexpr double kFrameInertia = 1e-7;

// A link collider that, against the robot's own links, collides only with the pairs the
// whole-body checker checks (RobotCollisionModel::SelfPairChecked: not adjacent, not welded,
// not always touching); `checked` is indexed by multibody link + 1 (0 the base), row-major.
class RobotLinkCollider : public btMultiBodyLinkCollider {
 public:
  RobotLinkCollider(btMultiBody* multibody, int link, const std::vector<char>* checked, int n)
      : btMultiBodyLinkCollider(multibody, link), checked_(checked), n_(n) {}
  bool checkCollideWithOverride(const btCollisionObject* co) const override {
    const btMultiBodyLinkCollider* other = btMultiBodyLinkCollider::upcast(co);
    if (!other || other->m_multiBody != m_multiBody) return true;
    if (!btMultiBodyLinkCollider::checkCollideWithOverride(co)) return false;
    return (*checked_)[(m_link + 1) * n_ + other->m_link + 1] != 0;
  }

 private:
  const std::vector<char>* checked_;
  int n_;
};

}  // namespace

// One URDF link as a multibody link: its principal inertial frame I in the link frame L.
struct RobotModel::Link {
  std::string name;
  urdf::JointConstSharedPtr joint;  // joint from the parent (null for the base)
  int parent = -1;                  // index into links_ (-1 for the base)
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  double mass = 0;
  Eigen::Vector3d inertia_I = Eigen::Vector3d::Zero();
  btMultiBodyLinkCollider* collider = nullptr;
};

namespace {

// A link's principal inertial frame I in its link frame L (the inertial origin times the
// tensor's eigenvectors, right-handed), its mass and principal moments; links without
// <inertial> (pure frames) get kFrameMass and kFrameInertia.
struct PrincipalInertia {
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  double mass = 0;
  Eigen::Vector3d inertia_I = Eigen::Vector3d::Zero();
};

PrincipalInertia LinkInertia(const urdf::Link& link) {
  PrincipalInertia p;
  if (link.inertial && link.inertial->mass > 0) {
    const urdf::Inertial& in = *link.inertial;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    Eigen::Matrix3d V = eig.eigenvectors();
    if (V.determinant() < 0) V.col(2) *= -1;
    p.X_LI = ToIsometry(in.origin);
    p.X_LI.linear() = p.X_LI.linear() * V;
    p.mass = in.mass;
    p.inertia_I = eig.eigenvalues().cwiseMax(kFrameInertia);
  } else {
    p.mass = kFrameMass;
    p.inertia_I = Eigen::Vector3d::Constant(kFrameInertia);
  }
  return p;
}

// Multibody link i below `parent` (multibody indices, -1 the base) for a URDF joint, with
// the parent's and the link's inertial frames X_LI_parent and X_LI (as URDF2Bullet does).
void SetupLink(btMultiBody* multibody, int i, int parent, const urdf::Joint& joint, double mass,
               const Eigen::Vector3d& inertia_I, const Eigen::Isometry3d& X_LI_parent,
               const Eigen::Isometry3d& X_LI) {
  const Eigen::Isometry3d X_PJ = ToIsometry(joint.parent_to_joint_origin_transform);
  const btTransform offset_in_parent = ToBt(X_LI_parent.inverse() * X_PJ);  // X_IpJ
  const btTransform offset_in_child = ToBt(X_LI.inverse());                 // X_IcL
  const btQuaternion rot_parent_to_this =
      offset_in_child.getRotation() * offset_in_parent.inverse().getRotation();
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: {
      const btVector3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
      multibody->setupRevolute(i, mass, ToBt(inertia_I), parent, rot_parent_to_this,
                               quatRotate(offset_in_child.getRotation(), axis),
                               offset_in_parent.getOrigin(), -offset_in_child.getOrigin(),
                               /*disableParentCollision=*/true);
      break;
    }
    case urdf::Joint::PRISMATIC: {
      const btVector3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
      multibody->setupPrismatic(i, mass, ToBt(inertia_I), parent, rot_parent_to_this,
                                quatRotate(offset_in_child.getRotation(), axis),
                                offset_in_parent.getOrigin(), -offset_in_child.getOrigin(),
                                /*disableParentCollision=*/true);
      break;
    }
    default:
      multibody->setupFixed(i, mass, ToBt(inertia_I), parent, rot_parent_to_this,
                            offset_in_parent.getOrigin(), -offset_in_child.getOrigin());
  }
}

// A compound of the link's URDF <collision> primitives in its inertial frame (X_LI); the
// primitives are kept in `shapes`. Throws naming the file and link for other geometry.
std::unique_ptr<btCompoundShape> CollisionCompound(
    const urdf::Link& link, const Eigen::Isometry3d& X_LI, double margin_m,
    const std::string& source, std::vector<std::unique_ptr<btCollisionShape>>* shapes) {
  auto compound = std::make_unique<btCompoundShape>();
  for (const auto& collision : link.collision_array) {
    if (!collision->geometry) continue;
    Shape shape_L;
    switch (collision->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& s = static_cast<const urdf::Box&>(*collision->geometry).dim;
        shape_L = Box{Eigen::Vector3d(s.x, s.y, s.z)};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*collision->geometry);
        shape_L = Cylinder{c.radius, c.length};
        break;
      }
      case urdf::Geometry::SPHERE:
        shape_L = Sphere{static_cast<const urdf::Sphere&>(*collision->geometry).radius};
        break;
      default:
        throw std::runtime_error("robot: URDF '" + source + "': link '" + link.name +
                                 "': only box, cylinder and sphere collisions are supported");
    }
    std::unique_ptr<btCollisionShape> shape = MakeBulletShape(shape_L);
    shape->setMargin(margin_m);
    compound->addChildShape(ToBt(X_LI.inverse() * ToIsometry(collision->origin)), shape.get());
    shapes->push_back(std::move(shape));
  }
  return compound;
}

}  // namespace

void RobotConfig::Validate() const {
  ThrowUnless(step_dt_s > 0 && step_dt_s < 0.1, "RobotConfig: step_dt_s", "in (0, 0.1)", step_dt_s);
  ThrowUnless(position_gain >= 0, "RobotConfig: position_gain", ">= 0", position_gain);
  ThrowUnless(velocity_gain >= 0, "RobotConfig: velocity_gain", ">= 0", velocity_gain);
  ThrowUnless(collision_margin_m >= 0, "RobotConfig: collision_margin_m", ">= 0",
              collision_margin_m);
  ThrowUnless(friction >= 0, "RobotConfig: friction", ">= 0", friction);
  const double orthonormality_error =
      (X_WB.linear() * X_WB.linear().transpose() - Eigen::Matrix3d::Identity()).norm();
  ThrowUnless(orthonormality_error <= 1e-6, "RobotConfig: X_WB rotation |R R^T - I|", "<= 1e-6",
              orthonormality_error);
}

RobotModel::RobotModel(btMultiBodyDynamicsWorld* world, const RobotConfig& config)
    : config_(config),
      kinematics_(LoadRobotDescription(config.urdf_path.empty() ? DefaultRobotUrdfPath()
                                                                : config.urdf_path),
                  config.X_WB),
      world_(world) {
  config_.Validate();
  if (!world_) throw std::invalid_argument("RobotModel: world is null");
  const RobotDescription& d = description();
  const urdf::ModelInterface& model = *d.urdf;

  // Links in depth-first order (children by joint name, as the joint order of q).
  std::function<void(const urdf::LinkConstSharedPtr&, int)> collect =
      [&](const urdf::LinkConstSharedPtr& link, int parent) {
        Link l;
        l.name = link->name;
        l.parent = parent;
        if (link->parent_joint) l.joint = link->parent_joint;
        const PrincipalInertia inertia = LinkInertia(*link);
        l.X_LI = inertia.X_LI;
        l.mass = inertia.mass;
        l.inertia_I = inertia.inertia_I;
        links_.push_back(l);
        const int self = static_cast<int>(links_.size()) - 1;
        std::vector<urdf::JointSharedPtr> joints = link->child_joints;
        std::sort(joints.begin(), joints.end(),
                  [](const auto& a, const auto& b) { return a->name < b->name; });
        for (const auto& joint : joints) collect(model.getLink(joint->child_link_name), self);
      };
  collect(model.getRoot(), -1);

  // The multibody: fixed base at X_WB, one link per URDF link below the root (as URDF2Bullet).
  const int num_links = static_cast<int>(links_.size()) - 1;
  const Link& base = links_[0];
  multibody_ = new btMultiBody(num_links, base.mass, ToBt(base.inertia_I), /*fixedBase=*/true,
                               /*canSleep=*/false);
  multibody_->setBaseWorldTransform(ToBt(config_.X_WB * base.X_LI));
  // Self-collision on, filtered per pair by RobotLinkCollider (the checker's pair rule).
  multibody_->setHasSelfCollision(true);
  joint_link_.assign(d.num_joints(), -1);
  for (int k = 1; k <= num_links; ++k) {
    const Link& l = links_[k];
    const Link& p = links_[l.parent];
    const int i = k - 1;
    SetupLink(multibody_, i, l.parent - 1, *l.joint, l.mass, l.inertia_I, p.X_LI, l.X_LI);
    const int q_index = d.JointIndex(l.joint->name);
    if (q_index >= 0) joint_link_[q_index] = i;
  }
  multibody_->finalizeMultiDof();
  world_->addMultiBody(multibody_);
  try {
    AttachToWorld();
  } catch (...) {
    DetachFromWorld();  // leave the caller's world as it was
    throw;
  }
}

// Colliders, motors, limits and sensor feedback into the world, then the zero pose (clamped).
void RobotModel::AttachToWorld() {
  MarkSelfCheckedPairs();
  AddLinkColliders();
  AddMotorsAndLimits();
  AttachSensorFeedback();
  ResetJointPositions(description().Clamp(Eigen::VectorXd::Zero(description().num_joints())));
}

// Which robot link pairs collide in Bullet: those the whole-body checker checks.
void RobotModel::MarkSelfCheckedPairs() {
  const int n = static_cast<int>(links_.size());
  self_checked_.assign(n * n, 0);
  CollisionModelOptions options;
  const RobotCollisionModel checker(kinematics_, options);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      self_checked_[a * n + b] = checker.SelfPairChecked(checker.LinkIndex(links_[a].name),
                                                         checker.LinkIndex(links_[b].name));
    }
  }
}

// Colliders: a compound of the URDF <collision> primitives, in the link's inertial frame,
// in broadphase group collision_group (the pedestal's mask leaves out static objects: both
// are welded to the world). Links without <collision> get a 1 mm sphere in broadphase
// group 0 with mask 0 (it never touches, is never hit by queries and has no contact
// response): Bullet 3.24 files a joint motor or limit under the island of its own link's
// collider and never solves constraints of links without one.
void RobotModel::AddLinkColliders() {
  const RobotDescription& d = description();
  const urdf::ModelInterface& model = *d.urdf;
  const int num_links = static_cast<int>(links_.size()) - 1;
  const int n = num_links + 1;
  for (int k = 0; k <= num_links; ++k) {
    const urdf::LinkConstSharedPtr link = model.getLink(links_[k].name);
    if (link->collision_array.empty()) {
      if (k == 0) continue;  // the fixed base carries no motor
      auto sphere = std::make_unique<btSphereShape>(1e-3);
      auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody_, k - 1);
      collider->setCollisionShape(sphere.get());
      collider->setCollisionFlags(collider->getCollisionFlags() |
                                  btCollisionObject::CF_NO_CONTACT_RESPONSE);
      multibody_->getLink(k - 1).m_collider = collider.get();
      world_->addCollisionObject(collider.get(), 0, 0);
      colliders_.push_back(std::move(collider));
      shapes_.push_back(std::move(sphere));
      continue;
    }
    auto compound =
        CollisionCompound(*link, links_[k].X_LI, config_.collision_margin_m, d.source, &shapes_);
    auto collider = std::make_unique<RobotLinkCollider>(multibody_, k - 1, &self_checked_, n);
    collider->setCollisionShape(compound.get());
    collider->setFriction(config_.friction);
    int mask = config_.collision_mask;
    if (k == 0) {
      multibody_->setBaseCollider(collider.get());
      mask &= ~static_cast<int>(btBroadphaseProxy::StaticFilter);
    } else {
      multibody_->getLink(k - 1).m_collider = collider.get();
    }
    world_->addCollisionObject(collider.get(), config_.collision_group, mask);
    links_[k].collider = collider.get();
    colliders_.push_back(std::move(collider));
    shapes_.push_back(std::move(compound));
  }
}

// Motors and limits on every movable joint.
void RobotModel::AddMotorsAndLimits() {
  const RobotDescription& d = description();
  for (int j = 0; j < d.num_joints(); ++j) {
    const int i = joint_link_[j];
    auto motor = std::make_unique<btMultiBodyJointMotor>(multibody_, i, 0, 0.0,
                                                         d.effort(j) * config_.step_dt_s);
    world_->addMultiBodyConstraint(motor.get());
    motors_.push_back(std::move(motor));
    auto limit =
        std::make_unique<btMultiBodyJointLimitConstraint>(multibody_, i, d.lower(j), d.upper(j));
    world_->addMultiBodyConstraint(limit.get());
    limits_.push_back(std::move(limit));
  }
}

// Joint feedback on the one link hanging from each sensor frame. @throws std::runtime_error
// naming the URDF when a sensor link has no child or more than one.
void RobotModel::AttachSensorFeedback() {
  const RobotDescription& d = description();
  const int num_links = static_cast<int>(links_.size()) - 1;
  for (int h = 0; h < 2; ++h) {
    const int sensor = LinkIndex(d.sensor_link[h]) + 1;
    for (int k = 1; k <= num_links; ++k) {
      if (links_[k].parent != sensor) continue;
      if (sensor_child_[h] >= 0) {
        throw std::runtime_error("robot: URDF '" + d.source + "': sensor link '" +
                                 d.sensor_link[h] + "' must have exactly one child link");
      }
      sensor_child_[h] = k - 1;
    }
    if (sensor_child_[h] < 0) {
      throw std::runtime_error("robot: URDF '" + d.source + "': sensor link '" + d.sensor_link[h] +
                               "' has no child link to weigh");
    }
    feedback_[h] = std::make_unique<btMultiBodyJointFeedback>();
    multibody_->getLink(sensor_child_[h]).m_jointFeedback = feedback_[h].get();
  }
}

RobotModel::~RobotModel() { DetachFromWorld(); }

void RobotModel::DetachFromWorld() {
  for (auto& motor : motors_) world_->removeMultiBodyConstraint(motor.get());
  for (auto& limit : limits_) world_->removeMultiBodyConstraint(limit.get());
  for (auto& collider : colliders_) world_->removeCollisionObject(collider.get());
  if (multibody_) world_->removeMultiBody(multibody_);
  delete multibody_;
  multibody_ = nullptr;
}

void RobotModel::ResetJointPositions(const Eigen::VectorXd& q) {
  const RobotDescription& d = description();
  if (q.size() != d.num_joints()) {
    throw std::invalid_argument("RobotModel: q has " + std::to_string(q.size()) +
                                " entries, the robot has " + std::to_string(d.num_joints()));
  }
  for (int j = 0; j < d.num_joints(); ++j) {
    if (q(j) < d.lower(j) - 1e-9 || q(j) > d.upper(j) + 1e-9) {
      throw std::invalid_argument(
          "RobotModel: joint '" + d.joint_names[j] + "' = " + std::to_string(q(j)) +
          " is outside [" + std::to_string(d.lower(j)) + ", " + std::to_string(d.upper(j)) + "]");
    }
    multibody_->setJointPos(joint_link_[j], q(j));
    multibody_->setJointVel(joint_link_[j], 0.0);
  }
  SetJointTargets(q);
  UpdateKinematics();
}

void RobotModel::SetJointTargets(const Eigen::VectorXd& q_target,
                                 const Eigen::VectorXd& qd_target) {
  const RobotDescription& d = description();
  if (q_target.size() != d.num_joints() ||
      (qd_target.size() != 0 && qd_target.size() != d.num_joints())) {
    throw std::invalid_argument("RobotModel: targets have " + std::to_string(q_target.size()) +
                                " / " + std::to_string(qd_target.size()) +
                                " entries, the robot has " + std::to_string(d.num_joints()));
  }
  q_target_ = d.Clamp(q_target);
  for (int j = 0; j < d.num_joints(); ++j) {
    motors_[j]->setPositionTarget(q_target_(j), config_.position_gain);
    motors_[j]->setVelocityTarget(qd_target.size() ? qd_target(j) : 0.0, config_.velocity_gain);
  }
}

Eigen::VectorXd RobotModel::JointPositions() const {
  Eigen::VectorXd q(num_joints());
  for (int j = 0; j < num_joints(); ++j) q(j) = multibody_->getJointPos(joint_link_[j]);
  return q;
}

Eigen::VectorXd RobotModel::JointVelocities() const {
  Eigen::VectorXd qd(num_joints());
  for (int j = 0; j < num_joints(); ++j) qd(j) = multibody_->getJointVel(joint_link_[j]);
  return qd;
}

void RobotModel::UpdateKinematics() const {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody_->forwardKinematics(world_to_local, local_origin);
  multibody_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

int RobotModel::LinkIndex(const std::string& link) const {
  for (size_t k = 0; k < links_.size(); ++k) {
    if (links_[k].name == link) return static_cast<int>(k) - 1;
  }
  throw std::invalid_argument("RobotModel: unknown link '" + link + "'");
}

Eigen::Isometry3d RobotModel::LinkPose(const std::string& link) const {
  const int i = LinkIndex(link);
  UpdateKinematics();
  const btTransform X_WI =
      i < 0 ? multibody_->getBaseWorldTransform() : multibody_->getLink(i).m_cachedWorldTransform;
  return FromBt(X_WI) * links_[i + 1].X_LI.inverse();
}

btMultiBodyLinkCollider* RobotModel::Collider(const std::string& link) const {
  return links_[LinkIndex(link) + 1].collider;
}

btMultiBodyLinkCollider* RobotModel::HandCollider(Hand hand) const {
  return links_[sensor_child_[static_cast<int>(hand)] + 1].collider;
}

double RobotModel::MassBelowSensor(Hand hand) const {
  // The subtree rooted at the link hanging from the sensor (links are in depth-first order).
  const int first = sensor_child_[static_cast<int>(hand)] + 1;
  std::vector<bool> below(links_.size(), false);
  double mass = 0;
  for (size_t k = first; k < links_.size(); ++k) {
    below[k] = (static_cast<int>(k) == first) || (links_[k].parent >= 0 && below[links_[k].parent]);
    if (below[k]) mass += links_[k].mass;
  }
  return mass;
}

Eigen::Vector3d RobotModel::SensorForce_S(Hand hand) const {
  // The feedback is the force the sensor exerts on its child, at the child's inertial frame.
  const int h = static_cast<int>(hand);
  const Eigen::Isometry3d X_WS = SensorPose(hand);
  const Eigen::Isometry3d X_WI =
      FromBt(multibody_->getLink(sensor_child_[h]).m_cachedWorldTransform);
  const Eigen::Matrix3d R_SI = X_WS.linear().transpose() * X_WI.linear();
  return -R_SI * FromBt(feedback_[h]->m_reactionForces.getLinear());
}

Eigen::Vector3d RobotModel::SensorTorque_S(Hand hand) const {
  const int h = static_cast<int>(hand);
  const Eigen::Isometry3d X_WS = SensorPose(hand);
  const Eigen::Isometry3d X_SI =
      X_WS.inverse() * FromBt(multibody_->getLink(sensor_child_[h]).m_cachedWorldTransform);
  const Eigen::Vector3d f_S = X_SI.linear() * FromBt(feedback_[h]->m_reactionForces.getLinear());
  const Eigen::Vector3d tau_S = X_SI.linear() * FromBt(feedback_[h]->m_reactionForces.getAngular());
  return -(tau_S + X_SI.translation().cross(f_S));
}

MultiBodyWorld::MultiBodyWorld(const Eigen::Vector3d& gravity_W, int solver_iterations) {
  collision_configuration = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_configuration.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                     solver.get(), collision_configuration.get());
  world->setGravity(ToBt(gravity_W));
  world->getSolverInfo().m_numIterations = solver_iterations;
}

MultiBodyWorld::~MultiBodyWorld() {
  world.reset();
  solver.reset();
  broadphase.reset();
  dispatcher.reset();
  collision_configuration.reset();
}

std::unique_ptr<MultiBodyWorld> MakeMultiBodyWorld(const Eigen::Vector3d& gravity_W,
                                                   int solver_iterations) {
  if (solver_iterations < 1) {
    throw std::invalid_argument("MakeMultiBodyWorld: solver_iterations = " +
                                std::to_string(solver_iterations) + " must be >= 1");
  }
  return std::make_unique<MultiBodyWorld>(gravity_W, solver_iterations);
}

}  // namespace supportbench
