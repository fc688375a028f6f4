// The rendered pictures of bench/views.h: a scene's view rendered for figures (depth in
// millimetres where there are objects, labels of the scene's objects, a colour PNG of the
// view's size), and a scene folder's recorded view preferred to a render.
#include "bench/views.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

Scene TwoBoxes() {
  Scene s;
  s.name = "two";
  s.objects = {testing::MakeTable(), testing::MakeBox("box_a", 0.2, 0.2, 0.1, 0, 0, 0.05, 1.0),
               testing::MakeBox("box_b", 0.1, 0.1, 0.1, 0, 0, 0.15, 0.5)};
  return s;
}

// Depth is in mm and present exactly where an object is seen; every object is seen.
TEST(Views, RenderedViewHasDepthInMillimetresWhereObjectsAre) {
  const std::optional<SceneView> view = RenderSceneView(TwoBoxes());
  ASSERT_TRUE(view.has_value());
  const CameraIntrinsics& k = view->camera.intrinsics;
  ASSERT_EQ(view->depth_mm.width, k.width);
  ASSERT_EQ(view->label.height, k.height);
  std::set<int> labels;
  for (std::size_t i = 0; i < view->label.pixels.size(); ++i) {
    const int label = view->label.pixels[i];
    const int depth = view->depth_mm.pixels[i];
    labels.insert(label);
    if (label == 0) {
      EXPECT_EQ(depth, 0) << i;
    } else {
      // The default rig stands about a metre from the pile.
      ASSERT_GT(depth, 300) << i;
      ASSERT_LT(depth, 3000) << i;
    }
  }
  EXPECT_EQ(labels, (std::set<int>{0, 1, 2, 3}));
  // The colour image: a PNG of the view's size.
  const std::string& png = view->rgb_png;
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(static_cast<int>(be32(16)), k.width);
  EXPECT_EQ(static_cast<int>(be32(20)), k.height);
  // The centre of the top box's top face, seen from above, carries the top box's label.
  const Eigen::Vector2d uv = ProjectToPixel(view->camera, Eigen::Vector3d(0, 0, 0.2));
  EXPECT_EQ(view->label.at(static_cast<int>(uv.x()), static_cast<int>(uv.y())), 3);
}

// A folder with a recorded view gives that view, not a render; one without gives a render.
TEST(Views, SceneViewPrefersTheRecordedView) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("views_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Scene scene = TwoBoxes();
  const std::optional<SceneView> rendered = SceneViewOf(dir.string(), scene);
  ASSERT_TRUE(rendered.has_value());
  EXPECT_EQ(rendered->depth_mm.width, CameraIntrinsics{}.width);

  for (const char* sub : {kDepthDir, kLabelDir, kRgbDir}) fs::create_directories(dir / sub);
  RecordedCamera camera;
  camera.view.intrinsics.width = 8;
  camera.view.intrinsics.height = 6;
  camera.view.intrinsics.cx = 3.5;
  camera.view.intrinsics.cy = 2.5;
  WriteFileAtomic((dir / kCameraFile).string(), CameraJson({camera}));
  const Image16 flat{8, 6, std::vector<std::uint16_t>(48, 7)};
  WriteFileAtomic((dir / kDepthDir / ViewFileName(0)).string(), EncodePng16(flat));
  WriteFileAtomic((dir / kLabelDir / ViewFileName(0)).string(), EncodePng16(flat));
  WriteFileAtomic((dir / kRgbDir / ViewFileName(0)).string(),
                  EncodePngRgb8(8, 6, std::vector<std::uint8_t>(144, 1)));
  const std::optional<SceneView> recorded = SceneViewOf(dir.string(), scene);
  ASSERT_TRUE(recorded.has_value());
  EXPECT_EQ(recorded->depth_mm.width, 8);
  EXPECT_EQ(recorded->depth_mm.at(2, 2), 7);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace supportbench
