// The BOP export of a small rendered set: layout, ids, poses in mm, shared models, the
// visibility of an unoccluded object, and what it refuses. The whole format is checked by an
// independent reader, tools/bop_check.py, in tests/tools/export_cli_test.py.
#include "sim/render/bop_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/render/outputs.h"
#include "tests/expect_throws.h"
#include "tests/render/render_test_util.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::MakeBox;
using test::MakeTable;

// Two equal boxes side by side and a sphere on the table.
Scene SmallPile() {
  Scene scene;
  scene.name = "small";
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(MakeBox("a", {0.1, 0.1, 0.1}, {-0.08, 0, 0.05}));
  scene.objects.push_back(MakeBox("b", {0.1, 0.1, 0.1}, {0.08, 0, 0.05}));
  Object s;
  s.id = "s";
  s.shape = Sphere{0.04};
  s.position_WB = {0, 0.12, 0.04};
  s.mass_kg = 0.1;
  scene.objects.push_back(s);
  return scene;
}

// A set of one scene (index 3) with two clean views.
std::string MakeSet(const std::string& name, bool with_views = true) {
  const std::string set = ::testing::TempDir() + name;
  fs::remove_all(set);
  const std::string scene_dir = SceneFolderPath(set, 3);
  fs::create_directories(scene_dir);
  WriteSceneFile(SmallPile(), scene_dir + "/" + kSceneFile);
  if (with_views) {
    RenderOptions options = GeneratedSetRenderOptions(2, /*noise=*/false);
    WriteRenderedViews(SmallPile(), options, scene_dir);
  }
  return set;
}

json ReadJson(const std::string& path) { return json::parse(ReadTextFile(path)); }

TEST(BopExport, WritesTheLayoutWithIdsPosesAndModels) {
  const std::string set = MakeSet("bop_export_set");
  const std::string out = ::testing::TempDir() + "bop_export_out";
  fs::remove_all(out);
  const BopExportSummary summary = ExportBopDataset(set, out, {});
  EXPECT_EQ(summary.scenes, 1);
  EXPECT_EQ(summary.images, 2);
  EXPECT_EQ(summary.annotations, 6);  // three dynamic objects in two images; not the table
  EXPECT_EQ(summary.models, 2);       // the two equal boxes share one model
  const std::string scene = out + "/test/000003";
  const json gt = ReadJson(scene + "/scene_gt.json");
  ASSERT_EQ(gt.size(), 2u);
  ASSERT_EQ(gt["1"].size(), 3u);
  EXPECT_EQ(gt["1"][0]["obj_id"], 1);
  EXPECT_EQ(gt["1"][1]["obj_id"], 1);
  EXPECT_EQ(gt["1"][2]["obj_id"], 2);
  // cam_t_m2c: the object's origin in the camera frame, in mm.
  const RecordedCamera cam = ReadCameraJson(SceneFolderPath(set, 3) + "/" + kCameraFile)[1];
  const Eigen::Vector3d t_mm = 1000 * (cam.view.X_CW() * Eigen::Vector3d(0.08, 0, 0.05));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(gt["1"][1]["cam_t_m2c"][i].get<double>(), t_mm[i], 1e-9);
  for (const char* f : {"/rgb/000001.png", "/depth/000001.png", "/mask/000001_000002.png",
                        "/mask_visib/000000_000000.png", "/scene_camera.json"}) {
    EXPECT_TRUE(fs::is_regular_file(scene + f)) << f;
  }
  EXPECT_EQ(ReadBinaryFile(scene + "/depth/000001.png"),
            ReadBinaryFile(SceneFolderPath(set, 3) + "/depth/000001.png"));
  // models_info in mm: the 0.1 m cube and the 0.04 m sphere.
  const json info = ReadJson(out + "/models/models_info.json");
  EXPECT_NEAR(info["1"]["diameter"].get<double>(), 100 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(info["1"]["min_x"].get<double>(), -50, 1e-9);
  EXPECT_NEAR(info["1"]["size_z"].get<double>(), 100, 1e-9);
  EXPECT_NEAR(info["2"]["diameter"].get<double>(), 80, 1e-9);
  EXPECT_TRUE(fs::is_regular_file(out + "/models/obj_000002.ply"));
  const json camera = ReadJson(out + "/camera.json");
  EXPECT_EQ(camera["width"], 640);
  EXPECT_EQ(camera["depth_scale"], 1.0);
}

TEST(BopExport, GtInfoFollowsTheToolkitsDefinitions) {
  const std::string set = MakeSet("bop_export_info_set");
  const std::string out = ::testing::TempDir() + "bop_export_info_out";
  fs::remove_all(out);
  ExportBopDataset(set, out, {});
  const json info = ReadJson(out + "/test/000003/scene_gt_info.json");
  for (const auto& [im, list] : info.items()) {
    for (const json& i : list) {
      const long all = i["px_count_all"], visib = i["px_count_visib"], valid = i["px_count_valid"];
      EXPECT_GT(all, 100);
      EXPECT_LE(visib, all);
      EXPECT_LE(valid, all);
      EXPECT_DOUBLE_EQ(i["visib_fract"].get<double>(), static_cast<double>(visib) / all);
      // The visible part's box lies inside the silhouette's.
      const json a = i["bbox_obj"], v = i["bbox_visib"];
      EXPECT_GE(v[0].get<int>(), a[0].get<int>());
      EXPECT_LE(v[0].get<int>() + v[2].get<int>(), a[0].get<int>() + a[2].get<int>());
    }
  }
  // Nothing stands in front of the boxes' tops from above: seen almost whole.
  EXPECT_GT(info["0"][0]["visib_fract"].get<double>(), 0.9);
}

TEST(BopExport, RefusesForeignFoldersAndSetsWithoutViews) {
  const std::string set = MakeSet("bop_export_refuse_set");
  const std::string foreign = ::testing::TempDir() + "bop_export_foreign";
  fs::remove_all(foreign);
  fs::create_directories(foreign);
  WriteFileAtomic(foreign + "/notes.txt", "mine");
  EXPECT_THROWS_WITH(ExportBopDataset(set, foreign, {}), OutputError, foreign, "did not create");
  EXPECT_EQ(ReadBinaryFile(foreign + "/notes.txt"), "mine");
  // An earlier export is replaced as a whole (its stale files go).
  const std::string out = ::testing::TempDir() + "bop_export_again";
  fs::remove_all(out);
  ExportBopDataset(set, out, {});
  WriteFileAtomic(out + "/test/000099/stale.json", "{}");
  ExportBopDataset(set, out, {});
  EXPECT_FALSE(fs::exists(out + "/test/000099"));
  EXPECT_TRUE(IsOwnedFolder(out));
  // No views: refused before anything is written.
  const std::string bare = MakeSet("bop_export_bare_set", /*with_views=*/false);
  const std::string none = ::testing::TempDir() + "bop_export_none";
  fs::remove_all(none);
  EXPECT_THROWS_WITH(ExportBopDataset(bare, none, {}), InputError, "scene_camera.json", "--views");
  EXPECT_FALSE(fs::exists(none));
  BopExportOptions bad;
  bad.split = "exam";
  EXPECT_THROWS_WITH(ExportBopDataset(set, none, bad), std::invalid_argument, "exam");
}

}  // namespace
}  // namespace supportbench
