// What the PCL translation units (segmentation.cc, fitting.cc) share: PCL's console chatter
// off, conversions to PCL clouds, and one RANSAC plane. Include only from PCL translation
// units: the public perception headers stay PCL-free.
#pragma once

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

// Debian's PCL (like FCL and KDL) is built for plain x86-64 without the sanitizers, so its
// Eigen hands glibc's malloc and free through as they are (EIGEN_MALLOC_ALREADY_ALIGNED).
// Clouds cross the library boundary both ways and the dynamic linker picks one copy of each
// inline Eigen allocator function for the whole process, so ours must do the same: -mavx
// or -march=native (32-byte alignment), or -fsanitize=address without the definition the
// top-level CMakeLists.txt then adds, would switch our side to Eigen's offset handmade
// blocks, and PCL would free() pointers that malloc() never returned.
static_assert(EIGEN_MALLOC_ALREADY_ALIGNED,
              "Eigen's heap layout must match Debian's PCL: see perception/pcl_util.h");

namespace supportbench {

// PCL's verbosity set once, process-wide, on first use: its RANSAC prints "Sample points too
// similar" to stderr; results say why a fit failed instead.
inline void QuietPcl() {
  static const bool once = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)once;
}

inline pcl::PointCloud<pcl::PointXYZ>::Ptr ToCloud(const std::vector<Eigen::Vector3d>& p_W) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(p_W.size());
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    (*cloud)[i].getVector3fMap() = p_W[i].cast<float>();
  }
  return cloud;
}

inline pcl::PointCloud<pcl::Normal>::Ptr ToNormals(const std::vector<Eigen::Vector3d>& n_W) {
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  normals->resize(n_W.size());
  for (std::size_t i = 0; i < n_W.size(); ++i) {
    (*normals)[i].getNormalVector3fMap() = n_W[i].cast<float>();
    (*normals)[i].curvature = 0;
  }
  return normals;
}

// A plane n_W . p = offset_m (n_W unit) and the indices of its inliers.
struct FoundPlane {
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
  double offset_m = 0;
  std::vector<int> inliers;
};

// One RANSAC plane (PCL's constant seed), refined by least squares on its inliers, among
// `indices` of `cloud` (all points if null): any plane (SACMODEL_PLANE), or constrained by
// `axis` within eps_rad (SACMODEL_PARALLEL_PLANE: normal perpendicular to axis;
// SACMODEL_PERPENDICULAR_PLANE: normal along axis). False if fewer than min_inliers.
inline bool RansacPlane(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                        const std::vector<int>* indices, pcl::SacModel model,
                        const Eigen::Vector3d& axis, double eps_rad, double threshold_m,
                        int max_iterations, int min_inliers, FoundPlane* out) {
  QuietPcl();
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(model);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(threshold_m);
  seg.setMaxIterations(max_iterations);
  if (model != pcl::SACMODEL_PLANE) {
    seg.setAxis(axis.cast<float>());
    seg.setEpsAngle(eps_rad);
  }
  seg.setInputCloud(cloud);
  if (indices) seg.setIndices(std::make_shared<pcl::Indices>(indices->begin(), indices->end()));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  if (static_cast<int>(inliers.indices.size()) < min_inliers || coefficients.values.size() != 4) {
    return false;
  }
  const Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  const double norm = n.norm();
  if (!(norm > 0)) return false;
  out->n_W = n / norm;
  out->offset_m = -coefficients.values[3] / norm;
  out->inliers.assign(inliers.indices.begin(), inliers.indices.end());
  return true;
}

}  // namespace supportbench
