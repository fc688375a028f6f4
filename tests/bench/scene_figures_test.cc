// The figures of one scene's errors (bench/scene_figures.h): edges judged against the ground
// truth, the colour-mapped depth and label images, projection of the nodes, labels that never
// overlap, the shared graph layout, and reading a scene folder's recorded view.
#include "bench/scene_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"
#include "tests/expect_throws.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

SupportGraph Graph(const std::vector<std::string>& nodes,
                   const std::vector<std::tuple<int, int, EdgeKind>>& edges) {
  SupportGraph g(nodes);
  for (const auto& [from, to, kind] : edges) g.AddEdge(from, to, kind);
  return g;
}

// Every one of n objects is itself.
SceneCorrespondence Identity(int n) {
  SceneCorrespondence m;
  for (int i = 0; i < n; ++i) {
    m.true_of_seen.push_back(i);
    m.seen_of_true.push_back(i);
  }
  return m;
}

// table->a is found, a->b is made up, b->c is missed.
TEST(SceneFigures, JudgesEveryEdgeTrueFalseOrMissed) {
  const std::vector<std::string> nodes{"table", "a", "b", "c"};
  const SupportGraph hyp = Graph(nodes, {{0, 1, EdgeKind::kCertain}, {1, 2, EdgeKind::kUnknown}});
  const SupportGraph gt = Graph(nodes, {{0, 1, EdgeKind::kCertain}, {2, 3, EdgeKind::kCertain}});
  const std::vector<JudgedEdge> judged = JudgeEdges(hyp, gt, Identity(4));
  ASSERT_EQ(judged.size(), 3u);
  EXPECT_EQ(judged[0].from, "a");  // sorted by (from, to)
  EXPECT_EQ(judged[0].to, "b");
  EXPECT_EQ(judged[0].verdict, EdgeVerdict::kFalse);
  EXPECT_EQ(judged[0].kind, EdgeKind::kUnknown);
  EXPECT_EQ(judged[1].from, "b");
  EXPECT_EQ(judged[1].verdict, EdgeVerdict::kMissed);
  EXPECT_EQ(judged[2].from, "table");
  EXPECT_EQ(judged[2].verdict, EdgeVerdict::kTrue);
  const VerdictCounts c = CountVerdicts(judged);
  EXPECT_EQ(c.true_edges, 1);
  EXPECT_EQ(c.false_edges, 1);
  EXPECT_EQ(c.missed_edges, 1);
  EXPECT_EQ(TruthEdges(gt).size(), 2u);
}

// A perceived hypothesis is judged through the correspondence, not by names: "x" is true a,
// the seen object named "a" is unmatched, so table->x and x->b are true and table->"a" false;
// a correspondence that does not fit the graphs is refused.
TEST(SceneFigures, JudgesOnTheTruthsIndicesThroughTheCorrespondence) {
  const SupportGraph gt =
      Graph({"table", "a", "b"}, {{0, 1, EdgeKind::kCertain}, {1, 2, EdgeKind::kCertain}});
  const SupportGraph hyp =
      Graph({"table", "x", "a", "b"},
            {{0, 1, EdgeKind::kCertain}, {1, 3, EdgeKind::kUncertain}, {0, 2, EdgeKind::kCertain}});
  const SceneCorrespondence match{{0, 1, -1, 2}, {0, 1, 3}};
  const std::vector<JudgedEdge> judged = JudgeEdges(hyp, gt, match);
  ASSERT_EQ(judged.size(), 3u);
  EXPECT_EQ(std::tie(judged[0].from, judged[0].to), std::make_tuple("table", "a"));
  EXPECT_EQ(judged[0].verdict, EdgeVerdict::kFalse);
  EXPECT_EQ(std::tie(judged[1].from, judged[1].to), std::make_tuple("table", "x"));
  EXPECT_EQ(judged[1].verdict, EdgeVerdict::kTrue);
  EXPECT_EQ(std::tie(judged[2].from, judged[2].to), std::make_tuple("x", "b"));
  EXPECT_EQ(judged[2].verdict, EdgeVerdict::kTrue);
  EXPECT_EQ(judged[2].kind, EdgeKind::kUncertain);
  // Only the unmatched "a" claimed: both true edges missed, named by the truth.
  const SupportGraph wrong = Graph({"table", "x", "a", "b"}, {{0, 2, EdgeKind::kCertain}});
  const VerdictCounts c = CountVerdicts(JudgeEdges(wrong, gt, match));
  EXPECT_EQ(c.true_edges, 0);
  EXPECT_EQ(c.false_edges, 1);
  EXPECT_EQ(c.missed_edges, 2);
  EXPECT_THROWS_WITH(JudgeEdges(hyp, gt, Identity(3)), std::invalid_argument,
                     "3 seen and 3 true objects", "hypothesis of 4 nodes");
}

