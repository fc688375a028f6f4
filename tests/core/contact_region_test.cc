// Contact regions against analytic answers: a box on a box at an offset (rectangle), a box
// on a box's edge (segment), a lying cylinder (segment), a sphere (point), a standing
// cylinder (disc), and degenerate input (skipped with a warning).
#include "core/contact_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/core/test_scenes.h"

namespace supportbench {
namespace {

using testing::AxisAngleDeg;
using testing::MakeBox;
using testing::MakeObject;
using testing::MakeTable;

// The region of the one contact between objects i and j.
ContactRegion RegionOf(const Scene& scene, int i, int j) {
  const std::vector<Contact> contacts = ComputeContacts(scene, ContactOptions{0.01});
  for (size_t k = 0; k < contacts.size(); ++k) {
    if (contacts[k].a == std::min(i, j) && contacts[k].b == std::max(i, j)) {
      return ComputeContactRegion(scene, contacts[k], static_cast<int>(k), RegionOptions{});
    }
  }
  ADD_FAILURE() << "no contact between " << i << " and " << j;
  return {};
}

// Axis-aligned bounds of the region's vertices.
Eigen::AlignedBox3d Bounds(const ContactRegion& r) {
  Eigen::AlignedBox3d box;
  for (const auto& v : r.vertices_W) box.extend(v);
  return box;
}

TEST(ContactRegion, BoxOnBoxAtAnOffsetIsTheOverlapRectangle) {
  Scene scene;
  scene.objects.push_back(MakeBox("low", {0.2, 0.2, 0.1}, {0, 0, 0.05}));
  scene.objects.push_back(MakeBox("high", {0.1, 0.1, 0.1}, {0.08, 0.03, 0.15}));
  const ContactRegion r = RegionOf(scene, 0, 1);
  ASSERT_TRUE(r.valid) << r.warning;
  EXPECT_EQ(r.kind, RegionKind::kPolygon);
  EXPECT_EQ(r.vertices_W.size(), 4u);
  EXPECT_NEAR(r.area_m2, 0.07 * 0.1, 1e-9);
  const Eigen::AlignedBox3d b = Bounds(r);
  EXPECT_NEAR(b.min().x(), 0.03, 1e-9);
  EXPECT_NEAR(b.max().x(), 0.10, 1e-9);
  EXPECT_NEAR(b.min().y(), -0.02, 1e-9);
  EXPECT_NEAR(b.max().y(), 0.08, 1e-9);
  EXPECT_NEAR(b.min().z(), 0.1, 1e-9);
  EXPECT_NEAR(b.max().z(), 0.1, 1e-9);
  EXPECT_NEAR(r.normal_W.z(), 1, 1e-12);
}

TEST(ContactRegion, BoxOnABoxEdgeIsTheEdgeSegment) {
  // A cube turned 45 degrees about x has a top edge along x at z = 0.05 sqrt(2).
  const double top = 0.05 * std::sqrt(2.0);
  Scene scene;
  scene.objects.push_back(
      MakeBox("edge", {0.1, 0.1, 0.1}, {0, 0, 0}, AxisAngleDeg(Eigen::Vector3d::UnitX(), 45)));
  scene.objects.push_back(MakeBox("plate", {0.3, 0.3, 0.02}, {0.02, 0, top + 0.01}));
  const ContactRegion r = RegionOf(scene, 0, 1);
  ASSERT_TRUE(r.valid) << r.warning;
  EXPECT_EQ(r.kind, RegionKind::kSegment);
  EXPECT_NEAR(r.length_m, 0.1, 1e-9);
  for (const auto& v : r.vertices_W) {
    EXPECT_NEAR(v.y(), 0, 1e-9);
    EXPECT_NEAR(v.z(), top, 1e-9);
  }
  EXPECT_NEAR(Bounds(r).min().x(), -0.05, 1e-9);
}

TEST(ContactRegion, BoxOverhangingAnEdgeKeepsOnlyTheSharedPart) {
  // The plate covers x in [0.0, 0.3] only: the segment is cut at x = 0.
  const double top = 0.05 * std::sqrt(2.0);
  Scene scene;
  scene.objects.push_back(
      MakeBox("edge", {0.1, 0.1, 0.1}, {0, 0, 0}, AxisAngleDeg(Eigen::Vector3d::UnitX(), 45)));
  scene.objects.push_back(MakeBox("plate", {0.3, 0.3, 0.02}, {0.15, 0, top + 0.01}));
  const ContactRegion r = RegionOf(scene, 0, 1);
  EXPECT_EQ(r.kind, RegionKind::kSegment);
  EXPECT_NEAR(r.length_m, 0.05, 1e-9);
}

TEST(ContactRegion, LyingCylinderIsItsSideLine) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeObject("cyl", Cylinder{0.03, 0.12}, {0.1, 0.05, 0.03},
                                     AxisAngleDeg(Eigen::Vector3d::UnitY(), 90)));
  const ContactRegion r = RegionOf(scene, 0, 1);
  ASSERT_TRUE(r.valid) << r.warning;
  EXPECT_EQ(r.kind, RegionKind::kSegment);
  EXPECT_NEAR(r.length_m, 0.12, 1e-9);
  const Eigen::AlignedBox3d b = Bounds(r);
  EXPECT_NEAR(b.min().x(), 0.04, 1e-9);
  EXPECT_NEAR(b.max().x(), 0.16, 1e-9);
  EXPECT_NEAR(b.min().y(), 0.05, 1e-9);
  EXPECT_NEAR(b.max().z(), 0, 1e-9);
}

