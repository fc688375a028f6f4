// Tests for core/ud: ground axes, projections against hand-computed polygons, intersections
// and the support area ratio r_s (paper §III-C).
#include "core/ud.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/core/test_scenes.h"

namespace supportbench {
namespace {

const Eigen::Vector3d kDown(0, 0, -9.81);

// Exact area of a regular n-gon inscribed in a circle of radius r.
double NGonArea(double r, int n) { return r * r * 0.5 * n * std::sin(2 * M_PI / n); }

Object MakeObject(const Shape& shape, const Eigen::Vector3d& p = Eigen::Vector3d::Zero(),
                  const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Object o;
  o.id = "obj";
  o.shape = shape;
  o.position_WB = p;
  o.orientation_WB = q;
  return o;
}

// Axis-aligned box resting with its base in the ground plane region [x0,x1]x[y0,y1].
Object BoxOver(double x0, double x1, double y0, double y1, double z = 0) {
  return MakeObject(Box{Eigen::Vector3d(x1 - x0, y1 - y0, 0.1)},
                    Eigen::Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), z));
}

double SignedArea(const Polygon2& p) {
  double s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % p.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

// Independent reference hull (Andrew's monotone chain in plain doubles), for cross-checks.
Polygon2 ReferenceHull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  Polygon2 h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Every vertex is a left turn: counter-clockwise and strictly convex.
void ExpectCounterClockwiseConvex(const Polygon2& p) {
  ASSERT_GE(p.size(), 3u);
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d e1 = p[(i + 1) % p.size()] - p[i];
    const Eigen::Vector2d e2 = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0) << "vertex " << (i + 1) % p.size();
  }
}

double Uniform(std::mt19937& gen) { return gen() / 4294967296.0; }

Eigen::Quaterniond RandomRotation(std::mt19937& gen) {
  return Eigen::Quaterniond(Uniform(gen) - 0.5, Uniform(gen) - 0.5, Uniform(gen) - 0.5,
                            Uniform(gen) - 0.5)
      .normalized();
}

// Gravity -z gives the world x/y axes; any gravity gives a right-handed frame (u, v, up).
TEST(GroundAxes, DefaultAndArbitraryGravity) {
  Eigen::Vector3d u, v;
  GroundAxes(kDown, &u, &v);
  EXPECT_TRUE(u.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d::UnitY()));
  std::mt19937 gen(1);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d g = RandomRotation(gen) * kDown;
    GroundAxes(g, &u, &v);
    EXPECT_NEAR(u.norm(), 1, 1e-12);
    EXPECT_NEAR(v.norm(), 1, 1e-12);
    EXPECT_NEAR(u.dot(g), 0, 1e-12);
    EXPECT_NEAR(u.dot(v), 0, 1e-12);
    EXPECT_TRUE(u.cross(v).isApprox(-g.normalized(), 1e-12));
  }
  EXPECT_THROW(GroundAxes(Eigen::Vector3d::Zero(), &u, &v), std::invalid_argument);
  EXPECT_THROW(GroundAxes(kDown, nullptr, &v), std::invalid_argument);
}

// Unit cube: the unit square, CCW, starting at the lexicographically smallest corner.
TEST(ProjectToGround, AxisAlignedBox) {
  const Polygon2 p = ProjectToGround(MakeObject(Box{}, Eigen::Vector3d(1, 2, 3)), kDown);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_TRUE(p[0].isApprox(Eigen::Vector2d(0.5, 1.5)));
  EXPECT_TRUE(p[1].isApprox(Eigen::Vector2d(1.5, 1.5)));
  EXPECT_TRUE(p[2].isApprox(Eigen::Vector2d(1.5, 2.5)));
  EXPECT_TRUE(p[3].isApprox(Eigen::Vector2d(0.5, 2.5)));
  EXPECT_NEAR(PolygonArea(p), 1.0, 1e-15);
  EXPECT_GT(SignedArea(p), 0);
}

