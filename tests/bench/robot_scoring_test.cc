// Robot scoring per strategy on the bundled validation scenes, outcomes pinned: the
// counterweight's top-down lift is a hazard that a10N+UD catches, a10N misses, the ground-truth
// row catches and `always one hand` misses; the shifted scene's lift is a safe task that
// a10N+UD secures needlessly; a second run reads every execution from robot_runs.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/robot_executor.h"
#include "bench/scoring.h"
#include "core/extractor.h"
#include "scenes/scene_io.h"
#include "sim/groundtruth.h"
#include "tests/bench/scene_dirs.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

using testing::MakeSceneDir;
using testing::MakeSceneDirFor;
const std::string& kBundled = testing::kBundledScenes;

SupportGraph Hypothesis(const SceneData& scene, const std::string& strategy) {
  ExtractorOptions ex;
  ex.strategy = Strategy::Parse(strategy);
  return ExtractSupport(scene.truth, ex).graph;
}

TEST(RobotScoring, HazardsCaughtMissedAndCache) {
  const fs::path root = fs::temp_directory_path() / ("robot_scoring_" + std::to_string(getpid()));
  fs::remove_all(root);
  const SceneData cw = LoadScene(MakeSceneDir(root, "vl_counterweight"), GtMode::kDirect, false);
  const SceneData sh = LoadScene(MakeSceneDir(root, "vl_shifted"), GtMode::kDirect, false);

  auto cache = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  const RobotScore cw_ud = cache->Score(cw, Hypothesis(cw, "a10N+UD"));
  const RobotScore cw_n = cache->Score(cw, Hypothesis(cw, "a10N"));
  const RobotScore cw_gt = cache->ScoreBound(cw, RobotBound::kGroundTruth);
  const RobotScore cw_one = cache->ScoreBound(cw, RobotBound::kAlwaysOneHand);
  const RobotScore sh_ud = cache->Score(sh, Hypothesis(sh, "a10N+UD"));
  const RobotScore sh_n = cache->Score(sh, Hypothesis(sh, "a10N"));
  for (const RobotScore* r : {&cw_ud, &cw_n, &cw_gt, &cw_one}) {
    EXPECT_EQ(r->tasks, cw_ud.tasks);  // one task list for every row
    int sum = 0;
    for (int n : r->outcomes) sum += n;
    EXPECT_EQ(sum, r->tasks);
  }
  // Counterweight: lifting B drops A one-handed, a hazard.
  ASSERT_GE(cw_ud.hazards, 1);
  EXPECT_EQ(cw_ud.hazards_caught, cw_ud.hazards);
  EXPECT_GE(cw_ud.falls_caught, 1);
  EXPECT_EQ(cw_ud.gcorr_matches, cw_ud.gcorr_checked);
  EXPECT_GE(cw_ud.gcorr_checked, 1);
  EXPECT_EQ(cw_n.hazards_missed, cw_n.hazards);
  EXPECT_GE(cw_n.objects_fallen, 1);
  EXPECT_GE(cw_n.outcome(RobotOutcome::kSupportFall), 1);
  EXPECT_EQ(cw_n.falls_caught, 0);
  EXPECT_EQ(cw_gt.hazards_caught, cw_gt.hazards);
  EXPECT_EQ(cw_one.hazards_missed, cw_one.hazards);
  EXPECT_EQ(cw_one.charged_falls(), cw_n.charged_falls());
  // Shifted: nothing falls; a10N+UD secures the board although it was not needed.
  EXPECT_EQ(sh_ud.outcome(RobotOutcome::kSupportFall), 0);
  EXPECT_GE(sh_ud.safe_secured_needlessly, 1);
  EXPECT_EQ(sh_n.safe_secured_needlessly, 0);
  // The cost of securing: every executed Algorithm 1 run there secured a board that did not
  // fall one-handed (no support to secure), without moving the heap by a centimetre.
  ASSERT_GE(sh_ud.secured, 1);
  EXPECT_EQ(sh_ud.secured_without_support, sh_ud.secured);
  EXPECT_EQ(sh_ud.securing_disturbed, 0);
  EXPECT_EQ(sh_n.secured_without_support, 0);
  EXPECT_EQ(sh_ud.hazards, 0);
  EXPECT_EQ(sh_ud.hazards_by_kind, (std::array<int, kHazardKindCount>{}));
  EXPECT_EQ(sh_ud.gcorr_matches, sh_ud.gcorr_checked);

  const int first = cache->executions();
  EXPECT_GT(first, 0);
  const nlohmann::json runs =
      nlohmann::json::parse(ReadTextFile((fs::path(cw.dir) / kRobotRunsFile).string()));
  EXPECT_EQ(runs.at("version"), kRobotRunsVersion);
  bool top_down = false;
  for (const auto& t : runs.at("tasks")) top_down = top_down || t.at("kind") == "top-down";
  EXPECT_TRUE(top_down) << runs.dump(1);
  // The control run (no robot) sees nothing move in the validation scene, and every kept
  // task's run with the ground-truth decision is clean (the bound row's rule).
  EXPECT_EQ(runs.at("moving_unaided_s"), nlohmann::json::object());
  EXPECT_EQ(runs.at("runs").at("unaided|hold").at("outcome"), "clean");
  EXPECT_EQ(cw_gt.outcome(RobotOutcome::kClean), cw_gt.tasks);
  EXPECT_EQ(cw_gt.dropped_unaided, 0);
  EXPECT_FALSE(cache->DetectionSamples(cw).empty());
  EXPECT_TRUE(ReadDetectionSamples(cw.dir, "other-commit", cw.scene_hash).empty());

  // Scoring again in the same process runs nothing new.
  EXPECT_EQ(cache->Score(cw, Hypothesis(cw, "a10N+UD")).falls_caught, cw_ud.falls_caught);
  EXPECT_EQ(cache->executions(), first);

  // A fresh process (new cache, same commit) reads every execution from disk.
  auto again = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  const RobotScore cw_ud2 = again->Score(cw, Hypothesis(cw, "a10N+UD"));
  const RobotScore sh_n2 = again->Score(sh, Hypothesis(sh, "a10N"));
  EXPECT_EQ(again->executions(), 0);
  EXPECT_EQ(cw_ud2.falls_caught, cw_ud.falls_caught);
  EXPECT_EQ(cw_ud2.outcomes, cw_ud.outcomes);
  EXPECT_EQ(sh_n2.outcomes, sh_n.outcomes);

  // Another commit discards the cache.
  auto other = std::make_shared<RobotRunCache>("other-commit", RobotTaskOptions{});
  other->Score(sh, Hypothesis(sh, "a10N"));
  EXPECT_GT(other->executions(), 0);
  if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(root);
}

