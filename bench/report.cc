// The set report: HTML tables, P-R scatter plots, worst scenes with pictures.
#include "bench/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "bench/draw.h"
#include "bench/robot_executor.h"
#include "bench/scene_figures.h"
#include "bench/table_output.h"
#include "bench/views.h"
#include "core/escape.h"
#include "core/metrics.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace fs = std::filesystem;

namespace {

// A table in its own box, which scrolls sideways if the table is still too wide for the page.
std::string TableBox(const std::string& table) {
  return "<div class=\"tablebox\">" + table + "</div>\n";
}

// The summary table of one input kind as HTML: the columns `table` prints, no-table ones
// included.
std::string SummaryHtml(const InputTable& t) {
  std::string h =
      "<table class=\"summary\"><tr><th>Strategy</th><th>Mean Prec</th><th>Mean Rec</th>"
      "<th>Micro Prec</th><th>Micro Rec</th><th>Micro F1</th><th>Closure Prec</th>"
      "<th>Closure Rec</th><th>No-table Prec</th><th>No-table Rec</th><th>No-table F1</th>"
      "</tr>\n";
  for (const StrategySummary& s : t.summary) {
    const std::string name = s.failed_scenes
                                 ? fmt::format("{} (failed on {})", s.strategy, s.failed_scenes)
                                 : s.strategy;
    h += fmt::format("<tr><td>{}</td>", XmlEscape(name));
    for (double v : {s.mean_precision, s.mean_recall, s.micro.precision(), s.micro.recall(),
                     s.micro.f1(), s.closure.precision(), s.closure.recall(),
                     s.dynamic_edges.precision(), s.dynamic_edges.recall(), s.dynamic_edges.f1()}) {
      h += "<td>" + Fraction2(v) + "</td>";
    }
    h += "</tr>\n";
  }
  return TableBox(h + "</table>");
}

// Per-scene precision/recall, the paper's Table I transposed (a row per scene).
std::string PerSceneHtml(const InputTable& t, const std::vector<std::string>& strategies) {
  std::string h = "<table><tr><th>Scene</th><th>objects</th>";
  for (const std::string& s : strategies) h += "<th>" + XmlEscape(s) + "<br>Prec / Rec</th>";
  h += "</tr>\n";
  for (const SceneScore& s : t.scenes) {
    h += fmt::format("<tr><td>{}</td><td>{}</td>", XmlEscape(s.label), s.true_objects);
    for (const StrategyScore& r : s.strategies) {
      h += fmt::format("<td>{} / {}</td>", Fraction2(r.edges.precision()),
                       Fraction2(r.edges.recall()));
    }
    h += "</tr>\n";
  }
  return TableBox(h + "</table>");
}

// Names of the judged edges with verdict `v`, in their order, as "x→y, ..." ("none": none).
std::string EdgeList(const std::vector<JudgedEdge>& judged, EdgeVerdict v) {
  std::string out;
  for (const JudgedEdge& e : judged) {
    if (e.verdict != v) continue;
    if (!out.empty()) out += ", ";
    out += XmlEscape(e.from) + "&rarr;" + XmlEscape(e.to);
  }
  return out.empty() ? "none" : out;
}

// One robot table: a row per decision source, the robot columns `columns` (RobotColumns()
// indices), each "n/d (p %)" cell on two lines.
std::string RobotTable(const std::vector<std::pair<std::string, RobotScore>>& rows,
                       const std::vector<std::size_t>& columns) {
  std::string table = "<table class=\"robot\"><tr><th>Decisions</th>";
  for (std::size_t c : columns) table += "<th>" + XmlEscape(RobotColumns()[c].header) + "</th>";
  table += "</tr>\n";
  for (const auto& [name, score] : rows) {
    table += "<tr><td>" + XmlEscape(name) + "</td>";
    for (std::size_t c : columns) {
      std::string cell = XmlEscape(RobotCell(RobotColumns()[c], score));
      if (const std::size_t at = cell.find(" ("); at != std::string::npos) {
        cell = cell.substr(0, at) + "<br>" + cell.substr(at + 1);
      }
      table += "<td>" + cell + "</td>";
    }
    table += "</tr>\n";
  }
  return TableBox(table + "</table>");
}

// The robot rows as HTML: outcomes, safety and hazards per decision source, every robot column
// shown in HTML once.
std::string RobotHtml(const InputTable& t) {
  if (t.robot_executor.empty()) return "";
  const auto rows = RobotRows(t);
  const RobotScore& any = rows.front().second;
  std::string h = fmt::format(
      "<h3>Robot scoring ({})</h3>\n<p>{} tasks kept, {} dropped as infeasible for every row "
      "alike ({} on objects that move without the robot, {} not clean even with the "
      "ground-truth decision, the rest not clean one-handed for the executor's reasons); {} "
      "hazards (one-hand execution is a support fall), {} safe tasks.</p>\n",
      XmlEscape(t.robot_executor), any.tasks, any.dropped, any.dropped_unaided,
      any.dropped_truth_unclean, any.hazards, any.safe_tasks);
  // The columns shown in HTML in the three groups of the Markdown tables (outcomes, safety,
  // hazards by kind; any other last), a table each, so that each fits a 1280 px window.
  const unsigned groups[] = {kRobotMarkdownOutcomes, kRobotMarkdownSafety, kRobotMarkdownHazards,
                             0u};
  const char* titles[] = {"Outcomes", "Safety", "Hazards by kind and the cost of securing",
                          "Other"};
  std::vector<bool> taken(RobotColumns().size(), false);
  for (std::size_t g = 0; g < std::size(groups); ++g) {
    std::vector<std::size_t> columns;
    for (std::size_t c = 0; c < RobotColumns().size(); ++c) {
      const unsigned shown = RobotColumns()[c].shown;
      if (taken[c] || !(shown & kRobotHtml) || (groups[g] && !(shown & groups[g]))) continue;
      taken[c] = true;
      columns.push_back(c);
    }
    if (!columns.empty()) {
      h += "<h4>" + std::string(titles[g]) + "</h4>\n" + RobotTable(rows, columns);
    }
  }
  return h;
}

// The detection ROC over every Algorithm 1 run the robot executor recorded
// (TableResult::detection).
std::string RocHtml(const std::vector<DetectionSample>& detection, double threshold) {
  std::vector<std::pair<double, bool>> samples;
  for (const DetectionSample& d : detection) samples.emplace_back(d.detection_fraction, d.fell);
  if (samples.empty()) return "";
  return "<h2>Support detection</h2>\n<p>Every executed Algorithm 1 run of the set whose "
         "one-hand run was executed too: the support existed (S fell in the one-hand run) "
         "against the detection signal: the larger of the securing wrist's wrench change that "
         "stays at the run's end (against the last second before the action; force over S's "
         "weight, torque over S's weight times the 4.5 cm grip radius) and its force change along "
         "the load the scene expects the hand to take up if T was the support (over that load, "
         "at least a tenth of S's weight); AUC " +
         AucText(DetectionAuc(samples), 3) +
         "; the red dot is the threshold in use.</p>\n<div class=\"row\">" +
         DetectionRocSvg(samples, threshold, 260, fmt::format("threshold {:.2f}", threshold)) +
         "</div>\n";
}

// The index of the strategy whose worst scenes are shown (a10N+UD unless chosen; the first
// if it was not scored).
std::size_t FocusStrategy(const TableResult& result, const ReportOptions& options) {
  std::size_t focus = 0;
  const std::string wanted = options.focus_strategy.empty() ? "a10N+UD" : options.focus_strategy;
  for (std::size_t k = 0; k < result.strategies.size(); ++k) {
    if (result.strategies[k] == wanted) focus = k;
  }
  return focus;
}

// The page head and the introduction.
std::string HeadHtml(std::size_t scene_count, const TableResult& result, const RunInfo& info) {
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width\">\n"
      "<title>supportbench report</title>\n<style>" +
      FigurePageCss() + "</style></head><body>\n";
  html += fmt::format(
      "<h1>Support hypotheses on {} scenes</h1>\n<p>Ground truth: <b>{}</b>. "
      "supportbench {} ({}). Precision and recall per eq. 6 of the paper; Mean = "
      "mean over scenes, Micro = counts summed over scenes, Closure = transitive "
      "closure of the hypothesis vs the removal relation R, No-table = micro scores of the "
      "edges with no static end.</p>\n",
      scene_count, GtModeName(result.gt), XmlEscape(info.project_version),
      XmlEscape(info.git_commit));
  return html;
}

// One input kind: its tables, a precision-over-recall plot per strategy, the per-scene
// values and the robot table.
std::string InputHtml(const InputTable& t, const TableResult& result) {
  std::string html = fmt::format("<h2>{} shapes</h2>\n", InputKindName(t.input));
  if (t.stats) html += "<p>Scenes: " + XmlEscape(SceneStatsSummaryLine(*t.stats)) + ".</p>\n";
  html += SummaryHtml(t);
  html +=
      "<h3>Precision over recall per scene (grey dots), mean (red cross), micro average "
      "(blue diamond)</h3>\n<div class=\"row\">\n";
  for (std::size_t k = 0; k < t.summary.size(); ++k) {
    std::vector<std::pair<double, double>> points;
    for (const SceneScore& s : t.scenes) {
      points.emplace_back(s.strategies[k].edges.recall(), s.strategies[k].edges.precision());
    }
    const StrategySummary& s = t.summary[k];
    html += PrScatterSvg(s.strategy, points, {s.mean_recall, s.mean_precision},
                         {s.micro.recall(), s.micro.precision()});
  }
  html += "</div>\n<details><summary>Per-scene values</summary>\n" +
          PerSceneHtml(t, result.strategies) + "</details>\n";
  html += RobotHtml(t);
  return html;
}

// The w-th worst scene of the focus strategy: the false and missed edges, every strategy's
// scores, and the figures (bench/scene_figures.h): the scene folder's view 0 (rendered when it
// has none) with depth and labels, the focus strategy's graph over the image and beside the
// ground truth on one layout, the other strategies below. Pictures go to the page's files
// folder as worst_<w>_*.png.
std::string WorstSceneHtml(std::size_t w, const SceneScore& score, const SceneData& data,
                           InputKind input, std::size_t focus, const TableResult& result,
                           const std::string& report_dir, const std::string& files_dir) {
  const Scene& seen = input == InputKind::kOracle ? data.truth : *data.perceived;
  const SceneCorrespondence itself = IdentityCorrespondence(data.truth);
  const SceneCorrespondence& match = input == InputKind::kOracle ? itself : PerceivedMatch(data);
  const StrategyScore& focused = score.strategies[focus];
  // The focus strategy's edges judged on the truth's indices (bench/scoring.h's comparison).
  const std::vector<JudgedEdge> judged = JudgeEdges(focused.hypothesis, data.gt, match);
  std::string scores;
  for (const StrategyScore& r : score.strategies) {
    scores += fmt::format("{}: {}/{} ", XmlEscape(r.strategy), Fraction2(r.edges.precision()),
                          Fraction2(r.edges.recall()));
  }
  std::string html = fmt::format(
      "<h3 id=\"worst-{}\">{}{}</h3>\n<p>{} &mdash; {}: F1 {}; false edges: {}; missed edges: "
      "{}.<br><small>Prec/Rec of all strategies: {}</small></p>\n",
      w, XmlEscape(score.label), score.seed ? fmt::format(" (seed {})", *score.seed) : "",
      XmlEscape(data.dir), XmlEscape(focused.strategy), Fraction2(focused.edges.f1()),
      EdgeList(judged, EdgeVerdict::kFalse), EdgeList(judged, EdgeVerdict::kMissed), scores);
  const std::optional<SceneView> view = SceneViewOf(data.dir, data.truth);
  if (!view) return html + "<p>(no camera view of this scene)</p>\n";

  // The focus strategy first (drawn openly), then the others in strategy order.
  SceneFigureInputs inputs;
  inputs.seen = &seen;
  inputs.truth = &data.truth;
  inputs.match = &match;
  inputs.truth_graph = data.gt;
  inputs.truth_caption = "Ground truth (" + std::string(GtModeName(result.gt)) + ") graph";
  std::vector<std::size_t> order{focus};
  for (std::size_t k = 0; k < score.strategies.size(); ++k) {
    if (k != focus) order.push_back(k);
  }
  for (std::size_t k : order) {
    const StrategyScore& r = score.strategies[k];
    inputs.hypotheses.push_back({XmlEscape(r.strategy) + (r.failed ? " (failed)" : ""),
                                 fmt::format("P {} &middot; R {}", Fraction2(r.edges.precision()),
                                             Fraction2(r.edges.recall())),
                                 r.hypothesis});
  }
  const std::string files = report_dir + "/" + files_dir;
  return html +
         SceneFiguresHtml(*view, inputs, {files, files_dir + "/", fmt::format("worst_{}_", w)});
}

// The worst scenes of the focus strategy (oracle input first), lowest F1 first.
std::string WorstScenesHtml(const std::vector<SceneData>& scenes, const TableResult& result,
                            const ReportOptions& options, std::size_t focus,
                            const std::string& report_dir) {
  const std::string focus_name = result.strategies.at(focus);
  const InputTable& t = result.inputs.front();
  std::vector<std::size_t> order(t.scenes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return t.scenes[a].strategies[focus].edges.f1() < t.scenes[b].strategies[focus].edges.f1();
  });
  const std::size_t shown = std::min<std::size_t>(order.size(), std::max(0, options.worst));
  std::string html = fmt::format("<h2>The {} worst scenes of {} ({} shapes, by F1)</h2>\n", shown,
                                 XmlEscape(focus_name), InputKindName(t.input));
  for (std::size_t w = 0; w < shown; ++w) {
    html += WorstSceneHtml(w, t.scenes[order[w]], scenes[order[w]], t.input, focus, result,
                           report_dir, ReportFilesFolder(options.page_name));
  }
  return html;
}

}  // namespace

std::string ReportFilesFolder(const std::string& page_name) {
  return fs::path(page_name).stem().string() + "_files";
}

std::string WriteSetReport(const std::string& report_dir, const std::vector<SceneData>& scenes,
                           const TableResult& result, const ReportOptions& options,
                           const RunInfo& info) {
  const std::size_t focus = FocusStrategy(result, options);
  std::string html = HeadHtml(scenes.size(), result, info);
  for (const InputTable& t : result.inputs) html += InputHtml(t, result);
  html += RocHtml(result.detection, result.load_fraction_threshold);
  html += WorstScenesHtml(scenes, result, options, focus, report_dir);
  if (!HaveDot()) {
    html += "<p>(graphviz <code>dot</code> not found: graphs laid out in layers without it)</p>\n";
  }
  html += "</body></html>\n";
  const std::string path = report_dir + "/" + options.page_name;
  WriteFileAtomic(path, html);
  return path;
}

}  // namespace supportbench
