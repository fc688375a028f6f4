// Robot scoring per strategy on the bundled validation scenes: a10N+UD secures and catches the
// counterweight's fall, a10N acts one-handed and causes it, the shifted case counts securing
// that was not needed, and a second run reads every execution from robot_runs.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "bench/robot_executor.h"
#include "bench/scoring.h"
#include "core/extractor.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

const std::string kBundled = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";

// A scene folder for a bundled scene: scene.json plus the three ground-truth files.
std::string MakeSceneDir(const fs::path& root, const std::string& name) {
  const fs::path dir = root / name;
  fs::create_directories(dir);
  const Scene scene = ReadSceneFile(kBundled + name + ".json");
  WriteFileAtomic((dir / kSceneFile).string(), ReadTextFile(kBundled + name + ".json"));
  const GroundTruth gt = ComputeGroundTruth(scene, GroundTruthOptions{});
  for (GtMode mode : {GtMode::kDirect, GtMode::kReduced, GtMode::kClosure}) {
    WriteFileAtomic((dir / GroundTruthFileName(mode)).string(), GroundTruthGraphJson(gt, mode));
  }
  return dir.string();
}

SupportGraph Hypothesis(const SceneData& scene, const std::string& strategy) {
  ExtractorOptions ex;
  ex.strategy = Strategy::Parse(strategy);
  return ExtractSupport(scene.truth, ex).graph;
}

TEST(RobotScoring, DecisionsFallsCatchesAndCache) {
  const fs::path root = fs::temp_directory_path() / ("robot_scoring_" + std::to_string(getpid()));
  fs::remove_all(root);
  const SceneData cw = LoadScene(MakeSceneDir(root, "vl_counterweight"), GtMode::kDirect, false);
  const SceneData sh = LoadScene(MakeSceneDir(root, "vl_shifted"), GtMode::kDirect, false);

  auto cache = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  const RobotScore cw_ud = cache->Score(cw, Hypothesis(cw, "a10N+UD"));
  const RobotScore cw_n = cache->Score(cw, Hypothesis(cw, "a10N"));
  const RobotScore sh_ud = cache->Score(sh, Hypothesis(sh, "a10N+UD"));
  const RobotScore sh_n = cache->Score(sh, Hypothesis(sh, "a10N"));
  ASSERT_GT(cw_ud.tasks, 0);
  EXPECT_EQ(cw_ud.tasks, cw_n.tasks);
  // Counterweight: Algorithm 1 catches the fall; one hand causes it.
  // (The seeded push of A carries B along, which counts as a fall for both strategies.)
  EXPECT_GE(cw_ud.falls_caught, 1);
  EXPECT_GE(cw_ud.gcorr_checked, 1);
  EXPECT_EQ(cw_ud.gcorr_matches, cw_ud.gcorr_checked);
  EXPECT_EQ(cw_ud.unneeded_securing, 0);
  EXPECT_EQ(cw_n.falls_caught, 0);
  EXPECT_EQ(cw_n.gcorr_checked, 0);
  EXPECT_GT(cw_n.falls_caused, cw_ud.falls_caused);
  EXPECT_GT(cw_ud.done_clean, cw_n.done_clean);
  // Shifted: a10N+UD secures although nothing would fall.
  EXPECT_GE(sh_ud.unneeded_securing, 1);
  EXPECT_EQ(sh_ud.falls_caused, 0);
  EXPECT_EQ(sh_n.unneeded_securing, 0);
  const int first = cache->executions();
  EXPECT_GT(first, 0);
  EXPECT_TRUE(fs::exists(fs::path(cw.dir) / kRobotRunsFile));

  // Scoring again in the same process runs nothing new.
  EXPECT_EQ(cache->Score(cw, Hypothesis(cw, "a10N+UD")).falls_caught, cw_ud.falls_caught);
  EXPECT_EQ(cache->executions(), first);

  // A fresh process (new cache, same commit) reads every execution from disk.
  auto again = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  const RobotScore cw_ud2 = again->Score(cw, Hypothesis(cw, "a10N+UD"));
  const RobotScore sh_n2 = again->Score(sh, Hypothesis(sh, "a10N"));
  EXPECT_EQ(again->executions(), 0);
  EXPECT_EQ(cw_ud2.falls_caught, cw_ud.falls_caught);
  EXPECT_EQ(cw_ud2.done_clean, cw_ud.done_clean);
  EXPECT_EQ(sh_n2.falls_caused, sh_n.falls_caused);

  // Another commit discards the cache.
  auto other = std::make_shared<RobotRunCache>("other-commit", RobotTaskOptions{});
  other->Score(sh, Hypothesis(sh, "a10N"));
  EXPECT_GT(other->executions(), 0);
  if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(root);
}

}  // namespace
}  // namespace supportbench
