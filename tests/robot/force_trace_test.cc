// Force-trace files: the CSV's header and shortest round-trip numbers, and the SVG plot's
// geometry read back from its text (the trace's points in time order inside the plot box, the
// threshold line at the height of a sample at F_max, the action marker only inside the trace's
// time range, the title escaped).
#include "robot/force_trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace supportbench {
namespace {

using Trace = std::vector<ForceTraceSample>;

// Lines of a text without their '\n'.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(ForceTraceCsv, HeaderAndShortestRoundTripNumbers) {
  EXPECT_EQ(ForceTraceCsv({}), "t_s,raw_N,filtered_units\n");
  const Trace trace = {{0.1, 14.715, 0.2}, {1.0 / 3.0, -2.5, 1e-300}, {2, 0, -0.0625}};
  EXPECT_EQ(ForceTraceCsv(trace),
            "t_s,raw_N,filtered_units\n"
            "0.1,14.715,0.2\n"
            "0.3333333333333333,-2.5,1e-300\n"
            "2,0,-0.0625\n");
}

// Seeded random doubles of every magnitude parse back bit for bit, in column order.
TEST(ForceTraceCsv, EveryValueParsesBackExactly) {
  std::mt19937_64 rng(3);
  auto any_double = [&] {
    for (;;) {
      const std::uint64_t bits = rng();
      double x;
      std::memcpy(&x, &bits, sizeof(x));
      if (std::isfinite(x)) return x;
    }
  };
  Trace trace(200);
  for (ForceTraceSample& s : trace) s = {any_double(), any_double(), any_double()};
  const std::vector<std::string> lines = Lines(ForceTraceCsv(trace));
  ASSERT_EQ(lines.size(), trace.size() + 1);
  for (size_t k = 0; k < trace.size(); ++k) {
    const char* p = lines[k + 1].c_str();
    char* end = nullptr;
    const double t = std::strtod(p, &end);
    ASSERT_EQ(*end, ',') << lines[k + 1];
    const double raw = std::strtod(end + 1, &end);
    ASSERT_EQ(*end, ',') << lines[k + 1];
    const double filtered = std::strtod(end + 1, &end);
    ASSERT_EQ(*end, '\0') << lines[k + 1];
    EXPECT_EQ(t, trace[k].t_s);
    EXPECT_EQ(raw, trace[k].raw_N);
    EXPECT_EQ(filtered, trace[k].filtered_units);
  }
}

// The x, y pairs of the SVG's polyline.
std::vector<std::pair<double, double>> PolylinePoints(const std::string& svg) {
  const std::string key =
      "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\"";
  const size_t at = svg.find(key);
  EXPECT_NE(at, std::string::npos) << svg;
  std::vector<std::pair<double, double>> out;
  if (at == std::string::npos) return out;
  std::istringstream in(
      svg.substr(at + key.size(), svg.find('"', at + key.size()) - at - key.size()));
  for (std::string pair; in >> pair;) {
    const size_t comma = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return out;
}

// The y1 of the first <line> whose attributes contain `marker` (y1 == y2: horizontal).
double HorizontalLineY(const std::string& svg, const std::string& marker) {
  const std::regex line("<line x1=\"[^\"]*\" y1=\"([^\"]*)\" x2=\"[^\"]*\" y2=\"([^\"]*)\" " +
                        marker);
  std::smatch m;
  if (!std::regex_search(svg, m, line)) {
    ADD_FAILURE() << "no line with " << marker;
    return -1;
  }
  EXPECT_EQ(m[1].str(), m[2].str());
  return std::stod(m[1].str());
}

// A step trace sampled every 0.1 s over [0, 2] s: 0 until 0.9 s, F_max = 0.2 at 1.0 s, then
// 0.5, with the raw newtons at scale 14.715 N per unit.
Trace StepTrace() {
  Trace trace;
  for (int k = 0; k <= 20; ++k) {
    const double value = k < 10 ? 0 : (k == 10 ? 0.2 : 0.5);
    trace.push_back({k / 10.0, 14.715 * value, value});
  }
  return trace;
}

// The plot box of a 720 x 360 plot spans x in [70, 700] and y in [40, 310]; time runs left to
// right, linearly (31.5 px per 0.1 s), and higher values are drawn higher.
TEST(ForceTraceSvg, TraceFillsThePlotBoxInTimeOrder) {
  const Trace trace = StepTrace();
  const std::string svg = ForceTraceSvg(trace, 0.2, 14.715, 1.0, "trace");
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"720\" height=\"360\"", 0),
            0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  const auto points = PolylinePoints(svg);
  ASSERT_EQ(points.size(), trace.size());
  for (size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR(points[k].first, 70 + 31.5 * k, 0.006) << k;
    EXPECT_GT(points[k].second, 40) << k;  // inside, with a margin above and below the trace
    EXPECT_LT(points[k].second, 310) << k;
  }
  EXPECT_EQ(points[0].second, points[9].second);  // equal values, equal heights
  EXPECT_EQ(points[11].second, points[20].second);
  EXPECT_GT(points[0].second, points[10].second);   // 0 is drawn below 0.2 ...
  EXPECT_GT(points[10].second, points[11].second);  // ... and 0.2 below 0.5
  // The value axis is linear: 0.2 sits at 0.4 of the way from 0 to 0.5.
  EXPECT_NEAR((points[0].second - points[10].second) / (points[0].second - points[11].second), 0.4,
              1e-3);
}