// Rotation about gravity keeps a 2 x 1 rectangle with four vertices.
TEST(ProjectToGround, BoxRotatedAboutGravity) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitZ()));
  const Polygon2 p = ProjectToGround(
      MakeObject(Box{Eigen::Vector3d(2, 1, 0.3)}, Eigen::Vector3d::Zero(), q), kDown);
  EXPECT_EQ(p.size(), 4u);
  EXPECT_NEAR(PolygonArea(p), 2.0, 1e-12);
  ExpectCounterClockwiseConvex(p);
}

// Tilted 45 degrees about x: a 1 x sqrt(2) rectangle (the mid-edge corners are collinear).
TEST(ProjectToGround, BoxTiltedAboutX) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()));
  const Polygon2 p = ProjectToGround(MakeObject(Box{}, Eigen::Vector3d::Zero(), q), kDown);
  EXPECT_EQ(p.size(), 4u);
  EXPECT_NEAR(PolygonArea(p), std::sqrt(2.0), 1e-12);
}

// A cube standing on a corner (body diagonal along gravity) projects to a regular hexagon
// of circumradius sqrt(2/3): area (3 sqrt(3) / 2) (2 / 3) = sqrt(3).
TEST(ProjectToGround, BoxOnCornerIsHexagon) {
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::UnitZ());
  const Polygon2 p = ProjectToGround(MakeObject(Box{}, Eigen::Vector3d::Zero(), q), kDown);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_NEAR(PolygonArea(p), std::sqrt(3.0), 1e-12);
  for (const Eigen::Vector2d& v : p) EXPECT_NEAR(v.norm(), std::sqrt(2.0 / 3.0), 1e-12);
  ExpectCounterClockwiseConvex(p);
}

// Upright cylinder: both end circles coincide, leaving one 64-gon of area r^2 (n/2) sin(2pi/n).
TEST(ProjectToGround, CylinderUpright) {
  const double r = 0.1;
  const Polygon2 p =
      ProjectToGround(MakeObject(Cylinder{r, 0.3}, Eigen::Vector3d(0.2, -0.1, 0.5)), kDown);
  EXPECT_EQ(p.size(), 64u);
  EXPECT_NEAR(PolygonArea(p), NGonArea(r, 64), 1e-15);
  EXPECT_NEAR(PolygonArea(p), M_PI * r * r, 0.002 * M_PI * r * r);
  ExpectCounterClockwiseConvex(p);
  EXPECT_EQ(ProjectToGround(MakeObject(Cylinder{r, 0.3}), kDown, 12).size(), 12u);
}

// Lying flat (axis along y, body x along x): the end circles project to segments of length
// 2r, so the hull is exactly a 2r x h rectangle.
TEST(ProjectToGround, CylinderLying) {
  const double r = 0.05, h = 0.4;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Polygon2 p = ProjectToGround(MakeObject(Cylinder{r, h}, Eigen::Vector3d::Zero(), q), kDown);
  EXPECT_EQ(p.size(), 4u);
  EXPECT_NEAR(PolygonArea(p), 2 * r * h, 1e-15);
  // Rolled by half a vertex step first: the widest vertex pair sits at +-pi/128 from x.
  const Eigen::Quaterniond rolled =
      q * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 128, Eigen::Vector3d::UnitZ()));
  const Polygon2 p2 =
      ProjectToGround(MakeObject(Cylinder{r, h}, Eigen::Vector3d::Zero(), rolled), kDown);
  EXPECT_NEAR(PolygonArea(p2), 2 * r * std::cos(M_PI / 128) * h, 1e-15);
}

