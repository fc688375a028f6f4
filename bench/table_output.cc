// Markdown, CSV and JSON writers of the comparison table.
#include "bench/table_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace supportbench {

TableLayout ParseTableLayout(const std::string& text) {
  if (text == "auto") return TableLayout::kAuto;
  if (text == "wide") return TableLayout::kWide;
  if (text == "compact") return TableLayout::kCompact;
  throw std::invalid_argument("--layout '" + text + "': expected auto, wide or compact");
}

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
std::string SummaryTable(const InputTable& table, std::size_t first) {
  std::string out = "| Strategy |";
  std::string rule = "|---|";
  const std::size_t end = std::size(kSummaryColumns);
  std::vector<double> best(end, -1);
  for (std::size_t c = first; c < end; ++c) {
    out += std::string(" ") + kSummaryColumns[c].header + " |";
    rule += "---:|";
    for (const StrategySummary& s : table.summary) {
      best[c] = std::max(best[c], kSummaryColumns[c].value(s));
    }
  }
  out += "\n" + rule + "\n";
  for (const StrategySummary& s : table.summary) {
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

// The second table: what happens when a robot acts on each strategy's graph.
std::string RobotTable(const InputTable& table) {
  if (table.robot_executor.empty()) {
    return "_Robot scoring: not available in this build (no robot executor registered; see "
           "bench/robot_scoring.h)._\n\n";
  }
  std::string out = "Robot scoring per strategy (" + table.robot_executor + "):\n\n";
  out +=
      "| Strategy | Tasks | Done clean | Falls caused | Falls caught | Unneeded securing | "
      "Feasible refused | G_corr = GT |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const StrategySummary& s : table.summary) {
    const RobotScore r = s.robot.value_or(RobotScore{});
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {}/{} |\n", s.strategy, r.tasks,
                       r.done_clean, r.falls_caused, r.falls_caught, r.unneeded_securing,
                       r.feasible_refused, r.gcorr_matches, r.gcorr_checked);
  }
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

nlohmann::json RobotJson(const RobotScore& r) {
  return {{"tasks", r.tasks},
          {"done_clean", r.done_clean},
          {"falls_caused", r.falls_caused},
          {"falls_caught", r.falls_caught},
          {"unneeded_securing", r.unneeded_securing},
          {"feasible_refused", r.feasible_refused},
          {"gcorr_checked", r.gcorr_checked},
          {"gcorr_matches", r.gcorr_matches}};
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
                       InputKindName(table.input), GtModeName(result.gt), n, n == 1 ? "" : "s");
    if (table.input == InputKind::kPerceived) out += PerceptionLine(table);
    if (wide) {
      out += "Precision and recall (eq. 6) per scene and their mean over scenes:\n\n";
      out += WideTable(table) + "\n";
      out +=
          "Micro averages (edge counts summed over scenes) and closure scores (transitive "
          "closure of the hypothesis vs the removal relation R):\n\n";
      out += SummaryTable(table, 2) + "\n";
    } else {
      out +=
          "Mean = mean over scenes of eq. 6; Micro = edge counts summed over scenes; "
          "Closure = transitive closure of the hypothesis vs the removal relation R. "
          "Per-scene values: --csv FILE (or --layout wide).\n\n";
      out += SummaryTable(table, 0) + "\n";
    }
    out += RobotTable(table);
  }
  return out;
}

std::string TableCsv(const TableResult& result) {
  bool robot = false;
  for (const InputTable& t : result.inputs) robot = robot || !t.robot_executor.empty();
  std::string out =
      "input,gt,scene,seed,dir,strategy,true_objects,input_objects,matched_objects,"
      "unmatched_objects,missed_objects,hyp_edges,gt_edges,true_positives,precision,recall,f1,"
      "closure_hyp,closure_gt,closure_tp,closure_precision,closure_recall,unmatched_edges";
  if (robot) {
    out +=
        ",robot_tasks,robot_done_clean,robot_falls_caused,robot_falls_caught,"
        "robot_unneeded_securing,robot_feasible_refused,robot_gcorr_checked,"
        "robot_gcorr_matches";
  }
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
        if (robot) {
          const RobotScore b = r.robot.value_or(RobotScore{});
          out += fmt::format(",{},{},{},{},{},{},{},{}", b.tasks, b.done_clean, b.falls_caused,
                             b.falls_caught, b.unneeded_securing, b.feasible_refused,
                             b.gcorr_checked, b.gcorr_matches);
        }
        out += "\n";
      }
    }
  }
  return out;
}

std::string TableJson(const TableResult& result) {
  nlohmann::json j;
  j["format"] = "supportbench.table";
  j["version"] = 1;
  j["gt"] = GtModeName(result.gt);
  j["strategy_order"] = result.strategies;
  for (const InputTable& t : result.inputs) {
    nlohmann::json input;
    // Per strategy: the seven numbers plus the raw counts behind them.
    input["strategies"] = nlohmann::json::object();
    for (const StrategySummary& s : t.summary) {
      nlohmann::json sj = {{"mean_precision", s.mean_precision},
                           {"mean_recall", s.mean_recall},
                           {"micro_precision", s.micro.precision()},
                           {"micro_recall", s.micro.recall()},
                           {"micro_f1", s.micro.f1()},
                           {"closure_precision", s.closure.precision()},
                           {"closure_recall", s.closure.recall()},
                           {"micro_counts", EdgeScoreJson(s.micro)},
                           {"closure_counts", EdgeScoreJson(s.closure)},
                           {"failed_scenes", s.failed_scenes}};
      if (s.robot) sj["robot"] = RobotJson(*s.robot);
      input["strategies"][s.strategy] = sj;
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
                           {"missed_objects", s.missed_objects}};
      sj["strategies"] = nlohmann::json::object();
      for (const StrategyScore& r : s.strategies) {
        nlohmann::json rj = {{"edges", EdgeScoreJson(r.edges)},
                             {"closure", EdgeScoreJson(r.closure)},
                             {"unmatched_edges", r.unmatched_edges}};
        if (r.failed) rj["failure"] = r.failure;
        if (r.robot) rj["robot"] = RobotJson(*r.robot);
        sj["strategies"][r.strategy] = rj;
      }
      input["scenes"].push_back(sj);
    }
    if (!t.robot_executor.empty()) input["robot_executor"] = t.robot_executor;
    j[InputKindName(t.input)] = input;
  }
  return j.dump(2) + "\n";
}

}  // namespace supportbench
