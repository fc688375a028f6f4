// WriteSceneFolder (bench/scene_folder.h) on a hand-built stack: every file of the layout
// (scenes/folder_layout.h), each exactly as its serializer gives it, the views written before
// the scene, and scene.json last, so that a folder with scene.json is complete.
#include "bench/scene_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "sim/scene_stats.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

class SceneFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("supportbench_scene_folder_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    pile_.scene = testing::Stack3();
    pile_.scene.seed = 42;
    pile_.gt = ComputeGroundTruth(pile_.scene, gt_options_);
    pile_.family = Family::kGroups;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Read(const char* file) const { return ReadTextFile((dir_ / file).string()); }

  fs::path dir_;
  GroundTruthOptions gt_options_;
  GeneratedPile pile_;
};

TEST_F(SceneFolderTest, WritesEveryFileAsItsSerializerGivesIt) {
  WriteSceneFolder(pile_, gt_options_, ViewWriter{}, dir_.string());
  for (const char* file : kGeneratedSceneFiles) {
    EXPECT_TRUE(fs::exists(dir_ / file)) << file;
  }
  EXPECT_EQ(Read(kSceneFile), SceneToJson(pile_.scene));
  EXPECT_EQ(Read(kGroundTruthDirectFile), GroundTruthGraphJson(pile_.gt, GtMode::kDirect));
  EXPECT_EQ(Read(kGroundTruthReducedFile), GroundTruthGraphJson(pile_.gt, GtMode::kReduced));
  EXPECT_EQ(Read(kGroundTruthClosureFile), GroundTruthGraphJson(pile_.gt, GtMode::kClosure));
  EXPECT_EQ(Read(kGroundTruthDetailsFile), GroundTruthDetailsJson(pile_.gt, gt_options_));
  EXPECT_EQ(Read(kSceneStatsFile), SceneStatsJson(GeneratedSceneStats(pile_)));
  // No views without a writer, and nothing else beside the layout's files.
  EXPECT_FALSE(fs::exists(dir_ / kDepthDir));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, static_cast<int>(std::size(kGeneratedSceneFiles)));
}

TEST_F(SceneFolderTest, ViewsComeBeforeTheSceneFile) {
  int calls = 0;
  const ViewWriter writer = [&](const Scene& scene, const std::string& scene_dir) {
    ++calls;
    EXPECT_EQ(scene_dir, dir_.string());
    EXPECT_EQ(scene.seed, pile_.scene.seed);
    // Everything but the scene is there already.
    EXPECT_TRUE(fs::exists(dir_ / kSceneStatsFile));
    EXPECT_TRUE(fs::exists(dir_ / kGroundTruthDetailsFile));
    EXPECT_FALSE(fs::exists(dir_ / kSceneFile));
    fs::create_directories(fs::path(scene_dir) / kDepthDir);
  };
  WriteSceneFolder(pile_, gt_options_, writer, dir_.string());
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(fs::exists(dir_ / kDepthDir));
  EXPECT_TRUE(fs::exists(dir_ / kSceneFile));
}

TEST_F(SceneFolderTest, AFailedViewWriterLeavesTheFolderIncomplete) {
  const ViewWriter failing = [](const Scene&, const std::string&) {
    throw std::runtime_error("no renderer");
  };
  EXPECT_THROW(WriteSceneFolder(pile_, gt_options_, failing, dir_.string()), std::runtime_error);
  EXPECT_TRUE(fs::exists(dir_ / kGroundTruthDirectFile));
  EXPECT_FALSE(fs::exists(dir_ / kSceneFile));  // generate redoes it on the next run
}

}  // namespace
}  // namespace supportbench
