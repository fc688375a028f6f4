// Renderer: exact depth against analytic planes and boxes, labels, colour, tessellation.
#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/render/render_test_util.h"

namespace supportbench {
namespace {

using test::MakeBox;
using test::MakeTable;
using test::PixelRay_W;
using test::RayBox;
using test::TopDownView;

// Nearest analytic hit among the scene's boxes: depth, label, and whether the pixel is
// safely inside one face (margin > 3 mm, so no edge falls inside the pixel).
struct Expected {
  double depth = 0;
  int label = 0;
  bool interior = false;
};
Expected CastBoxes(const Scene& scene, const CameraView& view, int u, int v) {
  Expected e;
  const Eigen::Vector3d p_WC = view.X_WC.translation(), d_W = PixelRay_W(view, u, v);
  double margin = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto hit = RayBox(scene.objects[i], p_WC, d_W);
    if (hit && (e.label == 0 || hit->depth < e.depth)) {
      e.depth = hit->depth;
      e.label = static_cast<int>(i) + 1;
      margin = hit->edge_margin;
    }
  }
  e.interior = e.label != 0 && margin > 0.003;
  return e;
}

// Every pixel of a box top seen straight down reads the analytic depth; so does the table.
TEST(RendererTest, TopDownBoxTopAndTableAreExact) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeBox("box", {0.2, 0.15, 0.1}, {0.03, -0.02, 0.05}));
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const CameraView view = TopDownView({0, 0, 1.0});
  const RenderedImages images = renderer.Render(view);
  ASSERT_EQ(images.width, 640);
  ASSERT_EQ(images.height, 480);

  int box_pixels = 0, table_pixels = 0;
  double max_err = 0;
  for (int v = 0; v < images.height; ++v) {
    for (int u = 0; u < images.width; ++u) {
      const Expected e = CastBoxes(scene, view, u, v);
      if (!e.interior) continue;
      const std::size_t i = static_cast<std::size_t>(v) * images.width + u;
      ASSERT_EQ(images.label[i], e.label) << "pixel " << u << "," << v;
      max_err = std::max(max_err, std::abs(images.depth_m[i] - e.depth));
      if (e.label == 2) {
        EXPECT_NEAR(e.depth, 0.9, 1e-12);
        ++box_pixels;
      } else {
        ++table_pixels;
      }
    }
  }
  EXPECT_LT(max_err, 1e-4);
  std::printf("max depth error %.3g m\n", max_err);
  EXPECT_GT(box_pixels, 10000);
  EXPECT_GT(table_pixels, 100000);
}

// A plane tilted by 35 degrees about an oblique axis: depth from ray-plane intersection.
TEST(RendererTest, TiltedPlaneIsExact) {
  Scene scene;
  const Eigen::Quaterniond q(
      Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d(1, 0.4, 0).normalized()));
  scene.objects.push_back(MakeBox("plane", {3, 3, 0.01}, {0.05, 0.02, 0}, q, true));
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const CameraView view = TopDownView({0, 0, 1.2});
  const RenderedImages images = renderer.Render(view, kRenderDepth);
  // Top face: through the centre + 5 mm along the face normal.
  const Eigen::Vector3d n_W = q * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p_WTop = Eigen::Vector3d(0.05, 0.02, 0) + 0.005 * n_W;
  std::vector<float> fast;
  renderer.RenderDepth(view, &fast);
  double max_err = 0, max_err_fast = 0;
  for (int v = 0; v < images.height; ++v) {
    for (int u = 0; u < images.width; ++u) {
      const Eigen::Vector3d d_W = PixelRay_W(view, u, v);
      const double t = n_W.dot(p_WTop - view.X_WC.translation()) / n_W.dot(d_W);
      const std::size_t i = static_cast<std::size_t>(v) * images.width + u;
      max_err = std::max(max_err, std::abs(images.depth_m[i] - t));
      max_err_fast = std::max(max_err_fast, std::abs(fast[i] - t));
    }
  }
  EXPECT_LT(max_err_fast, 1e-4);
  std::printf("fast path: max depth error %.3g m\n", max_err_fast);
  EXPECT_LT(max_err, 1e-4);
  std::printf("max depth error %.3g m\n", max_err);
  // |cos| of incidence at the principal point is cos(35 deg) (view ray is -z).
  const std::size_t centre = 240 * 640 + 320;
  EXPECT_NEAR(images.cos_incidence[centre], std::cos(35 * M_PI / 180), 2e-3);
}

