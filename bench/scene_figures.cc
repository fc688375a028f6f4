// Figures of one scene's errors: colour-mapped depth, label image, judged graphs over the
// image and on one shared layout (bench/scene_figures.h).
#include "bench/scene_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "core/escape.h"
#include "core/metrics.h"
#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace {

// Width and height of a PNG from its IHDR chunk; InputError naming `path` if it is none.
std::pair<int, int> PngSize(const std::string& png, const std::string& path) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (png.size() < 24 || png.compare(0, 8, kSignature) != 0 || png.compare(12, 4, "IHDR") != 0) {
    throw InputError(path + ": not a PNG file");
  }
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

// InputError unless the image at `path` is width x height, as scene_camera.json says.
void CheckViewSize(int width, int height, const CameraIntrinsics& k, const std::string& path) {
  if (width != k.width || height != k.height) {
    throw InputError(fmt::format("{}: {}x{} pixels, but {} says {}x{}", path, width, height,
                                 kCameraFile, k.width, k.height));
  }
}

}  // namespace

std::optional<SceneView> ReadSceneView(const std::string& scene_dir, int view) {
  // The camera first: a folder without one has no recorded views.
  const std::string camera_path = scene_dir + "/" + kCameraFile;
  if (!InputExists(camera_path)) return std::nullopt;
  const std::vector<RecordedCamera> cameras = ReadCameraJson(camera_path);
  if (view < 0 || static_cast<std::size_t>(view) >= cameras.size()) {
    throw InputError(
        fmt::format("{}: view {} missing ({} views)", camera_path, view, cameras.size()));
  }
  SceneView out;
  out.camera = cameras[view].view;
  const CameraIntrinsics& k = out.camera.intrinsics;

  // Depth in mm (the PNG's values times depth_scale), labels, and the colour PNG's bytes.
  const std::string name = ViewFileName(view);
  const std::string depth_path = scene_dir + "/" + kDepthDir + "/" + name;
  const std::string label_path = scene_dir + "/" + kLabelDir + "/" + name;
  const std::string rgb_path = scene_dir + "/" + kRgbDir + "/" + name;
  out.depth_mm = ReadDepthPng(depth_path);
  CheckViewSize(out.depth_mm.width, out.depth_mm.height, k, depth_path);
  if (cameras[view].depth_scale != 1.0) {
    for (std::uint16_t& d : out.depth_mm.pixels) {
      d = static_cast<std::uint16_t>(
          std::clamp(std::lround(d * cameras[view].depth_scale), 0L, 65535L));
    }
  }
  out.label = ReadLabelPng(label_path);
  CheckViewSize(out.label.width, out.label.height, k, label_path);
  out.rgb_png = ReadBinaryFile(rgb_path);
  const auto [w, h] = PngSize(out.rgb_png, rgb_path);
  CheckViewSize(w, h, k, rgb_path);
  return out;
}

namespace {

// Turbo (Google's colour map, polynomial fit) at x in [0, 1]: dark blue to dark red.
Rgb Turbo(double x) {
  x = std::clamp(x, 0.0, 1.0);
  const double r =
      0.13572138 +
      x * (4.61539260 +
           x * (-42.66032258 + x * (132.13108234 + x * (-152.94239396 + x * 59.28637943))));
  const double g =
      0.09140261 +
      x * (2.19418839 + x * (4.84296658 + x * (-14.18503333 + x * (4.27729857 + x * 2.82956604))));
  const double b =
      0.10667330 +
      x * (12.64194608 +
           x * (-60.58204836 + x * (110.36276771 + x * (-89.90310912 + x * 27.34824973))));
  auto byte = [](double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
  };
  return {byte(r), byte(g), byte(b)};
}

// Distinct colours for labels: hues by the golden ratio, two brightness levels alternating.
Rgb LabelColour(int index) {
  const double hue = std::fmod(0.05 + 0.61803398875 * index, 1.0) * 6.0;
  const double s = 0.7, v = index % 2 == 0 ? 0.95 : 0.7;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  return {static_cast<std::uint8_t>(rgb[sector][0] * 255),
          static_cast<std::uint8_t>(rgb[sector][1] * 255),
          static_cast<std::uint8_t>(rgb[sector][2] * 255)};
}

void SetPixel(RgbImage* image, std::size_t k, Rgb c) {
  image->rgb[3 * k] = c[0];
  image->rgb[3 * k + 1] = c[1];
  image->rgb[3 * k + 2] = c[2];
}

}  // namespace

RgbImage DepthColorImage(const Image16& depth_mm, double* near_mm, double* far_mm,
                         const std::vector<bool>& range_pixels) {
  // The range: the 1st and 99th percentile of the readings (a few stray ones do not set it),
  // of the chosen pixels if they hold enough.
  std::vector<std::uint16_t> valid;
  if (range_pixels.size() == depth_mm.pixels.size()) {
    for (std::size_t k = 0; k < depth_mm.pixels.size(); ++k) {
      if (range_pixels[k] && depth_mm.pixels[k] > 0) valid.push_back(depth_mm.pixels[k]);
    }
  }
  if (valid.size() < 100) {
    valid.clear();
    for (std::uint16_t d : depth_mm.pixels) {
      if (d > 0) valid.push_back(d);
    }
  }
  double lo = 0, hi = 0;
  if (!valid.empty()) {
    const std::size_t a = valid.size() / 100, b = valid.size() - 1 - valid.size() / 100;
    std::nth_element(valid.begin(), valid.begin() + a, valid.end());
    lo = valid[a];
    std::nth_element(valid.begin(), valid.begin() + b, valid.end());
    hi = valid[b];
  }
  if (near_mm) *near_mm = lo;
  if (far_mm) *far_mm = hi;

  // Near red, far blue (turbo's 0.1 to 0.9: its ends are too dark); no reading black.
  RgbImage out{depth_mm.width, depth_mm.height,
               std::vector<std::uint8_t>(depth_mm.pixels.size() * 3, 0)};
  const double span = std::max(hi - lo, 1.0);
  for (std::size_t k = 0; k < depth_mm.pixels.size(); ++k) {
    const std::uint16_t d = depth_mm.pixels[k];
    if (d > 0) SetPixel(&out, k, Turbo(0.1 + 0.8 * (1.0 - std::clamp((d - lo) / span, 0.0, 1.0))));
  }
  return out;
}