TEST(ContactRegion, StandingCylinderIsItsCapDisc) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeObject("cyl", Cylinder{0.03, 0.12}, {0.1, 0, 0.06}));
  const ContactRegion r = RegionOf(scene, 0, 1);
  EXPECT_EQ(r.kind, RegionKind::kPolygon);
  const int n = RegionOptions{}.polygon_sides;
  EXPECT_NEAR(r.area_m2, 0.5 * n * 0.03 * 0.03 * std::sin(2 * M_PI / n), 1e-9);
}

TEST(ContactRegion, SphereIsAPoint) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeObject("ball", Sphere{0.04}, {0.2, -0.1, 0.0395}));
  const ContactRegion r = RegionOf(scene, 0, 1);
  EXPECT_EQ(r.kind, RegionKind::kPoint);
  ASSERT_EQ(r.vertices_W.size(), 1u);
  EXPECT_NEAR(r.vertices_W[0].x(), 0.2, 1e-9);
  EXPECT_NEAR(r.vertices_W[0].y(), -0.1, 1e-9);
  EXPECT_NEAR(r.vertices_W[0].z(), -0.00025, 1e-6);  // mid-plane of a 0.5 mm overlap
}

TEST(ContactRegion, CrossedCylindersMeetInAPoint) {
  Scene scene;
  scene.objects.push_back(MakeObject("low", Cylinder{0.03, 0.2}, {0, 0, 0.03},
                                     AxisAngleDeg(Eigen::Vector3d::UnitY(), 90), true));
  scene.objects.push_back(MakeObject("high", Cylinder{0.03, 0.2}, {0, 0, 0.09},
                                     AxisAngleDeg(Eigen::Vector3d::UnitX(), 90)));
  const ContactRegion r = RegionOf(scene, 0, 1);
  ASSERT_TRUE(r.valid) << r.warning;
  // Two crossing lines: a point, or a segment no longer than the strip allows.
  EXPECT_LE(r.length_m, 2 * std::sqrt(2.0) * RegionOptions{}.band_m + 1e-9);
  EXPECT_NEAR(Bounds(r).center().x(), 0, 1e-6);
  EXPECT_NEAR(Bounds(r).center().y(), 0, 1e-6);
}

TEST(ContactRegion, DegenerateShapesAndPlanesAreSkippedWithAWarning) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeBox("flat", {0.1, 0.1, 0.0}, {0, 0, 0}));
  Contact c;
  c.a = 0;
  c.b = 1;
  ContactRegion r = ComputeContactRegion(scene, c, 0, RegionOptions{});
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.warning.find("flat"), std::string::npos) << r.warning;

  scene.objects[1] = MakeBox("ok", {0.1, 0.1, 0.1}, {0, 0, 0.05});
  c.normal_W = Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 1);
  r = ComputeContactRegion(scene, c, 0, RegionOptions{});
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.warning.find("not finite"), std::string::npos) << r.warning;
}

TEST(ContactRegion, BadOptionsAreRejected) {
  const auto message = [](const RegionOptions& o) {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  RegionOptions o;
  o.band_m = 0;
  EXPECT_EQ(message(o), "region options: band_m must be finite and > 0, got 0");
  o = RegionOptions{};
  o.polygon_sides = 3;
  EXPECT_EQ(message(o), "region options: polygon_sides must be >= 8, got 3");
}

}  // namespace
}  // namespace supportbench
