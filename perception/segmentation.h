// Point-cloud operations of the perception pipeline that need PCL, behind a PCL-free
// interface (Eigen vectors in, indices out): normals, the table plane, Euclidean clusters
// and the default segmentation of touching objects (LCCP on supervoxels).
//
// All points are in the world frame W, metres. Randomness: PCL's RANSAC draws from its own
// boost::mt19937 seeded with the constant 12345 (SampleConsensus(model, random = false)),
// never std::rand, so every result here is a pure function of its input.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

namespace supportbench {

// Unit normals by PCA over the neighbours within radius_m; normal i is flipped to face
// p_WView[i] (the camera that saw point i). Points with < 3 neighbours get the direction
// to their camera.
std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& p_W,
                                             const std::vector<Eigen::Vector3d>& p_WView,
                                             double radius_m);

// A plane n_W . p = offset_m with unit n_W, and its RANSAC inliers.
struct PlaneFit {
  bool found = false;
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  std::vector<int> inliers;
  // Signed height of p above the plane.
  double Height(const Eigen::Vector3d& p) const { return n_W.dot(p) - offset_m; }
};

// The largest plane whose normal is within max_tilt_deg of up_W (RANSAC, then least squares
// on the inliers); n_W points along up_W. found = false if it has < min_inliers points.
PlaneFit FitSupportPlane(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& up_W,
                         double max_tilt_deg, double threshold_m, int max_iterations,
                         int min_inliers);

// Euclidean clusters (connected by neighbours at most tolerance_m apart), largest first (ties:
// the smaller first index), each in index order and >= min_size. Throws
// std::invalid_argument for a tolerance <= 0 or a non-finite point.
std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3d>& p_W,
                                                double tolerance_m, int min_size);

// LCCP (locally convex connected patches) over supervoxels: touching convex objects meet at
// concave edges and come out as separate segments.
struct LccpOptions {
  // Defaults tuned on 10 generated piles (bench_perception_bench, SUPPORTBENCH_PERCEPTION_LCCP):
  // finer supervoxels and the extended convexity check separate more touching objects, at
  // the price of fragments that PerceptionOptions::min_lccp_segment_points then drops.
  double voxel_m = 0.004;       // supervoxel voxel resolution
  double seed_m = 0.012;        // supervoxel seed resolution
  double color_importance = 0;  // depth only
  double spatial_importance = 1;
  double normal_importance = 4;
  double concavity_tolerance_deg = 8;  // edges more concave than this cut segments
  double smoothness_threshold = 0.1;
  int k_factor = 1;          // 1: extended convexity check, 0: plain
  int min_segment_size = 3;  // in supervoxels (smaller ones merge into neighbours)
};

// Segments of the points (indices into p_W), largest first; points no supervoxel took are
// left out. A pure function of its input: PCL's own small-segment merge is not used (it
// walks a graph whose vertices are ordered by heap address, so its result changed from run
// to run); MergeSmallSegments does that step instead.
// The small-segment merge of LCCP, independent of how segments are numbered. Input: the
// segment of every supervoxel (supervoxel label -> any segment number) and the supervoxel
// adjacency (pairs of supervoxel labels). A segment is named by its smallest supervoxel
// label. While a segment of at most max_small_size supervoxels has a neighbour, the one of
// fewest supervoxels (ties: the smallest name) joins its neighbour of most supervoxels
// (ties: the smallest name). Returns supervoxel label -> name of its final segment.
std::map<std::uint32_t, std::uint32_t> MergeSmallSegments(
    const std::map<std::uint32_t, std::uint32_t>& segment_of_supervoxel,
    const std::multimap<std::uint32_t, std::uint32_t>& supervoxel_adjacency, int max_small_size);

std::vector<std::vector<int>> SegmentLccp(const std::vector<Eigen::Vector3d>& p_W,
                                          const std::vector<Eigen::Vector3d>& n_W,
                                          const LccpOptions& options);

}  // namespace supportbench
