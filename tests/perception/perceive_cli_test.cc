// `supportbench perceive` end to end: files written, summary line, exit codes; and
// `supportbench extract` reading the perceived scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenes/scene_io.h"
#include "sim/render/outputs.h"
#include "tests/tools/cli_test.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

// An object of 0.4 kg at p.
Object TestObject(const std::string& id, Shape shape, const Eigen::Vector3d& p) {
  Object o;
  o.id = id;
  o.shape = shape;
  o.position_WB = p;
  o.mass_kg = 0.4;
  return o;
}

// A table, a box carrying a cylinder, and a sphere, rendered (noisy) once per test: ctest runs
// each test in its own process, in parallel, so every test gets its own folder.
std::string SceneDir() {
  static const std::string dir = [] {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path d =
        fs::path(SUPPORTBENCH_BINARY_DIR) / "tests" / "perception" / ("cli_pile_" + test);
    fs::remove_all(d);
    Scene s;
    s.name = "cli_pile";
    Object table = TestObject("table", Box{{1.0, 1.0, 0.05}}, {0, 0, -0.025});
    table.is_static = true;
    table.mass_kg = 0;
    s.objects = {table, TestObject("box", Box{{0.12, 0.1, 0.06}}, {0, 0, 0.03}),
                 TestObject("can", Cylinder{0.03, 0.08}, {0.01, 0.0, 0.1}),
                 TestObject("ball", Sphere{0.04}, {0.2, 0.1, 0.04})};
    RenderOptions options;
    options.sensor.seed = 3;
    WriteRenderedViews(s, options, d.string());
    WriteSceneFile(s, (d / "scene.json").string());
    return d.string();
  }();
  return dir;
}

TEST(PerceiveCli, WritesSceneAndReport) {
  const std::string dir = SceneDir();
  fs::remove(fs::path(dir) / "perceived_scene.json");
  const auto r = RunCli("perceive " + dir + " --segmentation oracle", "perceive_ok");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3/3 true objects matched"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const Scene perceived = ReadSceneFile(dir + "/perceived_scene.json");
  EXPECT_NE(perceived.IndexOf("box"), -1);
  EXPECT_NE(perceived.IndexOf("can"), -1);
  EXPECT_NE(perceived.IndexOf("ball"), -1);
  EXPECT_NE(perceived.IndexOf("table"), -1);
  const auto report = nlohmann::json::parse(ReadTextFile(dir + "/perception_report.json"));
  EXPECT_EQ(report["format"], "supportbench.perception_report");
  EXPECT_EQ(report["segmentation"], "oracle");
  EXPECT_EQ(report["counts"]["matched"], 3);
  EXPECT_EQ(report["matches"].size(), 3u);
  EXPECT_TRUE(report["unmatched_true"].empty());

  // The extractor reads the perceived scene like any scene.
  const auto ex = RunCli("extract " + dir + "/perceived_scene.json --summary", "perceive_extract");
  EXPECT_EQ(ex.exit_code, 0) << ex.err;
}

