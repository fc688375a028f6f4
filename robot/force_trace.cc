#include "robot/force_trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/escape.h"

namespace supportbench {
namespace {

// Shortest text that parses back to the same double.
std::string Num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
}

// Fixed-point text for SVG coordinates and labels.
std::string Fixed(double x, int digits) {
  if (std::abs(x) < 0.5 * std::pow(10.0, -digits)) x = 0;  // no "-0.0"
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

// A "nice" tick step covering `span` with about `count` ticks.
double TickStep(double span, int count) {
  const double raw = span / std::max(1, count);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * mag) return m * mag;
  }
  return 10 * mag;
}

}  // namespace

std::string ForceTraceCsv(const std::vector<ForceTraceSample>& trace) {
  std::string out = "t_s,raw_N,filtered_units\n";
  for (const ForceTraceSample& s : trace) {
    out += Num(s.t_s) + "," + Num(s.raw_N) + "," + Num(s.filtered_units) + "\n";
  }
  return out;
}

std::string ForceTraceSvg(const std::vector<ForceTraceSample>& trace, double F_max_units,
                          double scale_N_per_unit, double action_start_s, const std::string& title,
                          int width, int height) {
  // Data ranges: time over the trace, value over the trace and the threshold, with margins.
  double t0 = 0, t1 = 1, v0 = -0.1, v1 = std::max(0.1, F_max_units * 1.5);
  if (!trace.empty()) {
    t0 = trace.front().t_s;
    t1 = std::max(t0 + 1e-3, trace.back().t_s);
    for (const ForceTraceSample& s : trace) {
      v0 = std::min(v0, s.filtered_units);
      v1 = std::max(v1, s.filtered_units);
    }
  }
  const double pad = 0.08 * (v1 - v0);
  v0 -= pad;
  v1 += pad;
  const double left = 70, right = width - 20.0, top = 40, bottom = height - 50.0;
  auto X = [&](double t) { return left + (t - t0) / (t1 - t0) * (right - left); };
  auto Y = [&](double v) { return bottom - (v - v0) / (v1 - v0) * (bottom - top); };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" "
      << "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">"
      << XmlEscape(title) << "</text>\n";

  // Axes with ticks and labels.
  svg << "<line x1=\"" << left << "\" y1=\"" << bottom << "\" x2=\"" << right << "\" y2=\""
      << bottom << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\""
      << left << "\" y2=\"" << bottom << "\" stroke=\"black\"/>\n";
  const double dt = TickStep(t1 - t0, 8);
  for (double t = std::ceil(t0 / dt) * dt; t <= t1 + 1e-9; t += dt) {
    svg << "<line x1=\"" << Fixed(X(t), 1) << "\" y1=\"" << bottom << "\" x2=\"" << Fixed(X(t), 1)
        << "\" y2=\"" << bottom + 5 << "\" stroke=\"black\"/><text x=\"" << Fixed(X(t), 1)
        << "\" y=\"" << bottom + 18 << "\" text-anchor=\"middle\">" << Fixed(t, dt < 1 ? 1 : 0)
        << "</text>\n";
  }
  const double dv = TickStep(v1 - v0, 6);
  for (double v = std::ceil(v0 / dv) * dv; v <= v1 + 1e-9; v += dv) {
    svg << "<line x1=\"" << left - 5 << "\" y1=\"" << Fixed(Y(v), 1) << "\" x2=\"" << left
        << "\" y2=\"" << Fixed(Y(v), 1) << "\" stroke=\"black\"/><text x=\"" << left - 8
        << "\" y=\"" << Fixed(Y(v) + 4, 1) << "\" text-anchor=\"end\">"
        << Fixed(v, dv < 0.1 ? 2 : (dv < 1 ? 1 : 0)) << "</text>\n";
  }
  svg << "<text x=\"" << (left + right) / 2 << "\" y=\"" << height - 12
      << "\" text-anchor=\"middle\">time (s)</text>\n<text transform=\"translate(18,"
      << (top + bottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">filtered force (units of "
      << Num(scale_N_per_unit) << " N)</text>\n";

  // Zero line, threshold and the start of the action.
  if (v0 < 0 && v1 > 0) {
    svg << "<line x1=\"" << left << "\" y1=\"" << Fixed(Y(0), 1) << "\" x2=\"" << right
        << "\" y2=\"" << Fixed(Y(0), 1) << "\" stroke=\"#bbbbbb\"/>\n";
  }
  svg << "<line x1=\"" << left << "\" y1=\"" << Fixed(Y(F_max_units), 1) << "\" x2=\"" << right
      << "\" y2=\"" << Fixed(Y(F_max_units), 1)
      << "\" stroke=\"#d62728\" stroke-dasharray=\"6,4\"/><text x=\"" << right - 4 << "\" y=\""
      << Fixed(Y(F_max_units) - 5, 1)
      << "\" text-anchor=\"end\" fill=\"#d62728\">F_max = " << Num(F_max_units) << " ("
      << Fixed(F_max_units * scale_N_per_unit, 2)
      << " N): the paper's threshold, shown; the detection signal decides</text>\n";
  if (action_start_s >= t0 && action_start_s <= t1) {
    svg << "<line x1=\"" << Fixed(X(action_start_s), 1) << "\" y1=\"" << top << "\" x2=\""
        << Fixed(X(action_start_s), 1) << "\" y2=\"" << bottom
        << "\" stroke=\"#888888\" stroke-dasharray=\"2,3\"/><text x=\""
        << Fixed(X(action_start_s) + 4, 1) << "\" y=\"" << top + 12
        << "\" fill=\"#555555\">action</text>\n";
  }

  // The filtered trace.
  svg << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\"";
  for (const ForceTraceSample& s : trace) {
    svg << Fixed(X(s.t_s), 2) << "," << Fixed(Y(s.filtered_units), 2) << " ";
  }
  svg << "\"/>\n</svg>\n";
  return svg.str();
}

}  // namespace supportbench