// Oblique default views of a rotated box pile: depth and labels match an exact ray cast.
TEST(RendererTest, ObliqueViewsOfRotatedBoxesMatchRayCast) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(
      MakeBox("a", {0.12, 0.08, 0.06}, {0, 0, 0.03},
              Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))));
  scene.objects.push_back(MakeBox("b", {0.1, 0.1, 0.1}, {0.15, 0.05, 0.05}));
  scene.objects.push_back(
      MakeBox("c", {0.2, 0.05, 0.04}, {-0.1, -0.1, 0.08},
              Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()))));
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  for (const CameraView& view : DefaultViews(scene, ViewRig{})) {
    const RenderedImages images = renderer.Render(view);
    int checked = 0, per_label[5] = {0, 0, 0, 0, 0};
    double max_err = 0;
    for (int v = 0; v < images.height; v += 2) {
      for (int u = 0; u < images.width; u += 2) {
        const Expected e = CastBoxes(scene, view, u, v);
        const std::size_t i = static_cast<std::size_t>(v) * images.width + u;
        if (e.label == 0) {
          // Clear background (margin of a pixel around silhouettes is not checked here).
          if (CastBoxes(scene, view, u + 1, v).label == 0 &&
              CastBoxes(scene, view, u - 1, v).label == 0 &&
              CastBoxes(scene, view, u, v + 1).label == 0 &&
              CastBoxes(scene, view, u, v - 1).label == 0) {
            ASSERT_EQ(images.label[i], 0);
            ASSERT_EQ(images.depth_m[i], 0.0f);
          }
          continue;
        }
        if (!e.interior) continue;
        // Skip pixels near an occlusion boundary: neighbours must see the same object.
        bool same = true;
        for (int k = -2; k <= 2 && same; k += 4) {
          same = CastBoxes(scene, view, u + k, v).label == e.label &&
                 CastBoxes(scene, view, u, v + k).label == e.label;
        }
        if (!same) continue;
        ASSERT_EQ(images.label[i], e.label) << "pixel " << u << "," << v;
        max_err = std::max(max_err, std::abs(images.depth_m[i] - e.depth));
        ++checked;
        ++per_label[e.label];
      }
    }
    EXPECT_LT(max_err, 1e-4);
    std::printf("max depth error %.3g m, %d px\n", max_err, checked);
    EXPECT_GT(checked, 10000);
    for (int l = 1; l <= 4; ++l) EXPECT_GT(per_label[l], 50) << "label " << l;
  }
}

// The depth-buffer fast path (RenderDepth) agrees with the float-shader depth everywhere,
// including silhouettes, and both see the same background.
TEST(RendererTest, FastDepthPathMatchesShaderDepth) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeBox("a", {0.12, 0.08, 0.06}, {0, 0, 0.03}));
  Object sphere;
  sphere.id = "s";
  sphere.shape = Sphere{0.05};
  sphere.position_WB = {0.15, 0.05, 0.05};
  scene.objects.push_back(sphere);
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  std::vector<float> fast;
  for (const CameraView& view : DefaultViews(scene, ViewRig{})) {
    const RenderedImages images = renderer.Render(view, kRenderDepth);
    renderer.RenderDepth(view, &fast);
    ASSERT_EQ(fast.size(), images.depth_m.size());
    // Equal up to float rounding; where two faces tie at an edge the passes may pick
    // different faces, whose depths there differ by far less than 0.1 mm.
    int differing = 0, beyond_tolerance = 0;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      const double diff = std::abs(fast[i] - images.depth_m[i]);
      differing += diff > 1e-5;
      beyond_tolerance += diff > 1e-4;
    }
    EXPECT_EQ(beyond_tolerance, 0);
    EXPECT_LT(differing, 20);
  }
}

