// The MuJoCo removal engine (sim/mujoco/mujoco_world.h): the model it builds (pair friction by
// Bullet's rule, buffers sized for the heap), that a full buffer and a body MuJoCo cannot take
// fail loudly, bit-identical reruns, and the removal ground truth it gives agreeing with
// Bullet's on every bundled scene.
#include "sim/mujoco/mujoco_world.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "tests/expect_throws.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

using testing::Names;

const std::string kBundled = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";

GroundTruthOptions InEngine(const RemovalEngine& engine) {
  GroundTruthOptions o;
  o.threads = 2;
  o.engine = engine;
  return o;
}

// Every bundled scene: MuJoCo's removal ground truth has Bullet's direct graph and R, at rest
// in both. (With MuJoCo's own box-box collider or its default contact softness fig3b and fig4
// do not; sim/README.md, "MuJoCo removal engine".)
TEST(MujocoWorldTest, BundledScenesAgreeWithBullet) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kBundled)) {
    if (entry.path().extension() != ".json") continue;
    const Scene scene = ReadSceneFile(entry.path().string());
    const GroundTruth bullet = ComputeGroundTruth(scene, InEngine(RemovalEngine{}));
    const GroundTruth mujoco = ComputeGroundTruth(scene, InEngine(MujocoEngine()));
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(bullet.at_rest()) << name;
    ASSERT_TRUE(mujoco.at_rest()) << name;
    EXPECT_EQ(Names(mujoco.direct), Names(bullet.direct)) << name;
    EXPECT_EQ(Names(mujoco.removal), Names(bullet.removal)) << name;
    EXPECT_GT(bullet.removal.num_edges(), 0) << name;
    ++scenes;
  }
  EXPECT_EQ(scenes, 8);
}

// One <pair> per pair with a moving side, its friction the geometric mean of the two (not
// MuJoCo's maximum), condim 6 with Bullet's combined rolling and spinning friction where a
// round shape takes part, no contact outside the pairs, and buffers sized from the count.
TEST(MujocoWorldTest, ModelUsesBulletsPairFrictionAndSizedBuffers) {
  Scene s = testing::CylinderPedestal();  // table, cyl, top
  s.objects[0].friction = 0.2;
  s.objects[1].friction = 0.8;
  s.objects[2].friction = 0.5;
  const WorldOptions options;
  const std::string mjcf = SceneToMjcf(s, options, {}, {});
  // table-cyl: sqrt(0.2 * 0.8) = 0.4; spinning and rolling 0.002 * sqrt(0.2) (the table has
  // none of its own).
  EXPECT_NE(mjcf.find("<pair geom1=\"g0\" geom2=\"g1\" condim=\"6\" friction=\"0.40000000000000002 "
                      "0.40000000000000002 0.000894"),
            std::string::npos)
      << mjcf;
  // table-top: two boxes, sqrt(0.2 * 0.5), no torsion.
  EXPECT_NE(mjcf.find("<pair geom1=\"g0\" geom2=\"g2\" condim=\"3\" friction=\"0.31622776601683794 "
                      "0.31622776601683794 0 0 0\""),
            std::string::npos)
      << mjcf;
  EXPECT_NE(mjcf.find("geom1=\"g1\" geom2=\"g2\""), std::string::npos);
  EXPECT_EQ(mjcf.find("contype=\"1\""), std::string::npos);
  const MujocoSizes sizes = MujocoSizesFor(2, 3);
  EXPECT_NE(mjcf.find("<size nconmax=\"" + std::to_string(sizes.nconmax) + "\" njmax=\"" +
                      std::to_string(sizes.njmax) + "\"/>"),
            std::string::npos)
      << mjcf;
  EXPECT_GE(MujocoSizesFor(15, 16).nconmax, kMujocoContactsPerBody * 15);
}