RgbImage LabelColorImage(const Image16& label, const Scene& scene) {
  // Each pixel by its label; a pixel whose right or lower neighbour has another label is a
  // boundary and drawn dark.
  RgbImage out{label.width, label.height, std::vector<std::uint8_t>(label.pixels.size() * 3, 255)};
  const std::size_t n = scene.objects.size();
  for (int v = 0; v < label.height; ++v) {
    for (int u = 0; u < label.width; ++u) {
      const std::size_t k = static_cast<std::size_t>(v) * label.width + u;
      const std::uint16_t l = label.pixels[k];
      const bool edge = (u + 1 < label.width && label.at(u + 1, v) != l) ||
                        (v + 1 < label.height && label.at(u, v + 1) != l);
      if (edge) {
        SetPixel(&out, k, {40, 40, 40});
      } else if (l > 0 && l <= n) {
        SetPixel(&out, k, scene.objects[l - 1].is_static ? Rgb{210, 210, 210} : LabelColour(l - 1));
      } else if (l > n) {
        SetPixel(&out, k, {0, 0, 0});  // a label of no object of this scene
      }
    }
  }
  return out;
}

std::vector<JudgedEdge> JudgeEdges(const SupportGraph& hypothesis, const SupportGraph& truth,
                                   const SceneCorrespondence& match) {
  if (match.true_of_seen.size() != hypothesis.nodes().size() ||
      match.seen_of_true.size() != truth.nodes().size()) {
    throw std::invalid_argument(fmt::format(
        "JudgeEdges: a correspondence of {} seen and {} true objects does not fit a hypothesis "
        "of {} nodes and a ground truth of {}",
        match.true_of_seen.size(), match.seen_of_true.size(), hypothesis.nodes().size(),
        truth.nodes().size()));
  }
  // Hypothesis edges on the truth's indices: true when the truth has the pair (an unmatched
  // end, -1, never), the truth's pairs no hypothesis edge reached missed.
  std::vector<JudgedEdge> out;
  std::set<IndexEdge> found;
  for (const Edge& e : hypothesis.Edges()) {
    const IndexEdge on_truth{match.TrueOf(e.from), match.TrueOf(e.to)};
    const bool in_truth = on_truth.first >= 0 && on_truth.second >= 0 &&
                          truth.HasEdge(on_truth.first, on_truth.second);
    if (in_truth) found.insert(on_truth);
    out.push_back({hypothesis.nodes()[e.from], hypothesis.nodes()[e.to],
                   in_truth ? EdgeVerdict::kTrue : EdgeVerdict::kFalse, e.kind});
  }
  for (const Edge& e : truth.Edges()) {
    if (found.count({e.from, e.to})) continue;
    out.push_back(
        {truth.nodes()[e.from], truth.nodes()[e.to], EdgeVerdict::kMissed, EdgeKind::kCertain});
  }
  std::sort(out.begin(), out.end(), [](const JudgedEdge& a, const JudgedEdge& b) {
    return std::tie(a.from, a.to) < std::tie(b.from, b.to);
  });
  return out;
}

std::vector<JudgedEdge> TruthEdges(const SupportGraph& truth) {
  std::vector<JudgedEdge> out;
  for (const Edge& e : truth.EdgesByName()) {
    out.push_back(
        {truth.nodes()[e.from], truth.nodes()[e.to], EdgeVerdict::kTrue, EdgeKind::kCertain});
  }
  return out;
}

VerdictCounts CountVerdicts(const std::vector<JudgedEdge>& edges) {
  VerdictCounts c;
  for (const JudgedEdge& e : edges) {
    ++(e.verdict == EdgeVerdict::kTrue    ? c.true_edges
       : e.verdict == EdgeVerdict::kFalse ? c.false_edges
                                          : c.missed_edges);
  }
  return c;
}

std::vector<NodePixel> ProjectObjects(const std::vector<const Scene*>& scenes,
                                      const CameraView& camera) {
  std::vector<NodePixel> out;
  std::set<std::string> seen;
  for (const Scene* scene : scenes) {
    for (const Object& o : scene->objects) {
      if (!seen.insert(o.id).second) continue;
      double depth_m = 0;
      const Eigen::Vector2d uv = ProjectToPixel(camera, o.position_WB, &depth_m);
      out.push_back({o.id, uv, o.is_static, depth_m > 0});
    }
  }
  return out;
}

