// Table I scoring on hand-made scene folders: eq. 6 per scene, perceived objects that are
// unmatched or missed, means vs micro sums, closure scores, errors naming files, thread
// independence and shard order, the three output formats, and the robot-table seam.
#include "bench/scoring.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/robot_scoring.h"
#include "bench/table_output.h"
#include "scenes/scene_io.h"
#include "tests/bench/scoring_fixture.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using testing::GtJson;
using testing::Only;
using testing::ScoringTest;
using testing::Stack;

TEST_F(ScoringTest, OracleStackScoresPerfectly) {
  const SceneData data = LoadScene(WriteScene("s", 1), GtMode::kDirect, false);
  const SceneScore s = ScoreScene(data, InputKind::kOracle, Only("a10N"));
  ASSERT_EQ(s.strategies.size(), 1u);
  EXPECT_EQ(s.strategies[0].strategy, "a10N");
  EXPECT_EQ(s.strategies[0].edges.true_positives, 2);
  EXPECT_DOUBLE_EQ(s.strategies[0].edges.precision(), 1.0);
  EXPECT_DOUBLE_EQ(s.strategies[0].edges.recall(), 1.0);
  // Closure of {table->a, a->b} is exactly R.
  EXPECT_EQ(s.strategies[0].closure.hypothesis_edges, 3);
  EXPECT_DOUBLE_EQ(s.strategies[0].closure.precision(), 1.0);
  EXPECT_EQ(s.matched_objects, 2);
  EXPECT_EQ(s.missed_objects, 0);
}

TEST_F(ScoringTest, UnmatchedPerceivedObjectsCountAgainstPrecisionAndRecall) {
  const std::string dir = WriteScene("s", 1);
  Scene perceived = Stack(1);
  perceived.objects[2].id = "unmatched_0";  // b was seen but not matched
  WriteSceneFile(perceived, dir + "/perceived_scene.json");
  const SceneData data = LoadScene(dir, GtMode::kDirect, true);
  const SceneScore s = ScoreScene(data, InputKind::kPerceived, Only("a10N"));
  // Hypothesis: table->a (true), a->unmatched_0 (false); a->b is missed.
  EXPECT_EQ(s.strategies[0].edges.hypothesis_edges, 2);
  EXPECT_EQ(s.strategies[0].edges.true_positives, 1);
  EXPECT_DOUBLE_EQ(s.strategies[0].edges.precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.strategies[0].edges.recall(), 0.5);
  EXPECT_EQ(s.strategies[0].unmatched_edges, 1);
  EXPECT_EQ(s.matched_objects, 1);
  EXPECT_EQ(s.unmatched_objects, 1);
  EXPECT_EQ(s.missed_objects, 1);
}