// Depth from 1000 to 2000 mm across a row, one missing reading: near red, far blue, no
// reading black, the range the percentiles of the readings.
TEST(SceneFigures, DepthIsColourMappedNearRedFarBlue) {
  Image16 depth{101, 1, {}};
  for (int u = 0; u <= 100; ++u) depth.pixels.push_back(static_cast<std::uint16_t>(1000 + 10 * u));
  depth.pixels[50] = 0;
  double near_mm = 0, far_mm = 0;
  const RgbImage image = DepthColorImage(depth, &near_mm, &far_mm);
  ASSERT_EQ(image.rgb.size(), 101u * 3);
  EXPECT_EQ(near_mm, 1010);  // the 1st percentile of the 100 readings: the second smallest
  EXPECT_EQ(far_mm, 1990);
  auto px = [&](int u) {
    return Rgb{image.rgb[3 * u], image.rgb[3 * u + 1], image.rgb[3 * u + 2]};
  };
  EXPECT_GT(px(1)[0], 2 * px(1)[2]) << "near is red";
  EXPECT_GT(px(99)[2], 2 * px(99)[0]) << "far is blue";
  EXPECT_EQ(px(50), (Rgb{0, 0, 0})) << "no reading";
  // The range from the chosen pixels alone (the pile), the others clamped to far.
  Image16 scene{300, 1, {}};
  std::vector<bool> pile;
  for (int u = 0; u < 300; ++u) {
    scene.pixels.push_back(static_cast<std::uint16_t>(u < 200 ? 1000 + u : 3000));
    pile.push_back(u < 200);
  }
  const RgbImage ranged = DepthColorImage(scene, &near_mm, &far_mm, pile);
  EXPECT_EQ(near_mm, 1002);
  EXPECT_EQ(far_mm, 1197);
  EXPECT_EQ(std::vector<std::uint8_t>(ranged.rgb.begin() + 3 * 250, ranged.rgb.begin() + 3 * 251),
            std::vector<std::uint8_t>(ranged.rgb.begin() + 3 * 199, ranged.rgb.begin() + 3 * 200))
      << "beyond the range: the far colour";
  DepthColorImage(scene, &near_mm, &far_mm, std::vector<bool>(300, false));
  EXPECT_EQ(far_mm, 3000) << "too few chosen pixels: the range of all";
  // Without readings: all black, a zero range.
  const RgbImage none = DepthColorImage(Image16{2, 1, {0, 0}}, &near_mm, &far_mm);
  EXPECT_EQ(none.rgb, std::vector<std::uint8_t>(6, 0));
  EXPECT_EQ(far_mm, 0);
}

