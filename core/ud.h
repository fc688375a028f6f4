// Uncertainty detection (paper §III-C): ground projections and the support area ratio.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// A convex polygon in the ground plane, counter-clockwise, in metres.
using Polygon2 = std::vector<Eigen::Vector2d>;

// A regular n-gon (for scenes and polygons built in code) of radius r about (cx, cy),
// counter-clockwise, its first vertex at angle phase (rad).
inline Polygon2 RegularPolygon(double cx, double cy, double r, int n, double phase = 0) {
  Polygon2 p;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n + phase;
    p.emplace_back(cx + r * std::cos(t), cy + r * std::sin(t));
  }
  return p;
}

// Orthonormal ground-plane axes (u, v) perpendicular to gravity, chosen deterministically
// from the gravity direction; (u, v, -g_hat) is right-handed.
void GroundAxes(const Eigen::Vector3d& gravity_W, Eigen::Vector3d* u_W, Eigen::Vector3d* v_W);

// Projection of a placed object onto the ground plane (perpendicular to gravity): the
// convex hull of the projected shape; round outlines use `sides` segments per circle.
Polygon2 ProjectToGround(const Object& object, const Eigen::Vector3d& gravity_W, int sides = 64);

// Area of a convex polygon (m^2).
double PolygonArea(const Polygon2& polygon);

// The paper's r_s = area(P_s) / area(P_A) with P_s the convex hull of the union of
// P_A ∩ P_C over the given supporters (CGAL polygon operations). 0 if none intersect.
double SupportAreaRatio(const Polygon2& p_a, const std::vector<Polygon2>& supporters);

// The intersections P_A ∩ P_C (each convex, possibly empty), for reuse across edges.
std::vector<Polygon2> IntersectWith(const Polygon2& p_a, const std::vector<Polygon2>& others);
// Area of the convex hull of the union of polygons, divided by area(p_a).
double HullAreaRatio(const Polygon2& p_a, const std::vector<const Polygon2*>& pieces);

}  // namespace supportbench
