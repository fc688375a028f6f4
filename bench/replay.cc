// Replay of one pile: regenerate, write every artefact, and the Table II row as HTML.
#include "bench/replay.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "bench/draw.h"
#include "bench/scene_figures.h"
#include "bench/scoring.h"
#include "bench/table_output.h"
#include "bench/views.h"
#include "core/escape.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace fs = std::filesystem;

namespace {

// A figure card of the report: caption over an inlined SVG or an image link.
std::string Card(const std::string& caption, const std::string& body) {
  return "<figure class=\"card\"><figcaption>" + caption + "</figcaption>" + body + "</figure>\n";
}

// Writes DOT (and SVG when dot exists) of a graph: base.dot, base.svg.
void WriteGraphFiles(const SupportGraph& graph, const std::string& title, const std::string& base) {
  const std::string dot = graph.ToDot(title);
  WriteFileAtomic(base + ".dot", dot);
  if (const auto svg = DotToSvg(dot)) WriteFileAtomic(base + ".svg", *svg);
}

std::string Score(const EdgeScore& s) {
  return fmt::format("P {} &middot; R {}", Fraction2(s.precision()), Fraction2(s.recall()));
}

// The two pictures every section shows: the cloud from view 0 and the ids on the colour
// render (HTML, or a note where there is none).
struct ReplayPictures {
  std::string cloud_html = "<p>(no point cloud)</p>";
  std::string objects_html = "<p>(no colour render)</p>";
};

ReplayPictures WritePictures(const std::string& out, const Scene& scene) {
  ReplayPictures p;
  if (const auto cloud = PointCloudImage(out, scene)) {
    WriteFileAtomic(out + "/pointcloud.png", EncodeRgbPng(*cloud));
    p.cloud_html = "<img src=\"pointcloud.png\" alt=\"point cloud\">";
  }
  if (const auto ids = RenderIdsImage(scene)) {
    WriteFileAtomic(out + "/ids.png", EncodeRgbPng(*ids));
    p.objects_html = "<img src=\"ids.png\" alt=\"objects with ids\">";
  }
  return p;
}

// The scene's scores against the direct and the reduced ground truth.
struct ReplayScores {
  std::vector<SceneData> data;  // the scene, direct ground truth
  TableResult direct;
  TableResult reduced;
};

ReplayScores ScoreReplay(const ReplayOptions& options, const std::string& out, bool perceived) {
  ReplayScores s;
  TableOptions table_options;
  table_options.strategies = options.strategies;
  table_options.extractor = options.extractor;
  table_options.inputs = {InputKind::kOracle};
  if (perceived) table_options.inputs.push_back(InputKind::kPerceived);
  s.data = {LoadScene(out, GtMode::kDirect, perceived)};
  s.direct = ScoreScenes(s.data, table_options);
  table_options.gt = GtMode::kReduced;
  s.reduced = ScoreScenes({LoadScene(out, GtMode::kReduced, perceived)}, table_options);
  return s;
}

// One input kind's section (Table II row): the point cloud and the extracted objects, then
// the figures of bench/scene_figures.h on view 0 (`view`; none: no figures): each strategy's
// hypothesis over the image and as a graph, judged against the direct ground truth, with its
// scores, and the ground truth on the same layout. Writes the graph files (DOT coloured as
// Fig. 2: black certain, blue unknown, red uncertain; SVG by dot).
std::string InputSection(const ReplayOptions& options, const GeneratedPile& pile,
                         const ReplayScores& scores, std::size_t in, const ReplayPictures& pictures,
                         const std::optional<SceneView>& view, const std::string& out) {
  const InputKind kind = scores.direct.inputs[in].input;
  const Scene& seen = kind == InputKind::kOracle ? scores.data[0].truth : *scores.data[0].perceived;
  const std::string prefix = kind == InputKind::kOracle ? "" : "perceived_";
  std::string cards;
  cards += Card("Point cloud view", pictures.cloud_html);
  std::string extracted = pictures.objects_html;
  if (kind == InputKind::kPerceived) {
    extracted = "<p>(perceived shapes)</p>";
    if (const auto ids = RenderIdsImage(seen)) {
      WriteFileAtomic(out + "/perceived_ids.png", EncodeRgbPng(*ids));
      extracted = "<img src=\"perceived_ids.png\" alt=\"perceived objects\">";
    }
  }
  cards += Card(kind == InputKind::kOracle ? "Extracted objects (true shapes)"
                                           : "Extracted objects (perceived)",
                extracted);
  ExtractorOptions ex_options = options.extractor;
  const std::vector<Contact> contacts =
      ComputeContacts(seen, ContactOptions{ex_options.contact_margin_m});
  std::optional<SeaAnalysis> sea;  // shared by the sea strategies
  SceneFigureInputs figures;
  const SceneCorrespondence itself = IdentityCorrespondence(scores.data[0].truth);
  figures.seen = &seen;
  figures.truth = &scores.data[0].truth;
  figures.match = kind == InputKind::kOracle ? &itself : &PerceivedMatch(scores.data[0]);
  figures.truth_graph = pile.gt.direct;
  figures.truth_caption = "Ground truth (direct) graph";
  figures.other_truths = {{"Ground truth (reduced) graph, as the paper shows it", pile.gt.reduced}};
  figures.open_hypotheses = options.strategies.size();
  figures.show_images = kind == InputKind::kOracle;  // the same view for both inputs
  for (std::size_t k = 0; k < options.strategies.size(); ++k) {
    ex_options.strategy = options.strategies[k];
    const Extraction ex = ExtractSupport(seen, ex_options, contacts, &sea);
    const std::string name = ex_options.strategy.Name();
    GraphDocument doc;
    doc.graph = ex.graph;
    doc.strategy = name;
    const std::string base = out + "/graphs/" + prefix + name;
    WriteFileAtomic(base + ".json", GraphToJson(doc));
    WriteGraphFiles(ex.graph, name, base);
    const StrategyScore& s = scores.direct.inputs[in].scenes[0].strategies[k];
    const StrategyScore& r = scores.reduced.inputs[in].scenes[0].strategies[k];
    figures.hypotheses.push_back(
        {XmlEscape(name),
         fmt::format("direct: {} &middot; reduced: {}", Score(s.edges), Score(r.edges)), ex.graph});
  }
  for (GtMode mode : {GtMode::kReduced, GtMode::kDirect}) {
    const SupportGraph& g = mode == GtMode::kReduced ? pile.gt.reduced : pile.gt.direct;
    const std::string mode_name = GtModeName(mode);
    WriteGraphFiles(g, "ground truth (" + mode_name + ")",
                    out + "/graphs/groundtruth_" + mode_name);
  }
  std::string html = fmt::format("<h2>{} shapes</h2>\n<div class=\"row\">\n{}</div>\n",
                                 kind == InputKind::kOracle ? "True" : "Perceived", cards);
  if (view) html += SceneFiguresHtml(*view, figures, {out, "", "view0_"});
  return html;
}

// report.html: the Table II row(s) `rows`, then the scores table and the file list.
std::string ReportHtml(const ReplayOptions& options, const Scene& scene, const GeneratedPile& pile,
                       const std::string& rows, const TableResult& scores) {
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">\n<title>" +
                     XmlEscape(scene.name) + " replay</title>\n<style>" + FigurePageCss() +
                     "</style></head><body>\n";
  html += fmt::format("<h1>Pile {} (seed {})</h1>\n<p>{} objects", XmlEscape(scene.name),
                      options.seed, scene.objects.size());
  if (!pile.recipes.empty()) {
    html += "; recipes:";
    for (Recipe r : pile.recipes) html += std::string(" ") + RecipeName(r);
  }
  html +=
      ". Paper Table II layout: point cloud view, extracted objects, then each strategy's "
      "hypothesis over the image and as a graph, on one layout with the ground truth.</p>\n";
  html += rows;
  html +=
      "<h2>Precision and recall (eq. 6) against the direct ground truth</h2>\n<table><tr>"
      "<th>input</th><th>strategy</th><th>Prec</th><th>Rec</th><th>Closure Prec</th>"
      "<th>Closure Rec</th></tr>\n";
  for (const InputTable& t : scores.inputs) {
    for (const StrategyScore& s : t.scenes[0].strategies) {
      html += fmt::format(
          "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
          "</tr>\n",
          InputKindName(t.input), XmlEscape(s.strategy), Fraction2(s.edges.precision()),
          Fraction2(s.edges.recall()), Fraction2(s.closure.precision()),
          Fraction2(s.closure.recall()));
    }
  }
  html +=
      "</table>\n<p>Files: scene.json, groundtruth*.json, graphs/ (JSON, DOT, SVG), "
      "scores.csv, manifest.json. Robot runs of this pile: <code>supportbench table DIR</code> "
      "(robot tables, cached in robot_runs.json) and <code>supportbench report DIR</code> (with "
      "the detection ROC).</p>\n</body></html>\n";
  return html;
}

// The manifest, last, with the list of files (sorted into result->files).
void WriteReplayManifest(const ReplayOptions& options, const RunInfo& info,
                         const GeneratedPile& pile, ReplayResult* result) {
  const std::string& out = options.out_dir;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.is_regular_file() && e.path().filename() != kManifestFile)
      result->files.push_back(fs::relative(e.path(), out).string());
  }
  std::sort(result->files.begin(), result->files.end());
  nlohmann::json manifest = BaseManifest(info);
  manifest["seed"] = options.seed;
  manifest["equivalent_generate"] = fmt::format(
      "supportbench generate --count 1 --seed {} --objects {}:{} --out DIR "
      "(scene 0 == this pile)",
      options.seed, options.pile.min_objects, options.pile.max_objects);
  manifest["parameters"] = nlohmann::json::parse(PileOptionsJson(options.pile));
  manifest["recipes"] = nlohmann::json::array();
  for (Recipe r : pile.recipes) manifest["recipes"].push_back(RecipeName(r));
  manifest["attempts"] = pile.attempts;
  manifest["files"] = result->files;
  manifest["warnings"] = result->warnings;
  WriteFileAtomic(out + "/" + kManifestFile, manifest.dump(2) + "\n");
}

}  // namespace