namespace {

// Colour, dash pattern and name of a verdict (Okabe-Ito colours, safe for colour blindness).
struct VerdictStyle {
  const char* colour;
  const char* dash;  // "" = solid
  const char* name;
};
VerdictStyle StyleOf(EdgeVerdict v) {
  switch (v) {
    case EdgeVerdict::kTrue:
      return {"#009e73", "", "true"};
    case EdgeVerdict::kFalse:
      return {"#d55e00", "", "false"};
    default:
      return {"#0072b2", "7 4", "missed"};
  }
}

std::string DashAttr(const VerdictStyle& s) {
  return *s.dash ? fmt::format(" stroke-dasharray=\"{}\"", s.dash) : std::string();
}

// A filled triangle with its tip at `tip`, pointing along the unit vector `dir`.
std::string ArrowHead(const Eigen::Vector2d& tip, const Eigen::Vector2d& dir, double length,
                      const char* colour) {
  const Eigen::Vector2d base = tip - dir * length, side(-dir.y(), dir.x());
  const Eigen::Vector2d a = base + side * length * 0.45, b = base - side * length * 0.45;
  return fmt::format("<path d=\"M{:.1f} {:.1f}L{:.1f} {:.1f}L{:.1f} {:.1f}Z\" fill=\"{}\"/>\n",
                     tip.x(), tip.y(), a.x(), a.y(), b.x(), b.y(), colour);
}

// An axis-aligned box for label placement.
struct LabelBox {
  double x0, y0, x1, y1;
  double Overlap(const LabelBox& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
    const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0.0;
  }
};

// Sizes over the image in screen pixels, times `u` (image pixels per screen pixel: the
// overlay is zoomed onto the pile, and dots, text and lines keep their size on screen).
struct OverlaySizes {
  double u = 1;
  double radius() const { return 5 * u; }
  double font() const { return 13 * u; }              // monospace
  double char_width() const { return 0.6 * font(); }  // its advance
  double label_height() const { return font() + 4 * u; }
};

// Where each node's label goes: the first of a ring of candidate places around its dot (near
// ones first) that overlaps no label placed before, no other dot and stays inside `view`;
// failing that, the candidate with the least overlap.
std::vector<LabelBox> PlaceLabels(const std::vector<Eigen::Vector2d>& dots,
                                  const std::vector<std::string>& texts, const LabelBox& view,
                                  const OverlaySizes& z) {
  std::vector<LabelBox> placed;
  const double r = z.radius();
  for (std::size_t i = 0; i < dots.size(); ++i) {
    const double w = z.char_width() * texts[i].size() + 6 * z.u, h = z.label_height();
    const Eigen::Vector2d p = dots[i];
    LabelBox best{0, 0, 0, 0};
    double best_cost = std::numeric_limits<double>::infinity();
    for (double reach : {1.0, 2.2, 3.6, 5.2}) {
      const double d = r + (2 + (reach - 1) * 10) * z.u;
      const double offsets[][2] = {{d, -h - z.u}, {d, z.u},         {-w - d, -h - z.u},
                                   {-w - d, z.u}, {-w / 2, -h - d}, {-w / 2, d}};
      for (const auto& o : offsets) {
        const LabelBox b{p.x() + o[0], p.y() + o[1], p.x() + o[0] + w, p.y() + o[1] + h};
        double cost = 0;
        for (const LabelBox& q : placed) cost += q.Overlap(b);
        for (const Eigen::Vector2d& q : dots) {
          cost += LabelBox{q.x() - r, q.y() - r, q.x() + r, q.y() + r}.Overlap(b);
        }
        if (b.x0 < view.x0 || b.y0 < view.y0 || b.x1 > view.x1 || b.y1 > view.y1) cost += w * h;
        cost += 1e-3 * reach * z.u * z.u;  // nearer places first among equals
        if (cost < best_cost) {
          best_cost = cost;
          best = b;
        }
      }
      if (best_cost < z.u * z.u) break;
    }
    placed.push_back(best);
  }
  return placed;
}

// One edge over the image: a curve between two dots (bent to its left, so that a->b and b->a
// stay apart) or, with a static end, a stub down from the dynamic dot to a ground mark.
std::string OverlayEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b, bool stub,
                        int stub_slot, const VerdictStyle& s, const OverlaySizes& z) {
  std::string path;
  std::string head;
  const double u = z.u, gap = z.radius() + u;
  if (stub) {
    const double x = b.x() + 7 * u * stub_slot, y0 = b.y() + gap, y1 = y0 + 20 * u;
    path = fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", x, y0, x, y1);
    head = fmt::format(
        "<path d=\"M{:.1f} {:.1f}h{:.1f}M{:.1f} {:.1f}h{:.1f}M{:.1f} {:.1f}h{:.1f}\" "
        "stroke=\"{}\" stroke-width=\"{:.2f}\"/>\n",
        x - 6 * u, y1, 12 * u, x - 4 * u, y1 + 4 * u, 8 * u, x - 2 * u, y1 + 8 * u, 4 * u, s.colour,
        2 * u);
  } else {
    const Eigen::Vector2d d = b - a;
    const double len = std::max(d.norm(), 1e-9);
    const Eigen::Vector2d c = (a + b) / 2 + Eigen::Vector2d(d.y(), -d.x()) / len * 0.15 * len;
    const Eigen::Vector2d start = a + (c - a).normalized() * gap;
    const Eigen::Vector2d dir_end = (b - c).normalized();
    const Eigen::Vector2d tip = b - dir_end * gap;
    const Eigen::Vector2d end = tip - dir_end * 8 * u;
    path = fmt::format("M{:.1f} {:.1f}Q{:.1f} {:.1f} {:.1f} {:.1f}", start.x(), start.y(), c.x(),
                       c.y(), end.x(), end.y());
    head = ArrowHead(tip, dir_end, 10 * u, s.colour);
  }
  const std::string dash =
      *s.dash ? fmt::format(" stroke-dasharray=\"{:.1f} {:.1f}\"", 7 * u, 4 * u) : "";
  return fmt::format(
             "<path d=\"{}\" fill=\"none\" stroke=\"#fff\" stroke-opacity=\"0.85\" "
             "stroke-width=\"{:.2f}\"/>\n<path d=\"{}\" fill=\"none\" stroke=\"{}\" "
             "stroke-width=\"{:.2f}\"{}/>\n",
             path, 6 * u, path, s.colour, 2.5 * u, dash) +
         head;
}

