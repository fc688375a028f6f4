// End to end: a small pile rendered from the default 3-view rig, perceived from its depth
// images (oracle and PCL segmentation), matched to the truth, written and read back as a
// scene the extractor accepts; and bad scene folders rejected with the file named.
#include "perception/perceive.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/extractor.h"
#include "perception/matching.h"
#include "perception/report.h"
#include "scenes/scene_io.h"
#include "sim/render/outputs.h"
#include "tests/core/test_scenes.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

using testing::MakeObject;

Eigen::Quaterniond Yaw(double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
}

// Table top at z = 0; a stack, an upright and a lying cylinder, a sphere and a lone box.
Scene TestPile() {
  Scene s;
  s.name = "perception_pile";
  Object table = MakeObject("table", Box{{1.2, 0.8, 0.05}}, {0, 0, -0.025});
  table.is_static = true;
  table.mass_kg = 0;
  const Eigen::Quaterniond lying(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  s.objects = {table,
               MakeObject("A", Box{{0.14, 0.10, 0.06}}, {0.0, 0.0, 0.03}, Yaw(20)),
               MakeObject("B", Box{{0.07, 0.06, 0.04}}, {0.01, 0.0, 0.08}, Yaw(-10)),
               MakeObject("C", Cylinder{0.035, 0.10}, {0.2, 0.12, 0.05}),
               MakeObject("D", Cylinder{0.03, 0.15}, {-0.2, 0.12, 0.03}, Yaw(30) * lying),
               MakeObject("E", Sphere{0.04}, {-0.15, -0.15, 0.04}),
               MakeObject("F", Box{{0.10, 0.09, 0.05}}, {0.2, -0.15, 0.025}, Yaw(40))};
  return s;
}

// Renders the pile once per noise setting into a folder under the test binary dir. A
// complete folder of the same scene is reused (ctest runs each test in its own process);
// a new one is rendered beside it and renamed into place, so parallel runs never see half.
std::string RenderedDir(bool noise) {
  const fs::path dir = fs::path(SUPPORTBENCH_BINARY_DIR) / "tests" / "perception" /
                       (noise ? "pile_noisy" : "pile_clean");
  const Scene scene = TestPile();
  const fs::path scene_path = dir / "scene.json";
  if (fs::exists(dir / "scene_camera.json") && fs::exists(scene_path) &&
      ReadTextFile(scene_path.string()) == SceneToJson(scene)) {
    return dir.string();
  }
  const fs::path tmp = dir.string() + ".tmp" + std::to_string(::getpid());
  fs::remove_all(tmp);
  RenderOptions options;
  options.sensor.noise = noise;
  options.sensor.seed = 11;
  WriteRenderedViews(scene, options, tmp.string());
  WriteSceneFile(scene, (tmp / "scene.json").string());
  std::error_code ec;
  if (fs::exists(dir / "scene_camera.json") && fs::exists(scene_path) &&
      ReadTextFile(scene_path.string()) == SceneToJson(scene)) {
    fs::remove_all(tmp);  // another process finished first
    return dir.string();
  }
  fs::remove_all(dir, ec);
  fs::rename(tmp, dir, ec);
  if (ec) fs::remove_all(tmp);
  return dir.string();
}

PerceptionOptions Options(SegmentationMethod method) {
  PerceptionOptions o;
  o.segmentation = method;
  return o;
}

void ExpectAllMatched(bool noise) {
  const std::string dir = RenderedDir(noise);
  const PerceptionResult result = PerceiveSceneDir(dir, Options(SegmentationMethod::kOracle));
  const Scene truth = ReadSceneFile(dir + "/scene.json");
  const MatchResult match = MatchObjects(truth, result.scene, {});
  const Scene named = ApplyMatchIds(truth, result.scene, match);
  const MatchSummary s = SummarizeMatch(match);
  EXPECT_EQ(s.matched, 6) << PerceptionReportJson(result, named, &truth, &match, dir);
  EXPECT_TRUE(match.unmatched_perceived.empty());
  EXPECT_LT(s.mean_centre_mm, 10);
  EXPECT_LT(s.mean_extent_mm, 10);
  for (const MatchPair& p : match.pairs) {
    EXPECT_TRUE(p.errors.same_type) << truth.objects[p.true_index].id;
    EXPECT_LT(p.errors.centre_mm, 25) << truth.objects[p.true_index].id;
  }
  // The table top is the plane z = 0.
  EXPECT_TRUE(result.table_plane.found);
  EXPECT_NEAR(result.table_plane.offset_m, 0, 0.003);
  EXPECT_GT(result.table_plane.n_W.z(), 0.999);

  // The perceived scene is a valid scene file, and the extractor takes it.
  const fs::path out = fs::path(dir) / "perceived_test.json";
  WriteSceneFile(named, out.string());
  const Scene back = ReadSceneFile(out.string());
  ASSERT_EQ(back.objects.size(), named.objects.size());
  EXPECT_EQ(back.objects[0].id, "table");
  EXPECT_TRUE(back.objects[0].is_static);
  const Extraction ex = ExtractSupport(back, ExtractorOptions{});
  EXPECT_GT(ex.graph.num_edges(), 0);
}

TEST(Perceive, OracleCleanAllMatched) { ExpectAllMatched(false); }
TEST(Perceive, OracleNoisyAllMatched) { ExpectAllMatched(true); }

TEST(Perceive, PclSegmentationSeparatesTouchingObjects) {
  const std::string dir = RenderedDir(true);
  const PerceptionResult result = PerceiveSceneDir(dir, Options(SegmentationMethod::kPcl));
  const Scene truth = ReadSceneFile(dir + "/scene.json");
  const MatchResult match = MatchObjects(truth, result.scene, {});
  const Scene named = ApplyMatchIds(truth, result.scene, match);
  // The stack A/B touches: both found separately.
  EXPECT_GE(match.pairs.size(), 5u) << PerceptionReportJson(result, named, &truth, &match, dir);
  EXPECT_NE(named.IndexOf("A"), -1);
  EXPECT_NE(named.IndexOf("B"), -1);
}

TEST(Perceive, DeterministicAcrossRuns) {
  const std::string dir = RenderedDir(true);
  for (SegmentationMethod m : {SegmentationMethod::kOracle, SegmentationMethod::kPcl}) {
    const Scene a = PerceiveSceneDir(dir, Options(m)).scene;
    const Scene b = PerceiveSceneDir(dir, Options(m)).scene;
    EXPECT_EQ(SceneToJson(a), SceneToJson(b)) << SegmentationMethodName(m);
  }
}

// Normals, fragment merging (with its speculative parallel fits) and segment fits run on
// TBB: one thread, two and all cores give the same scene, segments and fits.
TEST(Perceive, SameResultForAnyThreadCount) {
  const std::string dir = RenderedDir(true);
  const Scene truth = ReadSceneFile(dir + "/scene.json");
  std::vector<std::string> reports;
  for (int threads : {1, 2, 0}) {
    PerceptionOptions o = Options(SegmentationMethod::kPcl);
    o.threads = threads;
    PerceptionResult result = PerceiveSceneDir(dir, o);
    result.seconds = 0;  // timings are the only thing allowed to differ
    result.stage_seconds.clear();
    result.stage_cpu_seconds.clear();
    const MatchResult match = MatchObjects(truth, result.scene, {});
    const Scene named = ApplyMatchIds(truth, result.scene, match);
    reports.push_back(SceneToJson(result.scene) +
                      PerceptionReportJson(result, named, &truth, &match, dir));
  }
  EXPECT_EQ(reports[0], reports[1]);
  EXPECT_EQ(reports[0], reports[2]);
}

// A copy of the clean folder to break.
std::string BrokenCopy(const std::string& name) {
  const fs::path src = RenderedDir(false);
  const fs::path dst = fs::path(SUPPORTBENCH_BINARY_DIR) / "tests" / "perception" / name;
  fs::remove_all(dst);
  fs::copy(src, dst, fs::copy_options::recursive);
  return dst.string();
}

void ExpectInputErrorNaming(const std::string& dir, const std::string& needle,
                            SegmentationMethod method = SegmentationMethod::kOracle) {
  try {
    PerceiveSceneDir(dir, Options(method));
    ADD_FAILURE() << "no InputError for " << dir;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(PerceiveBadInput, MissingDepthImage) {
  const std::string dir = BrokenCopy("bad_missing_depth");
  fs::remove(fs::path(dir) / "depth" / "000001.png");
  ExpectInputErrorNaming(dir, "depth/000001.png", SegmentationMethod::kPcl);
}

TEST(PerceiveBadInput, MissingLabelImageForOracle) {
  const std::string dir = BrokenCopy("bad_missing_label");
  fs::remove(fs::path(dir) / "label" / "000002.png");
  ExpectInputErrorNaming(dir, "label/000002.png");
}

TEST(PerceiveBadInput, MissingCameraJson) {
  const std::string dir = BrokenCopy("bad_missing_camera");
  fs::remove(fs::path(dir) / "scene_camera.json");
  ExpectInputErrorNaming(dir, "scene_camera.json");
}

TEST(PerceiveBadInput, WronglySizedImage) {
  const std::string dir = BrokenCopy("bad_image_size");
  Image16 small;
  small.width = 320;
  small.height = 240;
  small.pixels.assign(320 * 240, 1000);
  WriteFileAtomic((fs::path(dir) / "depth" / "000002.png").string(), EncodePng16(small));
  ExpectInputErrorNaming(dir, "depth/000002.png");
}

TEST(PerceiveBadInput, CameraJsonDisagreesWithImages) {
  const std::string dir = BrokenCopy("bad_camera_json");
  const std::string path = (fs::path(dir) / "scene_camera.json").string();
  nlohmann::json j = nlohmann::json::parse(ReadTextFile(path));
  j["1"]["width"] = 800;
  WriteFileAtomic(path, j.dump(2));
  ExpectInputErrorNaming(dir, "scene_camera.json");
  ExpectInputErrorNaming(dir, "depth/000001.png");
}

TEST(PerceiveBadInput, NotAPng) {
  const std::string dir = BrokenCopy("bad_not_png");
  WriteFileAtomic((fs::path(dir) / "depth" / "000000.png").string(), "not a png");
  ExpectInputErrorNaming(dir, "depth/000000.png");
}

TEST(PerceiveOptions, ParseAndValidate) {
  EXPECT_EQ(ParseSegmentationMethod("oracle"), SegmentationMethod::kOracle);
  EXPECT_EQ(ParseSegmentationMethod("pcl"), SegmentationMethod::kPcl);
  EXPECT_THROWS_WITH(ParseSegmentationMethod("lccp"), std::invalid_argument,
                     "unknown segmentation method 'lccp' (expected pcl or oracle)");
  PerceptionOptions o;
  o.voxel_m = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  PerceptionOptions t;
  t.threads = -1;
  try {
    t.Validate();
    ADD_FAILURE() << "threads = -1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("threads"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace supportbench
