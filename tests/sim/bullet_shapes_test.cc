// Bullet primitives of scene shapes: the primitive type, and outer extents equal to the
// shape's (a box's and a cylinder's kept when the margin changes, as the world and the robot
// set theirs).
#include "sim/bullet_shapes.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <gtest/gtest.h>

#include "sim/bullet_convert.h"

namespace supportbench {
namespace {

// The axis-aligned box of the shape at the identity pose, margin included.
Eigen::Vector3d HalfExtents(const btConvexShape& shape) {
  btVector3 lo, hi;
  shape.getAabb(btTransform::getIdentity(), lo, hi);
  return 0.5 * FromBt(hi - lo);
}

TEST(BulletShapes, PrimitivesKeepTheShapesOuterExtents) {
  const auto box = MakeBulletShape(Box{Eigen::Vector3d(0.1, 0.06, 0.02)});
  EXPECT_EQ(box->getShapeType(), BOX_SHAPE_PROXYTYPE);
  box->setMargin(0.001);
  EXPECT_TRUE(HalfExtents(*box).isApprox(Eigen::Vector3d(0.05, 0.03, 0.01), 1e-9))
      << HalfExtents(*box).transpose();

  const auto cylinder = MakeBulletShape(Cylinder{0.03, 0.08});
  EXPECT_EQ(cylinder->getShapeType(), CYLINDER_SHAPE_PROXYTYPE);
  cylinder->setMargin(0.002);
  EXPECT_TRUE(HalfExtents(*cylinder).isApprox(Eigen::Vector3d(0.03, 0.03, 0.04), 1e-9))
      << HalfExtents(*cylinder).transpose();

  const auto sphere = MakeBulletShape(Sphere{0.025});
  EXPECT_EQ(sphere->getShapeType(), SPHERE_SHAPE_PROXYTYPE);
  EXPECT_TRUE(HalfExtents(*sphere).isApprox(Eigen::Vector3d::Constant(0.025), 1e-9))
      << HalfExtents(*sphere).transpose();
}

}  // namespace
}  // namespace supportbench