// The part of the image the overlay shows: the dots' box with room for labels and stubs,
// widened to the image's aspect ratio, at most 3x zoom, inside the image.
LabelBox OverlayView(const std::vector<Eigen::Vector2d>& dots, int width, int height) {
  if (dots.empty()) return {0, 0, double(width), double(height)};
  LabelBox b{dots[0].x(), dots[0].y(), dots[0].x(), dots[0].y()};
  for (const Eigen::Vector2d& p : dots) {
    b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()),
         std::max(b.y1, p.y())};
  }
  const double aspect = double(width) / height;
  double w = std::max({b.x1 - b.x0 + 180.0, (b.y1 - b.y0 + 110.0) * aspect, width / 3.0});
  w = std::min(w, double(width));
  const double h = w / aspect;
  const double x0 = std::clamp((b.x0 + b.x1) / 2 - w / 2, 0.0, width - w);
  const double y0 = std::clamp((b.y0 + b.y1) / 2 + 10 - h / 2, 0.0, height - h);
  return {x0, y0, x0 + w, y0 + h};
}

}  // namespace

std::string OverlaySvg(const std::string& image_href, int width, int height,
                       const std::vector<NodePixel>& nodes, const std::vector<JudgedEdge>& edges) {
  // Dots of dynamic objects in front of the camera, clamped into the image.
  std::map<std::string, std::size_t> index;
  std::vector<Eigen::Vector2d> dots;
  std::vector<std::string> ids;
  std::set<std::string> statics;
  for (const NodePixel& n : nodes) {
    if (n.is_static) statics.insert(n.id);
    if (n.is_static || !n.in_front) continue;
    index[n.id] = dots.size();
    dots.emplace_back(std::clamp(n.uv.x(), 4.0, width - 4.0),
                      std::clamp(n.uv.y(), 4.0, height - 4.0));
    ids.push_back(n.id);
  }
  // Zoomed onto the pile: the view box, and sizes that stay the same on screen.
  const LabelBox view = OverlayView(dots, width, height);
  const OverlaySizes z{(view.x1 - view.x0) / width};
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "class=\"overlay\" width=\"{0}\" height=\"{1}\" viewBox=\"{3:.1f} {4:.1f} {5:.1f} "
      "{6:.1f}\">\n"
      "<image href=\"{2}\" xlink:href=\"{2}\" x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\"/>\n",
      width, height, XmlEscape(image_href), view.x0, view.y0, view.x1 - view.x0, view.y1 - view.y0);
  // Edges first (under the dots and labels), missed ones last so that they stay visible.
  std::map<std::string, int> stubs;  // stubs drawn per dot
  for (EdgeVerdict pass : {EdgeVerdict::kTrue, EdgeVerdict::kFalse, EdgeVerdict::kMissed}) {
    for (const JudgedEdge& e : edges) {
      if (e.verdict != pass) continue;
      const bool from_static = statics.count(e.from) > 0, to_static = statics.count(e.to) > 0;
      if (from_static && to_static) continue;
      if (from_static || to_static) {
        const std::string& dynamic = from_static ? e.to : e.from;
        if (!index.count(dynamic)) continue;
        const Eigen::Vector2d p = dots[index[dynamic]];
        s += OverlayEdge(p, p, true, stubs[dynamic]++, StyleOf(e.verdict), z);
        continue;
      }
      if (!index.count(e.from) || !index.count(e.to)) continue;
      s += OverlayEdge(dots[index[e.from]], dots[index[e.to]], false, 0, StyleOf(e.verdict), z);
    }
  }
  // Dots, then labels on white boxes.
  for (const Eigen::Vector2d& p : dots) {
    s += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.2f}\" fill=\"#fff\" stroke=\"#222\" "
        "stroke-width=\"{:.2f}\"/>\n",
        p.x(), p.y(), z.radius(), 1.5 * z.u);
  }
  const std::vector<LabelBox> labels = PlaceLabels(dots, ids, view, z);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const LabelBox& b = labels[i];
    s += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" rx=\"{:.2f}\" "
        "fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#444\" stroke-width=\"{:.2f}\"/>"
        "<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"DejaVu Sans Mono, monospace\" "
        "font-size=\"{:.2f}\" fill=\"#111\">{}</text>\n",
        b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0, 3 * z.u, 0.5 * z.u, b.x0 + 3 * z.u, b.y1 - 4.5 * z.u,
        z.font(), XmlEscape(ids[i]));
  }
  return s + "</svg>\n";
}

namespace {

// The tokens of one line of `dot -Tplain`: words, or double-quoted strings (unquoted).
std::vector<std::string> PlainTokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ') {
      ++i;
      continue;
    }
    std::string token;
    if (line[i] == '"') {
      for (++i; i < line.size() && line[i] != '"'; ++i) {
        if (line[i] == '\\' && i + 1 < line.size()) ++i;
        token += line[i];
      }
      ++i;
    } else {
      while (i < line.size() && line[i] != ' ') token += line[i++];
    }
    out.push_back(token);
  }
  return out;
}

// A number of a `dot -Tplain` line; std::runtime_error if it is none.
double PlainNumber(const std::string& token) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size() || !std::isfinite(v)) {
    throw std::runtime_error("dot -Tplain: bad number '" + token + "'");
  }
  return v;
}

