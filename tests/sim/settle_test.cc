// Settling: a dropped scene comes to rest and passes the ground-truth rest check; objects
// that fall off the table, explode or never settle are named.
#include "sim/settle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scenes/scene_io.h"
#include "tests/expect_throws.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

// A stack dropped from 3 cm above its resting heights settles, and the stored result is at
// rest: the rest check of the ground truth moves nothing.
TEST(SettleTest, DroppedStackComesToRest) {
  Scene scene = testing::Stack3();
  for (std::size_t i = 1; i < scene.objects.size(); ++i)
    scene.objects[i].position_WB.z() += 0.03 * i;
  SettleOptions options;
  const SettleResult result = SettleToRest(scene, options);
  ASSERT_EQ(result.status, SettleStatus::kSettled) << OffenderList(scene, result.offenders);
  EXPECT_GE(result.rounds, 1);
  EXPECT_TRUE(CheckRest(result.scene, options.gt).empty());
  // The boxes sit on each other: C's bottom on B's top, within a millimetre.
  const double c_bottom = result.scene.objects[3].position_WB.z() - 0.05;
  const double b_top = result.scene.objects[2].position_WB.z() + 0.05;
  EXPECT_NEAR(c_bottom, b_top, 1e-3);
  // Ids, shapes and masses are kept; only poses change.
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_EQ(result.scene.objects[i].id, scene.objects[i].id);
    EXPECT_EQ(result.scene.objects[i].mass_kg, scene.objects[i].mass_kg);
  }
}

// A box beside the table falls off it and is named.
TEST(SettleTest, OffTableNamesTheObject) {
  Scene scene = testing::Stack3();
  scene.objects.push_back(testing::MakeBox("stray", 0.05, 0.05, 0.05, 0.8, 0, 0.1, 0.2));
  const SettleResult result = SettleToRest(scene, SettleOptions{});
  EXPECT_EQ(result.status, SettleStatus::kOffTable);
  EXPECT_EQ(OffenderList(scene, result.offenders), "stray");
}

// Settling keeps what rests low on a tilted slab: B, held by the post, lies 15 cm below the
// slab's top corner but above the slab's lowest point, so it is on the table, not off it (the
// rule the ground truth uses, LowestStaticPoint).
TEST(SettleTest, AnObjectLowOnATiltedSlabIsNotOffTheTable) {
  const Scene scene = testing::TiltedSlabWithPost();
  ASSERT_LT(scene.objects[1].position_WB.z(), LowestStaticTop(scene) - kFellOff_m);
  SettleOptions options;
  const SettleResult result = SettleToRest(scene, options);
  EXPECT_EQ(result.status, SettleStatus::kSettled) << OffenderList(scene, result.offenders);
  EXPECT_LT((result.scene.objects[1].position_WB - scene.objects[1].position_WB).norm(), 2e-3);
}

// A scene that is still moving at max_s is not settled, and the moving objects are named.
TEST(SettleTest, NotSettledInTime) {
  Scene scene = testing::Stack3();
  scene.objects[3].position_WB.z() += 0.5;  // C is still falling after 0.1 s
  SettleOptions options;
  options.min_s = 0;
  options.quiet_s = 0.05;
  options.max_s = 0.1;
  const SettleResult result = SettleToRest(scene, options);
  EXPECT_EQ(result.status, SettleStatus::kNotSettled);
  EXPECT_EQ(OffenderList(scene, result.offenders), "C");
}

// Exploding: an object thrown faster than the limit.
TEST(SettleTest, ExplodedIsNamed) {
  Scene scene = testing::Stack3();
  scene.objects[3].position_WB.z() += 0.5;
  SettleOptions options;
  options.explode_speed_mps = 1.0;  // C passes 1 m/s after 5 cm of fall
  const SettleResult result = SettleToRest(scene, options);
  EXPECT_EQ(result.status, SettleStatus::kExploded);
  EXPECT_EQ(OffenderList(scene, result.offenders), "C");
}

