// Pictures for reports without font or plotting libraries: a 5x7 bitmap font drawn into
// RGB images, GraphViz SVG via `dot -Tsvg`, and small SVG precision-recall plots (the
// pictures made by rendering, id overlays and point-cloud views, are in bench/views.h).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace supportbench {

// 8-bit RGB, row-major, row 0 at the top.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel
};
using Rgb = std::array<std::uint8_t, 3>;

// Width in pixels of `text` in the 5x7 font at `scale` (6 * scale per character).
int TextWidth(const std::string& text, int scale);
// Draws `text` with its top-left corner at (x, y) on a filled box of `background`
// (1 * scale padding); letters in their own case; unknown characters as '?'. Clips.
void DrawText(RgbImage* image, int x, int y, const std::string& text, int scale, Rgb foreground,
              Rgb background);

// PNG bytes of an RGB image.
std::string EncodeRgbPng(const RgbImage& image);

// True if graphviz `dot` is on PATH.
bool HaveDot();
// `dot -Tsvg` of DOT text; empty if dot is missing or fails.
std::optional<std::string> DotToSvg(const std::string& dot_text);
// `dot -T<format>` of DOT text (format: "svg", "plain", ...: letters only); empty if dot is
// missing or fails.
std::optional<std::string> DotToFormat(const std::string& dot_text, const std::string& format);
// An SVG file's text without its XML prolog and DOCTYPE, for inlining into HTML.
std::string InlineSvg(const std::string& svg);

// A precision (y) over recall (x) scatter in [0, 1]^2: one dot per scene, the mean marked
// by a red cross and the micro average by a blue diamond. Returns standalone SVG text.
std::string PrScatterSvg(const std::string& title,
                         const std::vector<std::pair<double, double>>& recall_precision,
                         std::pair<double, double> mean, std::pair<double, double> micro,
                         int size_px = 220);

// One point of a detection ROC: runs whose peak exceeds threshold_N count as detected.
struct RocPoint {
  double threshold_N = 0;
  double false_positive_rate = 0;  // detected among the runs where nothing fell
  double true_positive_rate = 0;   // detected among the runs where the secured object fell
};
// The runs of each kind, and those detected, at one threshold (a run with peak > threshold_N
// counts as detected).
struct RocCounts {
  int positives = 0;  // runs where the secured object fell
  int negatives = 0;
  int true_positives = 0;
  int false_positives = 0;
};
RocCounts CountAt(const std::vector<std::pair<double, bool>>& peak_fell, double threshold_N);
// The ROC point of one threshold: CountAt's counts as rates.
RocPoint RocAt(const std::vector<std::pair<double, bool>>& peak_fell, double threshold_N);
// The ROC of (peak filtered force in N, true fall) pairs, from the highest threshold down.
std::vector<RocPoint> DetectionRoc(const std::vector<std::pair<double, bool>>& peak_fell);
// The area under the ROC: the chance that a run where S fell scores above one where it did
// not (ties count half; Mann-Whitney). NaN (undefined) without runs of both kinds.
double DetectionAuc(const std::vector<std::pair<double, bool>>& peak_fell);
// An AUC as text: two decimals, or "undefined" for DetectionAuc's NaN.
std::string AucText(double auc, int decimals = 2);
// The ROC as standalone SVG, with the point of the threshold in use (threshold_N) marked and
// labelled `threshold_label` (default "F_max = <threshold_N> N").
std::string DetectionRocSvg(const std::vector<std::pair<double, bool>>& peak_fell,
                            double threshold_N, int size_px = 260,
                            const std::string& threshold_label = "");

}  // namespace supportbench
