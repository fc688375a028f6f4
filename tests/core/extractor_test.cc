#include "core/extractor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "test_scenes.h"

namespace supportbench {
namespace {

using testing::AxisAngleDeg;
using testing::MakeBox;
using testing::MakeObject;
using testing::MakeTable;
using Named = std::set<std::tuple<std::string, std::string, EdgeKind>>;

// Edges by name with kinds, for readable expectations.
Named EdgesOf(const SupportGraph& g) {
  Named out;
  for (const Edge& e : g.Edges()) out.insert({g.nodes()[e.from], g.nodes()[e.to], e.kind});
  return out;
}

SupportGraph Extract(const Scene& scene, const std::string& strategy, double margin = 0.01) {
  ExtractorOptions options;
  options.strategy = Strategy::Parse(strategy);
  options.contact_margin_m = margin;
  return ExtractSupport(scene, options).graph;
}

constexpr EdgeKind C = EdgeKind::kCertain;
constexpr EdgeKind U = EdgeKind::kUnknown;
constexpr EdgeKind X = EdgeKind::kUncertain;

TEST(Strategy, ParsesAndNamesThePaperSix) {
  std::vector<std::string> names;
  for (const Strategy& s : PaperStrategies()) names.push_back(s.Name());
  EXPECT_EQ(names, (std::vector<std::string>{"a0", "a10N", "a10S", "a0+UD", "a10N+UD", "a10S+UD"}));
  for (const std::string& n : names) EXPECT_EQ(Strategy::Parse(n).Name(), n);
  EXPECT_EQ(Strategy::Parse("A10n+ud").Name(), "a10N+UD");
  EXPECT_EQ(Strategy::Parse("a7.5S").Name(), "a7.5S");
  EXPECT_EQ(Strategy::Parse("a0N").Name(), "a0");
  for (const char* bad : {"", "a", "a10", "b10N", "a10X", "a10N+", "a10N+UDX", "a95N", "a-1N"}) {
    EXPECT_THROW(Strategy::Parse(bad), std::invalid_argument) << bad;
  }
}

TEST(Extractor, StackIsSupportedBottomUp) {
  Scene scene;
  scene.objects = {MakeTable(), MakeBox("A", {0.1, 0.1, 0.1}, {0, 0, 0.05}),
                   MakeBox("B", {0.1, 0.1, 0.1}, {0.01, 0, 0.15}),
                   MakeBox("C", {0.1, 0.1, 0.1}, {0, 0.01, 0.25})};
  for (const Strategy& s : PaperStrategies()) {
    EXPECT_EQ(EdgesOf(Extract(scene, s.Name())),
              (Named{{"table", "A", C}, {"A", "B", C}, {"B", "C", C}}))
        << s.Name();
  }
}

// Two spheres whose centre line is `deg` degrees from horizontal: the separating plane is
// `deg` from vertical, and the higher sphere acts on the lower one.
Scene SpherePair(double deg) {
  Scene scene;
  const double r = 0.05, t = deg * M_PI / 180.0;
  scene.objects = {
      MakeObject("low", Sphere{r}, {0, 0, 0.5}),
      MakeObject("high", Sphere{r}, {2 * r * std::cos(t), 0, 0.5 + 2 * r * std::sin(t)})};
  return scene;
}

TEST(Extractor, PlaneAngleThresholdAtAndAroundAlphaMax) {
  ExtractorOptions options;
  options.strategy = Strategy::Parse("a10N");
  for (double deg : {0.0, 5.0, 9.9, 10.0, 10.1, 45.0, 90.0}) {
    const Extraction ex = ExtractSupport(SpherePair(deg), options);
    ASSERT_EQ(ex.acts.size(), 1u);
    EXPECT_NEAR(ex.acts[0].plane_angle_deg, deg, 1e-6);
    // Below alpha_max the pair is unknown; at and above it the act relation holds.
    EXPECT_EQ(ex.acts[0].unknown, deg < 10.0 - 1e-9) << deg;
    EXPECT_EQ(ex.graph.HasEdge(0, 1), deg >= 10.0 - 1e-9) << deg;
    EXPECT_FALSE(ex.graph.HasEdge(1, 0)) << deg;
  }
  // a10S: both directions, labelled unknown; a0: the act relation even at 5 degrees.
  EXPECT_EQ(EdgesOf(Extract(SpherePair(5), "a10S")),
            (Named{{"low", "high", U}, {"high", "low", U}}));
  EXPECT_EQ(EdgesOf(Extract(SpherePair(5), "a0")), (Named{{"low", "high", C}}));
  // An exactly vertical plane decides nothing, even with a0.
  EXPECT_TRUE(EdgesOf(Extract(SpherePair(0), "a0")).empty());
}

TEST(Extractor, ActDirectionFollowsGravity) {
  Scene scene = SpherePair(30);
  EXPECT_EQ(EdgesOf(Extract(scene, "a10N")), (Named{{"low", "high", C}}));
  scene.gravity_W = Eigen::Vector3d(0, 0, 9.81);  // upside down
  EXPECT_EQ(EdgesOf(Extract(scene, "a10N")), (Named{{"high", "low", C}}));
}

TEST(Extractor, StaticObjectsAreNeverSupported) {
  Scene scene;
  scene.objects = {MakeTable(), MakeBox("A", {0.1, 0.1, 0.1}, {0.45, 0, 0.05})};
  // A wall beside A: static, a vertical plane.
  Object wall = MakeBox("wall", {0.05, 1, 0.5}, {0.525, 0, 0.25});
  wall.is_static = true;
  scene.objects.push_back(wall);
  EXPECT_EQ(EdgesOf(Extract(scene, "a10S+UD")), (Named{{"table", "A", C}, {"wall", "A", U}}));
}

// Paper Fig. 3b built inline: board A on C, 3/4 overhanging, B on A's supported end.
Scene Overhang() {
  Scene scene;
  scene.objects = {MakeTable(), MakeBox("C", {0.1, 0.1, 0.1}, {-0.1, 0, 0.05}),
                   MakeBox("A", {0.4, 0.1, 0.02}, {0.05, 0, 0.11}),
                   MakeBox("B", {0.1, 0.1, 0.1}, {-0.1, 0, 0.17})};
  return scene;
}

TEST(Extractor, UncertaintyDetectionAddsTopDownEdge) {
  ExtractorOptions options;
  const Extraction ex = ExtractSupport(Overhang(), options);
  EXPECT_EQ(EdgesOf(ex.graph),
            (Named{{"table", "C", C}, {"C", "A", C}, {"A", "B", C}, {"B", "A", X}}));
  ASSERT_EQ(ex.ud_checks.size(), 2u);  // (C, A) and (A, B)
  for (const UdCheck& u : ex.ud_checks) {
    if (u.a == 2) {  // A over C
      EXPECT_NEAR(u.support_ratio, 0.25, 1e-9);
    }
    if (u.a == 1) {  // C on the table
      EXPECT_NEAR(u.support_ratio, 1.0, 1e-9);
    }
  }
  // A threshold below 0.25 keeps A "well supported".
  options.rs_min = 0.2;
  EXPECT_FALSE(ExtractSupport(Overhang(), options).graph.HasEdge(3, 2));
  // Without UD no uncertain edge.
  EXPECT_FALSE(Extract(Overhang(), "a10N").HasEdge(3, 2));
}

TEST(Extractor, FloatingObjectGetsUncertainEdgesToAllItSupports) {
  Scene scene;
  scene.objects = {MakeBox("A", {0.1, 0.1, 0.1}, {0, 0, 0.5}),
                   MakeBox("B", {0.1, 0.1, 0.1}, {0, 0, 0.6})};
  EXPECT_EQ(EdgesOf(Extract(scene, "a10N+UD")), (Named{{"A", "B", C}, {"B", "A", X}}));
}

TEST(Extractor, OptionsAreValidated) {
  ExtractorOptions options;
  options.contact_margin_m = -1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = {};
  options.rs_min = 1.5;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = {};
  options.contact_margin_m = 1e308;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

// A seeded pile of boxes, cylinders and spheres resting roughly on each other.
Scene RandomPile(unsigned seed) {
  std::mt19937 rng(seed);
  auto u = [&] { return (rng() % 1000001) / 1000000.0; };
  Scene scene;
  scene.objects.push_back(MakeTable());
  for (int i = 0; i < 14; ++i) {
    const Eigen::Vector3d p(0.4 * u() - 0.2, 0.4 * u() - 0.2, 0.04 + 0.2 * u());
    const Eigen::Quaterniond q = AxisAngleDeg({u() - 0.5, u() - 0.5, u() - 0.5}, 360 * u());
    const std::string id = "o" + std::to_string(i);
    if (i % 3 == 0) scene.objects.push_back(MakeObject(id, Sphere{0.03 + 0.03 * u()}, p, q));
    if (i % 3 == 1) scene.objects.push_back(MakeObject(id, Cylinder{0.03 + 0.03 * u(), 0.1}, p, q));
    if (i % 3 == 2) scene.objects.push_back(MakeBox(id, {0.1 + 0.1 * u(), 0.08, 0.05}, p, q));
  }
  return scene;
}

TEST(ExtractorProperties, InvariantUnderRigidMotionWithGravity) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Scene scene = RandomPile(seed);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = AxisAngleDeg({0.3, -0.5, 0.8}, 73).toRotationMatrix();
    X.translation() = Eigen::Vector3d(1.5, -2, 0.7);
    const Scene moved = TransformScene(scene, X);
    // The piles are dense enough to test something.
    ASSERT_GE(Extract(scene, "a10S+UD").num_edges(), 8) << "seed " << seed;
    for (const Strategy& s : PaperStrategies()) {
      EXPECT_EQ(EdgesOf(Extract(scene, s.Name())), EdgesOf(Extract(moved, s.Name())))
          << "seed " << seed << " " << s.Name();
    }
  }
}

TEST(ExtractorProperties, InvariantUnderPermutationOfObjects) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Scene scene = RandomPile(seed);
    Scene shuffled = scene;
    std::mt19937 rng(seed + 100);
    std::shuffle(shuffled.objects.begin(), shuffled.objects.end(), rng);
    for (const Strategy& s : PaperStrategies()) {
      EXPECT_EQ(EdgesOf(Extract(scene, s.Name())), EdgesOf(Extract(shuffled, s.Name())))
          << "seed " << seed << " " << s.Name();
    }
  }
}

TEST(ExtractorProperties, InvariantUnderScalingSceneAndMargin) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Scene scene = RandomPile(seed);
    for (double k : {0.5, 3.0}) {
      Scene scaled = scene;
      for (Object& o : scaled.objects) {
        o.position_WB *= k;
        if (auto* b = std::get_if<Box>(&o.shape)) b->size *= k;
        if (auto* c = std::get_if<Cylinder>(&o.shape)) c->radius *= k, c->height *= k;
        if (auto* sp = std::get_if<Sphere>(&o.shape)) sp->radius *= k;
      }
      for (const Strategy& s : PaperStrategies()) {
        EXPECT_EQ(EdgesOf(Extract(scene, s.Name(), 0.01)),
                  EdgesOf(Extract(scaled, s.Name(), 0.01 * k)))
            << "seed " << seed << " scale " << k << " " << s.Name();
      }
    }
  }
}

}  // namespace
}  // namespace supportbench