ReplayResult RunReplay(const ReplayOptions& options, const RunInfo& info) {
  ReplayResult result;
  const std::string& out = options.out_dir;
  options.pile.Validate();
  fs::create_directories(out + "/graphs");
  if (!HaveDot())
    result.warnings.push_back("graphviz `dot` not found on PATH: DOT files only, no SVG");

  // Progress: one step at a time (kReplaySteps).
  const std::unique_ptr<Progress> progress =
      options.progress ? options.progress("replay steps", kReplaySteps) : nullptr;
  auto step = [&] {
    if (progress) progress->Tick();
  };

  // The pile exactly as generate makes scene 0 of a set with this seed.
  const GeneratedPile pile = GeneratePile(options.seed, options.pile);
  step();
  // Rendered views as generate renders them, then perception from them.
  std::error_code ec;
  fs::remove(out + "/" + kPerceivedSceneFile, ec);  // never score a stale perception
  fs::remove(out + "/" + kPerceptionReportFile, ec);
  WriteGeneratedScene(pile, options.pile, out, /*render=*/true, options.ensemble_members,
                      options.ensemble_engines);
  step();
  const Scene scene = ReadSceneFile(out + "/" + kSceneFile);
  try {
    PerceiveWithDefaults(out);
  } catch (const std::exception& e) {
    result.warnings.push_back(std::string("perception failed: ") + e.what());
  }
  const bool perceived = fs::exists(out + "/" + kPerceivedSceneFile);
  step();

  // Pictures, scores, then a section with graphs for each input kind.
  const ReplayPictures pictures = WritePictures(out, scene);
  const ReplayScores scores = ScoreReplay(options, out, perceived);
  WriteFileAtomic(out + "/scores.csv", TableCsv(scores.direct));
  step();
  const std::optional<SceneView> view = SceneViewOf(out, scene);
  std::string rows;
  for (std::size_t in = 0; in < scores.direct.inputs.size(); ++in) {
    rows += InputSection(options, pile, scores, in, pictures, view, out);
  }
  step();
  WriteGraphFiles(pile.gt.closure, "removal relation R", out + "/graphs/groundtruth_closure");
  WriteFileAtomic(out + "/report.html", ReportHtml(options, scene, pile, rows, scores.direct));
  WriteReplayManifest(options, info, pile, &result);
  step();
  return result;
}

}  // namespace supportbench
