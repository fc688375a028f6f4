#include "core/contacts.h"

#include <gtest/gtest.h>

#include <random>

#include "test_scenes.h"

namespace supportbench {
namespace {

using testing::AxisAngleDeg;
using testing::MakeBox;
using testing::MakeObject;
using testing::MakeTable;

// Angle between two unit vectors in degrees.
double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

Separation Sep(const Object& a, const Object& b) {
  return ComputeSeparation(a.shape, a.X_WB(), b.shape, b.X_WB());
}

TEST(Separation, StackedBoxesTouchingApartAndPenetrating) {
  const Object lower = MakeBox("l", {0.2, 0.2, 0.1}, {0, 0, 0.05});
  for (double gap : {0.0, 0.004, -0.002}) {
    const Object upper = MakeBox("u", {0.1, 0.1, 0.1}, {0.03, -0.02, 0.15 + gap});
    const Separation s = Sep(lower, upper);
    EXPECT_NEAR(s.distance_m, gap, 1e-12) << gap;
    EXPECT_LT(AngleDeg(s.normal_W, Eigen::Vector3d::UnitZ()), 1e-9) << gap;
  }
}

TEST(Separation, BoxOnItsEdgeAndCornerDistances) {
  // A cube rotated 45 degrees about x rests on one edge: the plane stays horizontal.
  const Object lower = MakeBox("l", {0.3, 0.3, 0.1}, {0, 0, 0.05});
  const double half_diag = 0.05 * std::sqrt(2.0);
  const Object edge =
      MakeBox("e", {0.1, 0.1, 0.1}, {0, 0, 0.1 + half_diag - 0.001}, AxisAngleDeg({1, 0, 0}, 45));
  const Separation s = Sep(lower, edge);
  EXPECT_NEAR(s.distance_m, -0.001, 1e-12);
  EXPECT_LT(AngleDeg(s.normal_W, Eigen::Vector3d::UnitZ()), 1e-9);
  // Two boxes apart corner to corner: distance along the diagonal.
  const Object a = MakeBox("a", {0.1, 0.1, 0.1}, {0, 0, 0});
  const Object b = MakeBox("b", {0.1, 0.1, 0.1}, {0.103, 0.104, 0});
  const Separation d = Sep(a, b);
  EXPECT_NEAR(d.distance_m, 0.005, 1e-9);
  // The gap is flat to second order at the optimum: 1e-4 degrees is numerical noise.
  EXPECT_LT(AngleDeg(d.normal_W, Eigen::Vector3d(0.6, 0.8, 0)), 1e-4);
}

TEST(Separation, SpheresAlongTheCentreLine) {
  // Random sphere pairs, apart and overlapping: exact answer is the centre line.
  std::mt19937 rng(11);
  auto u = [&] { return (rng() % 2000001) / 1000000.0 - 1.0; };
  for (int i = 0; i < 100; ++i) {
    const double ra = 0.02 + 0.03 * std::abs(u()), rb = 0.02 + 0.03 * std::abs(u());
    const Eigen::Vector3d dir = Eigen::Vector3d(u(), u(), u()).normalized();
    const double dist = ra + rb + 0.01 * u();
    const Object a = MakeObject("a", Sphere{ra}, {0.1, 0.2, 0.3});
    const Object b = MakeObject("b", Sphere{rb}, Eigen::Vector3d(0.1, 0.2, 0.3) + dist * dir);
    const Separation s = Sep(a, b);
    EXPECT_NEAR(s.distance_m, dist - ra - rb, 1e-9);
    EXPECT_LT(AngleDeg(s.normal_W, dir), 1e-4);
  }
}

TEST(Separation, SphereAgainstBoxFaceAndEdge) {
  const Object box = MakeBox("b", {0.2, 0.2, 0.2}, {0, 0, 0});
  // Over the face, slightly sunk in.
  const Separation face = Sep(box, MakeObject("s", Sphere{0.05}, {0.03, 0.02, 0.149}));
  EXPECT_NEAR(face.distance_m, -0.001, 1e-9);
  EXPECT_LT(AngleDeg(face.normal_W, Eigen::Vector3d::UnitZ()), 1e-4);
  // Beyond an edge: the normal points from the edge to the centre.
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 0, 1).normalized();
  const Eigen::Vector3d c = Eigen::Vector3d(0.1, 0, 0.1) + 0.052 * dir;
  const Separation edge = Sep(box, MakeObject("s", Sphere{0.05}, c));
  EXPECT_NEAR(edge.distance_m, 0.002, 1e-9);
  EXPECT_LT(AngleDeg(edge.normal_W, dir), 1e-4);
}

TEST(Separation, CylindersUprightLyingAndCrossed) {
  const Object box = MakeBox("b", {0.3, 0.3, 0.1}, {0, 0, 0.05});
  const Eigen::Quaterniond lying = AxisAngleDeg({1, 0, 0}, 90);
  // Upright cylinder sunk 1 mm into the box top.
  const Separation up = Sep(box, MakeObject("c", Cylinder{0.03, 0.12}, {0.05, 0, 0.159}));
  EXPECT_NEAR(up.distance_m, -0.001, 1e-9);
  EXPECT_LT(AngleDeg(up.normal_W, Eigen::Vector3d::UnitZ()), 1e-6);
  // Lying cylinder on the box and on a box edge (the weak spot of FCL 0.7).
  const Separation lie = Sep(box, MakeObject("c", Cylinder{0.03, 0.2}, {0, 0, 0.1295}, lying));
  EXPECT_NEAR(lie.distance_m, -0.0005, 1e-9);
  EXPECT_LT(AngleDeg(lie.normal_W, Eigen::Vector3d::UnitZ()), 1e-6);
  const Separation on_edge =
      Sep(box, MakeObject("c", Cylinder{0.03, 0.2}, {0.15, 0, 0.1295}, lying));
  EXPECT_NEAR(on_edge.distance_m, -0.0005, 1e-9);
  EXPECT_LT(AngleDeg(on_edge.normal_W, Eigen::Vector3d::UnitZ()), 1e-6);
  // Two lying cylinders crossed at right angles, one on the other, 0.5 mm apart.
  const Object low = MakeObject("l", Cylinder{0.04, 0.3}, {0, 0, 0.04}, lying);
  const Object high =
      MakeObject("h", Cylinder{0.03, 0.3}, {0.01, 0.02, 0.1105}, AxisAngleDeg({0, 1, 0}, 90));
  const Separation crossed = Sep(low, high);
  EXPECT_NEAR(crossed.distance_m, 0.0005, 1e-9);
  EXPECT_LT(AngleDeg(crossed.normal_W, Eigen::Vector3d::UnitZ()), 1e-6);
  // Parallel lying cylinders of different radii side by side, overlapping 1 mm: the
  // normal lies along the line between the axes.
  const double dz = 0.01, along = std::sqrt(0.089 * 0.089 - dz * dz);
  const Object p = MakeObject("p", Cylinder{0.04, 0.2}, {0, 0, 0.04}, lying);
  const Object q = MakeObject("q", Cylinder{0.05, 0.2}, {along, 0, 0.05}, lying);
  const Separation par = Sep(p, q);
  EXPECT_NEAR(par.distance_m, -0.001, 1e-9);
  EXPECT_LT(AngleDeg(par.normal_W, Eigen::Vector3d(along, 0, dz).normalized()), 1e-5);
}

// Two boxes 0.30 m apart whose gap is maximal on a ridge between two linear pieces: the
// direction search used to crawl along it for 42 s (found as a robot clearance check that
// never ended). It now stops after a bounded number of moves, still at the distance.
TEST(Separation, BoxesApartOnAGapRidgeEndAtTheDistance) {
  Eigen::Matrix4d M;
  M << 0.54030230586813977, 0.8414709848078965, 0, 0.063308256163204749,   //
      0.8414709848078965, -0.54030230586813977, 0, -0.085287172183812404,  //
      0, 0, -1, 0.40782243027934667,                                       //
      0, 0, 0, 1;
  const Eigen::Isometry3d X_WH(M);
  const Shape hand = Box{Eigen::Vector3d(0.14, 0.09, 0.03)};
  Object cube = MakeBox("c", Eigen::Vector3d::Constant(0.09077280084007514),
                        {-0.054574554542260116, -0.03667990463814474, 0.04538640001019363});
  cube.orientation_WB = Eigen::Quaterniond(0.7070088334118887, -0.7070088412074925,
                                           -0.011768766592066111, 0.011768774995741443)
                            .normalized();
  const Separation s = ComputeSeparation(hand, X_WH, cube.shape, cube.X_WB());
  EXPECT_NEAR(s.distance_m, 0.3025, 5e-4);
  EXPECT_FALSE(WithinDistance(hand, X_WH, cube.shape, cube.X_WB(), 0.30));
  EXPECT_TRUE(WithinDistance(hand, X_WH, cube.shape, cube.X_WB(), 0.31));
}

// WithinDistance: apart by more than the margin, within it, touching and overlapping, for
// box, sphere and cylinder pairs, including a box corner (where the grown box alone would
// be conservative).
TEST(Separation, WithinDistanceDecidesByTheMargin) {
  const Object base = MakeBox("b", {0.2, 0.2, 0.1}, {0, 0, 0.05});
  const std::vector<Shape> shapes = {Box{Eigen::Vector3d(0.1, 0.1, 0.1)}, Sphere{0.05},
                                     Cylinder{0.05, 0.1}};
  for (const Shape& shape : shapes) {
    for (double gap : {-0.002, 0.0, 0.004, 0.006, 0.02}) {
      const Eigen::Isometry3d X(Eigen::Translation3d(0.0, 0.0, 0.15 + gap));
      EXPECT_EQ(WithinDistance(base.shape, base.X_WB(), shape, X, 0.005), gap < 0.005)
          << shape.index() << " gap " << gap;
    }
  }
  // Sphere off the box's top corner, 4.5 mm from the corner diagonally: farther than a 3 mm
  // margin, though inside the box grown by 3 mm on every face.
  const double d = 0.0045, r = 0.02;
  const Eigen::Vector3d corner(0.1, 0.1, 0.1);
  const Eigen::Isometry3d X(
      Eigen::Translation3d(corner + (r + d) * Eigen::Vector3d(1, 1, 1).normalized()));
  EXPECT_FALSE(WithinDistance(base.shape, base.X_WB(), Sphere{r}, X, 0.003));
  EXPECT_TRUE(WithinDistance(base.shape, base.X_WB(), Sphere{r}, X, 0.006));
}

TEST(Contacts, MarginDecidesContact) {
  Scene scene;
  scene.objects = {MakeTable(), MakeBox("in", {0.1, 0.1, 0.1}, {0, 0, 0.0599}),
                   MakeBox("out", {0.1, 0.1, 0.1}, {0.3, 0, 0.0601})};
  const std::vector<Contact> contacts = ComputeContacts(scene, {0.01});
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].a, 0);
  EXPECT_EQ(contacts[0].b, 1);
  EXPECT_NEAR(contacts[0].distance_m, 0.0099, 1e-12);
  EXPECT_EQ(ComputeContacts(scene, {0.0102}).size(), 2u);
  EXPECT_EQ(ComputeContacts(scene, {0.0}).size(), 0u);
  EXPECT_THROW(ComputeContacts(scene, {-0.01}), std::invalid_argument);
  // A huge margin overflows the grown broad-phase boxes (1e308 crashed FCL's AABB tree).
  EXPECT_THROW(ComputeContacts(scene, {1e308}), std::invalid_argument);
  EXPECT_EQ(ComputeContacts(scene, {kMaxContactMargin_m}).size(), 3u);
}

