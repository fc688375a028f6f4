#include "sim/world.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/bullet_convert.h"
#include "sim/bullet_shapes.h"

namespace supportbench {

namespace {

// Tag in m_userIndex3 marking bodies that stand for scene objects (m_userIndex = index).
constexpr int kObjectTag = 0x5b0b;

// Bullet primitive for a shape with the given margin (outer size kept), at most a quarter of
// the box's smallest extent or of the cylinder's smaller half dimension; a sphere keeps
// Bullet's (its radius).
std::unique_ptr<btConvexShape> MakePrimitive(const Shape& shape, double margin_m) {
  std::unique_ptr<btConvexShape> out = MakeBulletShape(shape);
  if (const auto* box = std::get_if<Box>(&shape)) {
    out->setMargin(std::min(margin_m, 0.25 * box->size.minCoeff()));
  } else if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    out->setMargin(std::min(margin_m, 0.25 * std::min(cyl->radius, 0.5 * cyl->height)));
  }
  return out;
}

bool IsRound(const Shape& shape) { return !std::holds_alternative<Box>(shape); }

// The smallest half dimension of a shape, in metres (CCD's motion threshold).
double MinHalfDimension_m(const Shape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return 0.5 * b->size.minCoeff();
  if (const auto* c = std::get_if<Cylinder>(&shape)) return std::min(c->radius, 0.5 * c->height);
  return std::get<Sphere>(shape).radius;
}

// Throws std::invalid_argument unless each mask is empty or has one entry per object.
void CheckMasks(const Scene& scene, const std::vector<bool>& include,
                const std::vector<bool>& frozen) {
  for (const auto* mask : {&include, &frozen}) {
    if (!mask->empty() && mask->size() != scene.objects.size()) {
      throw std::invalid_argument(std::string("SimWorld: ") +
                                  (mask == &include ? "include" : "frozen") + " mask has " +
                                  std::to_string(mask->size()) + " entries for " +
                                  std::to_string(scene.objects.size()) + " objects");
    }
  }
}

}  // namespace

// All three shapes are symmetric about the body axes, so the tensor is diagonal there.
Eigen::Vector3d UniformInertia(const Shape& shape, double mass_kg) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    const Eigen::Vector3d s2 = box->size.cwiseProduct(box->size);
    return mass_kg / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  }
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    const double r2 = cyl->radius * cyl->radius;
    const double h2 = cyl->height * cyl->height;
    const double ixx = mass_kg * (3 * r2 + h2) / 12.0;
    return Eigen::Vector3d(ixx, ixx, 0.5 * mass_kg * r2);
  }
  const double r = std::get<Sphere>(shape).radius;
  return Eigen::Vector3d::Constant(0.4 * mass_kg * r * r);
}

struct SimWorld::Impl {
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // scene order, null if left out
  // Centre of mass in body frame per object (rigid body frame = COM frame, body axes).
  std::vector<Eigen::Vector3d> p_BoBcm_B;

