// Contact regions in the separating plane. Each shape contributes the part of it that touches
// the plane (its support feature: face, edge or corner of a box; cap, side line or rim point
// of a cylinder; a sphere's point), projected into plane coordinates (u, v) about the plane point.
// The region is the intersection of the two parts: Sutherland-Hodgman clipping of the
// lower-dimensional part by the half-planes of the other (a segment or point clipper is widened
// into a strip or square of half-width band_m), and CGAL's convex hull of what remains.
#include "core/contact_region.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <variant>

#include "core/check.h"
#include "core/enum_names.h"
#include "core/format.h"

namespace supportbench {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Points2 = std::vector<Eigen::Vector2d>;

// Below this, a part's extent counts as zero (metres) and its area as zero (m^2).
constexpr double kLengthEps = 1e-7;
constexpr double kAreaEps = 1e-12;

// A convex set in plane coordinates: hull vertices and their dimension.
struct Part2 {
  Points2 points;  // polygon counter-clockwise, segment end points, or one point
  RegionKind kind = RegionKind::kPoint;
};

// Orthonormal plane frame: origin on the plane, u and v spanning it, (u, v, n) right-handed.
struct PlaneFrame {
  Eigen::Vector3d origin_W, u_W, v_W, n_W;
  Eigen::Vector2d To2(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d d = p_W - origin_W;
    return {d.dot(u_W), d.dot(v_W)};
  }
  Eigen::Vector3d To3(const Eigen::Vector2d& p) const {
    return origin_W + p.x() * u_W + p.y() * v_W;
  }
};

// A box's touching feature along m: the face, edge or corner at its extreme, taking the
// face (then an edge) whose points vary by at most band along m, world frame.
std::vector<Eigen::Vector3d> BoxPart(const Box& box, const Eigen::Isometry3d& X_WB,
                                     const Eigen::Vector3d& m_W, double band) {
  const Eigen::Vector3d m_B = X_WB.linear().transpose() * m_W;
  const Eigen::Vector3d spread = box.size.cwiseProduct(m_B.cwiseAbs());  // per axis
  // Support corner; ties (m_k == 0) take the + side so corners stay corners.
  Eigen::Vector3d corner;
  for (int k = 0; k < 3; ++k) corner[k] = (m_B[k] >= 0 ? 0.5 : -0.5) * box.size[k];
  // Free axes: those along which the feature extends (spread within band, smallest first).
  int free_axes[2] = {-1, -1};
  int face_axis = -1;
  double best_face = band;
  for (int k = 0; k < 3; ++k) {
    const double v = spread.sum() - spread[k];  // variation over the face normal to k
    if (v <= best_face) best_face = v, face_axis = k;
  }
  if (face_axis >= 0) {
    free_axes[0] = (face_axis + 1) % 3;
    free_axes[1] = (face_axis + 2) % 3;
  } else {
    int edge_axis = -1;
    double best_edge = band;
    for (int k = 0; k < 3; ++k) {
      if (spread[k] <= best_edge) best_edge = spread[k], edge_axis = k;
    }
    free_axes[0] = edge_axis;
  }
  std::vector<Eigen::Vector3d> out = {corner};
  for (int axis : free_axes) {
    if (axis < 0) continue;
    const size_t count = out.size();
    for (size_t i = 0; i < count; ++i) {
      Eigen::Vector3d q = out[i];
      q[axis] = -q[axis];
      out.push_back(q);
    }
  }
  for (auto& p : out) p = X_WB * p;
  return out;
}

// A cylinder's touching feature along m: the cap disc when the cap is within band of
// parallel to the plane, the side line when the axis is, else the rim point.
std::vector<Eigen::Vector3d> CylinderPart(const Cylinder& cyl, const Eigen::Isometry3d& X_WB,
                                          const Eigen::Vector3d& m_W, double band, int sides) {
  const Eigen::Vector3d axis = X_WB.linear().col(2);
  const Eigen::Vector3d centre = X_WB.translation();
  const double t = axis.dot(m_W);
  const double sin_tilt = std::sqrt(std::max(0.0, 1 - t * t));
  std::vector<Eigen::Vector3d> out;
  if (2 * cyl.radius * sin_tilt <= band) {
    const Eigen::Vector3d cap = centre + (t >= 0 ? 0.5 : -0.5) * cyl.height * axis;
    const Eigen::Vector3d e1 = X_WB.linear().col(0), e2 = X_WB.linear().col(1);
    for (int i = 0; i < sides; ++i) {
      const double phi = 2 * M_PI * i / sides;
      out.push_back(cap + cyl.radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
  } else if (std::abs(t) * cyl.height <= band) {
    const Eigen::Vector3d radial = (m_W - t * axis).normalized();
    for (double s : {-0.5, 0.5})
      out.push_back(centre + s * cyl.height * axis + cyl.radius * radial);
  } else {
    out.push_back(X_WB * ShapeSupportPoint(cyl, X_WB.linear().transpose() * m_W));
  }
  return out;
}

// The touching part of any shape along m, world frame.
std::vector<Eigen::Vector3d> ShapePart(const Shape& shape, const Eigen::Isometry3d& X_WB,
                                       const Eigen::Vector3d& m_W, const RegionOptions& options) {
  if (const auto* box = std::get_if<Box>(&shape)) return BoxPart(*box, X_WB, m_W, options.band_m);
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    return CylinderPart(*cyl, X_WB, m_W, options.band_m, options.polygon_sides);
  }
  return {X_WB * ShapeSupportPoint(shape, X_WB.linear().transpose() * m_W)};
}

// Convex hull (CGAL) of planar points, classified as polygon, segment or point.
Part2 HullPart(const Points2& points) {
  Part2 out;
  if (points.empty()) return out;
  std::vector<Point2> in, hull;
  for (const auto& p : points) in.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull), Kernel());
  Points2 h;
  for (const Point2& p : hull) h.emplace_back(p.x(), p.y());
  // Farthest pair among the hull points: the segment if the hull is flat.
  double best = -1;
  std::pair<int, int> ends{0, 0};
  for (size_t i = 0; i < h.size(); ++i) {
    for (size_t j = i + 1; j < h.size(); ++j) {
      const double d = (h[i] - h[j]).squaredNorm();
      if (d > best) best = d, ends = {static_cast<int>(i), static_cast<int>(j)};
    }
  }
  double area = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const auto& p = h[i];
    const auto& q = h[(i + 1) % h.size()];
    area += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  if (h.size() >= 3 && area > kAreaEps && area > 1e-9 * best) {
    out.points = h;
    out.kind = RegionKind::kPolygon;
  } else if (h.size() >= 2 && std::sqrt(best) > kLengthEps) {
    out.points = {h[ends.first], h[ends.second]};
    out.kind = RegionKind::kSegment;
  } else {
    out.points = {h.empty() ? points.front() : h.front()};
    out.kind = RegionKind::kPoint;
  }
  return out;
}