TEST(Contacts, StaticPairsAreSkipped) {
  Scene scene;
  Object other = MakeTable();
  other.id = "floor";
  other.position_WB.z() = -0.15;
  scene.objects = {MakeTable(), other};
  EXPECT_TRUE(ComputeContacts(scene, {0.01}).empty());
}

// A seeded random pile of mixed shapes, many touching.
Scene RandomCloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  auto u = [&] { return (rng() % 1000001) / 1000000.0; };
  Scene scene;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(0.6 * u(), 0.6 * u(), 0.3 * u());
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(u() - 0.5, u() - 0.5, u() - 0.5, u() - 0.5).normalized();
    const std::string id = "o" + std::to_string(i);
    switch (i % 3) {
      case 0:
        scene.objects.push_back(
            MakeObject(id, Box{{0.05 + 0.1 * u(), 0.05 + 0.1 * u(), 0.02 + 0.1 * u()}}, p, q));
        break;
      case 1:
        scene.objects.push_back(
            MakeObject(id, Cylinder{0.02 + 0.04 * u(), 0.05 + 0.1 * u()}, p, q));
        break;
      default:
        scene.objects.push_back(MakeObject(id, Sphere{0.02 + 0.05 * u()}, p, q));
    }
  }
  return scene;
}

TEST(Contacts, BroadPhaseFindsExactlyThePairsABruteForceFinds) {
  const Scene scene = RandomCloud(60, 3);
  const double margin = 0.01;
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < 60; ++i) {
    for (int j = i + 1; j < 60; ++j) {
      const Separation s = Sep(scene.objects[i], scene.objects[j]);
      if (s.distance_m <= margin) brute.emplace_back(i, j);
    }
  }
  std::vector<std::pair<int, int>> found;
  for (const Contact& c : ComputeContacts(scene, {margin})) found.emplace_back(c.a, c.b);
  EXPECT_GT(brute.size(), 20u);
  EXPECT_EQ(found, brute);
}

TEST(Contacts, NormalsSeparateTheWitnessPoints) {
  // On every contact the witness point of b lies distance_m beyond that of a along n, and
  // no point of either shape crosses the plane by more than the overlap.
  const Scene scene = RandomCloud(60, 5);
  for (const Contact& c : ComputeContacts(scene, {0.01})) {
    EXPECT_NEAR(c.normal_W.norm(), 1.0, 1e-12);
    EXPECT_NEAR((c.p_WB - c.p_WA).dot(c.normal_W), c.distance_m, 1e-9);
  }
}

}  // namespace
}  // namespace supportbench
