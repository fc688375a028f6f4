// Primitive fitting on clean analytic clouds (points sampled on the visible surfaces, with
// exact normals) and the hidden-bottom extension.
#include "perception/fitting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace supportbench {
namespace {

constexpr double kSpacing = 0.003;

Eigen::Quaterniond Yaw(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
}

// Grid points on the face of a box with outward body normal sign * e_k.
void AddBoxFace(const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WB, int k, double sign,
                double keep_above_z, SegmentPoints* out) {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const Eigen::Vector3d h = 0.5 * size;
  for (double a = -h[k1]; a <= h[k1] + 1e-9; a += kSpacing) {
    for (double b = -h[k2]; b <= h[k2] + 1e-9; b += kSpacing) {
      Eigen::Vector3d q;
      q[k] = sign * h[k];
      q[k1] = a;
      q[k2] = b;
      const Eigen::Vector3d p = X_WB * q;
      if (p.z() < keep_above_z) continue;
      out->p_W.push_back(p);
      out->n_W.push_back(X_WB.linear() * (sign * Eigen::Vector3d::Unit(k)));
    }
  }
}

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Vector3d SortedExtents(const Shape& shape) {
  Eigen::Vector3d e;
  if (const auto* b = std::get_if<Box>(&shape)) e = b->size;
  if (const auto* c = std::get_if<Cylinder>(&shape)) e = {2 * c->radius, 2 * c->radius, c->height};
  if (const auto* s = std::get_if<Sphere>(&shape)) e = Eigen::Vector3d::Constant(2 * s->radius);
  std::sort(e.data(), e.data() + 3);
  return e;
}

void ExpectFit(const PrimitiveFit& fit, PrimitiveKind kind, const Eigen::Vector3d& centre,
               Eigen::Vector3d extents) {
  ASSERT_TRUE(fit.ok) << fit.why_not;
  EXPECT_EQ(PrimitiveKindName(fit.kind), std::string(PrimitiveKindName(kind)));
  EXPECT_LT((fit.position_WB - centre).norm(), 0.005) << fit.position_WB.transpose();
  std::sort(extents.data(), extents.data() + 3);
  const Eigen::Vector3d got = SortedExtents(fit.shape);
  EXPECT_LT((got - extents).cwiseAbs().maxCoeff(), 0.010) << got.transpose();
  EXPECT_NEAR(fit.orientation_WB.norm(), 1.0, 1e-9);
}

TEST(FitBox, TwoVisibleFaces) {
  // Top and one side of a yawed box: the other sides and the bottom are never seen.
  const Eigen::Vector3d size(0.12, 0.08, 0.06);
  const Eigen::Vector3d centre(0.1, -0.05, 0.03);
  const Eigen::Isometry3d X = Pose(centre, Yaw(30));
  SegmentPoints seg;
  AddBoxFace(size, X, 2, +1, -1, &seg);
  AddBoxFace(size, X, 0, +1, -1, &seg);
  const PrimitiveFit box = FitBox(seg, {});
  EXPECT_EQ(box.visible_faces, 2);
  ExpectFit(box, PrimitiveKind::kBox, centre, size);
  ExpectFit(FitBestPrimitive(seg, {}), PrimitiveKind::kBox, centre, size);
}

TEST(FitBox, ThreeVisibleFaces) {
  const Eigen::Vector3d size(0.10, 0.15, 0.05);
  const Eigen::Vector3d centre(-0.2, 0.1, 0.025);
  const Eigen::Isometry3d X = Pose(centre, Yaw(-65));
  SegmentPoints seg;
  AddBoxFace(size, X, 2, +1, -1, &seg);
  AddBoxFace(size, X, 0, -1, -1, &seg);
  AddBoxFace(size, X, 1, +1, -1, &seg);
  const PrimitiveFit box = FitBox(seg, {});
  EXPECT_EQ(box.visible_faces, 3);
  ExpectFit(box, PrimitiveKind::kBox, centre, size);
  ExpectFit(FitBestPrimitive(seg, {}), PrimitiveKind::kBox, centre, size);
  // The box's body z is the vertical axis.
  EXPECT_GT(std::abs((box.orientation_WB * Eigen::Vector3d::UnitZ()).z()), 0.999);
}

// Points on a cylinder's lateral surface within `arc_deg` of body direction `facing_B`
// (a body-frame direction perpendicular to the axis), plus the cap at +z if `top_cap`.
SegmentPoints CylinderPoints(double r, double h, const Eigen::Isometry3d& X, double arc_deg,
                             const Eigen::Vector3d& facing_B, bool top_cap) {
  SegmentPoints seg;
  const double phi0 = std::atan2(facing_B.y(), facing_B.x());
  const double dphi = kSpacing / r;
  for (double phi = phi0 - arc_deg * M_PI / 360; phi <= phi0 + arc_deg * M_PI / 360; phi += dphi) {
    for (double z = -0.5 * h; z <= 0.5 * h + 1e-9; z += kSpacing) {
      const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0);
      seg.p_W.push_back(X * Eigen::Vector3d(r * n.x(), r * n.y(), z));
      seg.n_W.push_back(X.linear() * n);
    }
  }
  if (top_cap) {
    for (double x = -r; x <= r; x += kSpacing) {
      for (double y = -r; y <= r; y += kSpacing) {
        if (x * x + y * y > r * r) continue;
        seg.p_W.push_back(X * Eigen::Vector3d(x, y, 0.5 * h));
        seg.n_W.push_back(X.linear() * Eigen::Vector3d::UnitZ());
      }
    }
  }
  return seg;
}

