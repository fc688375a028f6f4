// Heaps from another engine: a heap dropped and settled in the Open Dynamics Engine (ODE,
// Debian's libode-dev) is what a user brings from another tool. ODE's contact model (soft
// contacts with mm penetration, its friction pyramid, centred masses) leaves the heap out of
// rest in Bullet, as the foreign heaps were; `settle` brings it to rest and the
// removal ground truth then accepts it.
#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/groundtruth.h"
#include "sim/heap.h"
#include "sim/settle.h"

namespace supportbench {
namespace {

// One ODE world with a static table, four static walls and a body per dynamic object.
class OdeHeap {
 public:
  OdeHeap() {
    dInitODE2(0);
    world_ = dWorldCreate();
    space_ = dHashSpaceCreate(nullptr);
    contacts_ = dJointGroupCreate(0);
    dWorldSetGravity(world_, 0, 0, -9.81);
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-5);
    dWorldSetAutoDisableFlag(world_, 0);
  }
  ~OdeHeap() {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
    dCloseODE();
  }
  OdeHeap(const OdeHeap&) = delete;
  OdeHeap& operator=(const OdeHeap&) = delete;

  // Static objects become geoms without a body (walls are remembered, to remove them later);
  // dynamic ones bodies with their mass spread as a uniform solid (ODE needs the centre of
  // mass at the body origin, so an off-centre mass is one more thing ODE does differently).
  void Add(const Object& o) {
    dGeomID geom = nullptr;
    dMass mass;
    if (const auto* box = std::get_if<Box>(&o.shape)) {
      geom = dCreateBox(space_, box->size.x(), box->size.y(), box->size.z());
      dMassSetBoxTotal(&mass, o.mass_kg, box->size.x(), box->size.y(), box->size.z());
    } else if (const auto* c = std::get_if<Cylinder>(&o.shape)) {
      geom = dCreateCylinder(space_, c->radius, c->height);
      dMassSetCylinderTotal(&mass, o.mass_kg, 3, c->radius, c->height);
    } else {
      const double r = std::get<Sphere>(o.shape).radius;
      geom = dCreateSphere(space_, r);
      dMassSetSphereTotal(&mass, o.mass_kg, r);
    }
    const Eigen::Quaterniond& q_WB = o.orientation_WB;
    const dQuaternion q = {q_WB.w(), q_WB.x(), q_WB.y(), q_WB.z()};
    if (o.is_static) {
      dGeomSetPosition(geom, o.position_WB.x(), o.position_WB.y(), o.position_WB.z());
      dGeomSetQuaternion(geom, q);
      if (o.id.rfind(kHeapWallPrefix, 0) == 0) walls_.push_back(geom);
      bodies_.push_back(nullptr);
    } else {
      dBodyID body = dBodyCreate(world_);
      dBodySetMass(body, &mass);
      dGeomSetBody(geom, body);
      dBodySetPosition(body, o.position_WB.x(), o.position_WB.y(), o.position_WB.z());
      dBodySetQuaternion(body, q);
      bodies_.push_back(body);
    }
  }

  void RemoveWalls() {
    for (dGeomID wall : walls_) dGeomDestroy(wall);
    walls_.clear();
  }

  // Steps for `seconds` with ODE's quick-step solver, friction mu on every contact.
  void Run(double seconds, double mu) {
    mu_ = mu;
    const double dt_s = 0.002;
    for (int k = 0; k < static_cast<int>(seconds / dt_s); ++k) {
      dSpaceCollide(space_, this, &OdeHeap::NearCallback);
      dWorldQuickStep(world_, dt_s);
      dJointGroupEmpty(contacts_);
    }
  }

  // The scene with the ODE poses of the dynamic objects; the walls left out.
  Scene Result(const Scene& drawn) const {
    Scene out = drawn;
    out.objects.clear();
    for (std::size_t i = 0; i < drawn.objects.size(); ++i) {
      Object o = drawn.objects[i];
      if (o.is_static && o.id.rfind(kHeapWallPrefix, 0) == 0) continue;
      if (bodies_[i]) {
        const dReal* p = dBodyGetPosition(bodies_[i]);
        const dReal* q = dBodyGetQuaternion(bodies_[i]);
        o.position_WB = Eigen::Vector3d(p[0], p[1], p[2]);
        o.orientation_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
      }
      out.objects.push_back(o);
    }
    return out;
  }