// The pixel at each object's projected centre carries its label (spheres, cylinders too).
TEST(RendererTest, ProjectedCentresCarryLabels) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  Object sphere;
  sphere.id = "sphere";
  sphere.shape = Sphere{0.05};
  sphere.position_WB = {0.2, 0.1, 0.05};
  sphere.mass_kg = 1;
  Object cylinder;
  cylinder.id = "cylinder";
  cylinder.shape = Cylinder{0.04, 0.12};
  cylinder.position_WB = {-0.2, 0.05, 0.04};
  cylinder.orientation_WB = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  cylinder.mass_kg = 1;
  scene.objects.push_back(sphere);
  scene.objects.push_back(cylinder);
  scene.objects.push_back(MakeBox("box", {0.1, 0.1, 0.08}, {0.0, -0.15, 0.04}));
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  for (const CameraView& view : DefaultViews(scene, ViewRig{})) {
    const RenderedImages images = renderer.Render(view, kRenderLabel | kRenderColor);
    for (std::size_t i = 1; i < scene.objects.size(); ++i) {
      const Eigen::Vector2d uv = ProjectToPixel(view, scene.objects[i].position_WB);
      const int u = static_cast<int>(std::lround(uv.x())),
                v = static_cast<int>(std::lround(uv.y()));
      ASSERT_TRUE(u >= 0 && u < 640 && v >= 0 && v < 480);
      const std::size_t p = static_cast<std::size_t>(v) * 640 + u;
      EXPECT_EQ(images.label[p], i + 1) << scene.objects[i].id;
      // Shaded colour: not background, hue of the object (brightest channel as assigned).
      const Eigen::Vector3d base = ObjectColor(static_cast<int>(i), false);
      int argmax_base = 0, argmax_px = 0;
      for (int c = 1; c < 3; ++c) {
        if (base[c] > base[argmax_base]) argmax_base = c;
        if (images.rgb[3 * p + c] > images.rgb[3 * p + argmax_px]) argmax_px = c;
      }
      EXPECT_EQ(argmax_px, argmax_base) << scene.objects[i].id;
    }
  }
}

// A sphere seen head-on: silhouette radius and the depth at its centre, within tessellation.
TEST(RendererTest, SphereTessellationIsFine) {
  Scene scene;
  Object sphere;
  sphere.id = "s";
  sphere.shape = Sphere{0.1};
  scene.objects.push_back(sphere);
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  const CameraView view = TopDownView({0, 0, 1.0});
  const RenderedImages images = renderer.Render(view, kRenderDepth);
  // Nearest point straight below the camera at depth 0.9; the chord error of 64 segments
  // is r (1 - cos(pi / 64)) = 0.12 mm.
  EXPECT_NEAR(images.depth_m[240 * 640 + 320], 0.9, 2e-4);
  EXPECT_GE(kRoundSegments, 64);
  EXPECT_GT(renderer.triangle_count(), 2u * 64 * 30);
}

// Nothing in front of the camera, or a scene replaced by an empty one: all background.
TEST(RendererTest, EmptySceneIsBackground) {
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(Scene{});
  const RenderedImages images = renderer.Render(TopDownView({0, 0, 1.0}));
  for (float d : images.depth_m) ASSERT_EQ(d, 0.0f);
  for (auto l : images.label) ASSERT_EQ(l, 0);
}

// Other image sizes reallocate the framebuffer; bad intrinsics throw by message.
TEST(RendererTest, OtherSizesAndBadIntrinsics) {
  Scene scene;
  scene.objects.push_back(MakeTable());
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  CameraView view = TopDownView({0, 0, 1.0});
  view.intrinsics.width = 320;
  view.intrinsics.height = 240;
  view.intrinsics.cx = 159.5;
  view.intrinsics.cy = 119.5;
  view.intrinsics.fx = view.intrinsics.fy = 285.15;
  std::vector<float> depth;
  renderer.RenderDepth(view, &depth);
  ASSERT_EQ(depth.size(), 320u * 240u);
  EXPECT_NEAR(depth[120 * 320 + 160], 1.0, 1e-6);
  view.intrinsics.fx = -1;
  try {
    renderer.RenderDepth(view, &depth);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fx must be > 0, got -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace supportbench
