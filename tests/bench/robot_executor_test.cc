// The robot executor (bench/robot_executor.h) in real Bullet on the bundled counterweight
// scene: through TableOptions::robot as the table passes it, the top-down lift of the weight
// B off board A is pinned run by run (one-handed: A falls, a support fall; Algorithm 1
// securing A: A tips into the securing hand, detected and caught); the task list depends on
// the scene only; the on-disk cache is reused for the same scene file and replaced when that
// file changes or the cache is damaged; ReadDetectionSamples reads the Algorithm 1 runs.
#include "bench/robot_executor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/scoring.h"
#include "scenes/scene_io.h"
#include "tests/bench/scene_dirs.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

using testing::MakeSceneDir;

// A fresh folder under the temporary directory, removed at the end of the test unless
// SUPPORTBENCH_KEEP_TEST_DIRS is set.
class RobotExecutorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("robot_executor_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override {
    if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(root_);
  }
  // The counterweight scene's folder under root_/NAME.
  SceneData Counterweight(const std::string& name) const {
    return LoadScene(MakeSceneDir(root_ / name, "vl_counterweight"), GtMode::kDirect, false);
  }
  static nlohmann::json Runs(const SceneData& scene) {
    return nlohmann::json::parse(ReadTextFile(scene.dir + "/" + kRobotRunsFile));
  }
  // The cache's task list, and its run keys, of a scene folder.
  static nlohmann::json TasksAndKeys(const SceneData& scene) {
    const nlohmann::json runs = Runs(scene);
    nlohmann::json keys = nlohmann::json::array();
    for (const auto& [key, run] : runs.at("runs").items()) keys.push_back(key);
    return {{"tasks", runs.at("tasks")}, {"keys", keys}};
  }
  fs::path root_;
};

// The table's way in: the executor scores each strategy's row and both bounds, and the top-down
// lift's two runs come out as the physics says.
TEST_F(RobotExecutorTest, CounterweightLiftFallsOneHandedAndIsCaughtByAlgorithm1) {
  const SceneData scene = Counterweight("cw");
  auto cache = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  TableOptions options;
  options.strategies = ParseStrategyList("a10N,a10N+UD");
  options.robot = MakeSimRobotExecutor(cache);
  const TableResult result = ScoreScenes({scene}, options);
  ASSERT_EQ(result.inputs.size(), 1u);
  const InputTable& table = result.inputs[0];
  EXPECT_EQ(table.robot_executor,
            "ARMAR-III in Bullet, Algorithm 1; executions cached in robot_runs.json");
  ASSERT_EQ(table.summary.size(), 2u);
  ASSERT_TRUE(table.summary[0].robot && table.summary[1].robot);
  const RobotScore& a10n = *table.summary[0].robot;
  const RobotScore& ud = *table.summary[1].robot;
  // a10N has no uncertain edge (B, A): it lifts one-handed and A falls. a10N+UD secures A.
  ASSERT_GE(a10n.hazards, 1);
  EXPECT_EQ(a10n.hazards_missed, a10n.hazards);
  EXPECT_EQ(a10n.outcome(RobotOutcome::kSupportFall), a10n.hazards);
  EXPECT_EQ(ud.hazards_caught, ud.hazards);
  EXPECT_EQ(ud.outcome(RobotOutcome::kSupportFall), 0);
  // The hazard is an overhanging S (A off C, held down by B; robot/hazard_kind.h): a10N
  // misses it and flags no dropped hazard, a10N+UD catches it; securing the A that fell
  // one-handed is not needless. The bundled scene's ground truth has no confidences.
  const int overhanging = static_cast<int>(HazardKind::kOverhanging);
  EXPECT_EQ(a10n.hazards_by_kind[overhanging], a10n.hazards);
  EXPECT_EQ(a10n.hazards_caught_by_kind[overhanging], 0);
  EXPECT_EQ(ud.hazards_by_kind[overhanging], ud.hazards);
  EXPECT_EQ(ud.hazards_caught_by_kind[overhanging], ud.hazards);
  EXPECT_EQ(ud.confidence_scenes, 0);
  EXPECT_EQ(ud.hazards_contested, 0);
  EXPECT_GE(ud.secured, 1);
  EXPECT_EQ(ud.secured_without_support, ud.secured - ud.hazards_caught);
  EXPECT_LT(ud.securing_disturbance_max_m, 0.01);
  ASSERT_EQ(table.robot_bounds.size(), 2u);
  EXPECT_EQ(table.robot_bounds[0].first, "ground truth");
  EXPECT_EQ(table.robot_bounds[1].first, "always one hand");
  EXPECT_EQ(table.robot_bounds[1].second.outcomes, a10n.outcomes);

  // The runs behind it, as cached: the task is kept as a hazard.
  const nlohmann::json runs = Runs(scene);
  const nlohmann::json task = {
      {"key", "lift:B:A"}, {"kind", "top-down"}, {"kept", true}, {"hazard", true}};
  bool listed = false;
  for (const auto& t : runs.at("tasks")) listed = listed || t == task;
  EXPECT_TRUE(listed) << runs.at("tasks").dump(1);
  const nlohmann::json& naive = runs.at("runs").at("lift:B:A|naive");
  EXPECT_EQ(naive.at("outcome"), "support fall") << naive.dump(1);
  EXPECT_EQ(naive.at("objects_fallen"), 1);
  EXPECT_EQ(naive.at("falls_caught"), 0);
  const nlohmann::json& safe = runs.at("runs").at("lift:B:A|safe:A");
  // The securing hand holds A: A stays put, nothing falls, and the detection
  // signal (the wrist's wrench change, or its change along the load the scene expects)
  // detects the support.
  EXPECT_EQ(safe.at("outcome"), "clean") << safe.dump(1);
  EXPECT_TRUE(safe.at("fall_detected").get<bool>());
  EXPECT_FALSE(safe.at("secured_moved").get<bool>());
  EXPECT_EQ(safe.at("objects_fallen"), 0);
  EXPECT_TRUE(safe.at("fallen").empty());
  EXPECT_GT(safe.at("detection_fraction").get<double>(),
            RobotTaskOptions{}.manipulation.load_fraction_threshold);
  EXPECT_GE(safe.at("peak_load_fraction").get<double>(),
            safe.at("end_load_fraction").get<double>() - 0.05);
  EXPECT_EQ(naive.at("fallen"), nlohmann::json::array({"A"}));
  // The row's securing disturbance is its Algorithm 1 run's, as cached.
  EXPECT_EQ(ud.securing_disturbance_max_m, safe.at("securing_disturbance_m").get<double>());

  // The detection samples are the Algorithm 1 runs: this one's support existed (A fell in the
  // one-hand run). The table's are the cache file's.
  const std::vector<DetectionSample> samples =
      ReadDetectionSamples(scene.dir, "test-commit", scene.scene_hash);
  ASSERT_FALSE(samples.empty());
  bool fell = false;
  for (const DetectionSample& d : samples) fell = fell || d.fell;
  EXPECT_TRUE(fell);
  ASSERT_EQ(result.detection.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(result.detection[i].end_load_fraction, samples[i].end_load_fraction);
    EXPECT_EQ(result.detection[i].detection_fraction, samples[i].detection_fraction);
    EXPECT_EQ(result.detection[i].fell, samples[i].fell);
  }
}