// The threshold line (dashed red) lies at the height of the sample at F_max, the zero line at
// that of the zero samples; the label gives F_max in units and in newtons (0.2 x 14.715 N).
TEST(ForceTraceSvg, ThresholdAndZeroLinesSitAtTheirValues) {
  const std::string svg = ForceTraceSvg(StepTrace(), 0.2, 14.715, -1, "trace");
  const auto points = PolylinePoints(svg);
  ASSERT_EQ(points.size(), 21u);
  EXPECT_NEAR(HorizontalLineY(svg, "stroke=\"#d62728\" stroke-dasharray=\"6,4\""),
              points[10].second, 0.051);
  EXPECT_NEAR(HorizontalLineY(svg, "stroke=\"#bbbbbb\""), points[0].second, 0.051);
  EXPECT_NE(svg.find(">F_max = 0.2 (2.94 N): the paper's threshold, shown; the detection signal "
                     "decides</text>"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("filtered force (units of 14.715 N)"), std::string::npos);
  EXPECT_NE(svg.find(">time (s)</text>"), std::string::npos);
  // Time ticks cover the trace, at a round step.
  for (const char* label : {">0.0</text>", ">1.0</text>", ">2.0</text>"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
}

// The action marker is drawn at its time (1.0 s: halfway, x = 385) and only when it falls
// inside the trace's time range.
TEST(ForceTraceSvg, ActionMarkerOnlyInsideTheTrace) {
  const Trace trace = StepTrace();
  const std::string inside = ForceTraceSvg(trace, 0.2, 14.715, 1.0, "t");
  EXPECT_NE(inside.find(">action</text>"), std::string::npos);
  EXPECT_NE(inside.find("<line x1=\"385.0\" y1=\"40\" x2=\"385.0\" y2=\"310\" stroke=\"#888888\""),
            std::string::npos)
      << inside;
  for (double outside : {-1.0, -0.01, 2.01, 5.0}) {
    EXPECT_EQ(ForceTraceSvg(trace, 0.2, 14.715, outside, "t").find(">action</text>"),
              std::string::npos)
        << outside;
  }
  EXPECT_NE(ForceTraceSvg(trace, 0.2, 14.715, 0.0, "t").find(">action</text>"), std::string::npos);
  EXPECT_NE(ForceTraceSvg(trace, 0.2, 14.715, 2.0, "t").find(">action</text>"), std::string::npos);
}

// The title is escaped text; width and height set the canvas and the plot box (x to 380 at
// width 400).
TEST(ForceTraceSvg, TitleEscapedAndSizeHonoured) {
  const std::string svg = ForceTraceSvg(StepTrace(), 0.2, 14.715, -1, "lift <B> & \"C\"", 400, 200);
  EXPECT_NE(svg.find(">lift &lt;B&gt; &amp; &quot;C&quot;</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("<B>"), std::string::npos);
  EXPECT_NE(svg.find("width=\"400\" height=\"200\" viewBox=\"0 0 400 200\""), std::string::npos);
  const auto points = PolylinePoints(svg);
  ASSERT_EQ(points.size(), 21u);
  EXPECT_NEAR(points.front().first, 70, 0.006);
  EXPECT_NEAR(points.back().first, 380, 0.006);
  for (const auto& [x, y] : points) {
    EXPECT_GT(y, 40);
    EXPECT_LT(y, 150);
  }
}

// An empty trace still gives a whole plot: axes, threshold, no points, no NaN.
TEST(ForceTraceSvg, EmptyTraceIsAWholePlot) {
  const std::string svg = ForceTraceSvg({}, 0.2, 14.715, 0.5, "empty");
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_TRUE(PolylinePoints(svg).empty());
  EXPECT_NE(svg.find(">F_max = 0.2 (2.94 N): the paper's threshold, shown; the detection signal "
                     "decides</text>"),
            std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

}  // namespace
}  // namespace supportbench