// A sphere on a 3 degree ramp that ends in a wall: it rolls about 80 mm, then rests against
// the wall. Poses as placed: the sphere 1 mm above the ramp, 80 mm up from the wall's face.
Scene RampIntoWall() {
  const Eigen::Quaterniond R_WR(Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d p_WR(0, 0, 0.1);  // ramp centre; its +x end is the lower one
  auto on_ramp = [&](Object o, const Eigen::Vector3d& p_RO) {
    o.position_WB = p_WR + R_WR * p_RO;
    o.orientation_WB = R_WR;
    return o;
  };
  Object ramp = testing::MakeBox("ramp", 0.6, 0.3, 0.04, 0, 0, 0, 0);
  ramp.is_static = true;
  Object wall = testing::MakeBox("wall", 0.02, 0.3, 0.1, 0, 0, 0, 0);
  wall.is_static = true;
  Object ball = testing::MakeBox("ball", 0, 0, 0, 0, 0, 0, 0.2);
  ball.shape = Sphere{0.04};
  Scene s;
  s.name = "ramp_into_wall";
  s.objects = {testing::MakeTable(), on_ramp(ramp, Eigen::Vector3d(0, 0, 0)),
               on_ramp(wall, Eigen::Vector3d(0.29, 0, 0.07)),
               on_ramp(ball, Eigen::Vector3d(0.16, 0, 0.061))};
  return s;
}

// A heap that holds still over the horizon is kept as it is, after one round.
TEST(SettleTest, HoldOverHorizonKeepsAStillScene) {
  const Scene scene = ParseScene(SceneToJson(SettleToRest(testing::Stack3(), {}).scene), "stack");
  const SettleResult held = HoldOverHorizon(scene, 4.0, 3, SettleOptions{});
  ASSERT_EQ(held.status, SettleStatus::kSettled) << OffenderList(scene, held.offenders);
  EXPECT_EQ(held.rounds, 1);
  EXPECT_EQ(SceneToJson(held.scene), SceneToJson(scene));
}

// An object that moves during the horizon fails the round; the next round starts where it
// got to. With one round allowed the rolling ball is named; with two it comes to rest at the
// wall and the scene returned is the one that held.
TEST(SettleTest, HoldOverHorizonGoesOnFromWhereItCrept) {
  const Scene scene = RampIntoWall();
  const SettleResult once = HoldOverHorizon(scene, 2.0, 1, SettleOptions{});
  EXPECT_EQ(once.status, SettleStatus::kNotAtRest);
  EXPECT_EQ(OffenderList(scene, once.offenders), "ball");

  const SettleResult held = HoldOverHorizon(scene, 2.0, 3, SettleOptions{});
  ASSERT_EQ(held.status, SettleStatus::kSettled) << OffenderList(scene, held.offenders);
  EXPECT_EQ(held.rounds, 2);
  const double rolled_m = (held.scene.objects[3].position_WB - scene.objects[3].position_WB).norm();
  EXPECT_GT(rolled_m, 0.07);
  EXPECT_LT(rolled_m, 0.09);
  EXPECT_TRUE(CheckRest(held.scene, SettleOptions{}.gt).empty());
}

TEST(SettleTest, HoldOverHorizonRejectsABadHorizon) {
  EXPECT_THROW(HoldOverHorizon(testing::Stack3(), 0, 1, SettleOptions{}), std::invalid_argument);
  EXPECT_THROW(HoldOverHorizon(testing::Stack3(), 1, 0, SettleOptions{}), std::invalid_argument);
}

// MovedObjects: past either threshold, dynamic objects only, in scene order.
TEST(SettleTest, MovedObjectsListsWhatPassedEitherThreshold) {
  const Scene before = testing::Stack3();
  Scene after = before;
  after.objects[0].position_WB.x() += 1.0;  // the static table: never listed
  after.objects[1].position_WB.x() += 0.009;
  after.objects[2].orientation_WB = Eigen::AngleAxisd(6 * M_PI / 180, Eigen::Vector3d::UnitZ());
  after.objects[3].position_WB.z() -= 0.011;
  const std::vector<ObjectMove> moved = MovedObjects(before, after, 10.0, 5.0);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0].index, 2);
  EXPECT_NEAR(moved[0].turn_deg, 6.0, 1e-9);
  EXPECT_EQ(moved[1].index, 3);
  EXPECT_NEAR(moved[1].move_mm, 11.0, 1e-9);
  after.objects.pop_back();
  EXPECT_THROW(MovedObjects(before, after, 10.0, 5.0), std::invalid_argument);
}

TEST(SettleTest, ValidateNamesField) {
  SettleOptions options;
  options.max_s = -1;
  try {
    options.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("settle max_s must be in (0, 600] seconds, got -1"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace supportbench

namespace supportbench {
namespace {

// Past the time limit settling stops at its next step and says which round it was in.
TEST(SettleTest, APassedDeadlineStopsWithTheRound) {
  SettleOptions options;
  options.gt.deadline = Deadline::After(1e-6);
  while (!options.gt.deadline.Passed()) {
  }
  Scene dropped = testing::Stack3();
  for (Object& o : dropped.objects) {
    if (!o.is_static) o.position_WB.z() += 0.02;
  }
  EXPECT_THROWS_WITH(SettleToRest(dropped, options), DeadlineExceeded,
                     "stopped at the time limit of 1e-06 s after 0 of at most 4 rounds",
                     "round 1 stopped while settling");
}

// Progress reports simulated seconds, rising, within SettleBound_s.
TEST(SettleTest, ProgressRisesWithinTheBound) {
  SettleOptions options;
  Scene dropped = testing::Stack3();
  for (Object& o : dropped.objects) {
    if (!o.is_static) o.position_WB.z() += 0.02;
  }
  std::vector<double> seen;
  const SettleResult r = SettleToRest(dropped, options, [&](double s) { seen.push_back(s); });
  ASSERT_EQ(r.status, SettleStatus::kSettled);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_NEAR(seen.back(), r.simulated_s, 1e-9);
  EXPECT_LE(seen.back(), SettleBound_s(options));
}

}  // namespace
}  // namespace supportbench
