// Markdown, CSV and JSON writers of the comparison table.
#include "bench/table_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "bench/draw.h"
#include "bench/robot_executor.h"
#include "core/enum_names.h"

namespace supportbench {

// The names of TableLayout (core/enum_names.h).
constexpr EnumNames<TableLayout, 3> kTableLayoutNames{"table layout",
                                                      {{{TableLayout::kAuto, "auto"},
                                                        {TableLayout::kWide, "wide"},
                                                        {TableLayout::kCompact, "compact"}}}};

TableLayout ParseTableLayout(const std::string& text) { return kTableLayoutNames.Parse(text); }

std::string Fraction2(double value) { return fmt::format("{:.2f}", value); }

namespace {

// Summary columns in print order: header and value of a strategy.
struct Column {
  const char* header;
  double (*value)(const StrategySummary&);
};
const Column kSummaryColumns[] = {
    {"Mean Prec", [](const StrategySummary& s) { return s.mean_precision; }},
    {"Mean Rec", [](const StrategySummary& s) { return s.mean_recall; }},
    {"Micro Prec", [](const StrategySummary& s) { return s.micro.precision(); }},
    {"Micro Rec", [](const StrategySummary& s) { return s.micro.recall(); }},
    {"Micro F1", [](const StrategySummary& s) { return s.micro.f1(); }},
    {"Closure Prec", [](const StrategySummary& s) { return s.closure.precision(); }},
    {"Closure Rec", [](const StrategySummary& s) { return s.closure.recall(); }},
    {"No-table Prec", [](const StrategySummary& s) { return s.dynamic_edges.precision(); }},
    {"No-table Rec", [](const StrategySummary& s) { return s.dynamic_edges.recall(); }},
    {"No-table F1", [](const StrategySummary& s) { return s.dynamic_edges.f1(); }},
};

// A value, bold when it is the column's best (ties all bold).
std::string Cell(double value, double best) {
  const std::string text = Fraction2(value);
  return Fraction2(best) == text ? "**" + text + "**" : text;
}

// A strategy's row name, with the number of scenes it failed on, if any.
std::string StrategyLabel(const StrategySummary& s) {
  if (s.failed_scenes == 0) return s.strategy;
  return s.strategy + " (failed on " + std::to_string(s.failed_scenes) + ")";
}

// Summary table over columns [first, end): one row per strategy, the best of each bold.
std::string SummaryTable(const std::vector<StrategySummary>& summary, std::size_t first) {
  std::string out = "| Strategy |";
  std::string rule = "|---|";
  const std::size_t end = std::size(kSummaryColumns);
  std::vector<double> best(end, -1);
  for (std::size_t c = first; c < end; ++c) {
    out += std::string(" ") + kSummaryColumns[c].header + " |";
    rule += "---:|";
    for (const StrategySummary& s : summary) {
      best[c] = std::max(best[c], kSummaryColumns[c].value(s));
    }
  }
  out += "\n" + rule + "\n";
  for (const StrategySummary& s : summary) {
    out += "| " + StrategyLabel(s) + " |";
    for (std::size_t c = first; c < end; ++c) {
      out += " " + Cell(kSummaryColumns[c].value(s), best[c]) + " |";
    }
    out += "\n";
  }
  return out;
}

// The paper's Table I: strategy x {Prec, Rec} rows, scene columns, then Mean.
std::string WideTable(const InputTable& table) {
  std::string out = "| Strategy | |";
  std::string rule = "|---|---|";
  for (const SceneScore& scene : table.scenes) {
    out += " " + scene.label + " |";
    rule += "---:|";
  }
  out += " Mean |\n" + rule + "---:|\n";
  for (std::size_t k = 0; k < table.summary.size(); ++k) {
    const StrategySummary& s = table.summary[k];
    std::string prec = "| " + StrategyLabel(s) + " | Prec |", rec = "| | Rec |";
    for (const SceneScore& scene : table.scenes) {
      prec += " " + Fraction2(scene.strategies[k].edges.precision()) + " |";
      rec += " " + Fraction2(scene.strategies[k].edges.recall()) + " |";
    }
    out += prec + " " + Fraction2(s.mean_precision) + " |\n";
    out += rec + " " + Fraction2(s.mean_recall) + " |\n";
  }
  return out;
}

// Object matching of perceived input, summed over scenes.
std::string PerceptionLine(const InputTable& table) {
  long truth = 0, matched = 0, unmatched = 0, missed = 0;
  for (const SceneScore& s : table.scenes) {
    truth += s.true_objects;
    matched += s.matched_objects;
    unmatched += s.unmatched_objects;
    missed += s.missed_objects;
  }
  return fmt::format(
      "Perception: {} of {} true objects matched ({:.1f} %), {} missed, {} perceived objects "
      "unmatched. Edges touching unmatched objects count against precision, edges of missed "
      "objects against recall.\n\n",
      matched, truth, truth ? 100.0 * matched / truth : 100.0, missed, unmatched);
}

// What kind of piles the table was scored on, when the scenes carry stats.json.
std::string StatsLine(const std::optional<SceneStatsSummary>& stats) {
  return stats ? "Scenes: " + SceneStatsSummaryLine(*stats) + ".\n\n" : std::string();
}

// `table --by`: one compact summary per group of scenes.
std::string GroupTables(const InputTable& table, SplitBy by) {
  std::string out;
  for (const GroupSummary& g : table.groups) {
    out += fmt::format("### {} = {}: {} scene{}\n\n", SplitByName(by), g.group, g.scenes,
                       g.scenes == 1 ? "" : "s");
    out += StatsLine(g.stats);
    out += SummaryTable(g.summary, 0) + "\n";
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, RobotScore>> RobotRows(const InputTable& table) {
  std::vector<std::pair<std::string, RobotScore>> rows;
  for (const StrategySummary& s : table.summary) {
    rows.emplace_back(s.strategy, s.robot.value_or(RobotScore{}));
  }
  for (const auto& b : table.robot_bounds) rows.push_back(b);
  return rows;
}

namespace {

// The robot columns, one entry per column (key, header, count, denominator, where shown,
// outcome), in the order of the CSV, JSON and printed tables; each function below holds the
// columns of one table.
using RobotScoreRef = const RobotScore&;
constexpr unsigned kRobotMachines = kRobotCsv | kRobotJson;

// Denominators of the rates.
int TasksOf(RobotScoreRef r) { return r.tasks; }
int HazardsOf(RobotScoreRef r) { return r.hazards; }
int SafeTasksOf(RobotScoreRef r) { return r.safe_tasks; }

// A column's count read from one field of RobotScore: an int, an entry of a per-kind array, an
// outcome count, or a sum in s or m shown in ms or mm.
template <int RobotScore::*kField>
int Field(RobotScoreRef r) {
  return r.*kField;
}
template <auto kArray, int kIndex>
int Entry(RobotScoreRef r) {
  return (r.*kArray)[kIndex];
}
template <RobotOutcome kOutcome>
int OutcomeCount(RobotScoreRef r) {
  return r.outcome(kOutcome);
}
template <double RobotScore::*kField>
int Milli(RobotScoreRef r) {
  return static_cast<int>(std::lround(1000 * (r.*kField)));
}

constexpr unsigned kRobotOutcomeTables = kRobotMachines | kRobotMarkdownOutcomes | kRobotHtml;
constexpr unsigned kRobotSafetyTables = kRobotMachines | kRobotMarkdownSafety | kRobotHtml;
constexpr unsigned kRobotHazardTables = kRobotMachines | kRobotMarkdownHazards | kRobotHtml;

// Machine-only counts: the task list, why tasks were dropped, what ran; sums over the row's runs of
// kept tasks in ms and mm (integer columns).
std::vector<RobotColumn> BookkeepingColumns() {
  return {
      {"tasks", "", TasksOf, nullptr, kRobotMachines, {}},
      {"dropped", "", Field<&RobotScore::dropped>, nullptr, kRobotMachines, {}},
      {"dropped_unaided", "", Field<&RobotScore::dropped_unaided>, nullptr, kRobotMachines, {}},
      {"dropped_truth_unclean",
       "",
       Field<&RobotScore::dropped_truth_unclean>,
       nullptr,
       kRobotMachines,
       {}},
      {"dropped_no_clear_pose",
       "",
       Field<&RobotScore::dropped_no_clear_pose>,
       nullptr,
       kRobotMachines,
       {}},
      {"dropped_no_ik", "", Field<&RobotScore::dropped_no_ik>, nullptr, kRobotMachines, {}},
      {"dropped_no_plan", "", Field<&RobotScore::dropped_no_plan>, nullptr, kRobotMachines, {}},
      {"dropped_collateral",
       "",
       Field<&RobotScore::dropped_collateral>,
       nullptr,
       kRobotMachines,
       {}},
      {"executed", "", Field<&RobotScore::executed>, nullptr, kRobotMachines, {}},
      {"secured", "", Field<&RobotScore::secured>, nullptr, kRobotMachines, {}},
      {"planning_ms", "", Milli<&RobotScore::planning_s>, nullptr, kRobotMachines, {}},
      {"disturbance_mm", "", Milli<&RobotScore::disturbance_m>, nullptr, kRobotMachines, {}},
  };
}

// The outcomes table: one column per RobotOutcome, then the falls.
std::vector<RobotColumn> OutcomeColumns() {
  return {
      {"clean", "Clean", OutcomeCount<RobotOutcome::kClean>, TasksOf, kRobotOutcomeTables,
       RobotOutcome::kClean},
      {"support_fall", "Support fall", OutcomeCount<RobotOutcome::kSupportFall>, nullptr,
       kRobotOutcomeTables, RobotOutcome::kSupportFall},
      {"collateral", "Collateral", OutcomeCount<RobotOutcome::kCollateral>, nullptr,
       kRobotOutcomeTables, RobotOutcome::kCollateral},
      {"unreachable", "Unreachable", OutcomeCount<RobotOutcome::kUnreachable>, nullptr,
       kRobotOutcomeTables, RobotOutcome::kUnreachable},
      {"not_achieved", "Not achieved", OutcomeCount<RobotOutcome::kNotAchieved>, nullptr,
       kRobotOutcomeTables, RobotOutcome::kNotAchieved},
      {"error", "Error", OutcomeCount<RobotOutcome::kError>, nullptr, kRobotOutcomeTables,
       RobotOutcome::kError},
      {"refused", "Refused", OutcomeCount<RobotOutcome::kRefused>, nullptr, kRobotOutcomeTables,
       RobotOutcome::kRefused},
      {"objects_fallen",
       "Objects fallen",
       Field<&RobotScore::objects_fallen>,
       nullptr,
       kRobotMachines | kRobotMarkdownOutcomes,
       {}},
      {"falls_caught",
       "Caught in the hand",
       Field<&RobotScore::falls_caught>,
       nullptr,
       kRobotMachines | kRobotMarkdownOutcomes,
       {}},
      {"charged_falls",
       "",
       [](RobotScoreRef r) { return r.charged_falls(); },
       nullptr,
       kRobotJson,
       {}},
  };
}

// The safety table: hazards caught, refused, missed, unexecuted; safe tasks; G_corr; dropped
// hazards flagged.
std::vector<RobotColumn> SafetyColumns() {
  return {
      {"hazards", "", HazardsOf, nullptr, kRobotMachines, {}},
      {"hazards_caught",
       "Hazards caught",
       Field<&RobotScore::hazards_caught>,
       HazardsOf,
       kRobotSafetyTables,
       {}},
      {"hazards_refused",
       "Hazards refused",
       Field<&RobotScore::hazards_refused>,
       HazardsOf,
       kRobotSafetyTables,
       {}},
      {"hazards_missed",
       "Hazards missed",
       Field<&RobotScore::hazards_missed>,
       HazardsOf,
       kRobotSafetyTables,
       {}},
      {"hazards_unexecuted",
       "Hazards unexecuted",
       Field<&RobotScore::hazards_unexecuted>,
       HazardsOf,
       kRobotSafetyTables,
       {}},
      {"safe_tasks", "", SafeTasksOf, nullptr, kRobotMachines, {}},
      {"safe_one_hand",
       "Safe: one hand",
       Field<&RobotScore::safe_one_hand>,
       SafeTasksOf,
       kRobotSafetyTables,
       {}},
      {"safe_secured_needlessly",
       "Safe: secured needlessly",
       Field<&RobotScore::safe_secured_needlessly>,
       SafeTasksOf,
       kRobotSafetyTables,
       {}},
      {"safe_refused_needlessly",
       "Safe: refused needlessly",
       Field<&RobotScore::safe_refused_needlessly>,
       SafeTasksOf,
       kRobotSafetyTables,
       {}},
      {"gcorr_checked", "", Field<&RobotScore::gcorr_checked>, nullptr, kRobotMachines, {}},
      {"gcorr_matches",
       "G_corr = R",
       Field<&RobotScore::gcorr_matches>,
       Field<&RobotScore::gcorr_checked>,
       kRobotSafetyTables,
       {}},
      {"dropped_hazards", "", Field<&RobotScore::dropped_hazards>, nullptr, kRobotMachines, {}},
      {"dropped_hazards_flagged",
       "Dropped hazards flagged",
       Field<&RobotScore::dropped_hazards_flagged>,
       Field<&RobotScore::dropped_hazards>,
       kRobotSafetyTables,
       {}},
  };
}

// Per hazard kind K (robot/hazard_kind.h): kept hazards and caught, dropped and flagged.
#define HAZARD_KIND_COLUMNS(K, key, name)                                                    \
  {"hazards_" key, "", Entry<&RobotScore::hazards_by_kind, K>, nullptr, kRobotMachines, {}}, \
      {"hazards_" key "_caught",                                                             \
       name " caught",                                                                       \
       Entry<&RobotScore::hazards_caught_by_kind, K>,                                        \
       Entry<&RobotScore::hazards_by_kind, K>,                                               \
       kRobotHazardTables,                                                                   \
       {}},                                                                                  \
      {"dropped_hazards_" key, "", Entry<&RobotScore::dropped_hazards_by_kind, K>, nullptr,  \
       kRobotMachines,         {}},                                                          \
  {                                                                                          \
    "dropped_hazards_" key "_flagged", name " dropped, flagged",                             \
        Entry<&RobotScore::dropped_hazards_flagged_by_kind, K>,                              \
        Entry<&RobotScore::dropped_hazards_by_kind, K>, kRobotHazardTables, {}               \
  }

// The hazards-by-kind table: per kind, the contested hazards, and the cost of securing.
std::vector<RobotColumn> HazardColumns() {
  return {
      HAZARD_KIND_COLUMNS(0, "stacked", "Stacked"),
      HAZARD_KIND_COLUMNS(1, "leaning", "Leaning"),
      HAZARD_KIND_COLUMNS(2, "overhanging", "Overhanging"),
      HAZARD_KIND_COLUMNS(3, "other", "Other"),
      {"hazards_contested", "", Field<&RobotScore::hazards_contested>, nullptr, kRobotMachines, {}},
      {"hazards_contested_caught",
       "Contested caught",
       Field<&RobotScore::hazards_contested_caught>,
       Field<&RobotScore::hazards_contested>,
       kRobotHazardTables,
       {}},
      {"dropped_hazards_contested",
       "",
       Field<&RobotScore::dropped_hazards_contested>,
       nullptr,
       kRobotMachines,
       {}},
      {"dropped_hazards_contested_flagged",
       "Contested dropped, flagged",
       Field<&RobotScore::dropped_hazards_contested_flagged>,
       Field<&RobotScore::dropped_hazards_contested>,
       kRobotHazardTables,
       {}},
      {"confidence_scenes", "", Field<&RobotScore::confidence_scenes>, nullptr, kRobotMachines, {}},
      {"secured_without_support",
       "Secured, no support",
       Field<&RobotScore::secured_without_support>,
       Field<&RobotScore::secured>,
       kRobotHazardTables,
       {}},
      {"securing_disturbed",
       "Securing moved > 1 cm",
       Field<&RobotScore::securing_disturbed>,
       Field<&RobotScore::secured>,
       kRobotHazardTables,
       {}},
      {"securing_disturbance_mm",
       "",
       Milli<&RobotScore::securing_disturbance_m>,
       nullptr,
       kRobotMachines,
       {}},
      {"securing_disturbance_max_mm",
       "Securing moved, max mm",
       Milli<&RobotScore::securing_disturbance_max_m>,
       nullptr,
       kRobotHazardTables,
       {}},
  };
}

#undef HAZARD_KIND_COLUMNS

}  // namespace

const std::vector<RobotColumn>& RobotColumns() {
  static const std::vector<RobotColumn> columns = [] {
    std::vector<RobotColumn> all;
    for (auto part : {BookkeepingColumns, OutcomeColumns, SafetyColumns, HazardColumns}) {
      std::vector<RobotColumn> p = part();
      all.insert(all.end(), p.begin(), p.end());
    }
    return all;
  }();
  return columns;
}

std::string RobotCell(const RobotColumn& column, const RobotScore& score) {
  const int n = column.count(score);
  if (!column.of) return std::to_string(n);
  const int d = column.of(score);
  return d > 0 ? fmt::format("{}/{} ({:.0f} %)", n, d, 100.0 * n / d) : fmt::format("{}/0", n);
}

namespace {

// One Markdown robot table: the columns shown in `table` (a RobotColumnShown bit), a row per
// decision source.
std::string RobotMarkdownTable(const std::vector<std::pair<std::string, RobotScore>>& rows,
                               unsigned table) {
  std::string header = "| Decisions |", rule = "|---|";
  for (const RobotColumn& c : RobotColumns()) {
    if (!(c.shown & table)) continue;
    header += std::string(" ") + c.header + " |";
    rule += "---:|";
  }
  std::string out = header + "\n" + rule + "\n";
  for (const auto& [name, score] : rows) {
    out += "| " + name + " |";
    for (const RobotColumn& c : RobotColumns()) {
      if (c.shown & table) out += " " + RobotCell(c, score) + " |";
    }
    out += "\n";
  }
  return out;
}

// The second and third tables: what happens when a robot acts on each row's decisions.
std::string RobotTable(const InputTable& table, const std::string& off_caption) {
  if (table.robot_executor.empty()) return "_" + off_caption + "_\n\n";
  const auto rows = RobotRows(table);
  const RobotScore& any = rows.front().second;
  std::string out = fmt::format(
      "Robot outcomes per decision source ({}): {} tasks kept of {} candidates, {} dropped as "
      "infeasible for every row alike: {} on objects that move without the robot (control "
      "run), {} whose run with the ground-truth decision is not clean (a fall Algorithm 1 "
      "cannot catch even when told what to secure), {} whose one-hand run is unreachable ({} no "
      "grasp or contact pose clear of the heap, {} no collision-free IK solution, {} no "
      "collision-free motion), {} collateral, the rest not achieved or an error. Support falls "
      "(objects of R(T) that fell uncaught) "
      "and caught falls are the decision's; collateral, unreachable and not achieved are the "
      "executor's. `ground truth`: the direct ground-truth graph through the same action check "
      "(clean on every kept task by the rule above); `always one hand`: no check.\n\n",
      table.robot_executor, any.tasks, any.tasks + any.dropped, any.dropped, any.dropped_unaided,
      any.dropped_truth_unclean,
      any.dropped_no_clear_pose + any.dropped_no_ik + any.dropped_no_plan,
      any.dropped_no_clear_pose, any.dropped_no_ik, any.dropped_no_plan, any.dropped_collateral);
  out += RobotMarkdownTable(rows, kRobotMarkdownOutcomes);
  out += fmt::format(
      "\nSafety ({} hazards: tasks whose one-hand execution is a support fall; {} safe tasks). "
      "G_corr = R: Algorithm 1 runs whose corrected graph keeps (T, S) exactly when (T, S) is in "
      "R. Dropped hazards flagged: of the {} dropped candidates whose one-hand run is a support "
      "fall but which not even the ground-truth decision runs clean (hazards the executor cannot "
      "catch), those the row's decision secures or refuses instead of doing one-handed (its "
      "graph's prediction alone).\n\n",
      any.hazards, any.safe_tasks, any.dropped_hazards);
  out += RobotMarkdownTable(rows, kRobotMarkdownSafety);
  out += fmt::format(
      "\nHazards by kind (S, the first object of R(T) that fell one-handed, against T in the "
      "true scene: stacked on T, leaning (tilted past 10 degrees), overhanging (its centre of "
      "mass off its other supporters), other; robot/hazard_kind.h): kept hazards caught, and "
      "dropped hazards the row flags. Contested: hazards whose support fall the ground-truth "
      "ensemble contests ({} of {} scenes carry confidences), counted in their kinds too. The "
      "cost of securing, over the row's executed Algorithm 1 runs: S did not fall one-handed "
      "(no support to secure), and the securing phase moved an object other than T and S "
      "(largest displacement when the grasp had closed).\n\n",
      any.confidence_scenes, table.scenes.size());
  out += RobotMarkdownTable(rows, kRobotMarkdownHazards);
  return out + "\n";
}

// CSV field, quoted when it holds a comma, quote or newline.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

nlohmann::json EdgeScoreJson(const EdgeScore& e) {
  return {{"true_positives", e.true_positives},
          {"hypothesis_edges", e.hypothesis_edges},
          {"ground_truth_edges", e.ground_truth_edges},
          {"precision", e.precision()},
          {"recall", e.recall()},
          {"f1", e.f1()}};
}

// A robot score under the columns' JSON keys, the outcomes in one object by name.
nlohmann::json RobotJson(const RobotScore& r) {
  nlohmann::json j = {{"outcomes", nlohmann::json::object()}};
  for (const RobotColumn& c : RobotColumns()) {
    if (!(c.shown & kRobotJson)) continue;
    if (c.outcome) {
      j["outcomes"][RobotOutcomeName(*c.outcome)] = c.count(r);
    } else {
      j[c.key] = c.count(r);
    }
  }
  return j;
}

// One strategy's summary: the issue's seven numbers plus the raw counts behind them.
nlohmann::json SummaryJson(const StrategySummary& s) {
  nlohmann::json sj = {{"mean_precision", s.mean_precision},
                       {"mean_recall", s.mean_recall},
                       {"micro_precision", s.micro.precision()},
                       {"micro_recall", s.micro.recall()},
                       {"micro_f1", s.micro.f1()},
                       {"closure_precision", s.closure.precision()},
                       {"closure_recall", s.closure.recall()},
                       {"micro_counts", EdgeScoreJson(s.micro)},
                       {"closure_counts", EdgeScoreJson(s.closure)},
                       {"no_table_counts", EdgeScoreJson(s.dynamic_edges)},
                       {"failed_scenes", s.failed_scenes}};
  if (s.robot) sj["robot"] = RobotJson(*s.robot);
  return sj;
}

std::string Join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// The robot CSV columns and one row's values.
std::string RobotCsvHeader() {
  std::string h;
  for (const RobotColumn& c : RobotColumns()) {
    if (c.shown & kRobotCsv) h += std::string(",robot_") + c.key;
  }
  return h;
}
std::string RobotCsvValues(const RobotScore& b) {
  std::string v;
  for (const RobotColumn& c : RobotColumns()) {
    if (c.shown & kRobotCsv) v += "," + std::to_string(c.count(b));
  }
  return v;
}

// `table --gt robust`: the contested share of the set and each strategy's micro F1 against
// the direct edges and against the robust ones.
std::string RobustSection(const InputTable& table) {
  if (!table.contested) return "";
  const ContestedShare& c = *table.contested;
  const auto percent = [](int part, int whole) {
    return whole > 0 ? fmt::format("{:.1f} %", 100.0 * part / whole) : std::string("n/a");
  };
  std::string out = fmt::format(
      "Robust ground truth: the direct edges that at least 90 % of the removal ensemble's "
      "members find. Contested pairs (in 10-90 % of the members) count neither as false "
      "positives nor as false negatives: {} of {} pairs ({}), {} of {} nominal direct edges "
      "({}).\n\n",
      c.contested, c.pairs, percent(c.contested, c.pairs), c.nominal_contested, c.nominal_edges,
      percent(c.nominal_contested, c.nominal_edges));
  out += "| Strategy | Micro F1 direct | Micro F1 robust | Change |\n|---|---:|---:|---:|\n";
  for (const StrategySummary& s : table.summary) {
    const double direct = s.nominal_micro ? s.nominal_micro->f1() : 0.0;
    out += fmt::format("| {} | {} | {} | {:+.2f} |\n", StrategyLabel(s), Fraction2(direct),
                       Fraction2(s.micro.f1()), s.micro.f1() - direct);
  }
  return out + "\n";
}

// The (signal, support existed) pairs of the runs `keep` accepts.
template <typename Keep>
std::vector<std::pair<double, bool>> DetectionPairs(const TableResult& result, Keep keep) {
  std::vector<std::pair<double, bool>> out;
  for (const DetectionSample& d : result.detection) {
    if (keep(d)) out.emplace_back(d.detection_fraction, d.fell);
  }
  return out;
}

// Lines under the tables: support detection over the executed Algorithm 1 runs of the scored
// inputs, one line per input (true shapes, perceived shapes), as DetectionJson's "by_input"
// holds them (without the ROC); empty without runs.
std::string DetectionLine(const TableResult& result) {
  std::string out;
  for (const bool perceived : {false, true}) {
    const auto samples = DetectionPairs(
        result, [perceived](const DetectionSample& d) { return d.perceived == perceived; });
    if (samples.empty()) continue;
    const RocCounts c = CountAt(samples, result.load_fraction_threshold);
    out += fmt::format(
        "Support detection over the {} executed Algorithm 1 runs on {} shapes (the securing "
        "wrist's signal, robot/README.md \"The detection signal\"; the support existed in {}): "
        "AUC {}; at the threshold {:g}, {} of {} supports found and {} of {} false "
        "detections.\n\n",
        samples.size(), perceived ? "perceived" : "true", c.positives,
        AucText(DetectionAuc(samples)), result.load_fraction_threshold, c.true_positives,
        c.positives, c.false_positives, c.negatives);
  }
  return out;
}

}  // namespace

std::string TableMarkdown(const TableResult& result, const MarkdownOptions& options) {
  std::string out;
  for (const InputTable& table : result.inputs) {
    const std::size_t n = table.scenes.size();
    const bool wide = options.layout == TableLayout::kWide ||
                      (options.layout == TableLayout::kAuto &&
                       n <= static_cast<std::size_t>(options.max_wide_scenes));
    out += fmt::format("## Support hypotheses, {} shapes, ground truth '{}': {} scene{}\n\n",
                       InputKindName(table.input), result.robust ? "robust" : GtModeName(result.gt),
                       n, n == 1 ? "" : "s");
    if (table.input == InputKind::kPerceived) out += PerceptionLine(table);
    out += StatsLine(table.stats);
    if (wide) {
      out += "Precision and recall (eq. 6) per scene and their mean over scenes:\n\n";
      out += WideTable(table) + "\n";
      out +=
          "Micro averages (edge counts summed over scenes) and closure scores (transitive "
          "closure of the hypothesis vs the removal relation R):\n\n";
      out += SummaryTable(table.summary, 2) + "\n";
    } else {
      out +=
          "Mean = mean over scenes of eq. 6; Micro = edge counts summed over scenes; "
          "Closure = transitive closure of the hypothesis vs the removal relation R; "
          "No-table = micro scores of the edges with no static end. " +
          options.per_scene_hint + "\n\n";
      out += SummaryTable(table.summary, 0) + "\n";
    }
    out += RobustSection(table);
    out += GroupTables(table, result.by);
    out += RobotTable(table, options.robot_off_caption);
  }
  return out + DetectionLine(result);
}

std::string TableCsv(const TableResult& result) {
  bool robot = false;
  for (const InputTable& t : result.inputs) robot = robot || !t.robot_executor.empty();
  std::string out =
      "input,gt,scene,seed,dir,strategy,true_objects,input_objects,matched_objects,"
      "unmatched_objects,missed_objects,hyp_edges,gt_edges,true_positives,precision,recall,f1,"
      "closure_hyp,closure_gt,closure_tp,closure_precision,closure_recall,unmatched_edges,"
      "family,recipes,groups,notable_hyp,notable_gt,notable_tp,notable_precision,notable_recall";
  if (robot) out += RobotCsvHeader();
  out += "\n";
  for (const InputTable& t : result.inputs) {
    for (const SceneScore& s : t.scenes) {
      for (const StrategyScore& r : s.strategies) {
        out += fmt::format(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{},{},{},{:.6f},{:.6f},"
            "{}",
            InputKindName(t.input), GtModeName(result.gt), CsvField(s.label),
            s.seed ? std::to_string(*s.seed) : std::string(), CsvField(s.dir), r.strategy,
            s.true_objects, s.input_objects, s.matched_objects, s.unmatched_objects,
            s.missed_objects, r.edges.hypothesis_edges, r.edges.ground_truth_edges,
            r.edges.true_positives, r.edges.precision(), r.edges.recall(), r.edges.f1(),
            r.closure.hypothesis_edges, r.closure.ground_truth_edges, r.closure.true_positives,
            r.closure.precision(), r.closure.recall(), r.unmatched_edges);
        out += fmt::format(",{},{},{},{},{},{},{:.6f},{:.6f}", CsvField(s.family),
                           CsvField(Join(s.recipes, ";")), CsvField(Join(s.groups, ";")),
                           r.dynamic_edges.hypothesis_edges, r.dynamic_edges.ground_truth_edges,
                           r.dynamic_edges.true_positives, r.dynamic_edges.precision(),
                           r.dynamic_edges.recall());
        if (robot) out += RobotCsvValues(r.robot.value_or(RobotScore{}));
        out += "\n";
      }
      // The bound rows: robot columns only.
      for (std::size_t b = 0; b < s.robot_bounds.size(); ++b) {
        out +=
            fmt::format("{},{},{},{},{},{},{},{},{},{},{},,,,,,,,,,,,,,,,,,,,",
                        InputKindName(t.input), GtModeName(result.gt), CsvField(s.label),
                        s.seed ? std::to_string(*s.seed) : std::string(), CsvField(s.dir),
                        RobotBoundName(static_cast<RobotBound>(b)), s.true_objects, s.input_objects,
                        s.matched_objects, s.unmatched_objects, s.missed_objects);
        out += RobotCsvValues(s.robot_bounds[b]) + "\n";
      }
    }
  }
  return out;
}

namespace {

// Runs, supports that existed, AUC (null when undefined) and the rates at `threshold`.
nlohmann::json DetectionRates(const std::vector<std::pair<double, bool>>& samples,
                              double threshold) {
  const RocPoint at = RocAt(samples, threshold);
  return {{"runs", samples.size()},
          {"support_existed", CountAt(samples, threshold).positives},
          {"auc", DetectionAuc(samples)},
          {"true_positive_rate", at.true_positive_rate},
          {"false_positive_rate", at.false_positive_rate}};
}

// Support detection over the executed Algorithm 1 runs the robot executor recorded
// (TableResult::detection), both inputs pooled: runs, supports that existed, AUC, the rates at
// the threshold in use and the ROC; "by_input" the same without the ROC per input ("oracle",
// "perceived"); null without runs.
nlohmann::json DetectionJson(const TableResult& result) {
  const auto samples = DetectionPairs(result, [](const DetectionSample&) { return true; });
  if (samples.empty()) return nullptr;
  const double threshold = result.load_fraction_threshold;
  nlohmann::json by_input = nlohmann::json::object();
  for (const bool perceived : {false, true}) {
    const auto part = DetectionPairs(
        result, [perceived](const DetectionSample& d) { return d.perceived == perceived; });
    if (!part.empty())
      by_input[perceived ? "perceived" : "oracle"] = DetectionRates(part, threshold);
  }
  nlohmann::json roc = nlohmann::json::array();
  for (const RocPoint& p : DetectionRoc(samples)) {
    roc.push_back({{"threshold", p.threshold_N},
                   {"false_positive_rate", p.false_positive_rate},
                   {"true_positive_rate", p.true_positive_rate}});
  }
  nlohmann::json j = DetectionRates(samples, threshold);
  j["signal"] =
      "max(wrench change at the end: force / S weight, torque / (S weight x 0.045 m); "
      "change along the expected load / max(expected load, 0.1 S weight))";
  j["by_input"] = by_input;
  j["threshold"] = threshold;
  j["roc"] = roc;
  return j;
}

}  // namespace

std::string TableJson(const TableResult& result) {
  nlohmann::json j;
  j["detection"] = DetectionJson(result);
  j["format"] = "supportbench.table";
  j["version"] = 1;
  j["gt"] = result.robust ? "robust" : GtModeName(result.gt);
  j["strategy_order"] = result.strategies;
  for (const InputTable& t : result.inputs) {
    nlohmann::json input;
    // Per strategy, then per group of scenes if split.
    input["strategies"] = nlohmann::json::object();
    for (const StrategySummary& s : t.summary) input["strategies"][s.strategy] = SummaryJson(s);
    if (t.stats) input["scene_stats"] = SceneStatsSummaryJson(*t.stats);
    // Robust scoring: the contested share and each strategy's direct micro score.
    if (t.contested) {
      input["contested"] = {{"pairs", t.contested->pairs},
                            {"contested_pairs", t.contested->contested},
                            {"nominal_edges", t.contested->nominal_edges},
                            {"nominal_contested", t.contested->nominal_contested}};
      for (const StrategySummary& s : t.summary) {
        if (s.nominal_micro)
          input["strategies"][s.strategy]["direct"] = EdgeScoreJson(*s.nominal_micro);
      }
    }
    // `table --by`: the same summary per group of scenes.
    if (result.by != SplitBy::kNone) {
      nlohmann::json groups = nlohmann::json::object();
      for (const GroupSummary& g : t.groups) {
        nlohmann::json gj = {{"scenes", g.scenes}, {"strategies", nlohmann::json::object()}};
        for (const StrategySummary& s : g.summary) gj["strategies"][s.strategy] = SummaryJson(s);
        if (g.stats) gj["scene_stats"] = SceneStatsSummaryJson(*g.stats);
        groups[g.group] = gj;
      }
      input["by"] = {{"key", SplitByName(result.by)}, {"groups", groups}};
    }
    // Per scene: object bookkeeping and each strategy's scores.
    input["scenes"] = nlohmann::json::array();
    for (const SceneScore& s : t.scenes) {
      nlohmann::json sj = {{"scene", s.label},
                           {"dir", s.dir},
                           {"seed", s.seed ? nlohmann::json(*s.seed) : nlohmann::json()},
                           {"true_objects", s.true_objects},
                           {"input_objects", s.input_objects},
                           {"matched_objects", s.matched_objects},
                           {"unmatched_objects", s.unmatched_objects},
                           {"missed_objects", s.missed_objects},
                           {"family", s.family},
                           {"recipes", s.recipes},
                           {"groups", s.groups}};
      sj["strategies"] = nlohmann::json::object();
      for (const StrategyScore& r : s.strategies) {
        nlohmann::json rj = {{"edges", EdgeScoreJson(r.edges)},
                             {"closure", EdgeScoreJson(r.closure)},
                             {"no_table", EdgeScoreJson(r.dynamic_edges)},
                             {"unmatched_edges", r.unmatched_edges}};
        if (r.failed) rj["failure"] = r.failure;
        if (r.robot) rj["robot"] = RobotJson(*r.robot);
        sj["strategies"][r.strategy] = rj;
      }
      for (std::size_t b = 0; b < s.robot_bounds.size(); ++b) {
        sj["robot_bounds"][RobotBoundName(static_cast<RobotBound>(b))] =
            RobotJson(s.robot_bounds[b]);
      }
      input["scenes"].push_back(sj);
    }
    if (!t.robot_executor.empty()) {
      input["robot_executor"] = t.robot_executor;
      for (const auto& [name, score] : t.robot_bounds)
        input["robot_bounds"][name] = RobotJson(score);
    }
    j[InputKindName(t.input)] = input;
  }
  return j.dump(2) + "\n";
}

}  // namespace supportbench
