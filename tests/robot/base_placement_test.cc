// Where the robot stands (robot/base_placement.h): behind the table and the heap, never inside.
#include "robot/base_placement.h"

#include <gtest/gtest.h>

#include "core/geometry.h"
#include "robot/robot_description.h"

namespace supportbench {
namespace {

Object Table(double size_x_m, double size_y_m) {
  return MakeObject("table", Box{Eigen::Vector3d(size_x_m, size_y_m, 0.04)},
                    Eigen::Vector3d(0, 0, -0.02), Eigen::Quaterniond::Identity(), true);
}

Scene SceneOf(std::vector<Object> objects) {
  Scene s;
  s.objects = std::move(objects);
  return s;
}

// The constant is armar.urdf's pedestal: the front face of base_link's collision box.
TEST(BasePlacement, PedestalFrontIsTheUrdfsBaseBox) {
  const RobotDescription d = LoadRobotDescription(DefaultRobotUrdfPath());
  const std::vector<CollisionShape>* shapes = d.CollisionShapes(d.urdf->getRoot()->name);
  ASSERT_NE(shapes, nullptr);
  double front = -1e9;
  for (const CollisionShape& c : *shapes) {
    front = std::max(
        front, c.X_LS.translation().x() +
                   ShapeSupport(c.shape, c.X_LS.linear().transpose() * Eigen::Vector3d::UnitX()));
  }
  EXPECT_NEAR(front, kPedestalFront_m, 1e-12);
}

// On the 1 m table the default pose is flush with the near edge: it stays; a smaller table
// never pulls the robot forward.
TEST(BasePlacement, DefaultPoseStaysAtTheOneMetreTableAndNeverMovesForward) {
  const Eigen::Isometry3d X_WB = DefaultRobotBasePose();
  for (double size : {1.0, 0.8}) {
    const Eigen::Isometry3d placed = StandBehind(SceneOf({Table(size, size)}), X_WB);
    EXPECT_TRUE(placed.isApprox(X_WB, 1e-12)) << size << " m table";
  }
}

// A 1.6 m table's near edge is at x = -0.8: the pedestal's front goes there.
TEST(BasePlacement, ALargerTablePushesTheRobotBack) {
  const Eigen::Isometry3d placed = StandBehind(SceneOf({Table(1.6, 1.1)}), DefaultRobotBasePose());
  EXPECT_NEAR(placed.translation().x(), -0.8 - kPedestalFront_m, 1e-12);
  EXPECT_NEAR(placed.translation().y(), 0.0, 1e-12);
  EXPECT_TRUE(placed.linear().isApprox(Eigen::Matrix3d::Identity()));
}

// An object hanging over the near edge of the 1 m table, tilted, counts by its nearest point;
// a floor below the table-top plane does not count.
TEST(BasePlacement, AnObjectPastTheEdgeCountsAndAFloorDoesNot) {
  const Eigen::Quaterniond tilted(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  Object board = MakeObject("board", Box{Eigen::Vector3d(0.2, 0.1, 0.02)},
                            Eigen::Vector3d(-0.48, 0.1, 0.01), tilted);
  const double near_x = board.position_WB.x() -
                        ShapeSupport(board.shape, tilted.inverse() * -Eigen::Vector3d::UnitX());
  ASSERT_LT(near_x, -0.5);
  Object floor = MakeObject("floor", Box{Eigen::Vector3d(4, 4, 0.1)}, Eigen::Vector3d(0, 0, -0.8),
                            Eigen::Quaterniond::Identity(), true);
  const Eigen::Isometry3d placed =
      StandBehind(SceneOf({Table(1, 1), board, floor}), DefaultRobotBasePose());
  EXPECT_NEAR(placed.translation().x(), near_x - kPedestalFront_m, 1e-12);
}

// A robot facing +y steps back along -y, keeping its x and its orientation.
TEST(BasePlacement, StepsBackTheWayItFaces) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = Eigen::Vector3d(0.1, -0.6, 0);
  const Eigen::Isometry3d placed = StandBehind(SceneOf({Table(1.0, 1.4)}), X_WB);
  EXPECT_NEAR(placed.translation().x(), 0.1, 1e-12);
  EXPECT_NEAR(placed.translation().y(), -0.7 - kPedestalFront_m, 1e-12);
  EXPECT_TRUE(placed.linear().isApprox(X_WB.linear()));
}

// The four stands of a 1.6 x 1.1 m table (the recipe groups'), in the order tried: behind the
// near edge facing +x as StandBehind puts it, across the far edge facing -x, at the left end
// (+y) facing -y and at the right end (-y) facing +y, each pedestal front on its edge.
TEST(BasePlacement, StandsOnEachSideOfTheTableFacingIt) {
  const std::vector<Stand> stands = Stands(SceneOf({Table(1.6, 1.1)}), DefaultRobotBasePose());
  ASSERT_EQ(stands.size(), static_cast<std::size_t>(kStandCount));
  const double back = kPedestalFront_m;
  const struct {
    const char* name;
    Eigen::Vector3d p_WB, forward_W;
  } expected[] = {{"behind", {-0.8 - back, 0, 0}, Eigen::Vector3d::UnitX()},
                  {"far side", {0.8 + back, 0, 0}, -Eigen::Vector3d::UnitX()},
                  {"left side", {0, 0.55 + back, 0}, -Eigen::Vector3d::UnitY()},
                  {"right side", {0, -0.55 - back, 0}, Eigen::Vector3d::UnitY()}};
  for (int k = 0; k < kStandCount; ++k) {
    EXPECT_EQ(stands[k].name, expected[k].name);
    EXPECT_LT((stands[k].X_WB.translation() - expected[k].p_WB).norm(), 1e-12)
        << expected[k].name << ": " << stands[k].X_WB.translation().transpose();
    EXPECT_NEAR((stands[k].X_WB.linear() * Eigen::Vector3d::UnitX() - expected[k].forward_W).norm(),
                0.0, 1e-12)
        << expected[k].name;
    // Upright: the base's z stays the world's.
    EXPECT_NEAR(
        (stands[k].X_WB.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0,
        1e-12);
  }
  // The first stand is StandBehind's pose.
  EXPECT_TRUE(stands[0].X_WB.isApprox(
      StandBehind(SceneOf({Table(1.6, 1.1)}), DefaultRobotBasePose()), 1e-12));
}

// An object over the far edge moves only the far stand back, by its overhang.
TEST(BasePlacement, AnObjectPastOneEdgeMovesOnlyThatStand) {
  Object board = MakeObject("board", Box{Eigen::Vector3d(0.2, 0.1, 0.02)},
                            Eigen::Vector3d(0.55, 0.0, 0.01));  // 5 cm past x = 0.5
  const std::vector<Stand> plain = Stands(SceneOf({Table(1, 1)}), DefaultRobotBasePose());
  const std::vector<Stand> over = Stands(SceneOf({Table(1, 1), board}), DefaultRobotBasePose());
  EXPECT_NEAR(over[1].X_WB.translation().x(), 0.65 + kPedestalFront_m, 1e-12);
  EXPECT_NEAR(plain[1].X_WB.translation().x(), 0.6, 1e-12);
  for (int k : {0, 2, 3}) EXPECT_TRUE(over[k].X_WB.isApprox(plain[k].X_WB, 1e-12)) << k;
}

}  // namespace
}  // namespace supportbench
