// Primitive fitting by RANSAC (PCL sample_consensus) and the hidden-bottom extension.
// PCL's RANSAC is seeded with its constant 12345 (SampleConsensus(model, random = false)).
#include "perception/fitting.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "core/enum_names.h"
#include "perception/pcl_util.h"

namespace supportbench {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMinThickness_m = 0.005;

// Largest dimension of the points' world bounding box.
double Spread(const std::vector<Eigen::Vector3d>& p_W) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : p_W) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return p_W.empty() ? 0 : (hi - lo).maxCoeff();
}

// Axis-aligned half extents of a shape at a rotation, in the world frame.
Eigen::Vector3d WorldHalfExtents(const Shape& shape, const Eigen::Matrix3d& R_WB) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    return R_WB.cwiseAbs() * (0.5 * box->size);
  }
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    const Eigen::Vector3d a = R_WB.col(2);
    Eigen::Vector3d h;
    for (int i = 0; i < 3; ++i) {
      h[i] = std::abs(a[i]) * 0.5 * cyl->height +
             cyl->radius * std::sqrt(std::max(0.0, 1 - a[i] * a[i]));
    }
    return h;
  }
  return Eigen::Vector3d::Constant(std::get<Sphere>(shape).radius);
}

// True if p_W is inside the shape (grown by margin_m).
bool InsideShape(const Shape& shape, const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_W,
                 double margin_m) {
  const Eigen::Vector3d q = X_WB.inverse() * p_W;
  if (const auto* box = std::get_if<Box>(&shape)) {
    return (q.cwiseAbs() - 0.5 * box->size).maxCoeff() <= margin_m;
  }
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    return std::hypot(q.x(), q.y()) <= cyl->radius + margin_m &&
           std::abs(q.z()) <= 0.5 * cyl->height + margin_m;
  }
  return q.norm() <= std::get<Sphere>(shape).radius + margin_m;
}

// Reorders box axes so body z is the axis nearest world up (pointing up) and body x the
// one nearest world x, right-handed; sizes follow.
void CanonicalBoxAxes(Eigen::Matrix3d* R, Eigen::Vector3d* size) {
  int kz = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs((*R)(2, k)) > std::abs((*R)(2, kz))) kz = k;
  }
  const int k1 = (kz + 1) % 3, k2 = (kz + 2) % 3;
  const int kx = std::abs((*R)(0, k1)) >= std::abs((*R)(0, k2)) ? k1 : k2;
  const int ky = kx == k1 ? k2 : k1;
  Eigen::Vector3d z = R->col(kz), x = R->col(kx);
  if (z.z() < 0) z = -z;
  if (x.x() < 0) x = -x;
  Eigen::Matrix3d out;
  out.col(0) = x;
  out.col(1) = z.cross(x);
  out.col(2) = z;
  *size = Eigen::Vector3d((*size)[kx], (*size)[ky], (*size)[kz]);
  *R = out;
}

PrimitiveFit Failed(PrimitiveKind kind, std::string why) {
  PrimitiveFit fit;
  fit.kind = kind;
  fit.ok = false;
  fit.why_not = std::move(why);
  return fit;
}

}  // namespace

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const std::size_t k = std::min(
      values.size() - 1, static_cast<std::size_t>(std::floor(q * (values.size() - 1) + 0.5)));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// The names of PrimitiveKind, one table both ways (core/enum_names.h).
constexpr EnumNames<PrimitiveKind, 3> kPrimitiveKindNames{"primitive kind",
                                                          {{{PrimitiveKind::kBox, "box"},
                                                            {PrimitiveKind::kCylinder, "cylinder"},
                                                            {PrimitiveKind::kSphere, "sphere"}}}};

const char* PrimitiveKindName(PrimitiveKind kind) { return kPrimitiveKindNames.Name(kind); }

Eigen::Isometry3d PrimitiveFit::X_WB() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = orientation_WB.normalized().toRotationMatrix();
  X.translation() = position_WB;
  return X;
}