TEST_F(ScoringTest, MeanIsOverScenesMicroIsOverEdges) {
  SceneScore a, b;
  StrategyScore sa, sb;
  sa.strategy = sb.strategy = "x";
  sa.edges = {1, 1, 4};  // P 1, R 0.25
  sb.edges = {3, 6, 3};  // P 0.5, R 1
  a.strategies = {sa};
  b.strategies = {sb};
  const auto sum = Summarize({a, b}, {"x"});
  ASSERT_EQ(sum.size(), 1u);
  EXPECT_DOUBLE_EQ(sum[0].mean_precision, 0.75);
  EXPECT_DOUBLE_EQ(sum[0].mean_recall, 0.625);
  EXPECT_DOUBLE_EQ(sum[0].micro.precision(), 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(sum[0].micro.recall(), 4.0 / 7.0);
}

TEST_F(ScoringTest, ShardsScoreLikeTheWholeSetForAnyThreadCount) {
  // One set in one folder, and the same scenes split over two shard folders.
  for (int i = 0; i < 4; ++i) WriteScene("whole/scenes/00000" + std::to_string(i), 10 + i);
  for (int i = 0; i < 4; ++i) {
    WriteScene("shard" + std::to_string(i % 2) + "/scenes/00000" + std::to_string(i), 10 + i);
  }
  TableOptions options = Only("paper");
  const auto whole =
      LoadScenes(ResolveSceneDirs({(root_ / "whole").string()}), GtMode::kDirect, false, 1);
  const auto shards =
      LoadScenes(ResolveSceneDirs({(root_ / "shard1").string(), (root_ / "shard0").string()}),
                 GtMode::kDirect, false, 2);
  ASSERT_EQ(shards.size(), 4u);
  EXPECT_EQ(shards[0].label, "stack-10");
  EXPECT_EQ(shards[3].label, "stack-13");
  const std::string a = TableMarkdown(ScoreScenes(whole, options));
  options.threads = 2;
  const std::string b = TableMarkdown(ScoreScenes(shards, options));
  EXPECT_EQ(a, b);
  options.threads = 1;
  const TableResult r1 = ScoreScenes(whole, options);
  options.threads = 3;
  const TableResult r3 = ScoreScenes(whole, options);
  EXPECT_EQ(TableJson(r1), TableJson(r3));
  EXPECT_EQ(TableCsv(r1), TableCsv(r3));
}

TEST_F(ScoringTest, OutputFormats) {
  for (int i = 0; i < 3; ++i) WriteScene("set/scenes/00000" + std::to_string(i), i);
  const auto scenes =
      LoadScenes(ResolveSceneDirs({(root_ / "set").string()}), GtMode::kDirect, false, 1);
  const TableResult r = ScoreScenes(scenes, Only("a0,a10N+UD"));
  // CSV: header plus scenes x strategies rows.
  const std::string csv = TableCsv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 2);
  EXPECT_EQ(csv.rfind("input,gt,scene,seed,dir,strategy,", 0), 0u);
  // JSON: the keys per input kind.
  const auto j = nlohmann::json::parse(TableJson(r));
  for (const char* key : {"mean_precision", "mean_recall", "micro_precision", "micro_recall",
                          "micro_f1", "closure_precision", "closure_recall"}) {
    EXPECT_TRUE(j["oracle"]["strategies"]["a10N+UD"].contains(key)) << key;
  }
  EXPECT_EQ(j["oracle"]["scenes"].size(), 3u);
  EXPECT_EQ(j["gt"], "direct");
  // Markdown: wide layout (Table I) for few scenes, compact otherwise.
  const std::string wide = TableMarkdown(r);
  EXPECT_NE(wide.find("| a10N+UD | Prec |"), std::string::npos) << wide;
  EXPECT_NE(wide.find("| stack-0 |"), std::string::npos) << wide;
  MarkdownOptions compact;
  compact.max_wide_scenes = 2;
  EXPECT_NE(TableMarkdown(r, compact).find("| Strategy | Mean Prec |"), std::string::npos);
  EXPECT_NE(wide.find("Robot scoring: off"), std::string::npos);
}

// No-table scores leave out the edges with a static end: in the stack only a->b counts.
TEST_F(ScoringTest, NoTableScoresLeaveOutStaticEnds) {
  const SceneData data = LoadScene(WriteScene("s", 1), GtMode::kDirect, false);
  const SceneScore s = ScoreScene(data, InputKind::kOracle, Only("a10N"));
  EXPECT_EQ(s.strategies[0].edges.hypothesis_edges, 2);
  EXPECT_EQ(s.strategies[0].dynamic_edges.hypothesis_edges, 1);
  EXPECT_EQ(s.strategies[0].dynamic_edges.ground_truth_edges, 1);
  EXPECT_EQ(s.strategies[0].dynamic_edges.true_positives, 1);
  const auto sum = Summarize({s, s}, {"a10N"});
  EXPECT_EQ(sum[0].dynamic_edges.true_positives, 2);
}

// --by family: scenes are grouped by the family in their stats.json ("unknown" without one);
// --by recipe puts a groups scene under each of its recipes. Every output shows the groups.
TEST_F(ScoringTest, SplitByFamilyAndRecipe) {
  std::vector<std::string> dirs = {WriteScene("h1", 1), WriteScene("h2", 2), WriteScene("g", 3),
                                   WriteScene("u", 4)};
  SceneStats heap;
  heap.family = "heap";
  heap.dynamic_objects = 2;
  heap.layers = 2;
  SceneStats groups = heap;
  groups.family = "groups";
  groups.recipes = {"stack", "bridge", "stack"};
  WriteFileAtomic(dirs[0] + "/stats.json", SceneStatsJson(heap));
  WriteFileAtomic(dirs[1] + "/stats.json", SceneStatsJson(heap));
  WriteFileAtomic(dirs[2] + "/stats.json", SceneStatsJson(groups));
  const std::vector<SceneData> scenes = LoadScenes(dirs, GtMode::kDirect, false, 1);
  TableOptions options = Only("a10N");
  options.by = SplitBy::kFamily;
  const TableResult result = ScoreScenes(scenes, options);
  const auto& g = result.inputs[0].groups;
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].group, "groups");
  EXPECT_EQ(g[0].scenes, 1);
  EXPECT_EQ(g[1].group, "heap");
  EXPECT_EQ(g[1].scenes, 2);
  EXPECT_EQ(g[1].summary[0].micro.true_positives, 4);
  ASSERT_TRUE(g[1].stats.has_value());
  EXPECT_DOUBLE_EQ(g[1].stats->mean_layers, 2.0);
  EXPECT_EQ(g[2].group, "unknown");
  EXPECT_FALSE(g[2].stats.has_value());
  EXPECT_FALSE(result.inputs[0].stats.has_value());  // one scene has no stats.json
  const std::string md = TableMarkdown(result);
  EXPECT_NE(md.find("### family = heap: 2 scenes"), std::string::npos) << md;
  const nlohmann::json j = nlohmann::json::parse(TableJson(result));
  EXPECT_EQ(j["oracle"]["by"]["key"], "family");
  EXPECT_EQ(j["oracle"]["by"]["groups"]["heap"]["scenes"], 2);
  EXPECT_NE(TableCsv(result).find(",groups,stack;bridge;stack,groups,"), std::string::npos);

  options.by = SplitBy::kRecipe;
  const TableResult by_recipe = ScoreScenes(scenes, options);
  std::vector<std::string> names;
  for (const GroupSummary& gs : by_recipe.inputs[0].groups) names.push_back(gs.group);
  EXPECT_EQ(names, (std::vector<std::string>{"bridge", "heap", "stack", "unknown"}));
  EXPECT_THROW(ParseSplitBy("colour"), std::invalid_argument);
  EXPECT_EQ(ParseSplitBy("recipe"), SplitBy::kRecipe);
}

