// Bitmap font, overlays, point-cloud views, dot and SVG plots.
#include "bench/draw.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>

#include "core/escape.h"
#include "scenes/image_io.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace fs = std::filesystem;

namespace {

// 5x7 glyphs, one byte per row, bit 4 = leftmost column: digits, both cases, a few signs.
const std::map<char, std::array<std::uint8_t, 7>>& Font() {
  static const std::map<char, std::array<std::uint8_t, 7>> font = {
      {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
      {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
      {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
      {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
      {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
      {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
      {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
      {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
      {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
      {'A', {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11}},
      {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
      {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
      {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
      {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
      {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
      {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
      {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
      {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
      {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
      {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
      {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
      {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
      {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
      {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
      {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
      {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
      {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
      {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
      {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
      {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
      {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
      {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
      {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},
      {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
      {'a', {0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}},
      {'b', {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1E}},
      {'c', {0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E}},
      {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},
      {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
      {'f', {0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}},
      {'g', {0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x0E}},
      {'h', {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}},
      {'i', {0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E}},
      {'j', {0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0C}},
      {'k', {0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}},
      {'l', {0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
      {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},
      {'n', {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}},
      {'o', {0x00, 0x00, 0x0E, 0x11, 0x11, 0x11, 0x0E}},
      {'p', {0x00, 0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10}},
      {'q', {0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x01}},
      {'r', {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}},
      {'s', {0x00, 0x00, 0x0F, 0x10, 0x0E, 0x01, 0x1E}},
      {'t', {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}},
      {'u', {0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0D}},
      {'v', {0x00, 0x00, 0x11, 0x11, 0x11, 0x0A, 0x04}},
      {'w', {0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0A}},
      {'x', {0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}},
      {'y', {0x00, 0x11, 0x11, 0x11, 0x0F, 0x01, 0x0E}},
      {'z', {0x00, 0x00, 0x1F, 0x02, 0x04, 0x08, 0x1F}},
      {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},
      {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
      {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
      {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
      {'#', {0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},
      {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
      {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},
      {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}},
      {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
  };
  return font;
}

// Sets one pixel if inside the image.
void Put(RgbImage* image, int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= image->width || y >= image->height) return;
  std::uint8_t* p = &image->rgb[3 * (static_cast<std::size_t>(y) * image->width + x)];
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

}  // namespace

int TextWidth(const std::string& text, int scale) {
  return static_cast<int>(text.size()) * 6 * scale + scale;
}

void DrawText(RgbImage* image, int x, int y, const std::string& text, int scale, Rgb foreground,
              Rgb background) {
  // Background box with one unit of padding.
  const int w = TextWidth(text, scale) + scale, h = 9 * scale;
  for (int v = y; v < y + h; ++v) {
    for (int u = x; u < x + w; ++u) Put(image, u, v, background);
  }
  // Glyphs, each cell 6 units wide (5 + 1 spacing).
  int cx = x + scale;
  for (char ch : text) {
    auto it = Font().find(ch);
    const auto& glyph = it != Font().end() ? it->second : Font().at('?');
    for (int row = 0; row < 7; ++row) {
      for (int col = 0; col < 5; ++col) {
        if (!(glyph[row] & (0x10 >> col))) continue;
        for (int dy = 0; dy < scale; ++dy) {
          for (int dx = 0; dx < scale; ++dx) {
            Put(image, cx + col * scale + dx, y + scale + row * scale + dy, foreground);
          }
        }
      }
    }
    cx += 6 * scale;
  }
}

std::string EncodeRgbPng(const RgbImage& image) {
  return EncodePngRgb8(image.width, image.height, image.rgb);
}

bool HaveDot() {
  static const bool have = std::system("command -v dot >/dev/null 2>&1") == 0;
  return have;
}

std::optional<std::string> DotToSvg(const std::string& dot_text) {
  return DotToFormat(dot_text, "svg");
}

std::optional<std::string> DotToFormat(const std::string& dot_text, const std::string& format) {
  if (!HaveDot() || format.empty() ||
      !std::all_of(format.begin(), format.end(),
                   [](unsigned char c) { return std::isalpha(c) != 0; })) {
    return std::nullopt;
  }
  // A private folder (mkdtemp: new, mode 0700), so that `dot -o` never writes through a
  // name someone else put in the shared temp folder; removed with what is in it afterwards.
  std::string pattern = (fs::temp_directory_path() / "supportbench_dot_XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) return std::nullopt;
  const std::string dir = pattern;
  const std::string in = dir + "/graph.dot", out = dir + "/graph." + format;
  std::optional<std::string> svg;
  try {
    WriteFileAtomic(in, dot_text);
    const std::string cmd = "dot -T" + format + " '" + in + "' -o '" + out + "' 2>/dev/null";
    if (std::system(cmd.c_str()) == 0 && InputExists(out)) svg = ReadTextFile(out);
  } catch (const std::exception&) {
    svg.reset();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return svg;
}

std::string InlineSvg(const std::string& svg) {
  const std::size_t start = svg.find("<svg");
  return start == std::string::npos ? svg : svg.substr(start);
}

namespace {

// An SVG plot frame over [0, 1]^2: title, grid and ticks every 0.25, axis labels. Returns the
// open <svg> text; X and Y map data to pixels.
struct UnitSquare {
  int m = 34, w = 220, h = 220, pw = 0, ph = 0;
  double X(double x) const { return m + x * pw; }
  double Y(double y) const { return 22 + (1 - y) * ph; }
};
std::string UnitSquareFrame(const std::string& title, const std::string& x_label,
                            const std::string& y_label, int size_px, UnitSquare* f) {
  f->w = f->h = size_px;
  f->pw = f->w - f->m - 10;
  f->ph = f->h - f->m - 22;
  const int m = f->m, w = f->w, h = f->h, pw = f->pw, ph = f->ph;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "viewBox=\"0 0 {} {}\" font-family=\"sans-serif\" font-size=\"10\">\n",
      w, h, w, h);
  s += fmt::format(
      "<text x=\"{}\" y=\"14\" text-anchor=\"middle\" font-size=\"12\" "
      "font-weight=\"bold\">{}</text>\n",
      w / 2, XmlEscape(title));
  s += fmt::format(
      "<rect x=\"{}\" y=\"22\" width=\"{}\" height=\"{}\" fill=\"#fafafa\" "
      "stroke=\"#888\"/>\n",
      m, pw, ph);
  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0;
    s += fmt::format("<line x1=\"{:.1f}\" y1=\"22\" x2=\"{:.1f}\" y2=\"{}\" stroke=\"#ddd\"/>\n",
                     f->X(t), f->X(t), 22 + ph);
    s += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>\n", m,
                     f->Y(t), m + pw, f->Y(t));
    s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{:g}</text>\n", f->X(t),
                     22 + ph + 12, t);
    s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:g}</text>\n", m - 3,
                     f->Y(t) + 3, t);
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", m + pw / 2, h - 2,
                   XmlEscape(x_label));
  s += fmt::format(
      "<text x=\"10\" y=\"{}\" text-anchor=\"middle\" transform=\"rotate(-90 10 "
      "{})\">{}</text>\n",
      22 + ph / 2, 22 + ph / 2, XmlEscape(y_label));
  return s;
}

}  // namespace

RocCounts CountAt(const std::vector<std::pair<double, bool>>& peak_fell, double threshold_N) {
  RocCounts c;
  for (const auto& [peak, fell] : peak_fell) {
    ++(fell ? c.positives : c.negatives);
    if (peak > threshold_N) ++(fell ? c.true_positives : c.false_positives);
  }
  return c;
}

RocPoint RocAt(const std::vector<std::pair<double, bool>>& peak_fell, double threshold_N) {
  const RocCounts c = CountAt(peak_fell, threshold_N);
  return {threshold_N, c.negatives ? static_cast<double>(c.false_positives) / c.negatives : 0.0,
          c.positives ? static_cast<double>(c.true_positives) / c.positives : 0.0};
}

std::vector<RocPoint> DetectionRoc(const std::vector<std::pair<double, bool>>& peak_fell) {
  // From "nothing detected" (the highest peak) down to "everything detected" (below the
  // lowest), one point per distinct peak.
  std::vector<double> thresholds;
  for (const auto& pf : peak_fell) thresholds.push_back(pf.first);
  std::sort(thresholds.begin(), thresholds.end(), std::greater<double>());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  std::vector<RocPoint> out;
  for (double t : thresholds) out.push_back(RocAt(peak_fell, t));
  if (!thresholds.empty()) out.push_back(RocAt(peak_fell, thresholds.back() - 1.0));
  return out;
}

double DetectionAuc(const std::vector<std::pair<double, bool>>& peak_fell) {
  double wins = 0;
  long pairs = 0;
  for (const auto& [p, fell_p] : peak_fell) {
    if (!fell_p) continue;
    for (const auto& [n, fell_n] : peak_fell) {
      if (fell_n) continue;
      wins += p > n ? 1.0 : p == n ? 0.5 : 0.0;
      ++pairs;
    }
  }
  return pairs ? wins / static_cast<double>(pairs) : std::numeric_limits<double>::quiet_NaN();
}

std::string AucText(double auc, int decimals) {
  return std::isnan(auc) ? "undefined" : fmt::format("{:.{}f}", auc, decimals);
}

std::string DetectionRocSvg(const std::vector<std::pair<double, bool>>& peak_fell,
                            double threshold_N, int size_px, const std::string& threshold_label) {
  UnitSquare f;
  int positives = 0;
  for (const auto& pf : peak_fell) positives += pf.second;
  std::string s = UnitSquareFrame(
      fmt::format("Fall detection ROC ({} runs, {} falls)", peak_fell.size(), positives),
      "false detections / no fall", "detected / fell", size_px, &f);
  const std::vector<RocPoint> roc = DetectionRoc(peak_fell);
  s += "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\"";
  s += fmt::format("{:.1f},{:.1f} ", f.X(0), f.Y(0));
  for (const RocPoint& p : roc)
    s += fmt::format("{:.1f},{:.1f} ", f.X(p.false_positive_rate), f.Y(p.true_positive_rate));
  s += "\"/>\n";
  // The threshold in use: the point of the runs whose peak exceeds it.
  const RocPoint at = RocAt(peak_fell, threshold_N);
  s += fmt::format(
      "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"#d62728\"/><text x=\"{:.1f}\" "
      "y=\"{:.1f}\" fill=\"#d62728\">{}</text>\n",
      f.X(at.false_positive_rate), f.Y(at.true_positive_rate),
      std::min(f.X(at.false_positive_rate) + 6, f.X(0.45)), f.Y(at.true_positive_rate) + 14,
      threshold_label.empty() ? fmt::format("F_max = {:.2f} N", threshold_N)
                              : XmlEscape(threshold_label));
  return s + "</svg>\n";
}

std::string PrScatterSvg(const std::string& title,
                         const std::vector<std::pair<double, double>>& recall_precision,
                         std::pair<double, double> mean, std::pair<double, double> micro,
                         int size_px) {
  UnitSquare f;
  std::string s = UnitSquareFrame(title, "recall", "precision", size_px, &f);
  const auto X = [&](double r) { return f.X(r); };
  const auto Y = [&](double p) { return f.Y(p); };
  // Scenes, then the mean (red cross) and micro average (blue diamond).
  for (const auto& [r, p] : recall_precision) {
    s += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#444\" "
        "fill-opacity=\"0.35\"/>\n",
        X(r), Y(p));
  }
  const double mx = X(mean.first), my = Y(mean.second);
  s += fmt::format(
      "<path d=\"M{:.1f} {:.1f}L{:.1f} {:.1f}M{:.1f} {:.1f}L{:.1f} {:.1f}\" "
      "stroke=\"#d00\" stroke-width=\"2.5\"/>\n",
      mx - 6, my - 6, mx + 6, my + 6, mx - 6, my + 6, mx + 6, my - 6);
  const double ux = X(micro.first), uy = Y(micro.second);
  s += fmt::format(
      "<path d=\"M{:.1f} {:.1f}L{:.1f} {:.1f}L{:.1f} {:.1f}L{:.1f} {:.1f}Z\" "
      "fill=\"none\" stroke=\"#00c\" stroke-width=\"2\"/>\n",
      ux, uy - 6, ux + 6, uy, ux, uy + 6, ux - 6, uy);
  s += "</svg>\n";
  return s;
}

}  // namespace supportbench
