// The bitmap font, HTML escaping and the SVG scatter plot.
#include "bench/draw.h"

#include <gtest/gtest.h>

#include <cmath>

namespace supportbench {
namespace {

TEST(DrawTest, TextDrawsGlyphPixelsOnItsBox) {
  RgbImage image{40, 12, std::vector<std::uint8_t>(40 * 12 * 3, 0)};
  DrawText(&image, 0, 0, "1", 1, Rgb{255, 255, 255}, Rgb{10, 10, 10});
  // '1' has its stem in column 2 of the glyph, drawn at x = 1 + 2, rows 1..7.
  auto at = [&](int x, int y) { return image.rgb[3 * (y * image.width + x)]; };
  EXPECT_EQ(at(3, 3), 255);
  EXPECT_EQ(at(1, 3), 10);  // box
  EXPECT_EQ(at(30, 3), 0);  // untouched
  EXPECT_EQ(TextWidth("ab", 2), 26);
  // Clipping: drawing off the image is harmless.
  DrawText(&image, 35, 8, "g1_box", 2, Rgb{1, 2, 3}, Rgb{4, 5, 6});
}

// Letters keep their case (ids are lower case): 'a' and 'A' differ, and an unknown
// character is drawn as '?'.
TEST(DrawTest, TextKeepsTheCaseOfLetters) {
  auto drawn = [](const std::string& text) {
    RgbImage image{20, 12, std::vector<std::uint8_t>(20 * 12 * 3, 0)};
    DrawText(&image, 0, 0, text, 1, Rgb{255, 255, 255}, Rgb{10, 10, 10});
    return image.rgb;
  };
  EXPECT_NE(drawn("a"), drawn("A"));
  EXPECT_NE(drawn("box"), drawn("BOX"));
  EXPECT_EQ(drawn("~"), drawn("?"));
  EXPECT_NE(drawn("a"), drawn("?"));
}

TEST(DrawTest, Scatter) {
  const std::string svg =
      PrScatterSvg("a10N+UD", {{0.5, 1.0}, {1.0, 0.75}}, {0.75, 0.875}, {0.8, 0.9});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("a10N+UD"), std::string::npos);
  EXPECT_EQ(InlineSvg("<?xml version=\"1.0\"?>\n<svg/>"), "<svg/>");
}

}  // namespace
}  // namespace supportbench

namespace supportbench {
namespace {

// ROC of four runs: peaks 0.1 (no fall), 0.5 (no fall), 1.0 (fall), 2.0 (fall).
TEST(DetectionRoc, RatesPerThresholdAndTheMarkedPoint) {
  const std::vector<std::pair<double, bool>> runs = {
      {0.1, false}, {0.5, false}, {1.0, true}, {2.0, true}};
  const RocPoint at = RocAt(runs, 0.3);  // detects 0.5, 1.0, 2.0
  EXPECT_DOUBLE_EQ(at.true_positive_rate, 1.0);
  EXPECT_DOUBLE_EQ(at.false_positive_rate, 0.5);
  const std::vector<RocPoint> roc = DetectionRoc(runs);
  ASSERT_EQ(roc.size(), 5u);
  EXPECT_DOUBLE_EQ(roc.front().true_positive_rate, 0.0);  // threshold 2.0: nothing above it
  EXPECT_DOUBLE_EQ(roc[1].true_positive_rate, 0.5);       // threshold 1.0: only 2.0
  EXPECT_DOUBLE_EQ(roc.back().false_positive_rate, 1.0);  // below every peak
  const std::string svg = DetectionRocSvg(runs, 0.3);
  EXPECT_NE(svg.find("F_max = 0.30 N"), std::string::npos);
  EXPECT_NE(svg.find("4 runs, 2 falls"), std::string::npos);
  EXPECT_NE(DetectionRocSvg(runs, 0.3, 260, "threshold 0.30 x weight").find("threshold 0.30"),
            std::string::npos);
}

// AUC: the share of (fell, did not fall) pairs ranked right, ties half; 0 without both kinds.
TEST(DetectionRoc, AucCountsPairsRankedRight) {
  EXPECT_DOUBLE_EQ(DetectionAuc({{0.1, false}, {0.5, false}, {1.0, true}, {2.0, true}}), 1.0);
  EXPECT_DOUBLE_EQ(DetectionAuc({{0.1, true}, {0.5, false}, {1.0, true}}), 0.5);
  EXPECT_DOUBLE_EQ(DetectionAuc({{0.5, true}, {0.5, false}}), 0.5);
  EXPECT_TRUE(std::isnan(DetectionAuc({{0.5, true}, {0.7, true}})));
  EXPECT_EQ(AucText(DetectionAuc({{0.5, true}, {0.7, true}})), "undefined");
  EXPECT_EQ(AucText(0.7777, 3), "0.778");
}

}  // namespace
}  // namespace supportbench