  ~Impl() {
    // Remove bodies before the world goes, in reverse order of adding.
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) {
      if (*it) world->removeRigidBody(it->get());
    }
  }

  // The empty world: default collision configuration, dynamic AABB tree broadphase, and a
  // multibody-capable solver so that a robot can join this world later; gravity gravity_W
  // (m/s^2) and the solver settings of options (see sim/README.md).
  void CreateWorld(const Eigen::Vector3d& gravity_W, const WorldOptions& options) {
    config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btMultiBodyConstraintSolver>();
    world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                       solver.get(), config.get());
    world->setGravity(ToBt(gravity_W));
    // Overlapping pairs sorted, so the solver sees constraints in the same order every run.
    world->getDispatchInfo().m_deterministicOverlappingPairs = true;
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_timeStep = options.time_step_s;
    info.m_numIterations = options.solver_iterations;
    info.m_splitImpulse = options.split_impulse ? 1 : 0;
    info.m_splitImpulsePenetrationThreshold = options.split_impulse_threshold_m;
    info.m_erp = options.erp;
    info.m_erp2 = options.erp2;
    info.m_restitution = 0;
    info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_SIMD;
  }

  // The collision shape of a body whose frame sits at the centre of mass p_cm_B: the
  // primitive itself, or a compound with the primitive offset by -p_cm_B. Owned by shapes.
  btCollisionShape* ShapeAboutCentreOfMass(const Shape& shape, const Eigen::Vector3d& p_cm_B,
                                           double margin_m) {
    std::unique_ptr<btConvexShape> primitive = MakePrimitive(shape, margin_m);
    btCollisionShape* out = primitive.get();
    if (!p_cm_B.isZero(0)) {
      auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, 1);
      btTransform X_CmB;
      X_CmB.setIdentity();
      X_CmB.setOrigin(ToBt(-p_cm_B));
      compound->addChildShape(X_CmB, primitive.get());
      out = compound.get();
      shapes.push_back(std::move(primitive));
      shapes.push_back(std::move(compound));
    } else {
      shapes.push_back(std::move(primitive));
    }
    return out;
  }

  // Adds object i as bodies[i]: the rigid body frame at the centre of mass with the body's
  // axes. A static (or frozen) object is a static body at its scene pose (mass, inertia and
  // centre of mass play no part); a dynamic one gets the uniform shape's principal moments
  // about the centre of mass (the true distribution is unknown).
  void AddObject(int i, const Object& obj, bool is_static, const WorldOptions& options) {
    const Eigen::Vector3d p_cm = is_static ? Eigen::Vector3d::Zero() : obj.p_BoBcm_B;
    p_BoBcm_B[i] = p_cm;
    btCollisionShape* shape = ShapeAboutCentreOfMass(obj.shape, p_cm, options.collision_margin_m);
    const double mass = is_static ? 0.0 : obj.mass_kg;
    const Eigen::Vector3d inertia =
        is_static ? Eigen::Vector3d::Zero() : UniformInertia(obj.shape, mass);
    Eigen::Isometry3d X_WCm = obj.X_WB();
    X_WCm.translate(p_cm);
    btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, shape, ToBt(inertia));
    ci.m_startWorldTransform = ToBt(X_WCm);
    // Bullet multiplies the two bodies' friction: sqrt makes the pair's coefficient the
    // geometric mean of the scene's values (equal values give that value).
    ci.m_friction = std::sqrt(obj.friction);
    ci.m_restitution = 0;
    if (IsRound(obj.shape)) {
      ci.m_rollingFriction = options.rolling_friction_m;
      ci.m_spinningFriction = options.spinning_friction_m;
    }
    auto body = std::make_unique<btRigidBody>(ci);
    body->setUserIndex(i);
    body->setUserIndex3(kObjectTag);
    // Never sleep: Bullet does not wake bodies resting on a removed one.
    body->setActivationState(DISABLE_DEACTIVATION);
    if (options.friction_anchors) {
      body->setCollisionFlags(body->getCollisionFlags() |
                              btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    }
    if (is_static) {
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    } else if (options.ccd) {
      const double r_min = MinHalfDimension_m(obj.shape);
      body->setCcdMotionThreshold(r_min);
      body->setCcdSweptSphereRadius(0.8 * r_min);
    }
    world->addRigidBody(body.get());
    bodies[i] = std::move(body);
  }
};

SimWorld::SimWorld(const Scene& scene, const WorldOptions& options,
                   const std::vector<bool>& include, const std::vector<bool>& frozen)
    : impl_(std::make_unique<Impl>()), scene_(scene), options_(options) {
  CheckMasks(scene, include, frozen);
  Impl& d = *impl_;
  d.CreateWorld(scene.gravity_W, options);
  // One body per included object, in scene order; frozen objects are static bodies.
  const int n = static_cast<int>(scene.objects.size());
  d.bodies.resize(n);
  d.p_BoBcm_B.resize(n, Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i) {
    if (!include.empty() && !include[i]) continue;
    const Object& obj = scene.objects[i];
    d.AddObject(i, obj, obj.is_static || (!frozen.empty() && frozen[i]), options);
  }
}

SimWorld::~SimWorld() = default;

btMultiBodyDynamicsWorld* SimWorld::world() const { return impl_->world.get(); }

btRigidBody* SimWorld::body(int index) const { return impl_->bodies.at(index).get(); }

int SimWorld::ObjectIndexOf(const btCollisionObject* object) {
  if (object == nullptr || object->getUserIndex3() != kObjectTag) return -1;
  return object->getUserIndex();
}

void SimWorld::Step(int steps) {
  for (int k = 0; k < steps; ++k) {
    // maxSubSteps = 0: exactly one step of time_step_s, no interpolation.
    impl_->world->stepSimulation(options_.time_step_s, 0, options_.time_step_s);
    time_s_ += options_.time_step_s;
  }
}

