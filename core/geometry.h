// Shapes, poses and scenes: the value types every part of supportbench shares.
//
// Units are SI (metres, kilograms, seconds) unless a name says otherwise.
// Frames follow the monogram convention: X_WB is the pose of body frame B in
// world frame W, p_BoBcm_B the centre of mass of B from B's origin, in B.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace supportbench {

// A box centred on its body origin; `size` holds the full extents along x, y, z.
struct Box {
  Eigen::Vector3d size{1, 1, 1};
};

// A cylinder centred on its body origin with its axis along body z.
struct Cylinder {
  double radius = 1;
  double height = 1;
};

// A sphere centred on its body origin.
struct Sphere {
  double radius = 1;
};

// The closed set of primitive shapes.
using Shape = std::variant<Box, Cylinder, Sphere>;

// Name of a shape's type as written in scene files: "box", "cylinder", "sphere".
const char* ShapeTypeName(const Shape& shape);

// Volume of a shape in m^3.
double ShapeVolume(const Shape& shape);

// Radius of the smallest sphere about the body origin that contains the shape.
double ShapeBoundingRadius(const Shape& shape);

// The shape with every face moved inward by inset_m (>= 0), each dimension kept at least
// 0.5 mm: a contact test with it finds penetration deeper than inset_m, not resting contact.
Shape ShrunkBy(const Shape& shape, double inset_m);

// Support function h(n) = max over points x of the shape (in body frame) of x.n,
// for a direction n_B given in the body frame (need not be unit length).
double ShapeSupport(const Shape& shape, const Eigen::Vector3d& n_B);

// The point of the shape (body frame) that attains ShapeSupport in direction n_B.
Eigen::Vector3d ShapeSupportPoint(const Shape& shape, const Eigen::Vector3d& n_B);

// Density used for a default mass when a scene gives none (kg/m^3).
inline constexpr double kDefaultDensity = 500.0;
inline constexpr double kDefaultFriction = 0.5;

// One rigid object of a scene. `orientation_WB` is always unit length.
struct Object {
  std::string id;
  Shape shape;
  Eigen::Vector3d position_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_WB = Eigen::Quaterniond::Identity();
  double mass_kg = 0;                                   // > 0 for dynamic objects
  Eigen::Vector3d p_BoBcm_B = Eigen::Vector3d::Zero();  // centre of mass in body frame
  double friction = kDefaultFriction;
  bool is_static = false;

  // Pose of the body in the world.
  Eigen::Isometry3d X_WB() const;
};

// An object of `shape` at p_WB turned by q_WB (normalized); a dynamic one gets the default
// density's mass, a static one none. For scenes built in code (tests, benchmarks, examples).
inline Object MakeObject(const std::string& id, Shape shape, const Eigen::Vector3d& p_WB,
                         const Eigen::Quaterniond& q_WB = Eigen::Quaterniond::Identity(),
                         bool is_static = false) {
  Object o;
  o.id = id;
  o.shape = std::move(shape);
  o.position_WB = p_WB;
  o.orientation_WB = q_WB.normalized();
  o.is_static = is_static;
  o.mass_kg = is_static ? 0.0 : kDefaultDensity * ShapeVolume(o.shape);
  return o;
}

// A scene: objects resting under gravity. Immutable description; simulators copy it.
struct Scene {
  std::string name;
  Eigen::Vector3d gravity_W{0, 0, -9.81};
  std::vector<Object> objects;
  std::optional<std::uint64_t> seed;  // the generator seed that produced it, if any

  // Index of the object with this id, or -1.
  int IndexOf(const std::string& id) const;
  // is_static of every object, by scene index: the objects a robot cannot move
  // (core/actions.h CheckAction's mask).
  std::vector<bool> StaticMask() const;
};

// Applies a rigid motion X_NW to every object and rotates gravity along (frame change W -> N).
Scene TransformScene(const Scene& scene, const Eigen::Isometry3d& X_NW);

}  // namespace supportbench