// A hazard is contested when groundtruth_closure.json's confidences contest its (T, S), the
// pair as directed: contesting (A, B) leaves the hazard (T = B, S = A) uncontested, contesting
// (B, A) contests it. The second score reuses the first one's cached runs.
TEST_F(RobotExecutorTest, AHazardIsContestedWhenTheEnsembleContestsItsPair) {
  const SceneData scene = Counterweight("cw");
  const std::string closure_path = scene.dir + "/" + GroundTruthFileName(GtMode::kClosure);
  const nlohmann::json closure = nlohmann::json::parse(ReadTextFile(closure_path));
  const auto score_contesting = [&](const char* from, const char* to) {
    nlohmann::json doc = closure;
    doc["confidence"] = {{{"from", from},
                          {"to", to},
                          {"fraction", 0.5},
                          {"members", 4},
                          {"nominal", true},
                          {"contested", true}}};
    WriteFileAtomic(closure_path, doc.dump(1));
    TableOptions options;
    options.strategies = ParseStrategyList("a10N");
    options.robot =
        MakeSimRobotExecutor(std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{}));
    const RobotScore score = *ScoreScenes({scene}, options).inputs.at(0).summary.at(0).robot;
    EXPECT_EQ(score.confidence_scenes, 1);
    EXPECT_GE(score.hazards, 1);
    return score.hazards_contested;
  };
  EXPECT_EQ(score_contesting("A", "B"), 0);
  EXPECT_GE(score_contesting("B", "A"), 1);
}

