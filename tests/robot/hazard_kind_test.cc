// Hazard kinds (robot/hazard_kind.h) on small scenes built here, one per rule, and on the
// bundled counterweight lift (A overhangs C, held down by B).
#include "robot/hazard_kind.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/robot/robot_fixtures.h"

namespace supportbench {
namespace {

using testing::BundledScene;  // tests/robot/robot_fixtures.h
using testing::StaticTable;   // tests/robot/robot_fixtures.h

constexpr double kPi = 3.14159265358979323846;

// A dynamic box of size (x, y, z) m centred at p, turned by `tilt_rad` about +x_W.
Object BoxAt(const std::string& id, const Eigen::Vector3d& size, const Eigen::Vector3d& p,
             double tilt_rad = 0) {
  Object o;
  o.id = id;
  o.shape = Box{size};
  o.position_WB = p;
  o.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()));
  o.mass_kg = 0.2;
  return o;
}

// The table: a static 1 x 1 x 0.04 m slab whose top is z = 0 (StaticTable).
Scene WithTable(std::vector<Object> objects) {
  Scene s;
  s.objects.push_back(StaticTable(1, 1, 0.04));
  for (Object& o : objects) s.objects.push_back(std::move(o));
  return s;
}

// S (index 2) on top of T (index 1): stacked, whatever S's tilt.
TEST(HazardKind, StackedWhenSRestsOnT) {
  const Scene s = WithTable(
      {BoxAt("T", {0.1, 0.1, 0.1}, {0, 0, 0.05}), BoxAt("S", {0.06, 0.06, 0.06}, {0.01, 0, 0.13})});
  EXPECT_EQ(ClassifyHazard(s, 2, 1), HazardKind::kStacked);
  EXPECT_STREQ(HazardKindName(ClassifyHazard(s, 2, 1)), "stacked");
}

// A board with one end on the table, leaning 30 degrees against the cube T: leaning; the
// same board lying flat beside T is not.
TEST(HazardKind, LeaningWhenSIsTilted) {
  const double tilt = 30.0 * kPi / 180.0;
  // Board 0.2 long along y, 0.02 thick; its lower end on the table.
  const double half = 0.1;
  const Eigen::Vector3d centre(0, 0.1 - half * std::cos(tilt), half * std::sin(tilt) + 0.01);
  const Scene s = WithTable(
      {BoxAt("T", {0.1, 0.1, 0.12}, {0, 0.16, 0.06}), BoxAt("S", {0.08, 0.2, 0.02}, centre, tilt)});
  EXPECT_NEAR(TiltFromLevel_deg(s.objects[2]), 30.0, 1e-9);
  EXPECT_EQ(ClassifyHazard(s, 2, 1), HazardKind::kLeaning);
  const Scene flat = WithTable({BoxAt("T", {0.1, 0.1, 0.12}, {0, 0.16, 0.06}),
                                BoxAt("S", {0.08, 0.2, 0.02}, {0, -0.05, 0.01})});
  EXPECT_EQ(ClassifyHazard(flat, 2, 1), HazardKind::kOther);
}

// A board over a cube whose centre of mass lies beyond the cube's edge, held by T on its
// other end: overhanging. Over two cubes with the centre of mass between them (inside their
// support polygon, not over either footprint): not overhanging.
TEST(HazardKind, OverhangingWhenTheCentreOfMassIsOffTheSupport) {
  const Object cube = BoxAt("C", {0.1, 0.1, 0.1}, {0, -0.1, 0.05});
  const Object board = BoxAt("S", {0.08, 0.4, 0.02}, {0, 0.05, 0.11});
  const Object weight = BoxAt("T", {0.06, 0.06, 0.06}, {0, -0.1, 0.15});
  EXPECT_EQ(ClassifyHazard(WithTable({weight, cube, board}), 3, 1), HazardKind::kOverhanging);
  const Object far_cube = BoxAt("D", {0.1, 0.1, 0.1}, {0, 0.2, 0.05});
  EXPECT_EQ(ClassifyHazard(WithTable({weight, cube, board, far_cube}), 3, 1), HazardKind::kOther);
  // T itself never counts as a supporter: with T taken for C, nothing supports the board.
  EXPECT_EQ(ClassifyHazard(WithTable({weight, cube, board}), 3, 2), HazardKind::kOverhanging);
}

// Cylinders tilt from vertical or from lying down; spheres never lean.
TEST(HazardKind, TiltOfRoundShapes) {
  Object c;
  c.shape = Cylinder{0.03, 0.1};
  c.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(TiltFromLevel_deg(c), 0.0, 1e-9);
  c.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(TiltFromLevel_deg(c), 0.3 * 180 / kPi, 1e-9);
  Object ball;
  ball.shape = Sphere{0.04};
  ball.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
  EXPECT_EQ(TiltFromLevel_deg(ball), 0.0);
}

// The paper's counterweight: A overhangs C towards +y, and B on A's C end holds it.
TEST(HazardKind, TheBundledCounterweightIsOverhanging) {
  const Scene scene = BundledScene("vl_counterweight");
  EXPECT_EQ(ClassifyHazard(scene, scene.IndexOf("A"), scene.IndexOf("B")),
            HazardKind::kOverhanging);
}

}  // namespace
}  // namespace supportbench
