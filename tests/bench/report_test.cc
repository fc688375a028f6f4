// The set report (bench/report.h) on a hand-made scene without recorded views: the page and
// its files folder, the strategy table with the no-table columns `table` prints, every table
// in a box of its own, no Markdown left in the HTML, and the worst scene's figures: depth and
// labels beside the colour image, the hypothesis over the image with the ids in their own case
// and the missed edge in its colour.
#include "bench/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bench/scoring.h"
#include "scenes/scene_io.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Two boxes stacked on the table and one beside them. The ground truth given to the report
// holds one edge no strategy finds (box_c under box_b), so the figures show a missed edge.
SceneData MadeScene(const std::string& dir) {
  SceneData data;
  data.dir = dir;
  data.label = "made";
  data.truth.name = "made";
  data.truth.objects = {testing::MakeTable(),
                        testing::MakeBox("box_a", 0.2, 0.2, 0.1, 0, 0, 0.05, 1.0),
                        testing::MakeBox("box_b", 0.1, 0.1, 0.1, 0, 0, 0.15, 0.5),
                        testing::MakeBox("Box_C", 0.1, 0.1, 0.1, 0.3, 0, 0.05, 0.5)};
  SupportGraph gt({"table", "box_a", "box_b", "Box_C"});
  gt.AddEdge(0, 1, EdgeKind::kCertain);
  gt.AddEdge(1, 2, EdgeKind::kCertain);
  gt.AddEdge(0, 3, EdgeKind::kCertain);
  gt.AddEdge(3, 2, EdgeKind::kCertain);
  data.gt = gt;
  data.gt_direct = gt;
  data.removal = gt.Closure();
  return data;
}

TEST(Report, ShowsTheErrorsOfTheWorstSceneAndTablesThatFit) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<SceneData> scenes{MadeScene(dir.string())};
  TableOptions options;
  options.strategies = ParseStrategyList("a0,a10N+UD");
  const TableResult result = ScoreScenes(scenes, options);
  ReportOptions report;
  report.worst = 1;
  report.page_name = "page.html";
  const RunInfo info{"report", nlohmann::json::object(), "test-version", "test-commit"};
  const std::string path = WriteSetReport(dir.string(), scenes, result, report, info);
  EXPECT_EQ(path, (dir / "page.html").string());
  const std::string html = ReadTextFile(path);

  // The strategy table: the columns `table` prints, the no-table ones included.
  EXPECT_NE(html.find("<th>No-table Prec</th><th>No-table Rec</th><th>No-table F1</th>"),
            std::string::npos);
  const std::size_t row = html.find("<tr><td>a0</td>");
  ASSERT_NE(row, std::string::npos);
  EXPECT_EQ(Count(html.substr(row, html.find("</tr>", row) - row), "<td>"), 11u);
  // Every table in its own box (it wraps, and scrolls inside the box if still too wide); no
  // Markdown in the HTML.
  EXPECT_GE(Count(html, "<table"), 2u);
  EXPECT_EQ(Count(html, "<div class=\"tablebox\"><table"), Count(html, "<table"));
  EXPECT_EQ(html.find('`'), std::string::npos);

  // The worst scene's pictures, linked relatively from the files folder.
  for (const char* name : {"worst_0_rgb.png", "worst_0_depth.png", "worst_0_label.png"}) {
    const fs::path png = dir / "page_files" / name;
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(ReadBinaryFile(png.string()).substr(1, 3), "PNG") << png;
    EXPECT_NE(html.find(std::string("page_files/") + name), std::string::npos) << name;
  }
  EXPECT_NE(html.find("Depth: the pile from "), std::string::npos);
  // Each strategy over the image (one overlay per strategy and the ids alone), ids in their
  // own case, the missed edge Box_C->box_b in the missed colour, no "certain" labels.
  EXPECT_EQ(Count(html, "class=\"overlay\""), 1u + 2u);
  EXPECT_NE(html.find(">Box_C</text>"), std::string::npos);
  EXPECT_NE(html.find(">box_a</text>"), std::string::npos);
  EXPECT_NE(html.find("stroke=\"#0072b2\""), std::string::npos);
  EXPECT_NE(html.find("missed"), std::string::npos);
  EXPECT_EQ(html.find("certain</text>"), std::string::npos);
  // Hypothesis and ground truth on one layout: as many graph drawings as strategies + 1.
  EXPECT_EQ(Count(html, "class=\"graph\""), 3u);
  if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(dir);
}

}  // namespace
}  // namespace supportbench
