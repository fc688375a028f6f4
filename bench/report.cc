// The set report: HTML tables, P-R scatter plots, worst scenes with pictures.
#include "bench/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

#include "bench/draw.h"
#include "bench/robot_executor.h"
#include "bench/table_output.h"
#include "bench/views.h"
#include "core/escape.h"
#include "core/metrics.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace fs = std::filesystem;

namespace {

// The summary table of one input kind as HTML.
std::string SummaryHtml(const InputTable& t) {
  std::string h =
      "<table><tr><th>Strategy</th><th>Mean Prec</th><th>Mean Rec</th><th>Micro "
      "Prec</th><th>Micro Rec</th><th>Micro F1</th><th>Closure Prec</th><th>Closure "
      "Rec</th></tr>\n";
  for (const StrategySummary& s : t.summary) {
    h += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}"
        "</td><td>{}</td></tr>\n",
        XmlEscape(s.strategy), Fraction2(s.mean_precision), Fraction2(s.mean_recall),
        Fraction2(s.micro.precision()), Fraction2(s.micro.recall()), Fraction2(s.micro.f1()),
        Fraction2(s.closure.precision()), Fraction2(s.closure.recall()));
  }
  return h + "</table>\n";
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
  return h + "</table>\n";
}

// Names of the edges in `a` but not in `b`, as "x→y, ...".
std::string EdgeList(const std::set<NamedEdge>& a, const std::set<NamedEdge>& b) {
  std::string out;
  for (const NamedEdge& e : a) {
    if (b.count(e)) continue;
    if (!out.empty()) out += ", ";
    out += XmlEscape(e.first) + "&rarr;" + XmlEscape(e.second);
  }
  return out.empty() ? "none" : out;
}