// `text` inside a double-quoted DOT string.
std::string DotEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

constexpr double kPointsPerInch = 72;
constexpr double kGraphMargin = 8;
constexpr double kTitleHeight = 20;
constexpr double kGraphFont = 12;
// An edge's kind label: 10 px italic; its box (the white halo included) for placement.
constexpr int kEdgeLabelFont = 10;
constexpr double kEdgeLabelCharWidth = 0.6 * kEdgeLabelFont;  // generous for Helvetica
constexpr double kEdgeLabelHeight = 1.3 * kEdgeLabelFont;

// The nodes and edges of the union of `graphs`: ids in first-seen order, edges by index.
void UnionOf(const std::vector<const SupportGraph*>& graphs, std::vector<std::string>* ids,
             std::set<std::pair<int, int>>* edges) {
  std::map<std::string, int> index;
  auto id_of = [&](const std::string& name) {
    auto [it, added] = index.emplace(name, static_cast<int>(ids->size()));
    if (added) ids->push_back(name);
    return it->second;
  };
  for (const SupportGraph* g : graphs) {
    for (const std::string& n : g->nodes()) id_of(n);
  }
  for (const SupportGraph* g : graphs) {
    for (const Edge& e : g->Edges())
      edges->insert({id_of(g->nodes()[e.from]), id_of(g->nodes()[e.to])});
  }
}

// A layered layout without graphviz: a node's layer is the longest path of supports below it
// (capped at the node count, so cycles end), layers bottom-up, nodes of a layer side by side
// in id order.
GraphLayout LayeredLayout(const std::vector<std::string>& ids,
                          const std::set<std::pair<int, int>>& edges) {
  const int n = static_cast<int>(ids.size());
  std::vector<int> layer(n, 0);
  for (int round = 0; round < n; ++round) {
    bool changed = false;
    for (const auto& [from, to] : edges) {
      if (layer[to] < layer[from] + 1 && layer[from] + 1 < n) {
        layer[to] = layer[from] + 1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  const int layers = n ? *std::max_element(layer.begin(), layer.end()) + 1 : 0;
  std::vector<std::vector<int>> rows(layers);
  for (int i = 0; i < n; ++i) rows[layer[i]].push_back(i);
  GraphLayout out;
  const double row_h = 64, node_h = 22;
  for (int r = 0; r < layers; ++r) {
    std::sort(rows[r].begin(), rows[r].end(), [&](int a, int b) { return ids[a] < ids[b]; });
    double x = 0;
    for (int i : rows[r]) {
      const double w = ids[i].size() * 0.6 * kGraphFont + 16;
      out.nodes[ids[i]] = {Eigen::Vector2d(x + w / 2, (layers - 1 - r) * row_h + node_h / 2), w,
                           node_h};
      x += w + 18;
    }
    out.width = std::max(out.width, x - 18);
  }
  out.height = layers ? (layers - 1) * row_h + node_h : 0;
  return out;
}

}  // namespace

GraphLayout ParseDotPlainLayout(const std::string& plain, const std::vector<std::string>& ids) {
  GraphLayout out;
  out.from_dot = true;
  double graph_h = 0;
  auto id_of = [&](const std::string& name) -> const std::string& {
    const double k = name.size() >= 2 && name[0] == 'n' ? PlainNumber(name.substr(1)) : -1;
    if (k < 0 || k >= ids.size() || k != std::floor(k)) {
      throw std::runtime_error("dot -Tplain: unknown node " + name);
    }
    return ids[static_cast<std::size_t>(k)];
  };
  auto at = [&](double x_in, double y_in) {
    return Eigen::Vector2d(x_in * kPointsPerInch, (graph_h - y_in) * kPointsPerInch);
  };
  std::istringstream in(plain);
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> t = PlainTokens(line);
    if (t.empty()) continue;
    if (t[0] == "graph" && t.size() >= 4) {
      out.width = PlainNumber(t[2]) * kPointsPerInch;
      graph_h = PlainNumber(t[3]);
      out.height = graph_h * kPointsPerInch;
    } else if (t[0] == "node" && t.size() >= 6) {
      out.nodes[id_of(t[1])] = {at(PlainNumber(t[2]), PlainNumber(t[3])),
                                PlainNumber(t[4]) * kPointsPerInch,
                                PlainNumber(t[5]) * kPointsPerInch};
    } else if (t[0] == "edge" && t.size() >= 4) {
      const double n = PlainNumber(t[3]);
      if (n < 0 || n != std::floor(n) || 4 + 2 * n > t.size()) {
        throw std::runtime_error("dot -Tplain: short edge line");
      }
      const std::size_t count = static_cast<std::size_t>(n);
      std::vector<Eigen::Vector2d> points;
      for (std::size_t k = 0; k < count; ++k) {
        points.push_back(at(PlainNumber(t[4 + 2 * k]), PlainNumber(t[5 + 2 * k])));
      }
      out.curves[{id_of(t[1]), id_of(t[2])}] = points;
    }
  }
  if (out.nodes.size() != ids.size()) throw std::runtime_error("dot -Tplain: nodes missing");
  return out;
}

GraphLayout LayOutGraphs(const std::vector<const SupportGraph*>& graphs) {
  std::vector<std::string> ids;
  std::set<std::pair<int, int>> edges;
  UnionOf(graphs, &ids, &edges);
  // One DOT text of the union, nodes named n<k> (ids are labels), no edge labels.
  std::string dot = fmt::format(
      "digraph layout {{\n  rankdir=BT;\n  nodesep=0.25;\n  ranksep=0.4;\n"
      "  node [shape=box, fontname=\"Helvetica\", fontsize={}, height=0.3, "
      "margin=\"0.1,0.03\"];\n",
      kGraphFont);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    dot += fmt::format("  n{} [label=\"{}\"];\n", k, DotEscape(ids[k]));
  }
  for (const auto& [from, to] : edges) dot += fmt::format("  n{} -> n{};\n", from, to);
  dot += "}\n";
  if (const auto plain = DotToFormat(dot, "plain")) {
    try {
      return ParseDotPlainLayout(*plain, ids);
    } catch (const std::exception&) {
      // Unreadable output of an unexpected graphviz: the layout of our own below.
    }
  }
  return LayeredLayout(ids, edges);
}