double SurfaceDistance(const Shape& shape, const Eigen::Isometry3d& X_WB,
                       const Eigen::Vector3d& p_W, Eigen::Vector3d* n_W) {
  const Eigen::Vector3d q = X_WB.inverse() * p_W;
  Eigen::Vector3d n_B = Eigen::Vector3d::UnitZ();
  double dist = 0;
  if (const auto* box = std::get_if<Box>(&shape)) {
    // Outside: distance to the clamped point; inside: to the nearest face.
    const Eigen::Vector3d h = 0.5 * box->size;
    const Eigen::Vector3d dq = q.cwiseAbs() - h;
    if (dq.maxCoeff() > 0) {
      const Eigen::Vector3d clamped = q.cwiseMax(-h).cwiseMin(h);
      n_B = q - clamped;
      dist = n_B.norm();
      n_B /= dist;
    } else {
      int k = 0;
      dq.maxCoeff(&k);
      dist = -dq[k];
      n_B = Eigen::Vector3d::Unit(k) * (q[k] >= 0 ? 1.0 : -1.0);
    }
  } else if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    // Radial and cap distances; corners combine both.
    const double rr = std::hypot(q.x(), q.y());
    const Eigen::Vector3d radial =
        rr > 1e-12 ? Eigen::Vector3d(q.x() / rr, q.y() / rr, 0) : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d axial = Eigen::Vector3d::UnitZ() * (q.z() >= 0 ? 1.0 : -1.0);
    const double dl = rr - cyl->radius;
    const double dc = std::abs(q.z()) - 0.5 * cyl->height;
    if (dl > 0 && dc > 0) {
      dist = std::hypot(dl, dc);
      n_B = (dl * radial + dc * axial) / dist;
    } else if (dl > 0 || dc > 0) {
      dist = std::max(dl, dc);
      n_B = dl > dc ? radial : axial;
    } else {
      dist = std::min(-dl, -dc);
      n_B = -dl < -dc ? radial : axial;
    }
  } else {
    const double r = std::get<Sphere>(shape).radius;
    const double len = q.norm();
    dist = std::abs(len - r);
    n_B = len > 1e-12 ? Eigen::Vector3d(q / len) : Eigen::Vector3d::UnitZ();
  }
  if (n_W) *n_W = X_WB.linear() * n_B;
  return dist;
}

void ScoreFit(const SegmentPoints& segment, const FitOptions& options, PrimitiveFit* fit) {
  const std::size_t n = segment.p_W.size();
  const bool with_normals = segment.n_W.size() == n;
  const double cos_max = std::cos(options.score_normal_deg * kDeg);
  const double clip = 3 * options.score_threshold_m;
  const Eigen::Isometry3d X_WB = fit->X_WB();
  // Inlier: near the surface and (with normals) facing like it; residuals clipped.
  std::size_t inliers = 0;
  double sum_sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d n_S;
    const double d = SurfaceDistance(fit->shape, X_WB, segment.p_W[i], &n_S);
    const bool facing = !with_normals || std::abs(n_S.dot(segment.n_W[i])) >= cos_max;
    if (d <= options.score_threshold_m && facing) ++inliers;
    const double c = std::min(d, clip);
    sum_sq += c * c;
  }
  fit->inlier_fraction = n == 0 ? 0 : double(inliers) / n;
  fit->rms_m = n == 0 ? 0 : std::sqrt(sum_sq / n);
}