TEST(FitCylinder, Upright) {
  const double r = 0.04, h = 0.12;
  const Eigen::Vector3d centre(0.05, 0.02, 0.06);
  const SegmentPoints seg = CylinderPoints(r, h, Pose(centre, Eigen::Quaterniond::Identity()), 200,
                                           Eigen::Vector3d::UnitX(), true);
  ExpectFit(FitCylinder(seg, {}), PrimitiveKind::kCylinder, centre, {2 * r, 2 * r, h});
  const PrimitiveFit best = FitBestPrimitive(seg, {});
  ExpectFit(best, PrimitiveKind::kCylinder, centre, {2 * r, 2 * r, h});
  EXPECT_GT((best.orientation_WB * Eigen::Vector3d::UnitZ()).z(), 0.999);
}

TEST(FitCylinder, Lying) {
  // Axis along world y rotated by 20 deg of yaw; the upper half and one cap are visible.
  const double r = 0.035, h = 0.16;
  const Eigen::Vector3d centre(-0.1, 0.0, r);
  const Eigen::Quaterniond q =
      Yaw(20) * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d X = Pose(centre, q);
  // Body -y of this pose is world up: the visible arc faces it.
  SegmentPoints seg = CylinderPoints(r, h, X, 180, -Eigen::Vector3d::UnitY(), true);
  ExpectFit(FitCylinder(seg, {}), PrimitiveKind::kCylinder, centre, {2 * r, 2 * r, h});
  const PrimitiveFit best = FitBestPrimitive(seg, {});
  ExpectFit(best, PrimitiveKind::kCylinder, centre, {2 * r, 2 * r, h});
  const Eigen::Vector3d axis = best.orientation_WB * Eigen::Vector3d::UnitZ();
  EXPECT_GT(std::abs(axis.dot(q * Eigen::Vector3d::UnitZ())), 0.999);
}

TEST(FitSphere, UpperHemisphere) {
  const double r = 0.045;
  const Eigen::Vector3d centre(0.0, 0.1, r);
  SegmentPoints seg;
  for (double th = 0; th <= 0.6 * M_PI; th += kSpacing / r) {
    const int ring = std::max(1, static_cast<int>(2 * M_PI * r * std::sin(th) / kSpacing));
    for (int k = 0; k < ring; ++k) {
      const double phi = 2 * M_PI * k / ring;
      const Eigen::Vector3d n(std::sin(th) * std::cos(phi), std::sin(th) * std::sin(phi),
                              std::cos(th));
      seg.p_W.push_back(centre + r * n);
      seg.n_W.push_back(n);
    }
  }
  ExpectFit(FitSphere(seg, {}), PrimitiveKind::kSphere, centre, Eigen::Vector3d::Constant(2 * r));
  ExpectFit(FitBestPrimitive(seg, {}), PrimitiveKind::kSphere, centre,
            Eigen::Vector3d::Constant(2 * r));
}