// Labels: background white, a static object grey, objects in distinct colours, and the
// boundary between two labels dark.
TEST(SceneFigures, LabelImageColoursObjectsAndDarkensBoundaries) {
  Scene scene;
  scene.objects = {testing::MakeTable(), testing::MakeBox("a", 0.1, 0.1, 0.1, 0, 0, 0.05, 1),
                   testing::MakeBox("b", 0.1, 0.1, 0.1, 0, 0, 0.15, 1)};
  // Row: background, table, a, a, b, b (labels are object index + 1).
  const Image16 label{6, 2, {0, 1, 2, 2, 3, 3, 0, 1, 2, 2, 3, 3}};
  const RgbImage image = LabelColorImage(label, scene);
  auto px = [&](int u, int v) {
    const std::size_t k = 3 * (static_cast<std::size_t>(v) * 6 + u);
    return Rgb{image.rgb[k], image.rgb[k + 1], image.rgb[k + 2]};
  };
  EXPECT_EQ(px(0, 0), (Rgb{40, 40, 40}));  // background next to the table: a boundary
  EXPECT_EQ(px(1, 1), (Rgb{40, 40, 40}));
  EXPECT_EQ(px(2, 1), px(2, 1));
  EXPECT_NE(px(2, 1), px(4, 1));  // a and b differ
  EXPECT_EQ(px(5, 1), px(4, 1)) << "b's colour, not a boundary at the image edge";
  EXPECT_NE(px(5, 1), (Rgb{255, 255, 255}));
  const RgbImage bare = LabelColorImage(Image16{1, 1, {0}}, scene);
  EXPECT_EQ(bare.rgb, (std::vector<std::uint8_t>{255, 255, 255}));
  const RgbImage table = LabelColorImage(Image16{1, 1, {1}}, scene);
  EXPECT_EQ(table.rgb, (std::vector<std::uint8_t>{210, 210, 210}));
}

// A camera 1 m above the origin looking down: the origin projects to the principal point,
// a point 0.1 m along world +x to fx * 0.1 pixels from it; the first scene's object wins.
TEST(SceneFigures, NodesAreTheProjectedCentroids) {
  CameraView camera;
  camera.X_WC = LookAt(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  Scene seen, truth;
  seen.objects = {testing::MakeBox("a", 0.1, 0.1, 0.1, 0, 0, 0, 1)};
  truth.objects = {testing::MakeBox("a", 0.1, 0.1, 0.1, 0.5, 0, 0, 1),
                   testing::MakeBox("b", 0.1, 0.1, 0.1, 0.1, 0, 0, 1),
                   testing::MakeBox("behind", 0.1, 0.1, 0.1, 0, 0, 2, 1)};
  const std::vector<NodePixel> nodes = ProjectObjects({&seen, &truth}, camera);
  ASSERT_EQ(nodes.size(), 3u);
  EXPECT_EQ(nodes[0].id, "a");
  EXPECT_NEAR(nodes[0].uv.x(), camera.intrinsics.cx, 1e-6);
  EXPECT_NEAR(nodes[0].uv.y(), camera.intrinsics.cy, 1e-6);
  EXPECT_EQ(nodes[1].id, "b");
  EXPECT_NEAR(std::abs(nodes[1].uv.x() - camera.intrinsics.cx), camera.intrinsics.fx * 0.1, 1e-6);
  EXPECT_TRUE(nodes[1].in_front);
  EXPECT_FALSE(nodes[2].in_front);
}

// The boxes (x, y, width, height) of the label rectangles of an overlay SVG.
std::vector<std::array<double, 4>> LabelBoxes(const std::string& svg) {
  std::vector<std::array<double, 4>> out;
  const std::regex rect(
      "<rect x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" width=\"([0-9.]+)\" height=\"([0-9.]+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), rect); it != std::sregex_iterator();
       ++it) {
    out.push_back(
        {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])});
  }
  return out;
}

