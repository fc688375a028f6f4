// The robot added to a scene's SimWorld (sim/world.h): its colliders are not scene objects, the
// sensor weighs a welded body under the scene solver's settings, and an object released above
// the upturned palm lands on it and is detected by the filter.
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include "robot/median_filter.h"
#include "robot/robot_model.h"
#include "robot/wrist_sensor.h"
#include "sim/world.h"

namespace supportbench {
namespace {

constexpr double kG = 9.81;

Object Box(const std::string& id, double size, const Eigen::Vector3d& p, double mass_kg) {
  Object o;
  o.id = id;
  o.shape = supportbench::Box{Eigen::Vector3d::Constant(size)};
  o.position_WB = p;
  o.mass_kg = mass_kg;
  o.friction = 0.8;
  return o;
}

// A table and one box above where the left palm will be, palm up.
struct Fixture {
  explicit Fixture(double mass_kg) {
    Scene scene;
    scene.name = "robot_catch";
    Object table = Box("table", 1.0, Eigen::Vector3d(0, 0, -0.02), 0);
    table.shape = supportbench::Box{Eigen::Vector3d(1.0, 1.0, 0.04)};
    table.is_static = true;
    X_WP.translation() = Eigen::Vector3d(-0.2, 0.2, 0.15);
    scene.objects = {table,
                     Box("box", 0.06, X_WP.translation() + Eigen::Vector3d(0, 0, 0.05), mass_kg)};
    world = std::make_unique<SimWorld>(scene, WorldOptions{});
    RobotConfig config;
    config.step_dt_s = world->options().time_step_s;
    robot = std::make_unique<RobotModel>(world->world(), config);
    const IkResult ik =
        robot->kinematics().SolveBimanual(X_WP, std::nullopt, robot->description().MidRange());
    EXPECT_TRUE(ik.success) << ik.message;
    robot->ResetJointPositions(ik.q);
  }
  ~Fixture() { robot.reset(); }
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  // palm up
  std::unique_ptr<SimWorld> world;
  std::unique_ptr<RobotModel> robot;
};

TEST(RobotInSimWorld, CollidersAreNotSceneObjects) {
  Fixture f(0.1);
  EXPECT_EQ(SimWorld::ObjectIndexOf(f.robot->HandCollider(Hand::kLeft)), -1);
  EXPECT_EQ(f.world->world()->getNumMultibodies(), 1);
}

TEST(RobotInSimWorld, CatchesAndDetectsAFallingObject) {
  for (double mass_kg : {0.05, 0.5}) {
    Fixture f(mass_kg);
    btRigidBody* box = f.world->body(1);
    const btTransform start = box->getWorldTransform();
    WristSensor sensor(*f.robot, Hand::kLeft, {}, f.world->time_s());
    MedianDerivativeFilter filter;
    double t_detect = -1;
    const double t_release = 3.5;
    while (f.world->time_s() < 5.0) {
      // Held in place until released (the hand settles and the filter fills meanwhile).
      if (f.world->time_s() < t_release) {
        box->setWorldTransform(start);
        box->setLinearVelocity(btVector3(0, 0, 0));
        box->setAngularVelocity(btVector3(0, 0, 0));
        box->setGravity(btVector3(0, 0, 0));
      } else {
        box->setGravity(btVector3(0, 0, -kG));
      }
      f.world->Step();
      if (const auto s = sensor.Update(f.world->time_s())) {
        filter.Push(s->value);
        if (filter.detected() && t_detect < 0) t_detect = f.world->time_s();
      }
    }
    EXPECT_TRUE(filter.detected()) << mass_kg << " kg: peak " << filter.peak();
    EXPECT_GT(t_detect, t_release);
    // Resting on the palm, not on the table.
    EXPECT_NEAR(f.world->X_WB(1).translation().z(), f.X_WP.translation().z() + 0.03, 0.01);
    const double rise_N = sensor.samples().back().force_down_N - sensor.samples()[100].force_down_N;
    EXPECT_NEAR(rise_N, mass_kg * kG, 0.05 * mass_kg * kG + 0.15);
    std::printf("SimWorld catch %.2f kg: peak f_hat %.3f, %.3f s after release, rise %.3f N\n",
                mass_kg, filter.peak(), t_detect - t_release, rise_N);
  }
}

}  // namespace
}  // namespace supportbench