namespace {

// Turns face's normal outward: the mean of the points p_W lies behind the face.
void OrientFaceOutward(const std::vector<Eigen::Vector3d>& p_W, FoundPlane* face) {
  double mean = 0;
  for (const auto& p : p_W) mean += face->n_W.dot(p);
  mean /= static_cast<double>(p_W.size());
  if (mean > face->offset_m) {
    face->n_W = -face->n_W;
    face->offset_m = -face->offset_m;
  }
}

// Up to three box faces with outward normals: any plane, then one perpendicular to it
// (within eps_rad), then one perpendicular to both; each face's inliers (indices into p_W)
// leave the pool before the next search, which stops at fewer than min_inliers points left.
std::vector<FoundPlane> FindBoxFaces(const std::vector<Eigen::Vector3d>& p_W,
                                     const FitOptions& options, int min_inliers, double eps_rad) {
  const int n = static_cast<int>(p_W.size());
  auto cloud = ToCloud(p_W);
  std::vector<FoundPlane> faces;
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  for (int k = 0; k < 3; ++k) {
    if (static_cast<int>(remaining.size()) < min_inliers) break;
    FoundPlane face;
    bool found = false;
    if (k == 0) {
      found = RansacPlane(cloud, &remaining, pcl::SACMODEL_PLANE, Eigen::Vector3d::UnitZ(), 0,
                          options.distance_threshold_m, options.max_iterations, min_inliers, &face);
    } else if (k == 1) {
      found = RansacPlane(cloud, &remaining, pcl::SACMODEL_PARALLEL_PLANE, faces[0].n_W, eps_rad,
                          options.distance_threshold_m, options.max_iterations, min_inliers, &face);
    } else {
      const Eigen::Vector3d axis = faces[0].n_W.cross(faces[1].n_W).normalized();
      found = RansacPlane(cloud, &remaining, pcl::SACMODEL_PERPENDICULAR_PLANE, axis, eps_rad,
                          options.distance_threshold_m, options.max_iterations, min_inliers, &face);
    }
    if (!found) break;
    OrientFaceOutward(p_W, &face);
    std::vector<char> taken(n, 0);
    for (int i : face.inliers) taken[i] = 1;
    std::vector<int> rest;
    for (int i : remaining) {
      if (!taken[i]) rest.push_back(i);
    }
    remaining.swap(rest);
    faces.push_back(std::move(face));
  }
  return faces;
}

// The in-plane axis u (perpendicular to the unit normal n0_W) of the minimum-area rectangle
// around the points projected on the plane, searched in 0.5 degree steps over 90 degrees.
Eigen::Vector3d MinAreaRectangleAxis(const Eigen::Vector3d& n0_W,
                                     const std::vector<Eigen::Vector3d>& p_W) {
  const Eigen::Vector3d u0 = n0_W.unitOrthogonal();
  const Eigen::Vector3d v0 = n0_W.cross(u0);
  double best_area = std::numeric_limits<double>::max();
  Eigen::Vector3d best_u = u0;
  for (int step = 0; step < 180; ++step) {
    const double th = step * 0.5 * kDeg;
    const Eigen::Vector3d u = std::cos(th) * u0 + std::sin(th) * v0;
    const Eigen::Vector3d v = n0_W.cross(u);
    double ulo = 1e9, uhi = -1e9, vlo = 1e9, vhi = -1e9;
    for (const auto& p : p_W) {
      const double a = u.dot(p), b = v.dot(p);
      ulo = std::min(ulo, a);
      uhi = std::max(uhi, a);
      vlo = std::min(vlo, b);
      vhi = std::max(vhi, b);
    }
    const double area = (uhi - ulo) * (vhi - vlo);
    if (area < best_area) {
      best_area = area;
      best_u = u;
    }
  }
  return best_u;
}

// Orthonormal box axes (columns, world frame) from the faces (Gram-Schmidt); with one face,
// the in-plane axes of the minimum-area rectangle around the points. @pre faces not empty.
Eigen::Matrix3d BoxAxes(const std::vector<FoundPlane>& faces,
                        const std::vector<Eigen::Vector3d>& p_W) {
  Eigen::Matrix3d R;
  R.col(0) = faces[0].n_W;
  if (faces.size() >= 2) {
    Eigen::Vector3d a1 = faces[1].n_W - faces[1].n_W.dot(R.col(0)) * R.col(0);
    R.col(1) = a1.normalized();
  } else {
    R.col(1) = MinAreaRectangleAxis(R.col(0), p_W);
  }
  R.col(2) = R.col(0).cross(R.col(1));
  return R;
}

// Box extents [lo, hi] along each axis of R, in metres: a visible face (normal within eps_rad
// of the axis) fixes its side (mean of its inliers along the axis), hidden sides come from
// the extent_quantile quantiles of all points; at least kMinThickness_m thick.
void BoxExtents(const Eigen::Matrix3d& R, const std::vector<FoundPlane>& faces,
                const std::vector<Eigen::Vector3d>& p_W, const FitOptions& options, double eps_rad,
                Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  const int n = static_cast<int>(p_W.size());
  for (int k = 0; k < 3; ++k) {
    std::vector<double> t(n);
    for (int i = 0; i < n; ++i) t[i] = R.col(k).dot(p_W[i]);
    (*lo)[k] = Quantile(t, options.extent_quantile);
    (*hi)[k] = Quantile(t, 1 - options.extent_quantile);
    for (const FoundPlane& face : faces) {
      const double c = face.n_W.dot(R.col(k));
      if (std::abs(c) < std::cos(eps_rad)) continue;
      double side = 0;
      for (int i : face.inliers) side += R.col(k).dot(p_W[i]);
      side /= face.inliers.size();
      if (c > 0) {
        (*hi)[k] = side;
      } else {
        (*lo)[k] = side;
      }
    }
    if ((*hi)[k] - (*lo)[k] < kMinThickness_m) {
      const double mid = 0.5 * ((*hi)[k] + (*lo)[k]);
      (*lo)[k] = mid - 0.5 * kMinThickness_m;
      (*hi)[k] = mid + 0.5 * kMinThickness_m;
    }
  }
}

}  // namespace

