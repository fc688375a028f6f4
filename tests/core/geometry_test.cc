// core/geometry.h: shape names, volumes, bounding radii and support functions against their
// closed forms; ShrunkBy moves every face inward by the inset and keeps each dimension at least
// 0.5 mm; object poses, scene look-ups and rigid transforms of whole scenes.
#include "core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(Geometry, NamesVolumesAndBoundingRadiiAreTheClosedForms) {
  const Shape box = Box{Eigen::Vector3d(0.1, 0.05, 0.02)};
  const Shape cylinder = Cylinder{0.03, 0.08};
  const Shape sphere = Sphere{0.04};
  EXPECT_STREQ(ShapeTypeName(box), "box");
  EXPECT_STREQ(ShapeTypeName(cylinder), "cylinder");
  EXPECT_STREQ(ShapeTypeName(sphere), "sphere");
  EXPECT_DOUBLE_EQ(ShapeVolume(box), 0.1 * 0.05 * 0.02);
  EXPECT_DOUBLE_EQ(ShapeVolume(cylinder), M_PI * 0.03 * 0.03 * 0.08);
  EXPECT_DOUBLE_EQ(ShapeVolume(sphere), 4.0 / 3.0 * M_PI * 0.04 * 0.04 * 0.04);
  EXPECT_DOUBLE_EQ(ShapeBoundingRadius(box), 0.5 * std::sqrt(0.01 + 0.0025 + 0.0004));
  EXPECT_DOUBLE_EQ(ShapeBoundingRadius(cylinder), std::hypot(0.03, 0.04));
  EXPECT_DOUBLE_EQ(ShapeBoundingRadius(sphere), 0.04);
}

// The support point lies on the shape, attains the support value n . p, and no point of the
// shape (sampled in its volume) lies farther along n. Checked over random directions.
TEST(Geometry, SupportPointAttainsTheSupportAndBoundsTheShape) {
  const std::vector<Shape> shapes = {Box{Eigen::Vector3d(0.1, 0.05, 0.02)}, Cylinder{0.03, 0.08},
                                     Sphere{0.04}};
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto inside = [](const Shape& shape, const Eigen::Vector3d& p) {
    return std::visit(
        [&](const auto& s) -> bool {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, Box>) {
            return (p.cwiseAbs() - 0.5 * s.size).maxCoeff() <= 1e-12;
          } else if constexpr (std::is_same_v<T, Cylinder>) {
            return std::hypot(p.x(), p.y()) <= s.radius + 1e-12 &&
                   std::abs(p.z()) <= 0.5 * s.height + 1e-12;
          } else {
            return p.norm() <= s.radius + 1e-12;
          }
        },
        shape);
  };
  for (const Shape& shape : shapes) {
    const double r = ShapeBoundingRadius(shape);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d n_B(normal(rng), normal(rng), normal(rng));
      const Eigen::Vector3d p_B = ShapeSupportPoint(shape, n_B);
      EXPECT_TRUE(inside(shape, p_B)) << ShapeTypeName(shape) << " " << p_B.transpose();
      EXPECT_NEAR(ShapeSupport(shape, n_B), n_B.dot(p_B), 1e-12) << ShapeTypeName(shape);
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d q_B = r * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
        if (inside(shape, q_B)) {
          EXPECT_LE(n_B.dot(q_B), ShapeSupport(shape, n_B) + 1e-12);
        }
      }
    }
  }
  // Zero components: a box picks the face centre, a cylinder the axis.
  EXPECT_TRUE(
      ShapeSupportPoint(shapes[0], Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_TRUE(ShapeSupportPoint(shapes[1], -Eigen::Vector3d::UnitZ())
                  .isApprox(Eigen::Vector3d(0, 0, -0.04)));
}

// X_WB maps body points by the orientation, then the position; IndexOf finds ids by scene
// index or -1.
TEST(Geometry, PoseAndIndexOf) {
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Object o = MakeObject("a", Sphere{0.01}, Eigen::Vector3d(1, 2, 3), q_WB, false);
  EXPECT_TRUE((o.X_WB() * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3)));
  Scene scene;
  scene.objects = {o, MakeObject("b", Sphere{0.01}, Eigen::Vector3d::Zero(),
                                 Eigen::Quaterniond::Identity(), true)};
  EXPECT_EQ(scene.IndexOf("a"), 0);
  EXPECT_EQ(scene.IndexOf("b"), 1);
  EXPECT_EQ(scene.IndexOf("c"), -1);
}

// A rigid transform of the scene moves every object and rotates gravity with it, so relative
// poses and the angle between gravity and each body axis are kept.
TEST(Geometry, TransformSceneMovesObjectsAndGravityTogether) {
  Scene scene;
  scene.objects = {
      MakeObject("a", Box{Eigen::Vector3d(0.1, 0.1, 0.1)}, Eigen::Vector3d(0.2, 0, 0.05),
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())), false),
      MakeObject("b", Sphere{0.02}, Eigen::Vector3d(-0.1, 0.3, 0.1), Eigen::Quaterniond::Identity(),
                 false)};
  Eigen::Isometry3d X_NW = Eigen::Isometry3d::Identity();
  X_NW.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_NW.translation() = Eigen::Vector3d(0.5, -1, 2);
  const Scene moved = TransformScene(scene, X_NW);
  EXPECT_TRUE(moved.gravity_W.isApprox(X_NW.linear() * scene.gravity_W));
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    EXPECT_TRUE(moved.objects[i].X_WB().isApprox(X_NW * scene.objects[i].X_WB()));
    EXPECT_NEAR(moved.objects[i].orientation_WB.norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR((moved.objects[0].position_WB - moved.objects[1].position_WB).norm(),
              (scene.objects[0].position_WB - scene.objects[1].position_WB).norm(), 1e-12);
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