// Eight objects crowded within 12 pixels: every label in the ids' own case, no two labels
// overlapping; edges in the verdict colours, the table's as a stub to a ground mark.
TEST(SceneFigures, OverlayLabelsKeepTheirCaseAndNeverOverlap) {
  std::vector<NodePixel> nodes{{"table", {320, 400}, true, true}};
  for (int i = 0; i < 8; ++i) {
    nodes.push_back({"Box_" + std::string(1, static_cast<char>('a' + i)),
                     {300.0 + (i % 4) * 4, 200.0 + (i / 4) * 6},
                     false,
                     true});
  }
  const std::vector<JudgedEdge> edges{{"table", "Box_a", EdgeVerdict::kTrue, EdgeKind::kCertain},
                                      {"Box_a", "Box_b", EdgeVerdict::kFalse, EdgeKind::kCertain},
                                      {"Box_b", "Box_c", EdgeVerdict::kMissed, EdgeKind::kCertain}};
  const std::string svg = OverlaySvg("img/x.png", 640, 480, nodes, edges);
  EXPECT_NE(svg.find("href=\"img/x.png\""), std::string::npos);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NE(svg.find(">Box_" + std::string(1, static_cast<char>('a' + i)) + "</text>"),
              std::string::npos)
        << svg;
  }
  EXPECT_EQ(svg.find(">table</text>"), std::string::npos) << "static objects have no dot";
  const auto boxes = LabelBoxes(svg);
  ASSERT_EQ(boxes.size(), 8u);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_GE(boxes[i][0], 199.3);
    EXPECT_LE(boxes[i][0] + boxes[i][2], 199.4 + 213.3);
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const bool apart =
          boxes[i][0] + boxes[i][2] <= boxes[j][0] || boxes[j][0] + boxes[j][2] <= boxes[i][0] ||
          boxes[i][1] + boxes[i][3] <= boxes[j][1] || boxes[j][1] + boxes[j][3] <= boxes[i][1];
      EXPECT_TRUE(apart) << "labels " << i << " and " << j << " overlap";
    }
  }
  EXPECT_NE(svg.find("stroke=\"#009e73\""), std::string::npos);  // true
  EXPECT_NE(svg.find("stroke=\"#d55e00\""), std::string::npos);  // false
  EXPECT_TRUE(std::regex_search(
      svg, std::regex("stroke=\"#0072b2\" stroke-width=\"[0-9.]+\" stroke-dasharray")))
      << "missed, dashed";
  EXPECT_TRUE(std::regex_search(svg, std::regex("d=\"M[-0-9. ]+h[0-9.]+M[-0-9. ]+h[0-9.]+M")))
      << "the ground mark";
  // Zoomed 3x (the most) onto the crowded dots, centred on them: the text keeps its 13 px on
  // screen, 13 / 3 image pixels.
  EXPECT_NE(svg.find("viewBox=\"199.3 133.0 213.3 160.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("font-size=\"4.33\""), std::string::npos);
}

// dot -Tplain's output read into a layout: inches to pixels, y flipped, nodes by id.
TEST(SceneFigures, ReadsDotPlainLayouts) {
  const std::string plain =
      "graph 1 1.5 2\n"
      "node n0 1 0.25 0.75 0.3 table rounded box black lightgrey\n"
      "node n1 0.5 1.75 1.25 0.3 \"my box\" rounded box black lightgrey\n"
      "edge n0 n1 4 1 0.4 0.9 0.8 0.7 1.2 0.6 1.5 solid black\n"
      "stop\n";
  const GraphLayout layout = ParseDotPlainLayout(plain, {"table", "my box"});
  EXPECT_TRUE(layout.from_dot);
  EXPECT_DOUBLE_EQ(layout.width, 108);
  EXPECT_DOUBLE_EQ(layout.height, 144);
  EXPECT_DOUBLE_EQ(layout.nodes.at("table").centre.y(), 126);  // (2 - 0.25) * 72
  EXPECT_DOUBLE_EQ(layout.nodes.at("my box").width, 90);
  ASSERT_EQ(layout.curves.at({"table", "my box"}).size(), 4u);
  EXPECT_DOUBLE_EQ(layout.curves.at({"table", "my box"})[0].x(), 72);
  EXPECT_THROW(ParseDotPlainLayout("graph 1 1 1\nnode n7 0 0 1 1 x\n", {"a"}), std::runtime_error);
  EXPECT_THROW(ParseDotPlainLayout("graph 1 1 1\n", {"a"}), std::runtime_error);
}