// A half-plane n . x <= d in plane coordinates.
struct HalfPlane {
  Eigen::Vector2d n;
  double d;
};

// Half-planes of a convex part, widened by `tol`: polygon edges, a segment's strip and end
// caps, a point's square.
std::vector<HalfPlane> HalfPlanes(const Part2& part, double tol) {
  std::vector<HalfPlane> out;
  const Points2& p = part.points;
  if (part.kind == RegionKind::kPolygon) {
    for (size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i];
      const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward (CCW)
      out.push_back({n, n.dot(p[i]) + tol});
    }
  } else if (part.kind == RegionKind::kSegment) {
    const Eigen::Vector2d t = (p[1] - p[0]).normalized();
    const Eigen::Vector2d n(-t.y(), t.x());
    out.push_back({n, n.dot(p[0]) + tol});
    out.push_back({-n, -n.dot(p[0]) + tol});
    out.push_back({t, t.dot(p[1]) + tol});
    out.push_back({-t, -t.dot(p[0]) + tol});
  } else {
    for (const Eigen::Vector2d& n : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)}) {
      out.push_back({n, n.dot(p[0]) + tol});
      out.push_back({-n, -n.dot(p[0]) + tol});
    }
  }
  return out;
}

// Sutherland-Hodgman: the subject (closed polyline; a segment or point works too) clipped
// by each half-plane in turn.
Points2 Clip(Points2 subject, const std::vector<HalfPlane>& planes) {
  for (const HalfPlane& h : planes) {
    if (subject.empty()) break;
    if (subject.size() == 1) {
      if (h.n.dot(subject[0]) > h.d) subject.clear();
      continue;
    }
    Points2 out;
    for (size_t i = 0; i < subject.size(); ++i) {
      const Eigen::Vector2d& p = subject[i];
      const Eigen::Vector2d& q = subject[(i + 1) % subject.size()];
      const double sp = h.n.dot(p) - h.d, sq = h.n.dot(q) - h.d;
      if (sp <= 0) out.push_back(p);
      if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) out.push_back(p + sp / (sp - sq) * (q - p));
    }
    subject = out;
  }
  return subject;
}

// Why a shape cannot take part, or empty.
std::string ShapeProblem(const Shape& shape) {
  if (const auto* box = std::get_if<Box>(&shape)) {
    if (!box->size.allFinite() || (box->size.array() <= 0).any()) return "box size not positive";
  } else if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    if (!(cyl->radius > 0 && cyl->height > 0) || !std::isfinite(cyl->radius * cyl->height)) {
      return "cylinder radius or height not positive";
    }
  } else if (!(std::get<Sphere>(shape).radius > 0) ||
             !std::isfinite(std::get<Sphere>(shape).radius)) {
    return "sphere radius not positive";
  }
  return "";
}