// Tilted by alpha: the hull of two projected ellipses; matches an independent hull of the
// same 2n points, and the true silhouette area pi r^2 cos(alpha) + 2 r h sin(alpha).
TEST(ProjectToGround, CylinderTilted) {
  const double r = 0.08, h = 0.25, alpha = 0.5;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitY()));
  const Object o = MakeObject(Cylinder{r, h}, Eigen::Vector3d(0.1, 0.2, 0.3), q);
  const Polygon2 p = ProjectToGround(o, kDown);
  std::vector<Eigen::Vector2d> pts;
  for (double z : {-0.5 * h, 0.5 * h}) {
    for (int k = 0; k < 64; ++k) {
      const double t = 2 * M_PI * k / 64;
      const Eigen::Vector3d p_W = o.X_WB() * Eigen::Vector3d(r * std::cos(t), r * std::sin(t), z);
      pts.emplace_back(p_W.x(), p_W.y());
    }
  }
  const Polygon2 ref = ReferenceHull(pts);
  EXPECT_EQ(p.size(), ref.size());
  EXPECT_NEAR(PolygonArea(p), std::abs(SignedArea(ref)), 1e-15);
  const double exact = M_PI * r * r * std::cos(alpha) + 2 * r * h * std::sin(alpha);
  EXPECT_NEAR(PolygonArea(p), exact, 0.002 * exact);
  ExpectCounterClockwiseConvex(p);
}

// Sphere: a 64-gon about the projected centre, first vertex at angle 0 (along u).
TEST(ProjectToGround, Sphere) {
  const double r = 0.07;
  const Polygon2 p = ProjectToGround(MakeObject(Sphere{r}, Eigen::Vector3d(1, 2, 3)), kDown);
  ASSERT_EQ(p.size(), 64u);
  EXPECT_TRUE(p[0].isApprox(Eigen::Vector2d(1 + r, 2)));
  EXPECT_NEAR(PolygonArea(p), NGonArea(r, 64), 1e-15);
  ExpectCounterClockwiseConvex(p);
}

// Bad inputs are rejected with the offending value in the message.
TEST(ProjectToGround, Validation) {
  try {
    ProjectToGround(MakeObject(Box{}), kDown, 2);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got 2"), std::string::npos) << e.what();
  }
  try {
    ProjectToGround(MakeObject(Sphere{-1}), kDown);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sphere radius -1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ProjectToGround(MakeObject(Box{Eigen::Vector3d(1, 0, 1)}), kDown),
               std::invalid_argument);
  EXPECT_THROW(ProjectToGround(MakeObject(Box{}), Eigen::Vector3d::Zero()), std::invalid_argument);
}