TEST(ExtendHiddenBottoms, ReachesTheTable) {
  // Only the top 2 cm of the box's sides are visible (a neighbour hides the rest).
  const Eigen::Vector3d size(0.10, 0.08, 0.09);
  const Eigen::Vector3d centre(0, 0, 0.045);
  const Eigen::Isometry3d X = Pose(centre, Yaw(10));
  SegmentPoints seg;
  AddBoxFace(size, X, 2, +1, 0.07, &seg);
  AddBoxFace(size, X, 0, +1, 0.07, &seg);
  AddBoxFace(size, X, 1, +1, 0.07, &seg);
  std::vector<PrimitiveFit> fits = {FitBox(seg, {})};
  ASSERT_TRUE(fits[0].ok);
  EXPECT_LT(std::get<Box>(fits[0].shape).size.z(), 0.03);
  EXPECT_EQ(ExtendHiddenBottoms(SupportPlane{}, {}, &fits), 1);
  ExpectFit(fits[0], PrimitiveKind::kBox, centre, size);
  EXPECT_NEAR(fits[0].bottom_extension_m, 0.09 - 0.02, 0.006);
}

TEST(ExtendHiddenBottoms, StopsOnTheBoxBelow) {
  // A 4 cm box on a 6 cm box; of the upper box only its top is seen.
  const Eigen::Vector3d lower_size(0.2, 0.2, 0.06), upper_size(0.1, 0.1, 0.04);
  const Eigen::Vector3d lower_c(0, 0, 0.03), upper_c(0.02, 0.01, 0.08);
  SegmentPoints lower, upper;
  const Eigen::Isometry3d X_lower = Pose(lower_c, Yaw(5)), X_upper = Pose(upper_c, Yaw(25));
  AddBoxFace(lower_size, X_lower, 2, +1, -1, &lower);
  AddBoxFace(lower_size, X_lower, 0, +1, -1, &lower);
  AddBoxFace(lower_size, X_lower, 1, -1, -1, &lower);
  AddBoxFace(upper_size, X_upper, 2, +1, -1, &upper);
  AddBoxFace(upper_size, X_upper, 0, +1, 0.095, &upper);
  std::vector<PrimitiveFit> fits = {FitBox(lower, {}), FitBox(upper, {})};
  ASSERT_TRUE(fits[0].ok && fits[1].ok);
  ExtendHiddenBottoms(SupportPlane{}, {}, &fits);
  ExpectFit(fits[0], PrimitiveKind::kBox, lower_c, lower_size);
  ExpectFit(fits[1], PrimitiveKind::kBox, upper_c, upper_size);
  // And an upright cylinder standing on the table with its lower half hidden.
  const SegmentPoints cyl_seg = [&] {
    SegmentPoints s =
        CylinderPoints(0.03, 0.1, Pose({0.4, 0, 0.05}, Eigen::Quaterniond::Identity()), 200,
                       Eigen::Vector3d::UnitX(), true);
    SegmentPoints out;
    for (std::size_t i = 0; i < s.p_W.size(); ++i) {
      if (s.p_W[i].z() < 0.05) continue;
      out.p_W.push_back(s.p_W[i]);
      out.n_W.push_back(s.n_W[i]);
    }
    return out;
  }();
  std::vector<PrimitiveFit> cyl = {FitCylinder(cyl_seg, {})};
  ASSERT_TRUE(cyl[0].ok) << cyl[0].why_not;
  EXPECT_EQ(ExtendHiddenBottoms(SupportPlane{}, {}, &cyl), 1);
  ExpectFit(cyl[0], PrimitiveKind::kCylinder, {0.4, 0, 0.05}, {0.06, 0.06, 0.1});
}

TEST(SurfaceDistance, BoxCylinderSphere) {
  const Eigen::Isometry3d X = Pose({1, 2, 3}, Eigen::Quaterniond::Identity());
  Eigen::Vector3d n;
  EXPECT_NEAR(SurfaceDistance(Box{{0.2, 0.2, 0.2}}, X, {1.15, 2, 3}, &n), 0.05, 1e-12);
  EXPECT_NEAR(n.x(), 1, 1e-12);
  EXPECT_NEAR(SurfaceDistance(Box{{0.2, 0.2, 0.2}}, X, {1.0, 2, 3.07}, &n), 0.03, 1e-12);
  EXPECT_NEAR(n.z(), 1, 1e-12);
  EXPECT_NEAR(SurfaceDistance(Cylinder{0.1, 0.4}, X, {1.0, 2.15, 3}, &n), 0.05, 1e-12);
  EXPECT_NEAR(SurfaceDistance(Sphere{0.1}, X, {1.0, 2, 2.8}, &n), 0.1, 1e-12);
  EXPECT_NEAR(n.z(), -1, 1e-12);
}

}  // namespace
}  // namespace supportbench
