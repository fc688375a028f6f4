// PCL side of the perception pipeline (one translation unit with fitting.cc: PCL is costly
// to compile). Every RANSAC here uses PCL's default constant seed (12345).
#include "perception/segmentation.h"

#include <pcl/console/print.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "perception/pcl_util.h"

namespace supportbench {
namespace {

// Largest first; ties by smallest first index, so the order is deterministic.
void SortBySize(std::vector<std::vector<int>>* groups) {
  for (auto& g : *groups) std::sort(g.begin(), g.end());
  std::sort(groups->begin(), groups->end(), [](const auto& a, const auto& b) {
    if (a.size() != b.size()) return a.size() > b.size();
    return a.front() < b.front();
  });
}

}  // namespace

std::vector<Eigen::Vector3d> EstimateNormals(const std::vector<Eigen::Vector3d>& p_W,
                                             const std::vector<Eigen::Vector3d>& p_WView,
                                             double radius_m) {
  QuietPcl();
  std::vector<Eigen::Vector3d> n_W(p_W.size(), Eigen::Vector3d::UnitZ());
  if (p_W.empty()) return n_W;
  auto cloud = ToCloud(p_W);
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  // PCA normal per point over its radius neighbourhood (what pcl::NormalEstimation computes,
  // point by point, so in parallel: the tree's searches are const), then flipped toward its
  // camera. Each point's result depends on nothing else: the same for any thread count.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, p_W.size(), 512),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      pcl::Indices neighbours;
                      std::vector<float> sqr_distances;
                      Eigen::Vector4f plane;
                      float curvature = 0;
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const Eigen::Vector3d to_view = (p_WView[i] - p_W[i]).normalized();
                        Eigen::Vector3d n = to_view;
                        if (tree->radiusSearch(static_cast<pcl::index_t>(i), radius_m, neighbours,
                                               sqr_distances) > 0 &&
                            pcl::computePointNormal(*cloud, neighbours, plane, curvature)) {
                          const Eigen::Vector3d m = plane.head<3>().cast<double>();
                          if (m.allFinite() && m.norm() >= 0.5) n = m.normalized();
                          if (n.dot(to_view) < 0) n = -n;
                        }
                        n_W[i] = n;
                      }
                    });
  return n_W;
}

PlaneFit FitSupportPlane(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& up_W,
                         double max_tilt_deg, double threshold_m, int max_iterations,
                         int min_inliers) {
  QuietPcl();
  PlaneFit fit;
  if (static_cast<int>(p_W.size()) < std::max(3, min_inliers)) return fit;
  // RANSAC on planes whose normal is within max_tilt_deg of up, refined by least squares.
  FoundPlane plane;
  if (!RansacPlane(ToCloud(p_W), nullptr, pcl::SACMODEL_PERPENDICULAR_PLANE, up_W.normalized(),
                   max_tilt_deg * M_PI / 180.0, threshold_m, max_iterations, min_inliers, &plane)) {
    return fit;
  }
  // n . p = offset with n along up.
  Eigen::Vector3d n = plane.n_W;
  double offset = plane.offset_m;
  if (n.dot(up_W) < 0) {
    n = -n;
    offset = -offset;
  }
  fit.found = true;
  fit.n_W = n;
  fit.offset_m = offset;
  fit.inliers = std::move(plane.inliers);
  return fit;
}

std::map<std::uint32_t, std::uint32_t> MergeSmallSegments(
    const std::map<std::uint32_t, std::uint32_t>& segment_of_supervoxel,
    const std::multimap<std::uint32_t, std::uint32_t>& supervoxel_adjacency, int max_small_size) {
  // Name every segment by its smallest supervoxel (the map iterates in label order).
  std::map<std::uint32_t, std::uint32_t> name_of_segment;
  std::map<std::uint32_t, std::uint32_t> out;  // supervoxel -> segment name
  std::map<std::uint32_t, int> size;           // segment name -> supervoxels
  for (const auto& [supervoxel, segment] : segment_of_supervoxel) {
    const std::uint32_t name = name_of_segment.emplace(segment, supervoxel).first->second;
    out[supervoxel] = name;
    ++size[name];
  }
  std::map<std::uint32_t, std::set<std::uint32_t>> neighbours;
  for (const auto& [a, b] : supervoxel_adjacency) {
    const auto ia = out.find(a), ib = out.find(b);
    if (ia == out.end() || ib == out.end() || ia->second == ib->second) continue;
    neighbours[ia->second].insert(ib->second);
    neighbours[ib->second].insert(ia->second);
  }
  // Small segments with a neighbour, fewest supervoxels first (ties: smallest name).
  std::set<std::pair<int, std::uint32_t>> small;
  for (const auto& [name, count] : size) {
    if (count <= max_small_size && neighbours.count(name)) small.insert({count, name});
  }
  std::map<std::uint32_t, std::uint32_t> joined;  // merged segment -> the one it joined
  while (!small.empty()) {
    const auto [count, name] = *small.begin();
    small.erase(small.begin());
    std::set<std::uint32_t> around = std::move(neighbours[name]);
    neighbours.erase(name);
    // The neighbour of most supervoxels; the set's order breaks ties by the smallest name.
    std::uint32_t into = *around.begin();
    for (std::uint32_t m : around) {
      if (size[m] > size[into]) into = m;
    }
    small.erase({size[into], into});
    size[into] += count;
    size.erase(name);
    for (std::uint32_t m : around) {
      neighbours[m].erase(name);
      if (m != into) {
        neighbours[m].insert(into);
        neighbours[into].insert(m);
      }
    }
    joined[name] = into;
    if (size[into] <= max_small_size && !neighbours[into].empty()) {
      small.insert({size[into], into});
    }
  }
  for (auto& [supervoxel, name] : out) {
    for (auto it = joined.find(name); it != joined.end(); it = joined.find(name)) {
      name = it->second;
    }
  }
  return out;
}