// A candidate the executor cannot do (a box out of the robot's reach) is dropped with its
// one-hand outcome, the same for every row, and scoring goes on with the others. The box lies
// on a second table 3 m along both axes: the robot, standing behind the scene's table or at
// any other side (robot/base_placement.h Stands, each moved back past every object), never
// comes within reach of it.
TEST(RobotScoring, AnUnreachableCandidateIsDroppedNotScored) {
  const fs::path root =
      fs::temp_directory_path() / ("robot_scoring_drop_" + std::to_string(getpid()));
  fs::remove_all(root);
  Scene scene = ReadSceneFile(kBundled + "vl_shifted.json");
  Object stand;
  stand.id = "far_table";
  stand.shape = Box{Eigen::Vector3d(0.3, 0.3, 0.1)};
  stand.position_WB = Eigen::Vector3d(3.0, -3.0, -0.05);
  stand.is_static = true;
  scene.objects.push_back(stand);
  Object far;
  far.id = "far";
  far.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
  far.position_WB = Eigen::Vector3d(3.0, -3.0, 0.03);
  far.mass_kg = 0.2;
  scene.objects.push_back(far);
  const SceneData data = LoadScene(MakeSceneDirFor(root, "far", scene), GtMode::kDirect, false);
  auto cache = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  const RobotScore truth = cache->ScoreBound(data, RobotBound::kGroundTruth);
  const RobotScore ud = cache->Score(data, Hypothesis(data, "a10N+UD"));
  EXPECT_GE(truth.dropped, 1);
  EXPECT_EQ(ud.dropped, truth.dropped);
  EXPECT_EQ(ud.tasks, truth.tasks);
  EXPECT_EQ(truth.outcome(RobotOutcome::kClean), truth.tasks);
  const nlohmann::json runs =
      nlohmann::json::parse(ReadTextFile((fs::path(data.dir) / kRobotRunsFile).string()));
  bool far_dropped = false;
  for (const auto& t : runs.at("tasks")) {
    const std::string key = t.at("key");
    if (key.rfind("lift:far:", 0) != 0 && key.rfind("push:far:", 0) != 0) continue;
    EXPECT_FALSE(t.at("kept").get<bool>()) << t.dump();
    EXPECT_EQ(t.at("one_hand_outcome"), "unreachable") << t.dump();
    far_dropped = true;
  }
  EXPECT_TRUE(far_dropped) << runs.dump(1);
  if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(root);
}

