// RANSAC primitive fitting of one segment: boxes (the paper's variant of Garcia et al.'s
// fit that needs only two visible faces), cylinders (upright or lying) and spheres, a model
// choice by inlier fraction and residual, and the extension of boxes whose bottom is hidden
// down to the surface under them (paper §V-A: occlusion makes objects too small).
//
// World frame W with up = +z (gravity -z), metres. Deterministic: see segmentation.h.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// One segment's points with their unit normals (n_W may be empty for the sphere fit only).
struct SegmentPoints {
  std::vector<Eigen::Vector3d> p_W;
  std::vector<Eigen::Vector3d> n_W;
};

struct FitOptions {
  double distance_threshold_m = 0.004;  // RANSAC inlier distance
  int max_iterations = 500;             // RANSAC iterations per model
  // A box face needs this fraction of the segment's points (and at least min_face_points).
  double min_face_fraction = 0.06;
  int min_face_points = 20;
  double face_angle_tolerance_deg = 15;  // faces 2 and 3 must be this close to perpendicular
  double normal_distance_weight = 0.02;  // cylinder RANSAC (0.1 finds 17 % inliers)
  double min_radius_m = 0.005;
  double max_radius_m = 0.3;
  // Extents come from these quantiles of the points along each axis (robust to outliers).
  double extent_quantile = 0.005;
  // Scoring: a point is an inlier of a fitted shape if within score_threshold_m of its
  // surface and its normal within score_normal_deg of the surface normal there.
  double score_threshold_m = 0.005;
  double score_normal_deg = 30;
  // Fits whose inlier fractions differ by less than this are ranked by RMS residual.
  double score_tie_fraction = 0.03;
  // Round shapes must not be much larger than the points they explain.
  double max_size_over_spread = 1.3;
};

enum class PrimitiveKind { kBox, kCylinder, kSphere };
const char* PrimitiveKindName(PrimitiveKind kind);

// A fitted primitive: shape and pose, and how well it explains the segment.
struct PrimitiveFit {
  bool ok = false;
  PrimitiveKind kind = PrimitiveKind::kBox;
  Shape shape;
  Eigen::Vector3d position_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_WB = Eigen::Quaterniond::Identity();
  double inlier_fraction = 0;     // of the segment's points, by the scoring rule above
  double rms_m = 0;               // RMS surface distance, each clipped at 3 score thresholds
  int visible_faces = 0;          // boxes: planes found (1-3)
  double bottom_extension_m = 0;  // added by ExtendHiddenBottoms
  std::string why_not;            // if !ok: the reason

  Eigen::Isometry3d X_WB() const;
};

// Box by sequential RANSAC planes (first any plane, then planes perpendicular to it), the
// axes orthogonalized, extents from the faces' plane offsets and the points' quantiles.
PrimitiveFit FitBox(const SegmentPoints& segment, const FitOptions& options);
// Cylinder by SACMODEL_CYLINDER with normals; height from the points along the axis.
PrimitiveFit FitCylinder(const SegmentPoints& segment, const FitOptions& options);
// Sphere by SACMODEL_SPHERE.
PrimitiveFit FitSphere(const SegmentPoints& segment, const FitOptions& options);

// Fits all three and returns the best (highest inlier fraction; near-ties by RMS). `all`
// receives the three candidates (box, cylinder, sphere) if given.
PrimitiveFit FitBestPrimitive(const SegmentPoints& segment, const FitOptions& options,
                              std::vector<PrimitiveFit>* all = nullptr);

// The q-quantile of `values` by nearest rank (index round(q (n - 1)), clamped); 0 if empty.
double Quantile(std::vector<double> values, double q);

// Fraction of points explained and RMS residual of a shape at a pose (the scoring rule).
void ScoreFit(const SegmentPoints& segment, const FitOptions& options, PrimitiveFit* fit);

// Distance from p_W to the surface of a shape at X_WB, and the surface's unit normal at the
// nearest surface point (n_W may be null).
double SurfaceDistance(const Shape& shape, const Eigen::Isometry3d& X_WB,
                       const Eigen::Vector3d& p_W, Eigen::Vector3d* n_W = nullptr);

// The support plane under everything: n_W . p = offset_m, n_W up.
struct SupportPlane {
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
};

struct ExtensionOptions {
  double vertical_tolerance_deg = 15;  // a body axis this close to up counts as vertical
  double max_extension_m = 0.2;        // never extend further than this
  double min_gap_m = 0.002;            // smaller gaps are left alone
  double top_tolerance_m = 0.01;       // a surface may be this much above the bottom
  double min_overlap_m = 0.01;         // footprint overlap needed, in x and in y
};

// Boxes with a vertical axis and upright cylinders have hidden bottoms: each is extended
// down to the highest surface under its footprint (the table plane or the top of another
// fitted object), keeping its top. Returns how many were extended.
int ExtendHiddenBottoms(const SupportPlane& table, const ExtensionOptions& options,
                        std::vector<PrimitiveFit>* fits);

}  // namespace supportbench