namespace {

// The point at parameter t of a cubic Bezier piece p0..p3.
Eigen::Vector2d Bezier(const Eigen::Vector2d* p, double t) {
  const double u = 1 - t;
  return u * u * u * p[0] + 3 * u * u * t * p[1] + 3 * u * t * t * p[2] + t * t * t * p[3];
}

// An edge on a layout: dot's curve, or a straight line between the boxes' edges; the path,
// the arrow's tip and direction, and the drawn line as a polyline (where a kind label may go).
struct EdgePath {
  std::string d;
  Eigen::Vector2d tip, dir;
  std::vector<Eigen::Vector2d> line;
};
EdgePath LayoutEdgePath(const GraphLayout& layout, const JudgedEdge& e, const Eigen::Vector2d& o) {
  EdgePath out;
  const auto curve = layout.curves.find({e.from, e.to});
  if (curve != layout.curves.end() && curve->second.size() >= 4 &&
      (curve->second.size() - 1) % 3 == 0) {
    const std::vector<Eigen::Vector2d>& p = curve->second;
    out.d = fmt::format("M{:.1f} {:.1f}", p[0].x() + o.x(), p[0].y() + o.y());
    for (std::size_t k = 1; k + 2 < p.size(); k += 3) {
      out.d += fmt::format("C{:.1f} {:.1f} {:.1f} {:.1f} {:.1f} {:.1f}", p[k].x() + o.x(),
                           p[k].y() + o.y(), p[k + 1].x() + o.x(), p[k + 1].y() + o.y(),
                           p[k + 2].x() + o.x(), p[k + 2].y() + o.y());
    }
    // dot ends the curve where the arrow begins: the tip is one arrow length further.
    out.dir = (p.back() - p[p.size() - 2]).normalized();
    out.tip = p.back() + o + out.dir * 10;
    for (std::size_t k = 0; k + 3 < p.size(); k += 3) {
      for (int step = k == 0 ? 0 : 1; step <= 8; ++step)
        out.line.push_back(Bezier(&p[k], step / 8.0) + o);
    }
    return out;
  }
  const GraphLayout::Node& a = layout.nodes.at(e.from);
  const GraphLayout::Node& b = layout.nodes.at(e.to);
  const Eigen::Vector2d d = b.centre - a.centre;
  // Where the segment leaves a box of half-size (w/2, h/2) around its centre.
  auto exit = [](const GraphLayout::Node& n, const Eigen::Vector2d& dir) {
    const double sx = std::abs(dir.x()) > 1e-9 ? n.width / 2 / std::abs(dir.x()) : 1e9;
    const double sy = std::abs(dir.y()) > 1e-9 ? n.height / 2 / std::abs(dir.y()) : 1e9;
    return std::min(sx, sy);
  };
  out.dir = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(0, -1);
  const Eigen::Vector2d start = a.centre + out.dir * exit(a, out.dir) + o;
  out.tip = b.centre - out.dir * exit(b, out.dir) + o;
  const Eigen::Vector2d end = out.tip - out.dir * 10;
  out.d = fmt::format("M{:.1f} {:.1f}L{:.1f} {:.1f}", start.x(), start.y(), end.x(), end.y());
  out.line = {start, end};
  return out;
}

// A kind label's box, w x h, beside `line`: candidates step every 5 px along the line from its
// middle outwards (over its middle 80 %), on the right of it, then the left, each just clear
// of the line along its normal. The first that overlaps nothing in `taken` (labels placed
// before, node boxes) and stays inside `bounds` wins; failing that, the least overlap.
LabelBox PlaceEdgeLabel(const std::vector<Eigen::Vector2d>& line, double w, double h,
                        const std::vector<LabelBox>& taken, const LabelBox& bounds) {
  std::vector<double> at{0};  // arc length at each point of the line
  for (std::size_t k = 1; k < line.size(); ++k)
    at.push_back(at.back() + (line[k] - line[k - 1]).norm());
  const double length = at.back();
  // The point and unit direction at arc length s.
  auto along = [&](double s) {
    std::size_t k = 1;
    while (k + 1 < line.size() && at[k] < s) ++k;
    const Eigen::Vector2d d = line[k] - line[k - 1];
    const double piece = at[k] - at[k - 1];
    const double f = piece > 1e-9 ? std::clamp((s - at[k - 1]) / piece, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d dir =
        d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(0, -1);
    return std::make_pair(Eigen::Vector2d(line[k - 1] + f * d), dir);
  };
  LabelBox best{0, 0, 0, 0};
  double best_cost = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(0.4 * length / 5);
  for (int k = 0; k <= 2 * steps; ++k) {
    const double s = length / 2 + (k % 2 ? -1 : 1) * 5.0 * ((k + 1) / 2);
    const auto [p, dir] = along(s);
    const Eigen::Vector2d normal(-dir.y(), dir.x());
    // How far the box's centre sits from the line: its half-extent along the normal, plus 3 px.
    const double clear = 3 + std::abs(normal.x()) * w / 2 + std::abs(normal.y()) * h / 2;
    for (double side : {-1.0, 1.0}) {
      const Eigen::Vector2d c = p + side * clear * normal;
      const LabelBox b{c.x() - w / 2, c.y() - h / 2, c.x() + w / 2, c.y() + h / 2};
      double cost = 1e-3 * k;  // nearer the middle first among equals
      for (const LabelBox& q : taken) cost += q.Overlap(b);
      if (b.x0 < bounds.x0 || b.y0 < bounds.y0 || b.x1 > bounds.x1 || b.y1 > bounds.y1)
        cost += w * h;
      if (cost < best_cost) best_cost = cost, best = b;
      if (best_cost < 1) return best;
    }
  }
  return best;
}

}  // namespace

std::string JudgedGraphSvg(const GraphLayout& layout, const std::vector<JudgedEdge>& edges,
                           const std::string& title, bool truth) {
  const double w = std::max(layout.width + 2 * kGraphMargin, 160.0);
  const double h = layout.height + 2 * kGraphMargin + kTitleHeight;
  const Eigen::Vector2d o((w - layout.width) / 2, kGraphMargin + kTitleHeight);
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"graph\" width=\"{0:.0f}\" "
      "height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"Helvetica, Arial, "
      "sans-serif\" font-size=\"{2}\">\n<text x=\"{3:.1f}\" y=\"14\" text-anchor=\"middle\" "
      "font-weight=\"bold\">{4}</text>\n",
      w, h, kGraphFont, w / 2, XmlEscape(title));
  // Edges under the nodes; a kind label on unknown and uncertain edges only, each beside its
  // edge where it covers no node and no other label.
  std::vector<LabelBox> taken;
  for (const auto& [id, n] : layout.nodes) {
    const Eigen::Vector2d c = n.centre + o;
    taken.push_back(
        {c.x() - n.width / 2, c.y() - n.height / 2, c.x() + n.width / 2, c.y() + n.height / 2});
  }
  const LabelBox bounds{0, kTitleHeight, w, h};
  for (const JudgedEdge& e : edges) {
    if (!layout.nodes.count(e.from) || !layout.nodes.count(e.to)) continue;
    const VerdictStyle st = truth ? VerdictStyle{"#222", "", "truth"} : StyleOf(e.verdict);
    const EdgePath p = LayoutEdgePath(layout, e, o);
    s += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{}/>\n", p.d,
                     st.colour, DashAttr(st));
    s += ArrowHead(p.tip, p.dir, 10, st.colour);
    if (e.kind != EdgeKind::kCertain) {
      const std::string kind = EdgeKindName(e.kind);
      const LabelBox b = PlaceEdgeLabel(p.line, kEdgeLabelCharWidth * kind.size() + 4,
                                        kEdgeLabelHeight, taken, bounds);
      taken.push_back(b);
      s += fmt::format(
          "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{}\" fill=\"{}\" font-style=\"italic\" "
          "text-anchor=\"middle\" paint-order=\"stroke\" stroke=\"#fff\" "
          "stroke-width=\"3\">{}</text>\n",
          (b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2 + kEdgeLabelFont * 0.35, kEdgeLabelFont, st.colour,
          kind);
    }
  }
  for (const auto& [id, n] : layout.nodes) {
    const Eigen::Vector2d c = n.centre + o;
    s += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"5\" "
        "fill=\"#fff\" stroke=\"#333\"/><text x=\"{:.1f}\" y=\"{:.1f}\" "
        "text-anchor=\"middle\">{}</text>\n",
        c.x() - n.width / 2, c.y() - n.height / 2, n.width, n.height, c.x(), c.y() + 4,
        XmlEscape(id));
  }
  return s + "</svg>\n";
}