// One layout for hypothesis and ground truth: both drawings put every node at the same place;
// only unknown and uncertain edges carry a label.
TEST(SceneFigures, GraphsShareOneLayoutAndLabelOnlyDoubtfulEdges) {
  const std::vector<std::string> nodes{"table", "a", "b", "c"};
  const SupportGraph hyp = Graph(nodes, {{0, 1, EdgeKind::kCertain}, {1, 2, EdgeKind::kUnknown}});
  const SupportGraph gt = Graph(nodes, {{0, 1, EdgeKind::kCertain}, {2, 3, EdgeKind::kCertain}});
  const GraphLayout layout = LayOutGraphs({&gt, &hyp});
  ASSERT_EQ(layout.nodes.size(), 4u);
  // Supporters below what they support.
  EXPECT_GT(layout.nodes.at("table").centre.y(), layout.nodes.at("a").centre.y());
  EXPECT_GT(layout.nodes.at("b").centre.y(), layout.nodes.at("c").centre.y());
  const std::string h = JudgedGraphSvg(layout, JudgeEdges(hyp, gt, Identity(4)), "hypothesis");
  const std::string t = JudgedGraphSvg(layout, TruthEdges(gt), "truth");
  const std::regex node_rect("<rect [^>]*/><text x=\"[^\"]+\" y=\"[^\"]+\" text-anchor");
  auto rects = [&](const std::string& svg) {
    std::vector<std::string> out;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), node_rect);
         it != std::sregex_iterator(); ++it) {
      out.push_back(it->str());
    }
    return out;
  };
  EXPECT_EQ(rects(h).size(), 4u);
  EXPECT_EQ(rects(h), rects(t));
  EXPECT_NE(h.find(">unknown</text>"), std::string::npos);
  EXPECT_EQ(h.find("certain</text>"), std::string::npos);
  EXPECT_NE(h.find("stroke=\"#0072b2\""), std::string::npos) << "b->c missed";
  EXPECT_EQ(t.find("#d55e00"), std::string::npos) << "the truth has no false edge";
}

// The box of each edge-kind label of a graph SVG (10 px italic text, x at its start or, with
// text-anchor="middle", its centre; y its baseline), as (x, y, width, height): 0.55 em a
// character (Helvetica's lower case is narrower), 7.5 px above the baseline, 2.5 below.
std::vector<std::array<double, 4>> EdgeLabelBoxes(const std::string& svg) {
  std::vector<std::array<double, 4>> out;
  const std::regex text(
      "<text x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" font-size=\"10\"([^>]*)>(uncertain|unknown)</"
      "text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator();
       ++it) {
    const double w = 0.55 * 10 * (*it)[4].length();
    const bool middle = (*it)[3].str().find("text-anchor=\"middle\"") != std::string::npos;
    const double x = std::stod((*it)[1]) - (middle ? w / 2 : 0);
    out.push_back({x, std::stod((*it)[2]) - 7.5, w, 10});
  }
  return out;
}

// Whether two (x, y, width, height) boxes share any area.
bool Intersect(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3];
}

