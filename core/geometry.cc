#include "core/geometry.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/overloaded.h"

namespace supportbench {

const char* ShapeTypeName(const Shape& shape) {
  return std::visit(
      Overloaded{[](const Box&) { return "box"; }, [](const Cylinder&) { return "cylinder"; },
                 [](const Sphere&) { return "sphere"; }},
      shape);
}

double ShapeVolume(const Shape& shape) {
  return std::visit(
      Overloaded{[](const Box& b) { return b.size.prod(); },
                 [](const Cylinder& c) { return M_PI * c.radius * c.radius * c.height; },
                 [](const Sphere& s) { return 4.0 / 3.0 * M_PI * std::pow(s.radius, 3); }},
      shape);
}

double ShapeBoundingRadius(const Shape& shape) {
  return std::visit(
      Overloaded{[](const Box& b) { return 0.5 * b.size.norm(); },
                 [](const Cylinder& c) { return std::hypot(c.radius, 0.5 * c.height); },
                 [](const Sphere& s) { return s.radius; }},
      shape);
}

Shape ShrunkBy(const Shape& shape, double inset_m) {
  constexpr double kMin_m = 0.0005;
  return std::visit(
      Overloaded{
          [&](const Box& b) -> Shape {
            return Box{(b.size - Eigen::Vector3d::Constant(2 * inset_m)).cwiseMax(kMin_m)};
          },
          [&](const Cylinder& c) -> Shape {
            return Cylinder{std::max(kMin_m, c.radius - inset_m),
                            std::max(kMin_m, c.height - 2 * inset_m)};
          },
          [&](const Sphere& s) -> Shape { return Sphere{std::max(kMin_m, s.radius - inset_m)}; }},
      shape);
}

Eigen::Vector3d ShapeSupportPoint(const Shape& shape, const Eigen::Vector3d& n_B) {
  return std::visit(
      Overloaded{// Corner in the octant of n; ties (n_i == 0) pick the face centre.
                 [&](const Box& b) -> Eigen::Vector3d {
                   Eigen::Vector3d p;
                   for (int i = 0; i < 3; ++i) {
                     p[i] = n_B[i] > 0 ? 0.5 * b.size[i] : (n_B[i] < 0 ? -0.5 * b.size[i] : 0.0);
                   }
                   return p;
                 },
                 // Rim point: radial direction of n, cap chosen by the sign of n_z.
                 [&](const Cylinder& c) -> Eigen::Vector3d {
                   const double rho = std::hypot(n_B.x(), n_B.y());
                   Eigen::Vector3d p = Eigen::Vector3d::Zero();
                   if (rho > 0) {
                     p.x() = c.radius * n_B.x() / rho;
                     p.y() = c.radius * n_B.y() / rho;
                   }
                   p.z() = n_B.z() > 0 ? 0.5 * c.height : (n_B.z() < 0 ? -0.5 * c.height : 0.0);
                   return p;
                 },
                 [&](const Sphere& s) -> Eigen::Vector3d {
                   const double norm = n_B.norm();
                   return norm > 0 ? Eigen::Vector3d(s.radius * n_B / norm)
                                   : Eigen::Vector3d::Zero();
                 }},
      shape);
}

double ShapeSupport(const Shape& shape, const Eigen::Vector3d& n_B) {
  return std::visit(Overloaded{[&](const Box& b) { return 0.5 * b.size.dot(n_B.cwiseAbs()); },
                               [&](const Cylinder& c) {
                                 return c.radius * std::hypot(n_B.x(), n_B.y()) +
                                        0.5 * c.height * std::abs(n_B.z());
                               },
                               [&](const Sphere& s) { return s.radius * n_B.norm(); }},
                    shape);
}

Eigen::Isometry3d Object::X_WB() const {
  // Readers normalise; a non-unit quaternion here would scale every shape.
  SUPPORTBENCH_ASSERT(std::abs(orientation_WB.squaredNorm() - 1) < 1e-9);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = orientation_WB.toRotationMatrix();
  X.translation() = position_WB;
  return X;
}

int Scene::IndexOf(const std::string& id) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<bool> Scene::StaticMask() const {
  std::vector<bool> out;
  out.reserve(objects.size());
  for (const Object& o : objects) out.push_back(o.is_static);
  return out;
}

Scene TransformScene(const Scene& scene, const Eigen::Isometry3d& X_NW) {
  Scene out = scene;
  const Eigen::Quaterniond q_NW(X_NW.linear());
  out.gravity_W = X_NW.linear() * scene.gravity_W;
  for (Object& o : out.objects) {
    o.position_WB = X_NW * o.position_WB;
    o.orientation_WB = (q_NW * o.orientation_WB).normalized();
  }
  return out;
}

}  // namespace supportbench