PrimitiveFit FitBox(const SegmentPoints& segment, const FitOptions& options) {
  QuietPcl();
  const auto& p_W = segment.p_W;
  const int n = static_cast<int>(p_W.size());
  if (n < 10) return Failed(PrimitiveKind::kBox, "fewer than 10 points");
  const int min_inliers =
      std::max(options.min_face_points, static_cast<int>(options.min_face_fraction * n));
  const double eps_rad = options.face_angle_tolerance_deg * kDeg;
  const std::vector<FoundPlane> faces = FindBoxFaces(p_W, options, min_inliers, eps_rad);
  if (faces.empty()) return Failed(PrimitiveKind::kBox, "no plane with enough inliers");
  Eigen::Matrix3d R = BoxAxes(faces, p_W);
  Eigen::Vector3d lo, hi;
  BoxExtents(R, faces, p_W, options, eps_rad, &lo, &hi);

  // Pose and size, with canonical axis order (body z nearest up).
  Eigen::Vector3d size = hi - lo;
  const Eigen::Vector3d centre_R = 0.5 * (hi + lo);
  PrimitiveFit fit;
  fit.ok = true;
  fit.kind = PrimitiveKind::kBox;
  fit.position_WB = R * centre_R;
  fit.visible_faces = static_cast<int>(faces.size());
  CanonicalBoxAxes(&R, &size);
  fit.shape = Box{size};
  fit.orientation_WB = Eigen::Quaterniond(R).normalized();
  ScoreFit(segment, options, &fit);
  return fit;
}

PrimitiveFit FitCylinder(const SegmentPoints& segment, const FitOptions& options) {
  QuietPcl();
  const auto& p_W = segment.p_W;
  const int n = static_cast<int>(p_W.size());
  if (n < 10) return Failed(PrimitiveKind::kCylinder, "fewer than 10 points");
  if (segment.n_W.size() != p_W.size()) return Failed(PrimitiveKind::kCylinder, "no normals");
  // RANSAC on the lateral surface with normals (weight ~0.02, see the stack notes).
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_CYLINDER);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setNormalDistanceWeight(options.normal_distance_weight);
  seg.setMaxIterations(options.max_iterations);
  seg.setDistanceThreshold(options.distance_threshold_m);
  seg.setRadiusLimits(options.min_radius_m, options.max_radius_m);
  seg.setInputCloud(ToCloud(p_W));
  seg.setInputNormals(ToNormals(segment.n_W));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;
  seg.segment(inliers, c);
  if (c.values.size() != 7 || inliers.indices.size() < 10) {
    return Failed(PrimitiveKind::kCylinder, "no cylinder with enough inliers");
  }
  const Eigen::Vector3d p0(c.values[0], c.values[1], c.values[2]);
  Eigen::Vector3d axis(c.values[3], c.values[4], c.values[5]);
  const double radius = c.values[6];
  if (!(axis.norm() > 0) || !(radius > 0)) {
    return Failed(PrimitiveKind::kCylinder, "degenerate cylinder");
  }
  axis.normalize();
  if (axis.z() < 0) axis = -axis;
  if (2 * radius > options.max_size_over_spread * Spread(p_W)) {
    return Failed(PrimitiveKind::kCylinder, "radius larger than the segment");
  }
  // Height: the points on or inside the lateral surface, along the axis.
  std::vector<double> t;
  for (const auto& p : p_W) {
    const Eigen::Vector3d d = p - p0;
    const double along = d.dot(axis);
    if ((d - along * axis).norm() <= radius + 2 * options.distance_threshold_m) {
      t.push_back(along);
    }
  }
  if (t.size() < 10) return Failed(PrimitiveKind::kCylinder, "too few points on the cylinder");
  const double lo = Quantile(t, options.extent_quantile);
  const double hi = Quantile(t, 1 - options.extent_quantile);
  PrimitiveFit fit;
  fit.ok = true;
  fit.kind = PrimitiveKind::kCylinder;
  fit.shape = Cylinder{radius, std::max(kMinThickness_m, hi - lo)};
  fit.position_WB = p0 + 0.5 * (lo + hi) * axis;
  fit.orientation_WB = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  ScoreFit(segment, options, &fit);
  return fit;
}

