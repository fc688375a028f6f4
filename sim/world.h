// A Bullet world (double precision) built from a Scene: one rigid body per object, in scene
// order, plus the solver settings used for ground truth and pile generation (sim/README.md).
//
// The world is a btMultiBodyDynamicsWorld with a btMultiBodyConstraintSolver so that a robot
// (btMultiBody) can later join the same world. Build a fresh SimWorld for every run: Bullet's
// manifolds keep warm-start impulses, so rebuilding from the scene is what makes runs
// bit-identical.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/name_value.h"

class btMultiBodyDynamicsWorld;
class btRigidBody;
class btCollisionObject;

namespace supportbench {

// Solver and body settings. Defaults are documented in sim/README.md and chosen for stable
// stacks of up to ~8 boxes and small piles at rest.
struct WorldOptions {
  // Fixed step; every run uses exactly this step (no substepping, no interpolation).
  double time_step_s = 1.0 / 240.0;
  // Sequential-impulse iterations per step (stacks of > 7 boxes need more than 10).
  int solver_iterations = 50;
  // Bullet collision margin for boxes and cylinders. The outer size stays the scene's
  // (btBoxShape / btCylinderShape keep outer extents when the margin changes); only edges
  // get rounded by this radius. Spheres are exact (their radius is the margin).
  double collision_margin_m = 0.0005;
  // Split impulse for penetrations deeper than the threshold: position correction without
  // adding velocity, so resting stacks do not pop or creep.
  bool split_impulse = true;
  double split_impulse_threshold_m = -0.0001;
  // Error reduction: erp2 is used for split-impulse position correction, erp for
  // non-contact constraints (the robot's joint motors and limits, robot/robot_model.h).
  double erp = 0.2;
  double erp2 = 0.8;
  // Rolling and spinning friction of round shapes (spheres, cylinders), metres.
  double rolling_friction_m = 0.002;
  double spinning_friction_m = 0.002;
  // Friction anchors: contact points are kept while inside the friction cone, so static
  // friction holds positionally and leaning boards on edges do not creep.
  bool friction_anchors = true;
  // Continuous collision detection for fast bodies (drops) to avoid tunnelling.
  bool ccd = true;

  // Every field: the parameters a set's manifest records (scenes/json_archive.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(SB_NVP(time_step_s));
    a->Visit(SB_NVP(solver_iterations));
    a->Visit(SB_NVP(collision_margin_m));
    a->Visit(SB_NVP(split_impulse));
    a->Visit(SB_NVP(split_impulse_threshold_m));
    a->Visit(SB_NVP(erp));
    a->Visit(SB_NVP(erp2));
    a->Visit(SB_NVP(rolling_friction_m));
    a->Visit(SB_NVP(spinning_friction_m));
    a->Visit(SB_NVP(friction_anchors));
    a->Visit(SB_NVP(ccd));
  }
};

// One simulated scene. Objects may be left out (removal runs); their body is then null.
class SimWorld {
 public:
  // Builds the world from `scene`; objects with include[i] == false are left out
  // (an empty `include` keeps all). Objects with frozen[i] == true are in the world but held
  // at their scene pose as static bodies (an empty `frozen` freezes none; a local removal of
  // the ground truth, sim/groundtruth.h). Bodies are added in scene order.
  SimWorld(const Scene& scene, const WorldOptions& options, const std::vector<bool>& include = {},
           const std::vector<bool>& frozen = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // The Bullet world, for adding multibodies (robots) or inspecting manifolds.
  btMultiBodyDynamicsWorld* world() const;
  // Body of object `index` (scene order), or null if left out.
  btRigidBody* body(int index) const;
  // Scene index of a collision object of this world, or -1 (e.g. a robot link).
  static int ObjectIndexOf(const btCollisionObject* object);
  int num_objects() const { return static_cast<int>(scene_.objects.size()); }
  const Scene& scene() const { return scene_; }
  const WorldOptions& options() const { return options_; }

  // Advances by `steps` fixed steps.
  void Step(int steps = 1);
  double time_s() const { return time_s_; }

  // Pose of object i's body frame B (the scene's frame, not the centre of mass) in W.
  Eigen::Isometry3d X_WB(int index) const;
  // Translational velocity of the centre of mass and angular velocity, world frame.
  Eigen::Vector3d v_WBcm(int index) const;
  Eigen::Vector3d w_WB(int index) const;

  // Sum over contact points of the normal impulses applied in the last step, per pair of
  // objects (a < b), newtons * seconds. Pairs with no positive impulse are left out.
  struct PairImpulse {
    int a = 0;
    int b = 0;
    double impulse_Ns = 0;
  };
  std::vector<PairImpulse> LastStepNormalImpulses() const;

  // Every pair of objects (scene indices, a < b) with a contact point in Bullet's manifolds at
  // most `distance_m` apart after the last step, in manifold order (a pair may repeat).
  std::vector<std::pair<int, int>> TouchingPairs(double distance_m) const;

  // One body touching a scene object: another scene object (other_object >= 0) or a body of
  // the world that stands for none (other_object == -1, e.g. a robot link; `other` says which).
  struct ObjectTouch {
    int object = -1;        // scene index
    int other_object = -1;  // scene index of `other`, or -1
    const btCollisionObject* other = nullptr;
  };
  // What touches each scene object after the last step: for every contact manifold with a
  // point closer than distance_m (strictly) and a scene object on at least one side, one entry
  // per side that is a scene object, body 0's side first, in manifold order (a pair may
  // repeat). Unlike TouchingPairs, bodies that are not scene objects are included.
  std::vector<ObjectTouch> ObjectTouches(double distance_m) const;

  // The scene with every included object at its current simulated pose.
  Scene CurrentScene() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Scene scene_;
  WorldOptions options_;
  double time_s_ = 0;
};

// Principal moments of inertia (kg m^2) of a uniform shape of mass_kg about its centre, in the
// body axes: what every engine uses about the centre of mass (sim/README.md).
Eigen::Vector3d UniformInertia(const Shape& shape, double mass_kg);

// Bullet's version number, e.g. 324 for 3.24 (btGetVersion()).
int BulletVersion();

}  // namespace supportbench
