// Pictures that show where a support hypothesis goes wrong on one scene, for report.html
// (`supportbench report`) and the replay page: the depth image colour-mapped and the label
// image beside the colour image, each strategy's graph drawn over the colour image (nodes at
// the objects' centroids projected with the view's K and X_WC, edges coloured true, false or
// missed against the ground truth), and the graphs themselves laid out once per scene so that
// the hypotheses and the ground truth put every node in the same place.
//
// No GL here (the supportbench::bench target): a scene folder's recorded view is read from
// its files; bench/views.h renders one for scenes that have none. SVG is generated as text;
// the layout comes from graphviz `dot -Tplain` when it is installed, else from a layered
// layout of its own.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/draw.h"
#include "core/geometry.h"
#include "core/graph.h"
#include "core/scene_correspondence.h"
#include "scenes/camera.h"
#include "scenes/image_io.h"

namespace supportbench {

// One camera view of a scene: what the figures are drawn on.
struct SceneView {
  CameraView camera;    // K and X_WC
  Image16 depth_mm;     // millimetres, 0 = no reading
  Image16 label;        // object index + 1, 0 = background
  std::string rgb_png;  // the colour image as PNG bytes
};

// View `view` of a scene folder as generate and render write it (scene_camera.json, depth/,
// label/, rgb/); nullopt when the folder has no scene_camera.json. Throws InputError naming
// the file for a damaged or inconsistent view.
std::optional<SceneView> ReadSceneView(const std::string& scene_dir, int view = 0);

// Depth colour-mapped (turbo; near red, far blue) between the 1st and 99th percentile of the
// readings, which go to *near_mm and *far_mm (0 and 0 without readings); no reading is black.
// With `range_pixels` (one flag per pixel, e.g. the pile's objects) the range comes from the
// readings of those pixels alone (from all, if they hold fewer than 100); the others clamp.
RgbImage DepthColorImage(const Image16& depth_mm, double* near_mm = nullptr,
                         double* far_mm = nullptr, const std::vector<bool>& range_pixels = {});

// The label image: every object its own colour, static objects light grey, background white,
// and the boundaries between labels dark, so that the segmentation reads at a glance.
RgbImage LabelColorImage(const Image16& label, const Scene& scene);

// A hypothesis edge against the ground truth: true (in both), false (hypothesis only) or
// missed (ground truth only). `kind` is the hypothesis edge's (certain for missed edges).
enum class EdgeVerdict { kTrue, kFalse, kMissed };
struct JudgedEdge {
  std::string from;  // supporter id
  std::string to;    // supported id
  EdgeVerdict verdict = EdgeVerdict::kTrue;
  EdgeKind kind = EdgeKind::kCertain;
};
// Every edge of `hypothesis` (node i: seen object i) and `truth` (node j: true object j),
// judged on the truth's indices through `match` (seen -> true; an edge touching an unmatched
// seen object is false), named by their own graph's nodes and sorted by (from, to). Throws
// std::invalid_argument when `match` does not fit the graphs' node counts.
std::vector<JudgedEdge> JudgeEdges(const SupportGraph& hypothesis, const SupportGraph& truth,
                                   const SceneCorrespondence& match);
// The edges of `truth` alone, all true, sorted by (from, to): the ground truth drawn with
// JudgedGraphSvg.
std::vector<JudgedEdge> TruthEdges(const SupportGraph& truth);

// An object's node in the image: its centroid (the body origin, where the primitives are
// centred) projected into the view, in pixels (OpenCV: u right, v down).
struct NodePixel {
  std::string id;
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  bool is_static = false;
  bool in_front = true;  // the centroid is in front of the camera
};
// The nodes of the objects of `scenes`, in order, each id once (the first scene that has it:
// pass the input scene, then the true one, so that missed true objects get a place too).
std::vector<NodePixel> ProjectObjects(const std::vector<const Scene*>& scenes,
                                      const CameraView& camera);

// `edges` drawn over the image at `image_href` (width x height pixels): dynamic objects as
// dots labelled with their ids (monospace, in their own case, placed so that no two labels
// overlap), an edge from a static supporter (the table) as a short stub down to a ground
// mark. Empty `edges`: the labelled nodes alone. The view is zoomed onto the dots (at most
// 3x; sizes stay the same on screen). Standalone SVG text, width x height, scaled to its box.
std::string OverlaySvg(const std::string& image_href, int width, int height,
                       const std::vector<NodePixel>& nodes, const std::vector<JudgedEdge>& edges);

// Node places (and edge curves) of the union of some graphs, in SVG pixels (y down): every
// graph drawn with one layout puts each node in the same place.
struct GraphLayout {
  struct Node {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double width = 0, height = 0;
  };
  std::map<std::string, Node> nodes;
  // Cubic Bezier control points (1 + 3k points) per (from, to), from dot; absent: straight.
  std::map<std::pair<std::string, std::string>, std::vector<Eigen::Vector2d>> curves;
  double width = 0, height = 0;
  bool from_dot = false;
};
// Lays out the union of the nodes and edges of `graphs` once, supporters below what they
// support: `dot -Tplain` when graphviz is installed, else longest-path layers of its own.
GraphLayout LayOutGraphs(const std::vector<const SupportGraph*>& graphs);
// The layout's positions read from `dot -Tplain` output of a graph whose node k is named
// "n<k>" for ids[k]. Throws std::runtime_error for output it cannot read.
GraphLayout ParseDotPlainLayout(const std::string& plain, const std::vector<std::string>& ids);

// A graph drawn on `layout`: every node of the layout, `edges` coloured by verdict (missed
// dashed; `truth`: all dark, the ground truth itself), unknown and uncertain edges labelled
// with their kind, certain ones not. Standalone SVG text at the layout's size (12 px text:
// readable at 20 nodes).
std::string JudgedGraphSvg(const GraphLayout& layout, const std::vector<JudgedEdge>& edges,
                           const std::string& title, bool truth = false);

// The key to the verdict colours, as an HTML paragraph.
std::string VerdictLegendHtml();

// Counts of each verdict in `edges`.
struct VerdictCounts {
  int true_edges = 0, false_edges = 0, missed_edges = 0;
};
VerdictCounts CountVerdicts(const std::vector<JudgedEdge>& edges);

// The figures of one scene as HTML figure cards, for report.html and the replay page:
//   * the colour image with the labelled nodes, the depth colour-mapped and the label image
//     (PNGs written to image_dir as <stem>rgb.png, <stem>depth.png, <stem>label.png and
//     linked as href_dir + name: pages stay self-contained beside their folder);
//   * per hypothesis: its edges over the colour image and its graph, judged against `truth`;
//   * the ground truth's graph (and other_truths), on the same layout.
// `seen` is the input scene (oracle: the true scene), `truth` the true one, `match` which
// seen object is which true one (the hypotheses are on seen's indices, truth_graph and
// other_truths on truth's).
struct FigureHypothesis {
  std::string name_html;    // the strategy, as HTML
  std::string detail_html;  // e.g. its scores (HTML); may be empty
  SupportGraph graph;
};
struct SceneFigureInputs {
  const Scene* seen = nullptr;
  const Scene* truth = nullptr;
  const SceneCorrespondence* match = nullptr;  // seen -> truth (IdentityCorrespondence: oracle)
  std::vector<FigureHypothesis> hypotheses;
  SupportGraph truth_graph;
  std::string truth_caption;  // HTML
  // Other ground truths drawn on the same layout after it (caption HTML, graph), e.g. the
  // reduced one; laid out with the rest, not judged against.
  std::vector<std::pair<std::string, SupportGraph>> other_truths;
  std::size_t open_hypotheses = 1;  // drawn openly; the others inside a <details>
  bool show_images = true;          // false: the three image cards are left out (not the files)
};
struct SceneFigureFiles {
  std::string image_dir;  // where the PNGs go (exists)
  std::string href_dir;   // how the page links them ("" or "report_files/")
  std::string stem;       // file name prefix ("worst_0_")
};
std::string SceneFiguresHtml(const SceneView& view, const SceneFigureInputs& inputs,
                             const SceneFigureFiles& files);

// CSS for the figure cards and tables of the report pages: tables wrap and, if still too
// wide, scroll inside their own box (class "tablebox"); figures keep their natural size.
std::string FigurePageCss();

}  // namespace supportbench