PrimitiveFit FitSphere(const SegmentPoints& segment, const FitOptions& options) {
  QuietPcl();
  const auto& p_W = segment.p_W;
  const int n = static_cast<int>(p_W.size());
  if (n < 10) return Failed(PrimitiveKind::kSphere, "fewer than 10 points");
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_SPHERE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(options.max_iterations);
  seg.setDistanceThreshold(options.distance_threshold_m);
  seg.setRadiusLimits(options.min_radius_m, options.max_radius_m);
  seg.setInputCloud(ToCloud(p_W));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;
  seg.segment(inliers, c);
  if (c.values.size() != 4 || inliers.indices.size() < 10 || !(c.values[3] > 0)) {
    return Failed(PrimitiveKind::kSphere, "no sphere with enough inliers");
  }
  const double radius = c.values[3];
  if (2 * radius > options.max_size_over_spread * Spread(p_W)) {
    return Failed(PrimitiveKind::kSphere, "radius larger than the segment");
  }
  PrimitiveFit fit;
  fit.ok = true;
  fit.kind = PrimitiveKind::kSphere;
  fit.shape = Sphere{radius};
  fit.position_WB = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]);
  ScoreFit(segment, options, &fit);
  return fit;
}

PrimitiveFit FitBestPrimitive(const SegmentPoints& segment, const FitOptions& options,
                              std::vector<PrimitiveFit>* all) {
  // The three fits are independent: run them side by side.
  std::vector<PrimitiveFit> fits(3);
  tbb::parallel_invoke([&] { fits[0] = FitBox(segment, options); },
                       [&] { fits[1] = FitCylinder(segment, options); },
                       [&] { fits[2] = FitSphere(segment, options); });
  // Highest inlier fraction wins; near-ties go to the lower RMS residual.
  int best = -1;
  for (int k = 0; k < 3; ++k) {
    if (!fits[k].ok) continue;
    if (best < 0) {
      best = k;
      continue;
    }
    const double df = fits[k].inlier_fraction - fits[best].inlier_fraction;
    if (df > options.score_tie_fraction ||
        (std::abs(df) <= options.score_tie_fraction && fits[k].rms_m < fits[best].rms_m)) {
      best = k;
    }
  }
  PrimitiveFit out = best >= 0 ? fits[best] : Failed(PrimitiveKind::kBox, fits[0].why_not);
  if (all) *all = std::move(fits);
  return out;
}