Eigen::Isometry3d SimWorld::X_WB(int index) const {
  const btRigidBody* b = body(index);
  if (b == nullptr) return scene_.objects.at(index).X_WB();
  Eigen::Isometry3d X = FromBt(b->getWorldTransform());
  X.translate(-impl_->p_BoBcm_B[index]);
  return X;
}

Eigen::Vector3d SimWorld::v_WBcm(int index) const {
  const btRigidBody* b = body(index);
  return b ? FromBt(b->getLinearVelocity()) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d SimWorld::w_WB(int index) const {
  const btRigidBody* b = body(index);
  return b ? FromBt(b->getAngularVelocity()) : Eigen::Vector3d::Zero();
}

namespace {

// Calls visit(a, b, manifold) for every contact manifold of the world, a and b the scene
// indices of its bodies in the manifold's order (-1 for a body that is no scene object).
template <typename Visit>
void ForEachManifold(btDynamicsWorld* world, Visit&& visit) {
  btDispatcher* dispatcher = world->getDispatcher();
  const int num_manifolds = dispatcher->getNumManifolds();
  for (int m = 0; m < num_manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    visit(SimWorld::ObjectIndexOf(manifold->getBody0()),
          SimWorld::ObjectIndexOf(manifold->getBody1()), *manifold);
  }
}

// Calls visit(a, b, manifold) for every contact manifold between two distinct scene objects
// (scene indices a, b in the manifold's body order).
template <typename Visit>
void ForEachObjectManifold(btDynamicsWorld* world, Visit&& visit) {
  ForEachManifold(world, [&](int a, int b, const btPersistentManifold& manifold) {
    if (a < 0 || b < 0 || a == b) return;
    visit(a, b, manifold);
  });
}

// Whether a manifold holds a contact point closer than distance_m.
bool Closer(const btPersistentManifold& m, double distance_m) {
  for (int p = 0; p < m.getNumContacts(); ++p) {
    if (m.getContactPoint(p).getDistance() < distance_m) return true;
  }
  return false;
}

}  // namespace

std::vector<SimWorld::PairImpulse> SimWorld::LastStepNormalImpulses() const {
  // Sum applied normal impulses of every manifold point per object pair.
  std::map<std::pair<int, int>, double> sum;
  ForEachObjectManifold(impl_->world.get(), [&](int a, int b, const btPersistentManifold& m) {
    double impulse = 0;
    for (int p = 0; p < m.getNumContacts(); ++p)
      impulse += m.getContactPoint(p).getAppliedImpulse();
    if (impulse > 0) sum[{std::min(a, b), std::max(a, b)}] += impulse;
  });
  std::vector<PairImpulse> out;
  out.reserve(sum.size());
  for (const auto& [key, value] : sum) out.push_back({key.first, key.second, value});
  return out;
}

std::vector<std::pair<int, int>> SimWorld::TouchingPairs(double distance_m) const {
  std::vector<std::pair<int, int>> out;
  ForEachObjectManifold(impl_->world.get(), [&](int a, int b, const btPersistentManifold& m) {
    for (int p = 0; p < m.getNumContacts(); ++p) {
      if (m.getContactPoint(p).getDistance() <= distance_m) {
        out.emplace_back(std::min(a, b), std::max(a, b));
        break;
      }
    }
  });
  return out;
}

std::vector<SimWorld::ObjectTouch> SimWorld::ObjectTouches(double distance_m) const {
  std::vector<ObjectTouch> out;
  ForEachManifold(impl_->world.get(), [&](int a, int b, const btPersistentManifold& m) {
    if ((a < 0 && b < 0) || !Closer(m, distance_m)) return;
    if (a >= 0) out.push_back({a, b, m.getBody1()});
    if (b >= 0) out.push_back({b, a, m.getBody0()});
  });
  return out;
}

Scene SimWorld::CurrentScene() const {
  Scene out = scene_;
  for (int i = 0; i < num_objects(); ++i) {
    if (body(i) == nullptr) continue;
    const Eigen::Isometry3d X = X_WB(i);
    out.objects[i].position_WB = X.translation();
    out.objects[i].orientation_WB = Eigen::Quaterniond(X.rotation()).normalized();
  }
  return out;
}

int BulletVersion() { return btGetVersion(); }

}  // namespace supportbench
