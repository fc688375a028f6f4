// Perception: a scene folder's depth images and camera poses back to a Scene of primitive
// shapes (paper §III intro). Steps: back-project every view and register it in the world
// frame; voxel-downsample; crop to the workspace around the point the cameras look at;
// find the table plane (RANSAC, normal near up) and keep what stands above the table
// region; segment (LCCP on supervoxels, or the label images: `oracle`); fit one primitive
// per segment; extend hidden bottoms; the table becomes a static box whose top is the plane.
//
// Only depth, cameras (and, for `oracle`, labels) are read; never the true scene.json.
// World frame W, up = +z (the perceived scene's gravity is (0, 0, -9.81)), metres.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "perception/fitting.h"
#include "perception/segmentation.h"
#include "scenes/image_io.h"

namespace supportbench {

enum class SegmentationMethod { kPcl, kOracle };
// "pcl" or "oracle"; throws std::invalid_argument naming the value otherwise.
SegmentationMethod ParseSegmentationMethod(const std::string& name);
const char* SegmentationMethodName(SegmentationMethod method);

struct PerceptionOptions {
  SegmentationMethod segmentation = SegmentationMethod::kPcl;
  double voxel_m = 0.003;           // downsampling grid
  double workspace_radius_m = 1.0;  // horizontal crop around the cameras' look-at point
  double workspace_height_m = 1.0;  // crop this far above and below it
  double normal_radius_m = 0.01;
  // Table plane: RANSAC threshold, tilt allowed from up, and the clearance above it below
  // which points count as table.
  double table_threshold_m = 0.006;
  double table_max_tilt_deg = 10;
  double table_clearance_m = 0.007;
  double max_object_height_m = 0.8;  // above the table
  double table_margin_m = 0.02;      // objects may overhang the table points by this
  double table_thickness_m = 0.1;
  double default_table_extent_m = 1.0;  // if too few table points to measure it
  // Segments: each keeps its largest Euclidean component (gaps > cluster_tolerance_m split),
  // and is dropped if smaller than min_segment_points.
  double cluster_tolerance_m = 0.012;
  int min_segment_points = 40;
  int min_lccp_segment_points = 200;  // LCCP fragments (pieces of faces) are dropped below this
  // LCCP fragment repair: a segment smaller than merge_max_fragment_points or fitted with an
  // inlier fraction below merge_min_inlier_fraction merges into an adjacent segment of at
  // least min_lccp_segment_points if one
  // primitive fits the union with inlier fraction >= merge_min_inlier_fraction and at least
  // the parts' (size-weighted) fraction minus merge_tolerance. Fits on merge_fit_points.
  bool merge_fragments = true;
  int merge_max_fragment_points = 600;
  double merge_min_inlier_fraction = 0.8;
  double merge_tolerance = 0.03;
  int merge_fit_points = 600;
  int merge_min_fit_points = 50;  // smaller segments count as unfitted (fraction 0)
  int max_fit_points = 1200;      // larger segments are subsampled (every k-th point) for fitting
  LccpOptions lccp;
  FitOptions fit;
  ExtensionOptions extension;
  double density_kg_m3 = kDefaultDensity;  // perceived objects' mass = density * volume
  // Threads for normals and fitting (0: all cores); results are the same for any count.
  int threads = 0;
  // Throws std::invalid_argument naming the field and value if not usable.
  void Validate() const;
};

// What perception did with one segment.
struct SegmentReport {
  int num_points = 0;
  int oracle_label = -1;  // the label image value of an oracle segment
  PrimitiveFit fit;       // fit.ok = false: dropped (fit.why_not)
  int object_index = -1;  // index into PerceptionResult::scene.objects, -1 if dropped
};

struct PerceptionResult {
  SegmentationMethod segmentation = SegmentationMethod::kPcl;  // what made the segments
  Scene scene;  // objects[0] is the table ("table"); the others "p0", "p1", ...
  PlaneFit table_plane;
  std::vector<SegmentReport> segments;
  int num_points_registered = 0;  // valid depth pixels of all views
  int num_points_downsampled = 0;
  int num_points_above_table = 0;
  double seconds = 0;
  // Wall time of each stage, in pipeline order.
  std::vector<std::pair<std::string, double>> stage_seconds;
  std::vector<std::pair<std::string, double>> stage_cpu_seconds;  // process CPU time
};

// Perceives from already-read views (labels needed for kOracle).
PerceptionResult Perceive(const RenderedViews& views, const PerceptionOptions& options,
                          const std::string& scene_name);

// Reads SCENE_DIR's scene_camera.json, depth/ (and label/ for kOracle) and perceives.
// Throws InputError naming the file for missing or inconsistent inputs.
PerceptionResult PerceiveSceneDir(const std::string& scene_dir, const PerceptionOptions& options);

}  // namespace supportbench