// Two counterweighted boards side by side under one weight (the paper's VL scene doubled
// along x): lifting the weight one-handed drops both boards, and Algorithm 1 secures only one,
// so not even the ground-truth decision runs clean. The task is dropped, but it is a real
// hazard: it is counted as a dropped hazard, flagged by the rows whose decision secures or
// refuses (ground truth, a10N+UD) and not by those that lift one-handed.
TEST(RobotScoring, AHazardNoDecisionRunsCleanIsCountedAsADroppedHazard) {
  const fs::path root =
      fs::temp_directory_path() / ("robot_scoring_twin_" + std::to_string(getpid()));
  fs::remove_all(root);
  Scene scene = ReadSceneFile(kBundled + "vl_counterweight.json");
  Object& support = scene.objects[scene.IndexOf("C")];
  std::get<Box>(support.shape).size.x() = 0.22;
  Object& weight = scene.objects[scene.IndexOf("B")];
  std::get<Box>(weight.shape).size.x() = 0.21;
  weight.mass_kg = 3.0;  // twice the weight for twice the boards
  Object board = scene.objects[scene.IndexOf("A")];
  scene.objects[scene.IndexOf("A")].position_WB.x() = -0.205;
  board.id = "A2";
  board.position_WB.x() = -0.095;
  scene.objects.push_back(board);
  const SceneData data = LoadScene(MakeSceneDirFor(root, "twin", scene), GtMode::kDirect, false);
  ASSERT_TRUE(data.gt.HasEdge(data.truth.IndexOf("B"), data.truth.IndexOf("A")));
  ASSERT_TRUE(data.gt.HasEdge(data.truth.IndexOf("B"), data.truth.IndexOf("A2")));

  auto cache = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  const RobotScore truth = cache->ScoreBound(data, RobotBound::kGroundTruth);
  const RobotScore one = cache->ScoreBound(data, RobotBound::kAlwaysOneHand);
  const RobotScore ud = cache->Score(data, Hypothesis(data, "a10N+UD"));
  const RobotScore n = cache->Score(data, Hypothesis(data, "a10N"));
  ASSERT_GE(truth.dropped_hazards, 1);
  for (const RobotScore* r : {&one, &ud, &n}) EXPECT_EQ(r->dropped_hazards, truth.dropped_hazards);
  EXPECT_EQ(truth.dropped_hazards_flagged, truth.dropped_hazards);
  EXPECT_EQ(one.dropped_hazards_flagged, 0);
  EXPECT_EQ(ud.dropped_hazards_flagged, truth.dropped_hazards);
  EXPECT_EQ(n.dropped_hazards_flagged, 0);
  EXPECT_GE(truth.dropped_truth_unclean, 1);
  if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(root);
}

}  // namespace
}  // namespace supportbench