// Area is orientation independent; degenerate polygons have none; NaN is rejected.
TEST(PolygonArea, Basics) {
  Polygon2 square{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(PolygonArea(square), 2.0);
  std::reverse(square.begin(), square.end());
  EXPECT_DOUBLE_EQ(PolygonArea(square), 2.0);
  EXPECT_EQ(PolygonArea({}), 0.0);
  EXPECT_EQ(PolygonArea({{0, 0}, {1, 1}}), 0.0);
  EXPECT_THROW(PolygonArea({{0, 0}, {NAN, 0}, {0, 1}}), std::invalid_argument);
}

// Overlap, containment, touching and disjoint squares.
TEST(IntersectWith, Squares) {
  const Polygon2 a = ProjectToGround(BoxOver(0, 1, 0, 1), kDown);
  const std::vector<Polygon2> others = {
      ProjectToGround(BoxOver(0.5, 1.5, 0, 1), kDown),          // right half
      ProjectToGround(BoxOver(0.25, 0.75, 0.25, 0.75), kDown),  // inside
      ProjectToGround(BoxOver(1, 2, 0, 1), kDown),              // shares an edge
      ProjectToGround(BoxOver(3, 4, 3, 4), kDown),              // far away
      ProjectToGround(BoxOver(-1, 2, -1, 2), kDown),            // contains a
      {},                                                       // empty
  };
  const std::vector<Polygon2> pieces = IntersectWith(a, others);
  ASSERT_EQ(pieces.size(), others.size());
  EXPECT_NEAR(PolygonArea(pieces[0]), 0.5, 1e-15);
  EXPECT_NEAR(PolygonArea(pieces[1]), 0.25, 1e-15);
  EXPECT_TRUE(pieces[2].empty());
  EXPECT_TRUE(pieces[3].empty());
  EXPECT_NEAR(PolygonArea(pieces[4]), 1.0, 1e-15);
  EXPECT_TRUE(pieces[5].empty());
  // A diamond inside the square's corner region: a triangle of area 1/8.
  const Polygon2 diamond{{1, 0.5}, {1.5, 1}, {1, 1.5}, {0.5, 1}};
  EXPECT_NEAR(PolygonArea(IntersectWith(a, {diamond})[0]), 0.125, 1e-15);
  // Degenerate overlaps: identical polygons, collinear shared edges, identical 64-gons.
  EXPECT_NEAR(PolygonArea(IntersectWith(a, {a})[0]), 1.0, 1e-15);
  const Polygon2 strip = ProjectToGround(BoxOver(0, 1, 0.5, 2), kDown);
  EXPECT_NEAR(PolygonArea(IntersectWith(a, {strip})[0]), 0.5, 1e-15);
  const Polygon2 disc = ProjectToGround(MakeObject(Sphere{0.3}), kDown);
  EXPECT_NEAR(PolygonArea(IntersectWith(disc, {disc})[0]), NGonArea(0.3, 64), 1e-15);
  // Clockwise input is accepted.
  Polygon2 cw = others[0];
  std::reverse(cw.begin(), cw.end());
  EXPECT_NEAR(PolygonArea(IntersectWith(a, {cw})[0]), 0.5, 1e-15);
}

// Seeded random shapes: P ∩ Q and Q ∩ P are different clip computations with the same area,
// no larger than either polygon, and convex counter-clockwise.
TEST(IntersectWith, RandomSymmetry) {
  std::mt19937 gen(42);
  for (int s = 0; s < 300; ++s) {
    const Shape shapes[3] = {Box{Eigen::Vector3d(0.1 + 0.2 * Uniform(gen), 0.2, 0.05)},
                             Cylinder{0.05 + 0.05 * Uniform(gen), 0.2}, Sphere{0.08}};
    const Object a = MakeObject(shapes[s % 3], Eigen::Vector3d::Zero(), RandomRotation(gen));
    const Object c =
        MakeObject(shapes[(s / 3) % 3],
                   Eigen::Vector3d(0.3 * Uniform(gen) - 0.15, 0.3 * Uniform(gen) - 0.15, 0),
                   RandomRotation(gen));
    const Polygon2 pa = ProjectToGround(a, kDown), pc = ProjectToGround(c, kDown);
    const Polygon2 ac = IntersectWith(pa, {pc})[0], ca = IntersectWith(pc, {pa})[0];
    EXPECT_NEAR(PolygonArea(ac), PolygonArea(ca), 1e-14) << "sample " << s;
    EXPECT_LE(PolygonArea(ac), std::min(PolygonArea(pa), PolygonArea(pc)) + 1e-15);
    if (!ac.empty()) {
      EXPECT_GT(SignedArea(ac), 0);
    }
  }
}

// r_s for a box half over its support.
TEST(SupportAreaRatio, HalfSupported) {
  const Polygon2 a = ProjectToGround(BoxOver(0, 1, 0, 1, 1), kDown);
  EXPECT_NEAR(SupportAreaRatio(a, {ProjectToGround(BoxOver(0.5, 3, -1, 2), kDown)}), 0.5, 1e-12);
}

// Two separated supports under the ends: the hull fills the gap.
TEST(SupportAreaRatio, HullFillsGap) {
  const Polygon2 a = ProjectToGround(BoxOver(-0.5, 0.5, -0.5, 0.5, 1), kDown);
  const Polygon2 left = ProjectToGround(BoxOver(-0.7, -0.3, -1, 1), kDown);
  const Polygon2 right = ProjectToGround(BoxOver(0.3, 0.7, -1, 1), kDown);
  EXPECT_NEAR(SupportAreaRatio(a, {left, right}), 1.0, 1e-12);
  EXPECT_NEAR(SupportAreaRatio(a, {left}), 0.2, 1e-12);
  // Supports under two opposite corners: the unit square minus two triangles with legs 0.8.
  const Polygon2 c1 = ProjectToGround(BoxOver(-0.6, -0.3, -0.6, -0.3), kDown);
  const Polygon2 c2 = ProjectToGround(BoxOver(0.3, 0.6, 0.3, 0.6), kDown);
  EXPECT_NEAR(SupportAreaRatio(a, {c1, c2}), 1 - 0.8 * 0.8, 1e-12);
  // The same through the piecewise API.
  const std::vector<Polygon2> pieces = IntersectWith(a, {c1, c2});
  EXPECT_NEAR(HullAreaRatio(a, {&pieces[0], &pieces[1]}), 0.36, 1e-12);
  EXPECT_NEAR(HullAreaRatio(a, {&pieces[0]}), 0.04, 1e-12);
}

// No supporters, or supporters beside the object: r_s = 0.
TEST(SupportAreaRatio, Unsupported) {
  const Polygon2 a = ProjectToGround(BoxOver(0, 1, 0, 1, 1), kDown);
  EXPECT_EQ(SupportAreaRatio(a, {}), 0.0);
  EXPECT_EQ(SupportAreaRatio(a, {ProjectToGround(BoxOver(1, 2, 0, 1), kDown)}), 0.0);
  EXPECT_EQ(HullAreaRatio(a, {}), 0.0);
  EXPECT_THROW(HullAreaRatio(a, {nullptr}), std::invalid_argument);
  EXPECT_THROW(HullAreaRatio({}, {}), std::invalid_argument);
}

// Rotating the whole scene together with gravity changes no area and no ratio.
TEST(SupportAreaRatio, GravityNotAlongMinusZ) {
  const std::vector<Object> objects = {
      BoxOver(-0.5, 0.5, -0.5, 0.5, 1), BoxOver(-0.6, -0.3, -0.6, -0.3),
      BoxOver(0.3, 0.6, 0.3, 0.6),
      MakeObject(Cylinder{0.2, 0.3}, Eigen::Vector3d(0.4, -0.4, 0),
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())))};
  auto ratio = [&](const Eigen::Isometry3d& X) {
    std::vector<Polygon2> p;
    for (Object o : objects) {
      o.position_WB = X * o.position_WB;
      o.orientation_WB = Eigen::Quaterniond(X.linear()) * o.orientation_WB;
      p.push_back(ProjectToGround(o, X.linear() * kDown));
    }
    return std::make_pair(PolygonArea(p[3]), SupportAreaRatio(p[0], {p[1], p[2], p[3]}));
  };
  const auto [area0, r0] = ratio(Eigen::Isometry3d::Identity());
  EXPECT_GT(r0, 0.36);
  EXPECT_LT(r0, 1.0);
  std::mt19937 gen(3);
  for (int i = 0; i < 20; ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = RandomRotation(gen).toRotationMatrix();
    X.translation() = Eigen::Vector3d(Uniform(gen), Uniform(gen), Uniform(gen));
    const auto [area, r] = ratio(X);
    EXPECT_NEAR(area, area0, 1e-12);
    EXPECT_NEAR(r, r0, 1e-12);
  }
}

// Two overlapping 64-gons: the area of their intersection against CGAL
// Boolean_set_operations_2 with the exact kernel. (Its cost, and a pile's worth of UD work,
// are measured by bench/perf/ud_bench.cc, not here.)
TEST(IntersectWith, OverlappingRegular64GonsMatchCgal) {
  const Polygon2 a = testing::RegularPolygon(0, 0, 0.1, 64);
  const std::vector<Polygon2> others{testing::RegularPolygon(0.07, 0.02, 0.08, 64, 0.3)};
  EXPECT_NEAR(PolygonArea(IntersectWith(a, others)[0]), 0.012456271, 1e-9);
}

}  // namespace
}  // namespace supportbench