std::string VerdictLegendHtml() {
  std::string out = "<p class=\"legend\">Edges against the ground truth: ";
  for (EdgeVerdict v : {EdgeVerdict::kTrue, EdgeVerdict::kFalse, EdgeVerdict::kMissed}) {
    const VerdictStyle s = StyleOf(v);
    out += fmt::format(
        "<svg width=\"34\" height=\"10\"><path d=\"M2 5H32\" stroke=\"{}\" "
        "stroke-width=\"3\"{}/></svg> {} &nbsp; ",
        s.colour, DashAttr(s), s.name);
  }
  return out +
         "(true: in both; false: the hypothesis only; missed: the ground truth only). Over the "
         "image, nodes sit at the objects' projected centroids and an edge from a static object "
         "(the table) is a stub down to a ground mark; in the graphs, unknown and uncertain "
         "edges carry their kind.</p>\n";
}

namespace {

// A figure card: caption (HTML) over body (HTML).
std::string Card(const std::string& caption, const std::string& body,
                 const std::string& extra_class = "") {
  return "<figure class=\"card" + (extra_class.empty() ? "" : " " + extra_class) +
         "\"><figcaption>" + caption + "</figcaption>" + body + "</figure>\n";
}

// The caption's counts of a judged hypothesis.
std::string CountsText(const std::vector<JudgedEdge>& edges) {
  const VerdictCounts c = CountVerdicts(edges);
  return fmt::format("{} true, {} false, {} missed", c.true_edges, c.false_edges, c.missed_edges);
}

}  // namespace