TEST(PerceiveCli, OutOptionAndPclSegmentation) {
  const std::string dir = SceneDir();
  const std::string out =
      fs::path(SUPPORTBENCH_BINARY_DIR) / "tests" / "perception" / "cli_out" / "mine.json";
  fs::remove_all(fs::path(out).parent_path());
  // --out's folder must exist: only the file named is created.
  const auto missing = RunCli("perceive " + dir + " --out " + out, "perceive_out_missing");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_FALSE(fs::exists(fs::path(out).parent_path()));
  fs::create_directories(fs::path(out).parent_path());
  const auto r = RunCli("perceive " + dir + " --out " + out, "perceive_out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("pcl segmentation"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(fs::path(out).parent_path() / "perception_report.json"));
}

// A set folder: every scene perceived with progress and one summary line; a re-run with the
// same segmentation skips them (resume), another segmentation redoes them; a broken scene
// is named and the rest still written (exit 2); --out is for one scene only.
TEST(PerceiveCli, SetFolderResumesAndReportsBadScenes) {
  const fs::path set = fs::path(SUPPORTBENCH_BINARY_DIR) / "tests" / "perception" / "cli_set";
  fs::remove_all(set);
  for (const char* name : {"000000", "000001"}) {
    fs::create_directories(set / "scenes");
    fs::copy(SceneDir(), set / "scenes" / name, fs::copy_options::recursive);
    fs::remove(set / "scenes" / name / "perceived_scene.json");
    fs::remove(set / "scenes" / name / "perception_report.json");
  }
  const auto first = RunCli("perceive " + set.string() + " --segmentation oracle", "set_first");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("2 scene folders: 2 perceived (oracle"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("6/6 true objects matched"), std::string::npos) << first.out;
  const std::string scene0 = ReadTextFile((set / "scenes/000000/perceived_scene.json").string());

  const auto again = RunCli("perceive " + set.string() + " --segmentation oracle", "set_again");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("0 perceived"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("2 already perceived and skipped"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("6/6 true objects matched"), std::string::npos) << again.out;
  EXPECT_EQ(ReadTextFile((set / "scenes/000000/perceived_scene.json").string()), scene0);

  // A report of another form (here: segmentation not a string) is perceived again, and so
  // is every scene under another matching gate.
  WriteFileAtomic((set / "scenes/000000/perception_report.json").string(),
                  R"({"segmentation": 3, "counts": {"matched": "x"}})");
  const auto malformed =
      RunCli("perceive " + set.string() + " --segmentation oracle", "set_malformed");
  ASSERT_EQ(malformed.exit_code, 0) << malformed.err;
  EXPECT_NE(malformed.out.find("1 perceived"), std::string::npos) << malformed.out;
  EXPECT_NE(malformed.out.find("1 already perceived"), std::string::npos) << malformed.out;
  const auto gate =
      RunCli("perceive " + set.string() + " --segmentation oracle --gate-mm 40", "set_gate");
  ASSERT_EQ(gate.exit_code, 0) << gate.err;
  EXPECT_NE(gate.out.find("2 perceived"), std::string::npos) << gate.out;

  const auto pcl = RunCli("perceive " + set.string(), "set_pcl");
  ASSERT_EQ(pcl.exit_code, 0) << pcl.err;
  EXPECT_NE(pcl.out.find("2 perceived (pcl"), std::string::npos) << pcl.out;
  const auto report =
      nlohmann::json::parse(ReadTextFile((set / "scenes/000001/perception_report.json").string()));
  EXPECT_EQ(report["segmentation"], "pcl");
  EXPECT_EQ(report["match_gate_mm"], 50);

  fs::remove(set / "scenes/000001/depth/000001.png");
  fs::remove(set / "scenes/000000/perceived_scene.json");
  const auto broken = RunCli("perceive " + set.string() + " --force", "set_broken");
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("000001/depth/000001.png"), std::string::npos) << broken.err;
  EXPECT_NE(broken.out.find("1 failed"), std::string::npos) << broken.out;
  EXPECT_TRUE(fs::exists(set / "scenes/000000/perceived_scene.json"));

  const auto out = RunCli("perceive " + set.string() + " --out /tmp/x.json", "set_out");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_NE(out.err.find("--out"), std::string::npos) << out.err;
}

TEST(PerceiveCli, BadInputsExitTwo) {
  const auto bad_flag = RunCli("perceive " + SceneDir() + " --segmentation lccp", "perceive_flag");
  EXPECT_EQ(bad_flag.exit_code, 2);
  EXPECT_NE(bad_flag.err.find("--segmentation: unknown segmentation method 'lccp' (expected pcl "
                              "or oracle)"),
            std::string::npos)
      << bad_flag.err;
  const auto bad_threads = RunCli("perceive " + SceneDir() + " --threads -3", "perceive_threads");
  EXPECT_EQ(bad_threads.exit_code, 2);
  EXPECT_NE(bad_threads.err.find("--threads '-3'"), std::string::npos) << bad_threads.err;
  const auto no_dir = RunCli("perceive /nonexistent/scene_dir", "perceive_nodir");
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_NE(no_dir.err.find("/nonexistent/scene_dir"), std::string::npos) << no_dir.err;
  // A folder without depth images.
  const fs::path empty = fs::path(SUPPORTBENCH_BINARY_DIR) / "tests" / "perception" / "cli_empty";
  fs::remove_all(empty);
  fs::create_directories(empty);
  fs::copy_file(fs::path(SceneDir()) / "scene_camera.json", empty / "scene_camera.json");
  const auto no_depth = RunCli("perceive " + empty.string(), "perceive_nodepth");
  EXPECT_EQ(no_depth.exit_code, 2);
  EXPECT_NE(no_depth.err.find("depth/000000.png"), std::string::npos) << no_depth.err;
}

}  // namespace
}  // namespace supportbench