// Four doubtful edges between two nodes below and two above, 40 px apart: two run parallel and
// close, two cross at the same middle. No kind label covers another or a node, and each stays
// beside its own edge (within 40 px of the line through its ends).
TEST(SceneFigures, EdgeLabelsNeverOverlapEachOtherOrTheNodes) {
  GraphLayout layout;
  layout.width = 160;
  layout.height = 160;
  for (const auto& [id, x, y] : std::vector<std::tuple<std::string, double, double>>{
           {"p", 60, 145}, {"q", 100, 145}, {"r", 60, 15}, {"s", 100, 15}}) {
    layout.nodes[id] = {Eigen::Vector2d(x, y), 30, 22};
  }
  const std::vector<JudgedEdge> edges{{"p", "r", EdgeVerdict::kTrue, EdgeKind::kUncertain},
                                      {"p", "s", EdgeVerdict::kFalse, EdgeKind::kUnknown},
                                      {"q", "r", EdgeVerdict::kTrue, EdgeKind::kUncertain},
                                      {"q", "s", EdgeVerdict::kFalse, EdgeKind::kUncertain}};
  const std::string svg = JudgedGraphSvg(layout, edges, "close edges");
  const auto labels = EdgeLabelBoxes(svg);
  const auto nodes = LabelBoxes(svg);
  ASSERT_EQ(labels.size(), 4u) << svg;
  ASSERT_EQ(nodes.size(), 4u) << svg;
  // Where the layout sits in the picture: node p's box (the boxes come in id order) around p.
  const Eigen::Vector2d offset(nodes[0][0] + 15 - 60, nodes[0][1] + 11 - 145);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      EXPECT_FALSE(Intersect(labels[i], labels[j])) << "labels " << i << " and " << j << "\n"
                                                    << svg;
    }
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      EXPECT_FALSE(Intersect(labels[i], nodes[k])) << "label " << i << ", node " << k << "\n"
                                                   << svg;
    }
    // Beside its own edge: the label's centre within 40 px of the segment between its nodes
    // (labels come in edge order).
    const Eigen::Vector2d c(labels[i][0] + labels[i][2] / 2, labels[i][1] + labels[i][3] / 2);
    const Eigen::Vector2d a = layout.nodes.at(edges[i].from).centre + offset;
    const Eigen::Vector2d b = layout.nodes.at(edges[i].to).centre + offset;
    const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    EXPECT_LT((a + t * (b - a) - c).norm(), 40) << "label " << i << "\n" << svg;
  }
}

// A recorded view read back from a scene folder; a colour image of another size is refused,
// naming the file; a folder without scene_camera.json has none.
TEST(SceneFigures, ReadsTheRecordedViewOfASceneFolder) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("scene_view_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  for (const char* sub : {kDepthDir, kLabelDir, kRgbDir}) fs::create_directories(dir / sub);
  EXPECT_FALSE(ReadSceneView(dir.string()).has_value());
  RecordedCamera camera;
  camera.view.intrinsics.width = 4;
  camera.view.intrinsics.height = 3;
  camera.view.intrinsics.cx = 1.5;
  camera.view.intrinsics.cy = 1;
  camera.depth_scale = 2.0;
  WriteFileAtomic((dir / kCameraFile).string(), CameraJson({camera}));
  Image16 depth{4, 3, std::vector<std::uint16_t>(12, 500)};
  depth.pixels[0] = 0;
  WriteFileAtomic((dir / kDepthDir / ViewFileName(0)).string(), EncodePng16(depth));
  WriteFileAtomic((dir / kLabelDir / ViewFileName(0)).string(),
                  EncodePng16(Image16{4, 3, std::vector<std::uint16_t>(12, 1)}));
  const std::string rgb = EncodePngRgb8(4, 3, std::vector<std::uint8_t>(36, 9));
  WriteFileAtomic((dir / kRgbDir / ViewFileName(0)).string(), rgb);
  const std::optional<SceneView> view = ReadSceneView(dir.string());
  ASSERT_TRUE(view.has_value());
  EXPECT_EQ(view->depth_mm.at(1, 0), 1000) << "PNG value times depth_scale";
  EXPECT_EQ(view->depth_mm.at(0, 0), 0);
  EXPECT_EQ(view->label.at(3, 2), 1);
  EXPECT_EQ(view->rgb_png, rgb);
  EXPECT_DOUBLE_EQ(view->camera.intrinsics.cx, 1.5);
  const std::string rgb_path = (dir / kRgbDir / ViewFileName(0)).string();
  WriteFileAtomic(rgb_path, EncodePngRgb8(5, 3, std::vector<std::uint8_t>(45, 9)));
  EXPECT_THROWS_WITH(ReadSceneView(dir.string()), InputError,
                     rgb_path + ": 5x3 pixels, but scene_camera.json says 4x3");
  WriteFileAtomic(rgb_path, "not a png");
  EXPECT_THROWS_WITH(ReadSceneView(dir.string()), InputError, rgb_path + ": not a PNG file");
  EXPECT_THROWS_WITH(ReadSceneView(dir.string(), 1), InputError, "view 1 missing (1 views)");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace supportbench