 private:
  static void NearCallback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<OdeHeap*>(data);
    const dBodyID body_a = dGeomGetBody(a), body_b = dGeomGetBody(b);
    if (!body_a && !body_b) return;
    constexpr int kMaxContacts = 8;
    dContact contact[kMaxContacts];
    const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
    for (int k = 0; k < n; ++k) {
      // Rolling resistance as Bullet's world has it, or balls roll off ODE's table.
      contact[k].surface.mode =
          dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactRolling;
      contact[k].surface.mu = self->mu_;
      contact[k].surface.rho = contact[k].surface.rho2 = contact[k].surface.rhoN = 0.01;
      contact[k].surface.soft_erp = 0.2;
      contact[k].surface.soft_cfm = 1e-4;
      const dJointID joint = dJointCreateContact(self->world_, self->contacts_, &contact[k]);
      dJointAttach(joint, body_a, body_b);
    }
  }

  dWorldID world_;
  dSpaceID space_;
  dJointGroupID contacts_;
  std::vector<dBodyID> bodies_;  // per scene object; null for static ones
  std::vector<dGeomID> walls_;
  double mu_ = 0.6;
};

// A heap drawn as the generator draws it, dropped and settled in ODE: 3 s inside the walls,
// 3 s without them.
Scene OdeSettledHeap(std::uint64_t seed, int objects) {
  PileOptions options;
  options.family = FamilyChoice::kHeap;
  options.min_objects = options.max_objects = objects;
  std::mt19937_64 rng(seed);
  const Scene drawn = DrawHeap(rng, options).scene;
  OdeHeap ode;
  for (const Object& o : drawn.objects) ode.Add(o);
  ode.Run(3.0, 0.6);
  ode.RemoveWalls();
  ode.Run(3.0, 0.6);
  Scene heap = ode.Result(drawn);
  heap.name = "ode-heap-" + std::to_string(seed);
  heap.seed.reset();
  return heap;
}

// Three ODE heaps of 12 objects: each settles in Bullet within the rounds `settle` allows,
// the result passes the rest check, and the removal ground truth runs on it. At least one of
// them is out of rest in Bullet before settling (otherwise this test would prove nothing).
TEST(ForeignHeapTest, OdeHeapsSettleAndTakeGroundTruth) {
  int out_of_rest = 0;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const Scene heap = OdeSettledHeap(seed, 12);
    for (const Object& o : heap.objects) {
      ASSERT_GT(o.position_WB.z(), -0.05) << heap.name << ": " << o.id << " fell off in ODE";
    }
    SettleOptions options;
    options.gt.threads = 2;
    const std::vector<int> moved = CheckRest(heap, options.gt);
    if (!moved.empty()) ++out_of_rest;
    const SettleResult settled = SettleToRest(heap, options);
    std::printf(
        "%s: %zu objects move in Bullet's rest check before settling (%s); %s after %d "
        "rounds\n",
        heap.name.c_str(), moved.size(), OffenderList(heap, moved, 4).c_str(),
        SettleStatusName(settled.status), settled.rounds);
    ASSERT_EQ(settled.status, SettleStatus::kSettled)
        << heap.name << ": " << OffenderList(heap, settled.offenders);
    EXPECT_TRUE(CheckRest(settled.scene, options.gt).empty()) << heap.name;
    const GroundTruth gt = ComputeGroundTruth(settled.scene, options.gt);
    EXPECT_TRUE(gt.at_rest()) << heap.name;
    EXPECT_EQ(gt.removals.size(), settled.scene.objects.size()) << heap.name;
  }
  EXPECT_GE(out_of_rest, 1);
}

}  // namespace
}  // namespace supportbench
