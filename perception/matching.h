// Matching perceived objects to the true ones and the fit errors of each match.
//
// Assignment: Hungarian (Kuhn-Munkres, O(n^3)) on centroid distances between dynamic
// objects; a pair is admissible if its centroids are within gate_m, or if each centroid lies
// inside the other object's shape (3D overlap; large boards whose visible part is shifted).
// Matched perceived objects take the true id; the others become "unmatched_K". The
// perceived table (static) takes the id of the largest true static object.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// Minimum-cost assignment of rows to columns of a rectangular cost matrix (rows x cols).
// Entries that are +infinity are forbidden. Returns, per row, its column or -1 (when there
// are more rows than columns, or only forbidden entries remain). Throws
// std::invalid_argument for NaN or negative infinity entries.
std::vector<int> HungarianAssignment(const Eigen::MatrixXd& cost);

struct MatchOptions {
  double gate_m = 0.05;
  bool overlap_gate = true;  // also admit pairs whose centroids lie in each other's shape
};

// Errors of one perceived object against its true object.
struct FitErrors {
  double centre_mm = 0;
  Eigen::Vector3d extent_mm = Eigen::Vector3d::Zero();  // |sorted extents difference|
  double mean_extent_mm = 0;
  // Symmetry-aware orientation error: boxes modulo the 24 rotations of the cube, cylinders
  // by axis up to sign; none for spheres or differing shape types.
  std::optional<double> orientation_deg;
  bool same_type = true;
};

// Full extents of a shape in its body frame (box size; cylinder 2r, 2r, h; sphere 2r).
Eigen::Vector3d ShapeExtents(const Shape& shape);
FitErrors ComputeFitErrors(const Object& true_object, const Object& perceived);

struct MatchPair {
  int true_index = -1;       // into the true scene's objects
  int perceived_index = -1;  // into the perceived scene's objects
  FitErrors errors;
};

struct MatchResult {
  double gate_m = 0;                     // MatchOptions::gate_m the match was made with
  std::vector<MatchPair> pairs;          // dynamic objects, in perceived order
  std::vector<int> unmatched_true;       // dynamic true objects without a match
  std::vector<int> unmatched_perceived;  // dynamic perceived objects without a match
  int table_true_index = -1;             // true static object the table matched, if any
  int num_true_dynamic = 0;
  int num_perceived_dynamic = 0;
  double matched_fraction() const {
    return num_true_dynamic == 0 ? 1.0 : double(pairs.size()) / num_true_dynamic;
  }
};

MatchResult MatchObjects(const Scene& true_scene, const Scene& perceived,
                         const MatchOptions& options);

// Renames the perceived objects by the match: true ids, "unmatched_K" for the rest.
Scene ApplyMatchIds(const Scene& true_scene, const Scene& perceived, const MatchResult& match);

}  // namespace supportbench