// A stand-in executor that only counts calls: checks the seam, not robot behaviour.
class CountingExecutor : public RobotExecutor {
 public:
  std::string Name() const override { return "counting test executor"; }
  RobotScore Run(const SceneData&, const SupportGraph& hypothesis, const std::string&,
                 const Scene*) override {
    RobotScore r;
    r.tasks = 1;
    r.outcomes[static_cast<int>(RobotOutcome::kClean)] = hypothesis.num_edges();
    return r;
  }
  RobotScore RunBound(const SceneData&, RobotBound bound) override {
    RobotScore r;
    r.tasks = 1;
    r.hazards = bound == RobotBound::kGroundTruth ? 7 : 9;
    return r;
  }
  // One run decided on true shapes and one on perceived shapes, as a cache both tables filled.
  std::vector<DetectionSample> DetectionSamples(const SceneData&) override {
    DetectionSample oracle, perceived;
    oracle.end_load_fraction = 0.5;
    perceived.end_load_fraction = 0.1;
    perceived.perceived = true;
    return {oracle, perceived};
  }
};

// The detection figure counts only the runs of the inputs the table scores, whatever else the
// executor recorded.
TEST_F(ScoringTest, DetectionCountsOnlyTheScoredInputsRuns) {
  const auto scenes = LoadScenes({WriteScene("s", 1)}, GtMode::kDirect, false, 1);
  TableOptions oracle = Only("a10N");
  oracle.inputs = {InputKind::kOracle};
  oracle.robot = std::make_shared<CountingExecutor>();
  const TableResult r = ScoreScenes(scenes, oracle);
  ASSERT_EQ(r.detection.size(), 1u);
  EXPECT_FALSE(r.detection[0].perceived);
  EXPECT_EQ(r.detection[0].end_load_fraction, 0.5);
}

TEST_F(ScoringTest, RobotTableAppearsOnlyWithAnExecutor) {
  const auto scenes = LoadScenes({WriteScene("s", 1)}, GtMode::kDirect, false, 1);
  TableOptions with = Only("a10N");
  with.robot = std::make_shared<CountingExecutor>();
  const TableResult r = ScoreScenes(scenes, with);
  const std::string md = TableMarkdown(r);
  EXPECT_NE(md.find("Robot outcomes per decision source (counting test executor)"),
            std::string::npos);
  EXPECT_NE(md.find("| a10N | 2/1 (200 %) |"), std::string::npos) << md;
  // The bound rows follow the strategies, summed over scenes.
  ASSERT_EQ(r.inputs[0].robot_bounds.size(), 2u);
  EXPECT_EQ(r.inputs[0].robot_bounds[0].first, "ground truth");
  EXPECT_EQ(r.inputs[0].robot_bounds[0].second.hazards, 7);
  EXPECT_EQ(r.inputs[0].robot_bounds[1].first, "always one hand");
  EXPECT_NE(md.find("| always one hand |"), std::string::npos) << md;
  const std::string csv = TableCsv(r);
  EXPECT_NE(csv.find("robot_support_fall"), std::string::npos);
  EXPECT_NE(csv.find(",ground truth,"), std::string::npos);
  // Every CSV line has as many fields as the header.
  std::size_t fields = std::string::npos;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    const std::string line = csv.substr(start, end - start);
    const std::size_t n = std::count(line.begin(), line.end(), ',');
    if (fields == std::string::npos) fields = n;
    EXPECT_EQ(n, fields) << line;
    start = end + 1;
  }
  const TableResult plain = ScoreScenes(scenes, Only("a10N"));
  EXPECT_EQ(TableCsv(plain).find("robot_tasks"), std::string::npos);
}

}  // namespace
}  // namespace supportbench