int Rank(RegionKind kind) {
  return kind == RegionKind::kPoint ? 0 : kind == RegionKind::kSegment ? 1 : 2;
}

}  // namespace

// The names of RegionKind, one table both ways (core/enum_names.h).
constexpr EnumNames<RegionKind, 3> kRegionKindNames{"region kind",
                                                    {{{RegionKind::kPolygon, "polygon"},
                                                      {RegionKind::kSegment, "segment"},
                                                      {RegionKind::kPoint, "point"}}}};

const char* RegionKindName(RegionKind kind) { return kRegionKindNames.Name(kind); }

void RegionOptions::Validate() const {
  ThrowUnless(std::isfinite(band_m) && band_m > 0, "region options: band_m", "finite and > 0",
              band_m);
  ThrowUnless(polygon_sides >= 8, "region options: polygon_sides", ">= 8", polygon_sides);
}

ContactRegion ComputeContactRegion(const Scene& scene, const Contact& contact, int contact_index,
                                   const RegionOptions& options) {
  ContactRegion out;
  out.contact = contact_index;
  out.a = contact.a;
  out.b = contact.b;
  out.normal_W = contact.normal_W;
  const Object& oa = scene.objects.at(contact.a);
  const Object& ob = scene.objects.at(contact.b);
  // Degenerate input: report it, never compute on it.
  for (const Object* o : {&oa, &ob}) {
    const std::string problem = ShapeProblem(o->shape);
    if (!problem.empty()) {
      out.valid = false;
      out.warning = o->id + ": " + problem + "; pair skipped";
      return out;
    }
    if (!o->position_WB.allFinite() || !o->orientation_WB.coeffs().allFinite()) {
      out.valid = false;
      out.warning = o->id + ": pose not finite; pair skipped";
      return out;
    }
  }
  const double n_norm = contact.normal_W.norm();
  if (!contact.normal_W.allFinite() || !contact.p_WPlane.allFinite() ||
      std::abs(n_norm - 1) > 1e-6) {
    out.valid = false;
    out.warning = "separating plane not finite or normal not unit; pair skipped";
    return out;
  }

  // Both touching parts in plane coordinates.
  PlaneFrame frame;
  frame.origin_W = contact.p_WPlane;
  frame.n_W = contact.normal_W;
  frame.u_W = frame.n_W.unitOrthogonal();
  frame.v_W = frame.n_W.cross(frame.u_W);
  auto part = [&](const Object& o, const Eigen::Vector3d& m_W) {
    Points2 pts;
    for (const auto& p : ShapePart(o.shape, o.X_WB(), m_W, options)) pts.push_back(frame.To2(p));
    return HullPart(pts);
  };
  const Part2 pa = part(oa, frame.n_W);
  const Part2 pb = part(ob, -frame.n_W);

  // The lower-dimensional part clipped by the other; a polygon clips exactly.
  const bool a_subject = Rank(pa.kind) <= Rank(pb.kind);
  const Part2& subject = a_subject ? pa : pb;
  const Part2& clipper = a_subject ? pb : pa;
  const double tol = clipper.kind == RegionKind::kPolygon ? 0.0 : options.band_m;
  const Points2 clipped = Clip(subject.points, HalfPlanes(clipper, tol));
  Part2 region = HullPart(clipped);
  if (clipped.empty()) {
    region.points = {Eigen::Vector2d::Zero()};
    region.kind = RegionKind::kPoint;
    out.warning = "parts do not overlap in the plane; region is the witness midpoint";
  }
  out.kind = region.kind;
  for (const auto& p : region.points) out.vertices_W.push_back(frame.To3(p));
  if (region.kind == RegionKind::kPolygon) {
    for (size_t i = 0; i < region.points.size(); ++i) {
      const auto& p = region.points[i];
      const auto& q = region.points[(i + 1) % region.points.size()];
      out.area_m2 += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
  } else if (region.kind == RegionKind::kSegment) {
    out.length_m = (region.points[1] - region.points[0]).norm();
  }
  return out;
}

std::vector<ContactRegion> ComputeContactRegions(const Scene& scene,
                                                 const std::vector<Contact>& contacts,
                                                 const RegionOptions& options) {
  options.Validate();
  std::vector<ContactRegion> out;
  out.reserve(contacts.size());
  for (size_t k = 0; k < contacts.size(); ++k) {
    out.push_back(ComputeContactRegion(scene, contacts[k], static_cast<int>(k), options));
  }
  return out;
}

}  // namespace supportbench
