// Contacts between primitive objects: FCL broad and narrow phase plus an exact
// separating direction for each pair within the contact margin (paper §III-B).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

struct ContactOptions {
  // Objects whose distance is at most this are in contact (the paper's delta_c), metres.
  double margin_m = 0.01;
};

// Largest accepted contact margin (m). Far past any sensible delta_c (centimetres); beyond it
// the margin-grown boxes of the broad phase overflow (1e308 crashes FCL's AABB tree).
inline constexpr double kMaxContactMargin_m = 1000;

// One pair of objects within the contact margin.
struct Contact {
  int a = 0;  // scene index, a < b
  int b = 0;
  // Signed distance: > 0 gap, < 0 penetration depth (along normal_W), metres.
  double distance_m = 0;
  // Unit normal of the separating plane, pointing from a toward b, world frame.
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  // Witness points on a and b (deepest or nearest points along normal_W), world frame.
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  // A point on the separating plane (midway between the witness points), world frame.
  Eigen::Vector3d p_WPlane = Eigen::Vector3d::Zero();
};

// Separation of two placed shapes.
struct Separation {
  double distance_m = 0;                                // signed, as in Contact
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  // from first toward second
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
};

// Exact separating direction of two convex primitives from their support functions:
// the direction n maximising the gap -h_A(n) - h_B(-n) (the distance when apart, the
// negated penetration depth when overlapping). Box pairs use the 15 SAT axes exactly;
// pairs with round shapes add analytic candidates and refine on the sphere of directions.
// `hint_W`, if non-zero, is one more start (e.g. the line between FCL's nearest points).
Separation ComputeSeparation(const Shape& shape_a, const Eigen::Isometry3d& X_WA,
                             const Shape& shape_b, const Eigen::Isometry3d& X_WB,
                             const Eigen::Vector3d& hint_W = Eigen::Vector3d::Zero());

// Whether two placed shapes come closer than margin_m (or overlap), from FCL collision and
// GJK distance (to ~0.2 mm on round shapes). For clearance checks: microseconds per pair,
// where ComputeSeparation's direction search on shapes apart can take milliseconds.
bool WithinDistance(const Shape& shape_a, const Eigen::Isometry3d& X_WA, const Shape& shape_b,
                    const Eigen::Isometry3d& X_WB, double margin_m);

// Every pair of scene objects within the margin, sorted by (a, b). Uses an FCL dynamic
// AABB tree over boxes inflated by the margin and FCL signed distance on exact primitives.
std::vector<Contact> ComputeContacts(const Scene& scene, const ContactOptions& options);

}  // namespace supportbench
