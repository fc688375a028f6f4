// Settling: a dropped scene comes to rest and passes the ground-truth rest check; objects
// that fall off the table, explode or never settle are named.
#include "sim/settle.h"

#include <gtest/gtest.h>

#include <string>

#include "scenes/scene_io.h"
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

TEST(SettleTest, ValidateNamesField) {
  SettleOptions options;
  options.max_s = -1;
  try {
    options.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_s = -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace supportbench
