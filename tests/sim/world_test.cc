// The Bullet world built from a scene: poses, centre of mass, margins, determinism.
#include "sim/world.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

// Bodies appear in scene order, with the scene's poses, and map back to their index.
TEST(WorldTest, PosesAndIndices) {
  Scene s = testing::Counterweight(true);
  SimWorld sim(s, WorldOptions{});
  EXPECT_EQ(sim.world()->getNumCollisionObjects(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(SimWorld::ObjectIndexOf(sim.body(i)), i);
    EXPECT_TRUE(sim.X_WB(i).isApprox(s.objects[i].X_WB(), 1e-12));
  }
  EXPECT_TRUE(sim.body(0)->isStaticObject());
  EXPECT_EQ(sim.body(1)->getActivationState(), DISABLE_DEACTIVATION);
  // Friction: Bullet multiplies, so each body holds sqrt(friction).
  EXPECT_NEAR(sim.body(1)->getFriction() * sim.body(1)->getFriction(), 0.6, 1e-12);
}

// Leaving an object out gives a null body and a world without it.
TEST(WorldTest, IncludeMask) {
  SimWorld sim(testing::Stack3(), WorldOptions{}, {true, false, true, true});
  EXPECT_EQ(sim.body(1), nullptr);
  EXPECT_EQ(sim.world()->getNumCollisionObjects(), 3);
  sim.Step(60);
  // B falls onto the table.
  EXPECT_LT(sim.X_WB(2).translation().z(), 0.1);
}

// An off-centre centre of mass past the support edge tips the box; centred it stays.
TEST(WorldTest, OffCentreMassTips) {
  Scene s;
  s.objects = {testing::MakeTable(), testing::MakeBox("ledge", 0.1, 0.1, 0.1, 0, 0, 0.05, 1.0),
               testing::MakeBox("plank", 0.3, 0.05, 0.02, 0.1, 0, 0.11, 0.2)};
  {
    SimWorld sim(s, WorldOptions{});
    sim.Step(240);
    // COM 5 cm past the edge: the plank tips off the ledge.
    const Eigen::AngleAxisd turn(sim.X_WB(2).linear());
    EXPECT_GT(turn.angle(), 20.0 * M_PI / 180.0);
  }
  s.objects[2].p_BoBcm_B = Eigen::Vector3d(-0.1, 0, 0);  // COM over the ledge
  SimWorld sim(s, WorldOptions{});
  sim.Step(240);
  EXPECT_NEAR(sim.X_WB(2).translation().z(), 0.11, 0.002);
}

// A box resting on the table stays put to well under a millimetre (small margins).
TEST(WorldTest, RestingBoxStaysPut) {
  SimWorld sim(testing::Stack3(), WorldOptions{});
  sim.Step(480);
  for (int i = 1; i < 4; ++i) {
    EXPECT_LT((sim.X_WB(i).translation() - sim.scene().objects[i].position_WB).norm(), 5e-4);
  }
}

// Two fresh worlds give bit-identical trajectories.
TEST(WorldTest, BitIdenticalRuns) {
  Scene s = testing::Stack3();
  s.objects[3].position_WB += Eigen::Vector3d(0.03, 0.01, 0.05);  // C drops and settles
  SimWorld a(s, WorldOptions{});
  SimWorld b(s, WorldOptions{});
  for (int k = 0; k < 300; ++k) {
    a.Step();
    b.Step();
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.X_WB(i).matrix(), b.X_WB(i).matrix());
  }
}

// What touches each object: both sides of every touching object pair (the pairs
// TouchingPairs finds), and a body that is no scene object (a static box standing for a robot
// link, pressed against C's side), named by its pointer; a body a metre away touches nothing,
// and nothing is closer than -1 m.
TEST(WorldTest, ObjectTouchesNamesEveryBodyOnAnObject) {
  const Scene s = testing::Stack3();
  SimWorld sim(s, WorldOptions{});
  auto make_link = [](const Eigen::Vector3d& p_W) {
    static btBoxShape shape(btVector3(0.02, 0.02, 0.02));
    btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, &shape);
    ci.m_startWorldTransform.setIdentity();
    ci.m_startWorldTransform.setOrigin(btVector3(p_W.x(), p_W.y(), p_W.z()));
    return std::make_unique<btRigidBody>(ci);
  };
  // C spans x in [-0.05, 0.05]: the link's face sits 0.5 mm into it.
  const auto link = make_link({0.0695, 0, 0.25});
  const auto far = make_link({1.5, 0, 0.25});
  sim.world()->addRigidBody(link.get());
  sim.world()->addRigidBody(far.get());
  sim.Step(2);  // pairs with a static body have manifolds from the second step on
  const std::vector<SimWorld::ObjectTouch> touches = sim.ObjectTouches(0.002);
  std::set<std::pair<int, int>> object_pairs;
  int link_on_C = 0;
  for (const SimWorld::ObjectTouch& t : touches) {
    ASSERT_GE(t.object, 0);
    EXPECT_NE(t.other, far.get());
    EXPECT_NE(t.other, sim.body(t.object));
    if (t.other_object >= 0) {
      EXPECT_EQ(t.other, sim.body(t.other_object));
      object_pairs.insert({t.object, t.other_object});
    } else {
      EXPECT_EQ(t.other, link.get());
      EXPECT_EQ(t.object, 3);
      ++link_on_C;
    }
  }
  EXPECT_EQ(link_on_C, 1);
  // table-A, A-B, B-C, each from both sides.
  const std::set<std::pair<int, int>> expected = {{0, 1}, {1, 0}, {1, 2}, {2, 1}, {2, 3}, {3, 2}};
  EXPECT_EQ(object_pairs, expected);
  for (const auto& [a, b] : sim.TouchingPairs(0.002)) {
    EXPECT_TRUE(object_pairs.count({a, b}) && object_pairs.count({b, a})) << a << " " << b;
  }
  EXPECT_TRUE(sim.ObjectTouches(-1.0).empty());
  sim.world()->removeRigidBody(far.get());
  sim.world()->removeRigidBody(link.get());
}

}  // namespace
}  // namespace supportbench