// Fifteen boxes in three courses of five touching their neighbours, the middle course shifted
// by a quarter box (each of its boxes on two below), the top one on the middle one: the
// buffers sized for 15 bodies hold every contact of the rest check with room to spare.
TEST(MujocoWorldTest, BuffersHoldAFifteenBoxWall) {
  Scene s;
  s.name = "wall15";
  s.objects.push_back(testing::MakeTable());
  for (int row = 0; row < 3; ++row) {
    for (int k = 0; k < 5; ++k) {
      const double x = -0.2 + 0.1 * k + (row > 0 ? 0.025 : 0.0);
      s.objects.push_back(testing::MakeBox("b" + std::to_string(row) + std::to_string(k), 0.1, 0.1,
                                           0.05, x, 0, 0.025 + 0.05 * row, 0.3));
    }
  }
  MujocoWorld world(s, WorldOptions{});
  for (int step = 0; step < 240; ++step) world.Step();
  EXPECT_GT(world.max_contacts_used(), 40);  // 15 on the table course, 4+ per box above
  EXPECT_LT(world.max_contacts_used(), world.sizes().nconmax / 2);
  EXPECT_LT(world.max_rows_used(), world.sizes().njmax / 2);
  for (int i = 1; i < static_cast<int>(s.objects.size()); ++i) {  // and the wall stands
    EXPECT_LT((world.X_WB(i).translation() - s.objects[i].position_WB).norm(), 1e-3) << i;
  }
}

// A buffer too small for the contacts is an error at the step that fills it, never a run
// that goes on without them.
TEST(MujocoWorldTest, FullContactBufferThrows) {
  MujocoWorld world(testing::Stack3(), WorldOptions{}, {}, {}, MujocoSizes{4, 24});
  EXPECT_THROWS_WITH(
      {
        for (int step = 0; step < 10; ++step) world.Step();
      },
      std::runtime_error, "contact");
}

// A dynamic body below MuJoCo's compiler minimum (a 0.1 mm grain of default mass: principal
// moment ~8e-18 kg m^2) is std::invalid_argument naming the object and the field; Bullet takes
// the same scene.
TEST(MujocoWorldTest, ShapeMujocoCannotTakeNamesTheObject) {
  const Scene s = testing::Stack3WithGrain();
  EXPECT_THROWS_WITH(MujocoWorld(s, WorldOptions{}), std::invalid_argument,
                     "object 'grain' (index 4): field 'shape': MuJoCo cannot simulate this sphere");
  EXPECT_THROWS_WITH(ComputeGroundTruth(s, InEngine(MujocoEngine())), std::invalid_argument,
                     "object 'grain'");
  EXPECT_NO_THROW(SimWorld(s, WorldOptions{}));
}

// Two worlds of one scene give bit-identical trajectories.
TEST(MujocoWorldTest, RunsAreBitIdentical) {
  const Scene s = ReadSceneFile(kBundled + "fig3c.json");
  std::vector<bool> include(s.objects.size(), true);
  include[1] = false;
  MujocoWorld a(s, WorldOptions{}, include), b(s, WorldOptions{}, include);
  for (int step = 0; step < 200; ++step) {
    a.Step();
    b.Step();
  }
  for (int i = 0; i < static_cast<int>(s.objects.size()); ++i) {
    EXPECT_EQ(a.X_WB(i).matrix(), b.X_WB(i).matrix()) << i;
  }
}

// Engine names: bullet, mujoco, and nothing else.
TEST(MujocoWorldTest, EngineNamed) {
  EXPECT_TRUE(EngineNamed("bullet").is_bullet());
  EXPECT_EQ(EngineNamed("mujoco").name, "mujoco");
  EXPECT_FALSE(EngineNamed("mujoco").local_removals);
  EXPECT_THROWS_WITH(EngineNamed("ode"), std::invalid_argument, "unknown engine 'ode'");
  GroundTruthOptions o = InEngine(MujocoEngine());
  o.local_removals = true;
  EXPECT_THROWS_WITH(o.Validate(), std::invalid_argument, "local_removals");
  EXPECT_EQ(MujocoVersion().substr(0, 3), "2.2");
}

}  // namespace
}  // namespace supportbench
