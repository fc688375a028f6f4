// Bullet collision primitives of the scene's shapes, shared by the sim world and the robot's
// multibody (robot depends on sim, not the reverse).
#pragma once

#include <BulletCollision/CollisionShapes/btConvexShape.h>

#include <memory>

#include "core/geometry.h"

namespace supportbench {

// A new Bullet primitive of `shape` in its body frame: a btBoxShape of half the box's size, a
// btCylinderShapeZ (axis along body z) or a btSphereShape. It has Bullet's default margin;
// callers set their own (box and cylinder keep their outer extents when it changes).
std::unique_ptr<btConvexShape> MakeBulletShape(const Shape& shape);

}  // namespace supportbench
