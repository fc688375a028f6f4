// The bitmap font, HTML escaping and the SVG scatter plot.
#include "bench/draw.h"

#include <gtest/gtest.h>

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

TEST(DrawTest, EscapeAndScatter) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
  const std::string svg =
      PrScatterSvg("a10N+UD", {{0.5, 1.0}, {1.0, 0.75}}, {0.75, 0.875}, {0.8, 0.9});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("a10N+UD"), std::string::npos);
  EXPECT_EQ(InlineSvg("<?xml version=\"1.0\"?>\n<svg/>"), "<svg/>");
}

}  // namespace
}  // namespace supportbench