std::vector<std::vector<int>> SegmentLccp(const std::vector<Eigen::Vector3d>& p_W,
                                          const std::vector<Eigen::Vector3d>& n_W,
                                          const LccpOptions& options) {
  QuietPcl();
  using PointT = pcl::PointXYZRGBA;
  std::vector<std::vector<int>> out;
  if (p_W.size() < 10) return out;
  // Supervoxels over the points with their (camera-oriented) normals; no colour.
  auto cloud = std::make_shared<pcl::PointCloud<PointT>>();
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  cloud->resize(p_W.size());
  normals->resize(p_W.size());
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    (*cloud)[i].getVector3fMap() = p_W[i].cast<float>();
    (*cloud)[i].rgba = 0xff808080u;
    (*normals)[i].getNormalVector3fMap() = n_W[i].cast<float>();
    (*normals)[i].curvature = 0;
  }
  pcl::SupervoxelClustering<PointT> super(static_cast<float>(options.voxel_m),
                                          static_cast<float>(options.seed_m));
  super.setUseSingleCameraTransform(false);
  super.setInputCloud(cloud);
  super.setNormalCloud(normals);
  super.setColorImportance(static_cast<float>(options.color_importance));
  super.setSpatialImportance(static_cast<float>(options.spatial_importance));
  super.setNormalImportance(static_cast<float>(options.normal_importance));
  std::map<std::uint32_t, pcl::Supervoxel<PointT>::Ptr> clusters;
  super.extract(clusters);
  if (clusters.empty()) return out;
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  super.getSupervoxelAdjacency(adjacency);

  // Merge supervoxels across convex edges; concave edges (between touching objects) cut.
  pcl::LCCPSegmentation<PointT> lccp;
  lccp.setConcavityToleranceThreshold(static_cast<float>(options.concavity_tolerance_deg));
  lccp.setSanityCheck(true);
  lccp.setSmoothnessCheck(true, static_cast<float>(options.voxel_m),
                          static_cast<float>(options.seed_m),
                          static_cast<float>(options.smoothness_threshold));
  lccp.setKFactor(static_cast<std::uint32_t>(options.k_factor));
  // 0: PCL's own small-segment merge is off. It visits the graph's vertices in heap-address
  // order (boost::setS), so which fragment joined which changed from run to run.
  lccp.setMinSegmentSize(0);
  lccp.setInputSupervoxels(clusters, adjacency);
  lccp.segment();
  std::map<std::uint32_t, std::uint32_t> segment_of_supervoxel;
  lccp.getSupervoxelToSegmentMap(segment_of_supervoxel);
  const std::map<std::uint32_t, std::uint32_t> final_segment =
      MergeSmallSegments(segment_of_supervoxel, adjacency, options.min_segment_size);

  // Group the input points by final segment (getLabeledCloud keeps the input order and
  // labels each point with its supervoxel, 0 for none).
  pcl::PointCloud<pcl::PointXYZL>::Ptr labeled = super.getLabeledCloud();
  std::map<std::uint32_t, std::vector<int>> by_label;
  const std::size_t n = std::min(labeled->size(), p_W.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = final_segment.find((*labeled)[i].label);
    if (it == final_segment.end()) continue;
    by_label[it->second].push_back(static_cast<int>(i));
  }
  for (auto& [label, indices] : by_label) out.push_back(std::move(indices));
  SortBySize(&out);
  return out;
}

}  // namespace supportbench