// A perceived strategy's Algorithm 1 runs are executions of their own ("safe:A@perceived"),
// securing A as perceived_scene.json shows it: here A perceived twice as heavy, so the same
// load change is half the fraction of A's weight. One-hand runs are shared.
TEST_F(RobotExecutorTest, PerceivedDecisionsSecureWhatThePerceivedSceneShows) {
  const SceneData truth_only = Counterweight("cw");
  Scene perceived = truth_only.truth;
  perceived.objects[perceived.IndexOf("A")].mass_kg *= 2;
  WriteFileAtomic(truth_only.dir + "/" + kPerceivedSceneFile, SceneToJson(perceived));
  const SceneData scene = LoadScene(truth_only.dir, GtMode::kDirect, true);
  auto cache = std::make_shared<RobotRunCache>("test-commit", RobotTaskOptions{});
  TableOptions options;
  options.strategies = ParseStrategyList("a10N+UD");
  options.inputs = {InputKind::kOracle, InputKind::kPerceived};
  options.robot = MakeSimRobotExecutor(cache);
  const TableResult result = ScoreScenes({scene}, options);
  ASSERT_EQ(result.inputs.size(), 2u);
  const nlohmann::json runs = Runs(scene).at("runs");
  ASSERT_TRUE(runs.contains("lift:B:A|safe:A")) << runs.dump(1);
  ASSERT_TRUE(runs.contains("lift:B:A|safe:A@perceived")) << runs.dump(1);
  EXPECT_FALSE(runs.contains("lift:B:A|naive@perceived"));
  const double truth_fraction = runs.at("lift:B:A|safe:A").at("end_load_fraction");
  const double seen_fraction = runs.at("lift:B:A|safe:A@perceived").at("end_load_fraction");
  EXPECT_NEAR(seen_fraction, truth_fraction / 2, 0.1 * truth_fraction);
  // Both runs are detection samples.
  EXPECT_GE(cache->DetectionSamples(scene).size(), 2u);
}

// The same scene in another folder gets the same tasks and runs: the list is seeded by the
// scene (its name, as it has no seed), not by where it lies.
TEST_F(RobotExecutorTest, TheTaskListDependsOnTheSceneOnly) {
  const SceneData first = Counterweight("one");
  const SceneData second = Counterweight("two");
  ASSERT_FALSE(first.truth.seed.has_value());
  for (const SceneData* s : {&first, &second}) {
    RobotRunCache cache("test-commit", RobotTaskOptions{});
    cache.ScoreBound(*s, RobotBound::kAlwaysOneHand);
    EXPECT_GT(cache.executions(), 0);
  }
  EXPECT_EQ(TasksAndKeys(first), TasksAndKeys(second));
}

// robot_runs.json is reused by a new cache of the same commit for the same scene file, and
// replaced (everything runs again) when scene.json changes, even by one byte, or the cache
// file is damaged. Its detection samples are read with the same checks: none for another
// commit or scene file, or from a damaged or absent file.
TEST_F(RobotExecutorTest, TheDiskCacheFollowsTheSceneFile) {
  SceneData scene = Counterweight("cw");
  const auto samples = [&](const std::string& commit) {
    return ReadDetectionSamples(scene.dir, commit, scene.scene_hash);
  };
  const auto run = [&] {
    RobotRunCache cache("test-commit", RobotTaskOptions{});
    cache.ScoreBound(scene, RobotBound::kGroundTruth);
    return cache.executions();
  };
  const int all = run();
  EXPECT_GT(all, 0);
  EXPECT_EQ(run(), 0);
  const std::string scene_path = scene.dir + "/" + kSceneFile;
  EXPECT_FALSE(samples("test-commit").empty());
  EXPECT_TRUE(samples("other-commit").empty());
  WriteFileAtomic(scene_path, ReadTextFile(scene_path) + "\n");
  const std::string old_hash = scene.scene_hash;
  scene = LoadScene(scene.dir, GtMode::kDirect, false);
  ASSERT_NE(scene.scene_hash, old_hash);
  EXPECT_TRUE(samples("test-commit").empty());  // the file is of the old scene.json
  EXPECT_FALSE(ReadDetectionSamples(scene.dir, "test-commit", old_hash).empty());
  EXPECT_EQ(run(), all);
  EXPECT_EQ(run(), 0);

  WriteFileAtomic(scene.dir + "/" + kRobotRunsFile, "{ damaged");
  EXPECT_TRUE(samples("test-commit").empty());
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(run(), all);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("discarding a damaged robot-runs cache"), std::string::npos) << err;
  EXPECT_EQ(Runs(scene).at("version"), kRobotRunsVersion);
  EXPECT_FALSE(samples("test-commit").empty());
  fs::remove(scene.dir + "/" + kRobotRunsFile);
  EXPECT_TRUE(samples("test-commit").empty());
}

}  // namespace
}  // namespace supportbench