namespace {

// The bottom face of a fit whose body axis k lies within the vertical tolerance: e_up_W is
// that axis pointing up, |cos_tilt| its cosine to world z, and samples_W a 5 x 5 grid (a
// disc for cylinders) over 80 % of the bottom face, at height z_bottom_m.
struct BottomFace {
  int k = 2;
  Eigen::Vector3d e_up_W;
  double cos_tilt = 1;
  std::vector<Eigen::Vector3d> samples_W;
  double z_bottom_m = 0;
};

// The bottom face of a box or cylinder fit standing within vertical_tolerance (cos_vertical);
// nullopt for spheres, failed fits and tilted ones.
std::optional<BottomFace> VerticalBottomFace(const PrimitiveFit& fit, double cos_vertical) {
  if (!fit.ok || fit.kind == PrimitiveKind::kSphere) return std::nullopt;
  const Eigen::Matrix3d R = fit.orientation_WB.toRotationMatrix();
  BottomFace face;
  if (fit.kind == PrimitiveKind::kBox) {
    R.row(2).cwiseAbs().maxCoeff(&face.k);
  }
  const int k = face.k;
  if (std::abs(R(2, k)) < cos_vertical) return std::nullopt;
  face.cos_tilt = std::abs(R(2, k));
  const double sign = R(2, k) > 0 ? 1.0 : -1.0;
  face.e_up_W = sign * R.col(k);
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double half_height = 0;
  if (const auto* box = std::get_if<Box>(&fit.shape)) {
    half = 0.5 * box->size;
    half_height = half[k];
  } else {
    const auto& cyl = std::get<Cylinder>(fit.shape);
    half = Eigen::Vector3d(cyl.radius, cyl.radius, 0.5 * cyl.height);
    half_height = half.z();
  }
  const Eigen::Vector3d p_bottom = fit.position_WB - half_height * face.e_up_W;
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  for (int a = -2; a <= 2; ++a) {
    for (int b = -2; b <= 2; ++b) {
      Eigen::Vector3d offset = 0.4 * (a * half[k1] * R.col(k1) + b * half[k2] * R.col(k2));
      if (fit.kind == PrimitiveKind::kCylinder && (a * a + b * b) > 4) continue;
      face.samples_W.push_back(p_bottom + offset);
    }
  }
  face.z_bottom_m = p_bottom.z();
  return face;
}

// Height (world z, metres) of the highest surface under the bottom face of fit `self`: the
// table plane, or another fit's surface (tops at most top_tolerance_m above the bottom)
// found by stepping down the vertical line through each sample in 2 mm steps. -inf if none.
double HighestSurfaceBelow(const BottomFace& face, std::size_t self, const SupportPlane& table,
                           const std::vector<PrimitiveFit>& fits, const ExtensionOptions& options) {
  double z_surface = -std::numeric_limits<double>::infinity();
  for (const auto& s : face.samples_W) {
    if (std::abs(table.n_W.z()) > 1e-6) {
      const double z_table =
          (table.offset_m - table.n_W.x() * s.x() - table.n_W.y() * s.y()) / table.n_W.z();
      z_surface = std::max(z_surface, z_table);
    }
    for (std::size_t j = 0; j < fits.size(); ++j) {
      if (j == self || !fits[j].ok) continue;
      const Eigen::Matrix3d R_j = fits[j].orientation_WB.toRotationMatrix();
      const Eigen::Vector3d hj = WorldHalfExtents(fits[j].shape, R_j);
      const double top = fits[j].position_WB.z() + hj.z();
      const double bottom = fits[j].position_WB.z() - hj.z();
      if (top > face.z_bottom_m + options.top_tolerance_m || top <= z_surface) continue;
      if (std::abs(s.x() - fits[j].position_WB.x()) > hj.x() ||
          std::abs(s.y() - fits[j].position_WB.y()) > hj.y()) {
        continue;
      }
      const Eigen::Isometry3d X_j = fits[j].X_WB();
      for (double z = top; z >= std::max(bottom, z_surface); z -= 0.002) {
        if (InsideShape(fits[j].shape, X_j, Eigen::Vector3d(s.x(), s.y(), z), 0.001)) {
          z_surface = std::max(z_surface, z);
          break;
        }
      }
    }
  }
  return z_surface;
}

}  // namespace

int ExtendHiddenBottoms(const SupportPlane& table, const ExtensionOptions& options,
                        std::vector<PrimitiveFit>* fits) {
  const double cos_vertical = std::cos(options.vertical_tolerance_deg * kDeg);
  const std::vector<PrimitiveFit> before = *fits;  // supports as fitted, tops never move
  int extended = 0;
  for (std::size_t i = 0; i < fits->size(); ++i) {
    PrimitiveFit& fit = (*fits)[i];
    const std::optional<BottomFace> face = VerticalBottomFace(fit, cos_vertical);
    if (!face) continue;
    const double gap = face->z_bottom_m - HighestSurfaceBelow(*face, i, table, before, options);
    if (!(gap > options.min_gap_m) || gap > options.max_extension_m) continue;

    // Extend downward along the vertical axis, keeping the top.
    const double along = gap / face->cos_tilt;
    if (auto* box = std::get_if<Box>(&fit.shape)) {
      box->size[face->k] += along;
    } else {
      std::get<Cylinder>(fit.shape).height += along;
    }
    fit.position_WB -= 0.5 * along * face->e_up_W;
    fit.bottom_extension_m = along;
    ++extended;
  }
  return extended;
}

}  // namespace supportbench