std::string SceneFiguresHtml(const SceneView& view, const SceneFigureInputs& inputs,
                             const SceneFigureFiles& files) {
  if (!inputs.seen || !inputs.truth || !inputs.match) {
    throw std::invalid_argument("SceneFiguresHtml: seen, truth and match must be set");
  }
  // The three images of the view.
  const int w = view.camera.intrinsics.width, h = view.camera.intrinsics.height;
  // Depth coloured over the range of the pile's objects (the table clamps to far).
  std::vector<bool> pile(view.label.pixels.size(), false);
  for (std::size_t k = 0; k < pile.size(); ++k) {
    const std::size_t l = view.label.pixels[k];
    pile[k] = l > 0 && l <= inputs.truth->objects.size() && !inputs.truth->objects[l - 1].is_static;
  }
  double near_mm = 0, far_mm = 0;
  const RgbImage depth = DepthColorImage(view.depth_mm, &near_mm, &far_mm, pile);
  WriteFileAtomic(files.image_dir + "/" + files.stem + "rgb.png", view.rgb_png);
  WriteFileAtomic(files.image_dir + "/" + files.stem + "depth.png", EncodeRgbPng(depth));
  WriteFileAtomic(files.image_dir + "/" + files.stem + "label.png",
                  EncodeRgbPng(LabelColorImage(view.label, *inputs.truth)));
  const std::string rgb_href = files.href_dir + files.stem + "rgb.png";
  const std::vector<NodePixel> nodes = ProjectObjects({inputs.seen, inputs.truth}, view.camera);
  std::string html;
  if (inputs.show_images) {
    // The colour image at full size; depth and labels at half size beside it, one above the
    // other, so that the three fit a 1280 px window.
    const std::string half = std::to_string(w / 2);
    html +=
        "<div class=\"row\">\n" +
        Card("Colour image, object ids at their centroids", OverlaySvg(rgb_href, w, h, nodes, {}),
             "image") +
        "<figure class=\"card half\"><figcaption>" +
        fmt::format("Depth: the pile from {:.0f} mm (red) to {:.0f} mm (blue), no reading black",
                    near_mm, far_mm) +
        "</figcaption><img src=\"" + XmlEscape(files.href_dir + files.stem + "depth.png") +
        "\" alt=\"depth\" width=\"" + half +
        "\"><figcaption>Labels (true objects; static "
        "grey)</figcaption><img src=\"" +
        XmlEscape(files.href_dir + files.stem + "label.png") + "\" alt=\"labels\" width=\"" + half +
        "\"></figure>\n</div>\n";
  }
  html += VerdictLegendHtml();

  // One layout for every graph of the scene; per hypothesis its edges over the image and its
  // graph, then the ground truth.
  std::vector<const SupportGraph*> graphs{&inputs.truth_graph};
  for (const FigureHypothesis& hyp : inputs.hypotheses) graphs.push_back(&hyp.graph);
  for (const auto& other : inputs.other_truths) graphs.push_back(&other.second);
  const GraphLayout layout = LayOutGraphs(graphs);
  std::string open, closed;
  for (std::size_t k = 0; k < inputs.hypotheses.size(); ++k) {
    const FigureHypothesis& hyp = inputs.hypotheses[k];
    const std::vector<JudgedEdge> judged = JudgeEdges(hyp.graph, inputs.truth_graph, *inputs.match);
    const std::string detail = "<br><small>" + CountsText(judged) +
                               (hyp.detail_html.empty() ? "" : "; " + hyp.detail_html) + "</small>";
    const std::string cards =
        Card(hyp.name_html + " over the image" + detail, OverlaySvg(rgb_href, w, h, nodes, judged),
             "image") +
        Card(hyp.name_html + " graph" + detail, JudgedGraphSvg(layout, judged, ""), "graph");
    (k < inputs.open_hypotheses ? open : closed) += cards;
  }
  std::string truths =
      Card(inputs.truth_caption, JudgedGraphSvg(layout, TruthEdges(inputs.truth_graph), "", true),
           "graph");
  for (const auto& [caption, g] : inputs.other_truths) {
    truths += Card(caption, JudgedGraphSvg(layout, TruthEdges(g), "", true), "graph");
  }
  html += "<div class=\"row\">\n" + open + truths + "</div>\n";
  if (!closed.empty()) {
    html +=
        "<details><summary>The other strategies over the image</summary>\n<div "
        "class=\"row\">\n" +
        closed + "</div>\n</details>\n";
  }
  return html;
}

std::string FigurePageCss() {
  return "body{font-family:sans-serif;margin:1.5em;max-width:1800px}"
         "table{border-collapse:collapse;margin-bottom:1em}"
         "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
         "th{vertical-align:bottom;max-width:9em;overflow-wrap:anywhere}"
         "td:first-child,th:first-child{text-align:left}"
         ".tablebox{max-width:100%;overflow-x:auto;margin-bottom:1em}"
         ".tablebox table{margin-bottom:0}"
         "table.robot{font-size:85%}table.robot td{white-space:nowrap}"
         ".row{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}"
         ".card{margin:0;border:1px solid #ccc;padding:6px;max-width:100%;overflow-x:auto;"
         "box-sizing:border-box}"
         ".card.image svg,.card.half img{display:block;max-width:100%;height:auto}"
         "td:first-child{white-space:nowrap}.card.half{max-width:min(100%,22em)}.card.half "
         "figcaption{font-size:90%}"
         ".card.graph svg{display:block}"
         "figcaption{font-weight:bold;margin-bottom:4px}figcaption small{font-weight:normal}"
         ".legend{font-size:90%}.legend svg{vertical-align:middle}"
         "pre{white-space:pre-wrap}";
}

}  // namespace supportbench
