// Scoring support hypotheses against ground truth over scene sets: the paper's Table I
// (§V-A, eq. 6) per scene and strategy, micro averages, and closure scores against the
// removal relation R ("what falls if X is removed").
//
// Scene folders are read by bench/scoring_io.h. Edges are compared on the true scene's indices:
// a perceived scene's objects reach them through SceneData::perceived_match (read from the ids
// perception gives: the true id when matched, `unmatched_K` otherwise), so edges touching
// unmatched objects never match (they count against precision) and edges of missed true objects
// are never found (they count against recall).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bench/progress.h"
#include "bench/robot_scoring.h"
#include "bench/scoring_io.h"
#include "core/extractor.h"
#include "core/metrics.h"
#include "scenes/folder_layout.h"
#include "sim/groundtruth.h"
#include "sim/scene_stats.h"

namespace supportbench {

// How tables are split into groups of scenes (`table --by`): none, by scene family, or by
// recipe (a groups scene counts under each recipe it holds; heaps under "heap").
enum class SplitBy { kNone, kFamily, kRecipe };
const char* SplitByName(SplitBy by);
// Parses "none", "family", "recipe"; throws std::invalid_argument naming the value.
SplitBy ParseSplitBy(const std::string& text);
// The groups a scene belongs to under `by` (one "all" group for kNone).
std::vector<std::string> SceneGroups(const SceneData& scene, SplitBy by);

// One strategy on one scene.
struct StrategyScore {
  std::string strategy;
  EdgeScore edges;  // hypothesis vs ground truth (eq. 6); robust: contested pairs left out
  std::optional<EdgeScore> nominal_edges;  // robust only: the same against the direct edges
  EdgeScore closure;                       // closure of the hypothesis vs R
  // Edges with no static end (neither the table nor any other static object): table edges
  // are almost always right and inflate every strategy's figures.
  EdgeScore dynamic_edges;
  int unmatched_edges = 0;  // hypothesis edges touching an unmatched perceived object
  // The strategy failed on this scene (e.g. an LP solver failure): scored with no edges and
  // precision 0 in the means; `failure` says why.
  bool failed = false;
  std::string failure;
  std::optional<RobotScore> robot;  // only when TableOptions::robot holds an executor
  SupportGraph hypothesis;          // the extracted graph (no edges when failed): for pictures
};

// All strategies on one scene for one input kind.
struct SceneScore {
  std::string label;
  std::string dir;
  std::optional<std::uint64_t> seed;
  std::string family;                // from stats.json, "" when absent
  std::vector<std::string> recipes;  // from stats.json
  std::vector<std::string> groups;   // SceneGroups under TableOptions::by
  int true_objects = 0;              // dynamic objects of scene.json
  int input_objects = 0;             // dynamic objects the extractor saw
  int matched_objects = 0;    // perceived objects carrying a true id (= true_objects for oracle)
  int unmatched_objects = 0;  // perceived objects without a true id
  int missed_objects = 0;     // true dynamic objects absent from the input
  std::vector<StrategyScore> strategies;  // in the order of TableOptions::strategies
  std::vector<RobotScore> robot_bounds;   // RobotBound order, if an executor ran
};

// Summary of one strategy over all scenes.
struct StrategySummary {
  std::string strategy;
  double mean_precision = 0;  // mean over scenes of eq. 6
  double mean_recall = 0;
  EdgeScore micro;                         // edge counts summed over scenes
  std::optional<EdgeScore> nominal_micro;  // robust only: micro against the direct edges
  EdgeScore closure;                       // closure counts summed over scenes
  EdgeScore dynamic_edges;                 // edges without a static end, summed over scenes
  std::optional<RobotScore> robot;         // summed over scenes, if an executor ran
  int failed_scenes = 0;                   // scenes where the strategy failed
};

// The summary of one group of scenes (`table --by`).
struct GroupSummary {
  std::string group;
  int scenes = 0;
  std::vector<StrategySummary> summary;    // strategy order
  std::optional<SceneStatsSummary> stats;  // when every scene of the group has stats.json
};

// Robust scoring: the confidences summed over the scenes.
struct ContestedShare {
  int pairs = 0;
  int contested = 0;
  int nominal_edges = 0;
  int nominal_contested = 0;
};

struct InputTable {
  InputKind input = InputKind::kOracle;
  std::optional<ContestedShare> contested;  // robust only
  std::vector<SceneScore> scenes;
  std::vector<StrategySummary> summary;  // strategy order
  std::string robot_executor;            // RobotExecutor::Name(), empty if none ran
  // The robot table's bound rows (RobotBound order), summed over scenes, if an executor ran.
  std::vector<std::pair<std::string, RobotScore>> robot_bounds;
  std::optional<SceneStatsSummary> stats;  // when every scene has stats.json
  std::vector<GroupSummary> groups;        // by group name; empty for SplitBy::kNone
};

struct TableOptions {
  std::vector<Strategy> strategies = DefaultTableStrategies();
  std::vector<InputKind> inputs = {InputKind::kOracle};
  GtMode gt = GtMode::kDirect;
  // Score against the robust edges of the direct ground truth (SceneData::robust, which every
  // scene must have), each strategy's direct score beside.
  bool robust = false;
  ExtractorOptions extractor;  // strategy is overwritten per run
  int threads = 0;             // 0 = all cores; results never depend on it
  SplitBy by = SplitBy::kNone;
  // The robot executor (bench/robot_executor.h) for the robot table; null: no robot table.
  std::shared_ptr<RobotExecutor> robot;
  // Where ScoreScenes reports the scenes scored (robot executions included), one count over
  // every input kind (a scene counts once per input): a Progress (bench/progress.h) made for
  // (label, total); empty: none.
  ProgressFactory progress;
  // The support-detection threshold the executor runs with (a fraction of S's weight,
  // ManipulationOptions::load_fraction_threshold; the same default), at which the detection
  // figures (rates, the ROC's marked point) are read.
  double load_fraction_threshold = 0.2;
};

struct TableResult {
  GtMode gt = GtMode::kDirect;
  bool robust = false;  // scored against the robust direct edges
  SplitBy by = SplitBy::kNone;
  std::vector<std::string> strategies;
  std::vector<InputTable> inputs;
  double load_fraction_threshold = 0.2;  // TableOptions'
  // The robot executor's detection samples (RobotExecutor::DetectionSamples) of every scene
  // folder, folders in path order; empty when no executor ran.
  std::vector<DetectionSample> detection;
};

// Scores one scene for one input kind (contacts computed once, reused by every strategy).
SceneScore ScoreScene(const SceneData& scene, InputKind input, const TableOptions& options);

// Scores every scene (in parallel over scenes; output independent of the thread count).
TableResult ScoreScenes(const std::vector<SceneData>& scenes, const TableOptions& options);

// Means and sums over scenes, strategy by strategy.
std::vector<StrategySummary> Summarize(const std::vector<SceneScore>& scenes,
                                       const std::vector<std::string>& strategies);

}  // namespace supportbench
