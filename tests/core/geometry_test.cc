// Shape helpers of core/geometry.h: ShrunkBy moves every face inward by the inset and keeps
// each dimension at least 0.5 mm.
#include "core/geometry.h"

#include <gtest/gtest.h>

namespace supportbench {
namespace {

TEST(Geometry, ShrunkByMovesEveryFaceInward) {
  const Shape box = ShrunkBy(Box{Eigen::Vector3d(0.1, 0.05, 0.02)}, 0.001);
  EXPECT_TRUE(std::get<Box>(box).size.isApprox(Eigen::Vector3d(0.098, 0.048, 0.018)));
  const Shape cylinder = ShrunkBy(Cylinder{0.03, 0.08}, 0.002);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(cylinder).radius, 0.028);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(cylinder).height, 0.076);
  EXPECT_DOUBLE_EQ(std::get<Sphere>(ShrunkBy(Sphere{0.04}, 0.001)).radius, 0.039);
  // Zero inset: the same shape.
  EXPECT_TRUE(std::get<Box>(ShrunkBy(Box{Eigen::Vector3d(0.1, 0.05, 0.02)}, 0.0))
                  .size.isApprox(Eigen::Vector3d(0.1, 0.05, 0.02)));
}

// The static mask follows the objects by scene index; an empty scene has an empty mask.
TEST(Geometry, StaticMaskIsIsStaticByIndex) {
  Scene scene;
  EXPECT_TRUE(scene.StaticMask().empty());
  for (const bool is_static : {false, true, false, true}) {
    scene.objects.push_back(MakeObject("o" + std::to_string(scene.objects.size()), Sphere{0.01},
                                       Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                                       is_static));
  }
  EXPECT_EQ(scene.StaticMask(), (std::vector<bool>{false, true, false, true}));
}

TEST(Geometry, ShrunkByKeepsHalfAMillimetre) {
  const Shape thin = ShrunkBy(Box{Eigen::Vector3d(0.1, 0.05, 0.001)}, 0.001);
  EXPECT_DOUBLE_EQ(std::get<Box>(thin).size.z(), 0.0005);
  EXPECT_DOUBLE_EQ(std::get<Sphere>(ShrunkBy(Sphere{0.001}, 0.002)).radius, 0.0005);
  const Shape flat = ShrunkBy(Cylinder{0.0008, 0.0015}, 0.001);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(flat).radius, 0.0005);
  EXPECT_DOUBLE_EQ(std::get<Cylinder>(flat).height, 0.0005);
}

}  // namespace
}  // namespace supportbench