namespace supportbench {
namespace {

// groundtruth.json with confidences: table->a held by every member, a->b by half of them
// (contested), table->b by every member though the nominal run lacks it.
std::string RobustGtJson(const Scene& s) {
  nlohmann::json doc = nlohmann::json::parse(GtJson(s, {{"a", "b"}, {"table", "a"}}, "direct"));
  const auto pair = [](const char* from, const char* to, double fraction, bool nominal) {
    return nlohmann::json{{"from", from}, {"to", to},           {"fraction", fraction},
                          {"members", 4}, {"nominal", nominal}, {"contested", false}};
  };
  doc["confidence"] = {pair("a", "b", 0.5, true), pair("table", "a", 1.0, true),
                       pair("table", "b", 1.0, false)};
  return doc.dump(2) + "\n";
}

TEST_F(ScoringTest, RobustLeavesContestedPairsOutOfBothErrors) {
  const std::string dir = WriteScene("s", 1);
  WriteFileAtomic(dir + "/groundtruth.json", RobustGtJson(Stack(1)));
  const SceneData data = LoadScene(dir, GtMode::kDirect, false, /*need_robust=*/true);
  ASSERT_TRUE(data.robust);
  // On the scene's indices: table 0, a 1, b 2.
  ASSERT_EQ(data.truth.IndexOf("a"), 1);
  ASSERT_EQ(data.truth.IndexOf("b"), 2);
  EXPECT_EQ(data.robust->contested, (std::set<IndexEdge>{{1, 2}}));
  EXPECT_EQ(data.robust->edges, (std::set<IndexEdge>{{0, 1}, {0, 2}}));
  EXPECT_EQ(data.robust->nominal_contested, 1);
  TableOptions options = Only("a10N");
  options.robust = true;
  const SceneScore s = ScoreScene(data, InputKind::kOracle, options);
  // a10N says table->a, a->b: a->b is contested (not counted), table->b is missed.
  const StrategyScore& r = s.strategies[0];
  EXPECT_EQ(r.edges.hypothesis_edges, 1);
  EXPECT_EQ(r.edges.true_positives, 1);
  EXPECT_EQ(r.edges.ground_truth_edges, 2);
  ASSERT_TRUE(r.nominal_edges);
  EXPECT_DOUBLE_EQ(r.nominal_edges->f1(), 1.0);
  // The table says so: the contested share and the change of F1.
  const TableResult table = ScoreScenes({data}, options);
  ASSERT_TRUE(table.inputs[0].contested);
  EXPECT_EQ(table.inputs[0].contested->contested, 1);
  const std::string md = TableMarkdown(table);
  EXPECT_NE(md.find("ground truth 'robust'"), std::string::npos) << md;
  EXPECT_NE(md.find("1 of 3 pairs (33.3 %), 1 of 2 nominal direct edges (50.0 %)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a10N | 1.00 | 0.67 | -0.33 |"), std::string::npos) << md;
  EXPECT_EQ(nlohmann::json::parse(TableJson(table))["gt"], "robust");
}

TEST_F(ScoringTest, RobustNeedsConfidencesAndNamesTheBadField) {
  const std::string dir = WriteScene("s", 1);
  EXPECT_THROWS_WITH(LoadScene(dir, GtMode::kDirect, false, true), InputError,
                     dir + "/groundtruth.json", "'confidence' is missing", "--gt-ensemble");
  nlohmann::json doc = nlohmann::json::parse(RobustGtJson(Stack(1)));
  doc["confidence"][1]["fraction"] = 1.5;
  WriteFileAtomic(dir + "/groundtruth.json", doc.dump());
  EXPECT_THROWS_WITH(LoadScene(dir, GtMode::kDirect, false, true), InputError,
                     "confidence[1].fraction", "1.5");
  doc = nlohmann::json::parse(RobustGtJson(Stack(1)));
  doc["confidence"][0]["to"] = "z";
  WriteFileAtomic(dir + "/groundtruth.json", doc.dump());
  EXPECT_THROWS_WITH(LoadScene(dir, GtMode::kDirect, false, true), InputError, "confidence[0].to",
                     "\"z\"", "no object of", dir + "/scene.json");
}

}  // namespace
}  // namespace supportbench
