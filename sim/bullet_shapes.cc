#include "sim/bullet_shapes.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "sim/bullet_convert.h"

namespace supportbench {

std::unique_ptr<btConvexShape> MakeBulletShape(const Shape& shape) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    return std::make_unique<btBoxShape>(ToBt(0.5 * box->size));
  }
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    return std::make_unique<btCylinderShapeZ>(
        btVector3(cyl->radius, cyl->radius, 0.5 * cyl->height));
  }
  return std::make_unique<btSphereShape>(std::get<Sphere>(shape).radius);
}

}  // namespace supportbench
