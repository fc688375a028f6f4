// The table writers (bench/table_output.h) on a hand-made TableResult: the layout parser,
// two-decimal fractions, Markdown (wide up to max_wide_scenes, compact beyond, best values
// bold, failed strategies named, the detection line), CSV quoting and field counts, JSON format and
// sorted keys, the robot column list.
#include "bench/table_output.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace supportbench {
namespace {

EdgeScore Edges(int true_positives, int hypothesis_edges, int ground_truth_edges) {
  EdgeScore e;
  e.true_positives = true_positives;
  e.hypothesis_edges = hypothesis_edges;
  e.ground_truth_edges = ground_truth_edges;
  return e;
}

StrategyScore Score(const std::string& strategy, const EdgeScore& edges) {
  StrategyScore s;
  s.strategy = strategy;
  s.edges = edges;
  s.closure = edges;
  s.dynamic_edges = edges;
  return s;
}

// Two scenes (the second's label holds a comma, to be quoted in CSV), two strategies: a10N
// finds the 3 true edges with 3 claimed; a0 finds 2 with 4 claimed, and fails on the second
// scene (no edges, precision 0 in the mean).
TableResult TwoScenes() {
  TableResult r;
  r.strategies = {"a0", "a10N"};
  InputTable t;
  for (const std::string label : {"pile-1", "pile,2"}) {
    SceneScore s;
    s.label = label;
    s.dir = "set/scenes/" + label;
    s.seed = 7;
    s.strategies = {Score("a0", Edges(2, 4, 3)), Score("a10N", Edges(3, 3, 3))};
    t.scenes.push_back(s);
  }
  t.scenes[1].strategies[0] = Score("a0", Edges(0, 0, 3));  // failed: no edges
  t.scenes[1].strategies[0].failed = true;
  t.scenes[1].strategies[0].failure = "test failure";
  t.summary = Summarize(t.scenes, r.strategies);
  r.inputs.push_back(t);
  return r;
}

TEST(TableOutput, ParsesTheThreeLayouts) {
  EXPECT_EQ(ParseTableLayout("auto"), TableLayout::kAuto);
  EXPECT_EQ(ParseTableLayout("wide"), TableLayout::kWide);
  EXPECT_EQ(ParseTableLayout("compact"), TableLayout::kCompact);
  EXPECT_THROW(ParseTableLayout("tall"), std::invalid_argument);
}

TEST(TableOutput, FractionsHaveTwoDecimals) {
  EXPECT_EQ(Fraction2(0.834), "0.83");
  EXPECT_EQ(Fraction2(0.835001), "0.84");
  EXPECT_EQ(Fraction2(1), "1.00");
  EXPECT_EQ(Fraction2(0), "0.00");
}

TEST(TableOutput, MarkdownIsWideForFewScenesAndCompactForMany) {
  const TableResult r = TwoScenes();
  const std::string wide = TableMarkdown(r);
  EXPECT_NE(wide.find("| pile-1 |"), std::string::npos) << wide;
  EXPECT_NE(wide.find("| a10N | Prec | 1.00 | 1.00 | 1.00 |"), std::string::npos) << wide;
  EXPECT_NE(wide.find("| a0 (failed on 1) | Prec | 0.50 | 1.00 | 0.25 |"), std::string::npos)
      << wide;
  EXPECT_NE(wide.find("| | Rec | 0.67 | 0.00 | 0.33 |"), std::string::npos) << wide;
  MarkdownOptions compact;
  compact.max_wide_scenes = 1;
  const std::string md = TableMarkdown(r, compact);
  EXPECT_EQ(md.find("| pile-1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Strategy | Mean Prec |"), std::string::npos) << md;
  // The column's best is bold: a10N's precision 1.00 beats a0's 0.50.
  EXPECT_NE(md.find("| a10N | **1.00** |"), std::string::npos) << md;
  MarkdownOptions forced;
  forced.layout = TableLayout::kWide;
  forced.max_wide_scenes = 1;
  EXPECT_NE(TableMarkdown(r, forced).find("| pile-1 |"), std::string::npos);
}

// Under the tables, one line says how the securing wrist's detection did over the executed
// Algorithm 1 runs, at the threshold in use (a reading equal to it is not a detection); no
// line without runs.
TEST(TableOutput, MarkdownEndsWithTheDetectionLine) {
  TableResult r = TwoScenes();
  EXPECT_EQ(TableMarkdown(r).find("Support detection"), std::string::npos);
  r.load_fraction_threshold = 0.42;
  for (const auto& [fraction, fell] : std::vector<std::pair<double, bool>>{
           {0.9, true}, {0.42, true}, {0.1, true}, {0.5, false}, {0.05, false}, {0.0, false}}) {
    DetectionSample d;
    d.detection_fraction = fraction;
    d.fell = fell;
    r.detection.push_back(d);
  }
  const std::string md = TableMarkdown(r);
  // AUC: of the 9 (support, non-support) pairs, 0.9 beats all 3, 0.42 and 0.1 beat 2 each.
  EXPECT_NE(md.find("Support detection over the 6 executed Algorithm 1 runs on true shapes"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("perceived shapes"), std::string::npos) << md;
  EXPECT_NE(md.find("the support existed in 3): AUC 0.78; at the threshold 0.42, 1 of 3 "
                    "supports found and 1 of 3 false detections."),
            std::string::npos)
      << md;
}

// Each input gets its own detection line and "by_input" entry; an input whose runs all
// lacked (or all had) the support has no AUC: "undefined" in the text, null in the JSON.
TEST(TableOutput, DetectionIsReportedPerInputAndAnAucWithoutBothKindsIsUndefined) {
  TableResult r = TwoScenes();
  r.load_fraction_threshold = 0.42;
  for (const auto& [fraction, fell, perceived] : std::vector<std::tuple<double, bool, bool>>{
           {0.9, true, false}, {0.1, false, false}, {0.3, false, true}, {0.6, false, true}}) {
    DetectionSample d;
    d.detection_fraction = fraction;
    d.fell = fell;
    d.perceived = perceived;
    r.detection.push_back(d);
  }
  const std::string md = TableMarkdown(r);
  EXPECT_NE(md.find("over the 2 executed Algorithm 1 runs on true shapes (the securing wrist's "
                    "signal, robot/README.md \"The detection signal\"; the support existed in "
                    "1): AUC 1.00; at the threshold 0.42, 1 of 1 supports found and 0 of 1"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("over the 2 executed Algorithm 1 runs on perceived shapes (the securing "
                    "wrist's signal, robot/README.md \"The detection signal\"; the support "
                    "existed in 0): AUC undefined; at the threshold 0.42, 0 of 0 supports found "
                    "and 1 of 2 false detections."),
            std::string::npos)
      << md;
  const nlohmann::json j = nlohmann::json::parse(TableJson(r));
  EXPECT_EQ(j["detection"]["runs"], 4);
  EXPECT_DOUBLE_EQ(j["detection"]["auc"].get<double>(), 1.0);
  EXPECT_EQ(j["detection"]["by_input"]["oracle"]["runs"], 2);
  EXPECT_DOUBLE_EQ(j["detection"]["by_input"]["oracle"]["auc"].get<double>(), 1.0);
  EXPECT_TRUE(j["detection"]["by_input"]["perceived"]["auc"].is_null());
  EXPECT_DOUBLE_EQ(j["detection"]["by_input"]["perceived"]["false_positive_rate"].get<double>(),
                   0.5);
}

TEST(TableOutput, CsvHasOneRowPerSceneAndStrategyAndQuotesCommas) {
  const std::string csv = TableCsv(TwoScenes());
  EXPECT_EQ(csv.rfind("input,gt,scene,seed,dir,strategy,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2);
  EXPECT_NE(csv.find("\"pile,2\""), std::string::npos) << csv;
  // Every line has as many fields as the header (commas inside quotes do not count).
  std::size_t header_fields = 0;
  std::size_t start = 0;
  for (int line = 0; start < csv.size(); ++line) {
    const std::size_t end = csv.find('\n', start);
    std::size_t fields = 1;
    bool quoted = false;
    for (std::size_t i = start; i < end; ++i) {
      if (csv[i] == '"') quoted = !quoted;
      if (csv[i] == ',' && !quoted) ++fields;
    }
    if (line == 0) header_fields = fields;
    EXPECT_EQ(fields, header_fields) << csv.substr(start, end - start);
    start = end + 1;
  }
}

TEST(TableOutput, JsonIsVersionedWithSortedKeys) {
  const std::string text = TableJson(TwoScenes());
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "supportbench.table");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["strategy_order"], nlohmann::json::array({"a0", "a10N"}));
  EXPECT_EQ(j["oracle"]["scenes"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["oracle"]["strategies"]["a10N"]["mean_precision"].get<double>(), 1.0);
  // Sorted keys: the text is what a sorted dump of the same document gives.
  EXPECT_EQ(text, j.dump(2) + "\n");
}

TEST(TableOutput, RobotRowsAreTheStrategiesThenTheBoundRows) {
  TableResult r = TwoScenes();
  EXPECT_EQ(RobotRows(r.inputs[0]).size(), 2u);
  r.inputs[0].robot_bounds = {{"ground truth", RobotScore{}}, {"always one hand", RobotScore{}}};
  const auto rows = RobotRows(r.inputs[0]);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].first, "a0");
  EXPECT_EQ(rows[3].first, "always one hand");
  EXPECT_NE(TableMarkdown(r).find("_Robot scoring: off._\n"), std::string::npos);
  MarkdownOptions captioned;
  captioned.robot_off_caption = "Robot scoring: off (here).";
  EXPECT_NE(TableMarkdown(r, captioned).find("_Robot scoring: off (here)._\n"), std::string::npos);
}

// The one robot column list: unique keys, a header exactly where people see the column, each
// outcome once (its key its name in snake case), and cells as rates or counts.
TEST(TableOutput, RobotColumnsNameEachColumnOnce) {
  const unsigned people = kRobotMarkdownOutcomes | kRobotMarkdownSafety | kRobotHtml;
  std::set<std::string> keys;
  std::vector<int> outcome_columns(kRobotOutcomeCount, 0);
  for (const RobotColumn& c : RobotColumns()) {
    EXPECT_TRUE(keys.insert(c.key).second) << c.key;
    EXPECT_EQ(std::string(c.header).empty(), !(c.shown & people)) << c.key;
    if (c.outcome) {
      ++outcome_columns[static_cast<int>(*c.outcome)];
      std::string name = RobotOutcomeName(*c.outcome);
      std::replace(name.begin(), name.end(), ' ', '_');
      EXPECT_EQ(c.key, name);
    }
  }
  EXPECT_EQ(outcome_columns, std::vector<int>(kRobotOutcomeCount, 1));

  RobotScore score;
  score.tasks = 4;
  score.outcomes[static_cast<int>(RobotOutcome::kClean)] = 3;
  score.objects_fallen = 5;
  std::map<std::string, std::string> cells;
  for (const RobotColumn& c : RobotColumns()) cells[c.key] = RobotCell(c, score);
  EXPECT_EQ(cells["clean"], "3/4 (75 %)");
  EXPECT_EQ(cells["objects_fallen"], "5");
  EXPECT_EQ(cells["hazards_caught"], "0/0");
}

}  // namespace
}  // namespace supportbench