// The robot rows as HTML: outcomes and safety figures per decision source, one column per
// robot column shown in HTML.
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
  h += "<table><tr><th>Decisions</th>";
  for (const RobotColumn& c : RobotColumns()) {
    if (c.shown & kRobotHtml) h += "<th>" + XmlEscape(c.header) + "</th>";
  }
  h += "</tr>\n";
  for (const auto& [name, score] : rows) {
    h += "<tr><td>" + XmlEscape(name) + "</td>";
    for (const RobotColumn& c : RobotColumns()) {
      if (c.shown & kRobotHtml) h += "<td>" + RobotCell(c, score) + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

// The detection ROC over every Algorithm 1 run recorded in the scenes' robot_runs.json.
std::string RocHtml(const std::vector<SceneData>& scenes, double threshold) {
  std::vector<std::pair<double, bool>> samples;
  for (const SceneData& s : scenes) {
    for (const DetectionSample& d : ReadDetectionSamples(s.dir)) {
      samples.emplace_back(d.peak_load_fraction, d.fell);
    }
  }
  if (samples.empty()) return "";
  return "<h2>Support detection</h2>\n<p>Every executed Algorithm 1 run of the set whose "
         "one-hand run was executed too: the support existed (S fell in the one-hand run) "
         "against the securing wrist's peak load change as a fraction of S's weight; AUC " +
         fmt::format("{:.3f}", DetectionAuc(samples)) +
         "; the red dot is the threshold in use.</p>\n<div class=\"row\">" +
         DetectionRocSvg(samples, threshold, 260,
                         fmt::format("threshold {:.2f} x weight", threshold)) +
         "</div>\n";
}

std::string SvgOrPre(const std::string& dot) {
  if (const auto svg = DotToSvg(dot)) return InlineSvg(*svg);
  return "<pre>" + XmlEscape(dot) + "</pre>";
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
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">\n<title>supportbench report</title>\n"
      "<style>body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse;"
      "margin-bottom:1em}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
      ".row{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}"
      ".card{margin:0;border:1px solid #ccc;padding:6px;max-width:420px}"
      ".card img{max-width:400px}.card svg{max-width:400px;height:auto}"
      "figcaption{font-weight:bold}</style></head><body>\n";
  html += fmt::format(
      "<h1>Support hypotheses on {} scenes</h1>\n<p>Ground truth: <b>{}</b>. "
      "supportbench {} ({}). Precision and recall per eq. 6 of the paper; Mean = "
      "mean over scenes, Micro = counts summed over scenes, Closure = transitive "
      "closure of the hypothesis vs the removal relation R.</p>\n",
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

// The w-th worst scene of the focus strategy: its picture (ids drawn on a render, written to
// the page's files folder, else the scene folder's first colour view), the false and missed edges,
// the hypothesis and the ground truth.
std::string WorstSceneHtml(std::size_t w, const SceneScore& score, const SceneData& data,
                           InputKind input, std::size_t focus, const std::string& focus_name,
                           const TableResult& result, const TableOptions& table_options,
                           const std::string& report_dir, const std::string& files_dir) {
  const Scene& seen = input == InputKind::kOracle ? data.truth : *data.perceived;
  ExtractorOptions ex_options = table_options.extractor;
  ex_options.strategy = Strategy::Parse(focus_name);
  const Extraction ex = ExtractSupport(seen, ex_options);
  const std::set<NamedEdge> hyp = NamedEdges(ex.graph), gt = NamedEdges(data.gt);

  std::string picture = "<p>(no picture)</p>";
  if (const auto ids = RenderIdsImage(seen)) {
    const std::string name = fmt::format("worst_{}.png", w);
    WriteFileAtomic(report_dir + "/" + files_dir + "/" + name, EncodeRgbPng(*ids));
    picture = "<img src=\"" + XmlEscape(files_dir + "/" + name) + "\" alt=\"scene\">";
  } else if (fs::exists(data.dir + "/rgb/000000.png")) {
    picture = "<img src=\"" +
              XmlEscape(fs::relative(data.dir + "/rgb/000000.png", report_dir).string()) +
              "\" alt=\"scene\">";
  }
  std::string scores;
  for (const StrategyScore& r : score.strategies) {
    scores += fmt::format("{}: {}/{} ", XmlEscape(r.strategy), Fraction2(r.edges.precision()),
                          Fraction2(r.edges.recall()));
  }
  std::string html = fmt::format(
      "<h3>{}{}</h3>\n<p>{} &mdash; {}: F1 {}; false edges: {}; missed edges: {}.<br>"
      "<small>Prec/Rec of all strategies: {}</small></p>\n<div class=\"row\">\n",
      XmlEscape(score.label), score.seed ? fmt::format(" (seed {})", *score.seed) : "",
      XmlEscape(data.dir), XmlEscape(focus_name), Fraction2(score.strategies[focus].edges.f1()),
      EdgeList(hyp, gt), EdgeList(gt, hyp), scores);
  html += "<figure class=\"card\"><figcaption>Objects</figcaption>" + picture + "</figure>\n";
  html += "<figure class=\"card\"><figcaption>" + XmlEscape(focus_name) + "</figcaption>" +
          SvgOrPre(ex.graph.ToDot(focus_name)) + "</figure>\n";
  html += "<figure class=\"card\"><figcaption>Ground truth (" + std::string(GtModeName(result.gt)) +
          ")</figcaption>" +
          SvgOrPre(data.gt.ToDot(std::string("ground truth ") + GtModeName(result.gt))) +
          "</figure>\n</div>\n";
  return html;
}

// The worst scenes of the focus strategy (oracle input first), lowest F1 first.
std::string WorstScenesHtml(const std::vector<SceneData>& scenes, const TableResult& result,
                            const TableOptions& table_options, const ReportOptions& options,
                            std::size_t focus, const std::string& report_dir) {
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
    html += WorstSceneHtml(w, t.scenes[order[w]], scenes[order[w]], t.input, focus, focus_name,
                           result, table_options, report_dir, ReportFilesFolder(options.page_name));
  }
  return html;
}

}  // namespace

std::string ReportFilesFolder(const std::string& page_name) {
  return fs::path(page_name).stem().string() + "_files";
}

std::string WriteSetReport(const std::string& report_dir, const std::vector<SceneData>& scenes,
                           const TableResult& result, const TableOptions& table_options,
                           const ReportOptions& options, const RunInfo& info) {
  const std::size_t focus = FocusStrategy(result, options);
  std::string html = HeadHtml(scenes.size(), result, info);
  for (const InputTable& t : result.inputs) html += InputHtml(t, result);
  html += RocHtml(scenes, result.load_fraction_threshold);
  html += WorstScenesHtml(scenes, result, table_options, options, focus, report_dir);
  if (!HaveDot()) html += "<p>(graphviz `dot` not found: graphs shown as DOT text)</p>\n";
  html += "</body></html>\n";
  const std::string path = report_dir + "/" + options.page_name;
  WriteFileAtomic(path, html);
  return path;
}

}  // namespace supportbench
