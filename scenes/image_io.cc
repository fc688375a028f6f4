#include "scenes/image_io.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/format.h"
#include "scenes/json_text.h"
#include "scenes/scene_io.h"

namespace supportbench {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// libpng error handling: the message goes to a fixed buffer, then longjmp back.
struct PngError {
  char message[256] = {0};
};
void PngErrorFn(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(err->message, sizeof(err->message), "%s", msg);
  png_longjmp(png, 1);
}
void PngWarningFn(png_structp, png_const_charp) {}

void PngWriteFn(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<char*>(data), length);
}
void PngFlushFn(png_structp) {}

// Encodes rows of `bytes` (already in PNG byte order) to a PNG in memory.
std::string EncodePng(int width, int height, int bit_depth, int color_type,
                      const std::vector<std::uint8_t>& bytes, std::size_t row_bytes) {
  std::string out;
  PngError err;
  std::vector<png_bytep> rows(height);
  for (int v = 0; v < height; ++v) {
    rows[v] = const_cast<png_bytep>(bytes.data() + v * row_bytes);
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, PngErrorFn, PngWarningFn);
  if (!png) throw std::runtime_error("png: cannot create write struct");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(std::string("png: encoding failed: ") + err.message);
  }
  png_set_write_fn(png, &out, PngWriteFn, PngFlushFn);
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return out;
}

// Reads from a memory buffer.
struct PngSource {
  const std::string* data;
  std::size_t pos;
};
void PngReadFn(png_structp png, png_bytep out, png_size_t length) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (src->pos + length > src->data->size()) png_error(png, "file is truncated");
  std::memcpy(out, src->data->data() + src->pos, length);
  src->pos += length;
}

// Header of a decoded PNG and, if it was 16-bit gray, its pixels in big-endian bytes.
struct PngDecoded {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  std::vector<std::uint8_t> bytes;
};

// Decodes the header; decodes the pixels only if the image is 16-bit gray. Returns false
// with err->message set on a libpng error.
// The largest ratio deflate reaches (zlib tech notes: 1032:1 for long runs).
constexpr double kMaxDeflateRatio = 1032.0;

bool DecodePng16(const std::string& data, PngDecoded* out, PngError* err) {
  PngSource src{&data, 0};
  std::vector<png_bytep> rows;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, err, PngErrorFn, PngWarningFn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &src, PngReadFn);
  // No larger than the cameras allow (CameraIntrinsics), so a forged header cannot make
  // the decoder allocate gigabytes before it finds the data missing.
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_read_info(png, info);
  out->width = png_get_image_width(png, info);
  out->height = png_get_image_height(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  out->color_type = png_get_color_type(png, info);
  if (out->bit_depth == 16 && out->color_type == PNG_COLOR_TYPE_GRAY) {
    const std::size_t row_bytes = 2 * static_cast<std::size_t>(out->width);
    // Deflate compresses by at most 1032:1, so a file this small cannot hold the rows its
    // header announces (a filter byte each): refuse before allocating them. A 151-byte
    // header claiming 16384 x 16384 made every read allocate 512 MB (found by fuzzing).
    const double raw_bytes = static_cast<double>(row_bytes + 1) * out->height;
    if (static_cast<double>(data.size()) < raw_bytes / kMaxDeflateRatio) {
      std::snprintf(err->message, sizeof(err->message),
                    "a file of %zu bytes cannot hold the %u x %u 16-bit image its header "
                    "announces",
                    data.size(), static_cast<unsigned>(out->width),
                    static_cast<unsigned>(out->height));
      png_destroy_read_struct(&png, &info, nullptr);
      return false;
    }
    out->bytes.resize(row_bytes * out->height);
    rows.resize(out->height);
    for (png_uint_32 v = 0; v < out->height; ++v) rows[v] = out->bytes.data() + v * row_bytes;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

std::string ColorTypeName(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "gray";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "gray+alpha";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    default:
      return "colour type " + std::to_string(color_type);
  }
}

// Reads `count` finite numbers from field `name` of a camera entry.
std::vector<double> NumberArray(const json& entry, const std::string& name, std::size_t count,
                                const std::string& where) {
  if (!entry.contains(name)) throw InputError(where + ": missing field \"" + name + "\"");
  const json& value = entry.at(name);
  if (!value.is_array() || value.size() != count) {
    throw InputError(where + ": field \"" + name + "\" must be an array of " +
                     std::to_string(count) + " numbers, got " + ShownJson(value));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      throw InputError(where + ": field \"" + name + "\"[" + std::to_string(i) +
                       "] must be a finite number, got " + ShownJson(value[i]));
    }
    out.push_back(value[i].get<double>());
  }
  return out;
}

// A positive integer field (width, height).
int PositiveInt(const json& entry, const std::string& name, const std::string& where) {
  if (!entry.contains(name)) throw InputError(where + ": missing field \"" + name + "\"");
  const json& value = entry.at(name);
  if (!value.is_number_integer() || value.get<long long>() <= 0 || value.get<long long>() > 16384) {
    throw InputError(where + ": field \"" + name + "\" must be an integer in 1..16384, got " +
                     ShownJson(value));
  }
  return static_cast<int>(value.get<long long>());
}

}  // namespace

std::string EncodePng16(const Image16& image) {
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height ||
      image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument("png: 16-bit image of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " holds " +
                                std::to_string(image.pixels.size()) + " pixels");
  }
  // PNG stores 16-bit samples big-endian.
  std::vector<std::uint8_t> bytes(2 * image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    bytes[2 * i] = static_cast<std::uint8_t>(image.pixels[i] >> 8);
    bytes[2 * i + 1] = static_cast<std::uint8_t>(image.pixels[i] & 0xff);
  }
  return EncodePng(image.width, image.height, 16, PNG_COLOR_TYPE_GRAY, bytes,
                   2 * static_cast<std::size_t>(image.width));
}

std::string EncodePngRgb8(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != 3 * static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("png: RGB image of " + std::to_string(width) + "x" +
                                std::to_string(height) + " holds " + std::to_string(rgb.size()) +
                                " bytes");
  }
  return EncodePng(width, height, 8, PNG_COLOR_TYPE_RGB, rgb, 3 * static_cast<std::size_t>(width));
}

std::string EncodePngGray8(int width, int height, const std::vector<std::uint8_t>& gray) {
  if (width <= 0 || height <= 0 || gray.size() != static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("png: 8-bit gray image of " + std::to_string(width) + "x" +
                                std::to_string(height) + " holds " + std::to_string(gray.size()) +
                                " bytes");
  }
  return EncodePng(width, height, 8, PNG_COLOR_TYPE_GRAY, gray, static_cast<std::size_t>(width));
}

// A PNG file is read only as far as its header's size can explain: the raw rows (a filter
// byte each) plus 1/64 for deflate's and the chunks' overhead, plus 1 MiB for other chunks.
// A file whose first 24 bytes are no PNG header may hold 1 MiB (it is refused when decoded).
Image16 ReadPng16(const std::string& path, const std::string& what) {
  const std::string head = ReadFileHead(path, 24);  // signature, IHDR length and type, W, H
  std::uintmax_t max_bytes = std::uintmax_t{1} << 20;
  if (head.size() == 24 && !png_sig_cmp(reinterpret_cast<png_const_bytep>(head.data()), 0, 8)) {
    auto be32 = [&](std::size_t at) {
      std::uintmax_t v = 0;
      for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(head[at + i]);
      return v;
    };
    const std::uintmax_t width = std::min<std::uintmax_t>(be32(16), kMaxImageSide);
    const std::uintmax_t height = std::min<std::uintmax_t>(be32(20), kMaxImageSide);
    const std::uintmax_t raw = (2 * width + 1) * height;
    max_bytes += raw + raw / 64;
  }
  return DecodePng16Image(ReadBinaryFile(path, max_bytes), path, what);
}

Image16 DecodePng16Image(const std::string& data, const std::string& path,
                         const std::string& what) {
  // Signature first, so a non-PNG gets a plain message.
  if (data.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(data.data()), 0, 8)) {
    throw InputError(path + ": not a PNG file (" + what + " image expected)");
  }
  PngDecoded decoded;
  PngError err;
  if (!DecodePng16(data, &decoded, &err)) {
    throw InputError(path + ": cannot decode PNG: " + err.message);
  }
  // Only 16-bit single-channel images are depth or label images.
  if (decoded.bit_depth != 16 || decoded.color_type != PNG_COLOR_TYPE_GRAY) {
    throw InputError(
        path + ": " + what + " image must be a 16-bit single-channel (gray) PNG, got " +
        std::to_string(decoded.bit_depth) + "-bit " + ColorTypeName(decoded.color_type));
  }
  Image16 image;
  image.width = static_cast<int>(decoded.width);
  image.height = static_cast<int>(decoded.height);
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] =
        static_cast<std::uint16_t>((decoded.bytes[2 * i] << 8) | decoded.bytes[2 * i + 1]);
  }
  return image;
}

Image16 ReadDepthPng(const std::string& path) { return ReadPng16(path, "depth"); }
Image16 ReadLabelPng(const std::string& path) { return ReadPng16(path, "label"); }

std::string CameraJson(const std::vector<RecordedCamera>& cameras) {
  json root = json::object();
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    const CameraView& view = cameras[k].view;
    const CameraIntrinsics& in = view.intrinsics;
    const Eigen::Isometry3d X_CW = view.X_CW();
    // BOP: row-major K and R_w2c; t_w2c in millimetres.
    json entry;
    entry["cam_K"] = {in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0};
    json R = json::array();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R.push_back(X_CW.linear()(r, c));
    }
    entry["cam_R_w2c"] = R;
    const Eigen::Vector3d t_mm = 1000.0 * X_CW.translation();
    entry["cam_t_w2c"] = {t_mm.x(), t_mm.y(), t_mm.z()};
    entry["depth_scale"] = cameras[k].depth_scale;
    entry["width"] = in.width;
    entry["height"] = in.height;
    root[std::to_string(k)] = entry;
  }
  return root.dump(2) + "\n";
}

namespace {

// The root of a scene_camera.json text: an object of views whose keys are the view indices
// 0..K-1. Throws InputError naming source otherwise (NUL bytes, invalid JSON, other keys).
json ParseViewsObject(const std::string& json_text, const std::string& source) {
  CheckNoNul(json_text, source);  // the parser would stop there and ignore the rest
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {
    throw InputError(source + ": not valid JSON: " + Excerpt(e.what()));
  }
  if (!root.is_object() || root.empty()) {
    throw InputError(source + ": expected an object of views {\"0\": {...}, ...}, got " +
                     ShownJson(root));
  }
  const std::size_t count = root.size();
  for (const auto& item : root.items()) {
    const std::string& key = item.key();
    const bool numeric = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos &&
                         key.size() <= 6 && (key == "0" || key[0] != '0');
    if (!numeric || std::stoul(key) >= count) {
      throw InputError(source + ": view key \"" + Excerpt(key) + "\" is not a view index in 0.." +
                       std::to_string(count - 1));
    }
  }
  return root;
}

// Intrinsics of one view entry: cam_K = [fx 0 cx; 0 fy cy; 0 0 1] (no skew, fx, fy > 0) and
// the positive image width and height. Throws InputError naming `where` and the field.
CameraIntrinsics ParseIntrinsics(const json& entry, const std::string& where) {
  const std::vector<double> K = NumberArray(entry, "cam_K", 9, where);
  if (K[1] != 0 || K[3] != 0 || K[6] != 0 || K[7] != 0 || K[8] != 1) {
    throw InputError(where + ": field \"cam_K\" must be [fx, 0, cx, 0, fy, cy, 0, 0, 1], got " +
                     ShownJson(entry.at("cam_K")));
  }
  if (!(K[0] > 0) || !(K[4] > 0)) {
    throw InputError(where + ": field \"cam_K\" needs fx > 0 and fy > 0, got fx " +
                     ExactNumber(K[0]) + ", fy " + ExactNumber(K[4]));
  }
  CameraIntrinsics in;
  in.fx = K[0];
  in.cx = K[2];
  in.fy = K[4];
  in.cy = K[5];
  in.width = PositiveInt(entry, "width", where);
  in.height = PositiveInt(entry, "height", where);
  return in;
}

// The camera pose X_WC of one view entry from its extrinsics: cam_R_w2c a proper rotation
// (row-major, |R R^T - I| <= 1e-5) and cam_t_w2c in mm within the coordinate bound. Throws
// InputError naming `where` and the field.
Eigen::Isometry3d ParseX_WC(const json& entry, const std::string& where) {
  const std::vector<double> R = NumberArray(entry, "cam_R_w2c", 9, where);
  Eigen::Matrix3d R_CW;
  R_CW << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  const double ortho_err = (R_CW * R_CW.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (ortho_err > 1e-5 || R_CW.determinant() < 0) {
    throw InputError(where + ": field \"cam_R_w2c\" is not a rotation (|R R^T - I| = " +
                     ExactNumber(ortho_err) + ", det = " + ExactNumber(R_CW.determinant()) + ")");
  }
  const std::vector<double> t = NumberArray(entry, "cam_t_w2c", 3, where);
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(t[i]) <= 1000 * kMaxCoordinate_m)) {
      throw InputError(where + ": field \"cam_t_w2c\"[" + std::to_string(i) +
                       "] must be in [-1e7, 1e7] mm (positions are bounded by 1e4 m), got " +
                       ExactNumber(t[i]));
    }
  }
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear() = R_CW;
  X_CW.translation() = Eigen::Vector3d(t[0], t[1], t[2]) / 1000.0;
  return X_CW.inverse();
}

// depth_scale of one view entry (PNG value times depth_scale is millimetres): a finite
// number > 0. Throws InputError naming `where` otherwise.
double ParseDepthScale(const json& entry, const std::string& where) {
  if (!entry.contains("depth_scale")) {
    throw InputError(where + ": missing field \"depth_scale\"");
  }
  const json& scale = entry.at("depth_scale");
  if (!scale.is_number() || !(scale.get<double>() > 0) || !std::isfinite(scale.get<double>())) {
    throw InputError(where + ": field \"depth_scale\" must be a number > 0, got " +
                     ShownJson(scale));
  }
  return scale.get<double>();
}

}  // namespace

std::vector<RecordedCamera> ParseCameraJson(const std::string& json_text,
                                            const std::string& source) {
  const json root = ParseViewsObject(json_text, source);
  std::vector<RecordedCamera> cameras(root.size());
  for (std::size_t k = 0; k < cameras.size(); ++k) {
    const std::string where = source + ": view \"" + std::to_string(k) + "\"";
    const json& entry = root.at(std::to_string(k));
    if (!entry.is_object())
      throw InputError(where + ": expected an object, got " + ShownJson(entry));
    RecordedCamera& cam = cameras[k];
    cam.view.intrinsics = ParseIntrinsics(entry, where);
    cam.view.X_WC = ParseX_WC(entry, where);
    cam.depth_scale = ParseDepthScale(entry, where);
  }
  return cameras;
}

std::vector<RecordedCamera> ReadCameraJson(const std::string& path) {
  return ParseCameraJson(ReadTextFile(path), path);
}

RenderedViews ReadRenderedViews(const std::string& scene_dir, bool with_labels) {
  const fs::path dir(scene_dir);
  const std::string camera_path = (dir / kCameraFile).string();
  RenderedViews out;
  out.cameras = ReadCameraJson(camera_path);
  // Each view's images must exist and match the size the camera JSON gives.
  auto read_checked = [&](const std::string& folder, std::size_t k) {
    const std::string path = (dir / folder / ViewFileName(static_cast<int>(k))).string();
    Image16 image = ReadPng16(path, folder);
    const CameraIntrinsics& in = out.cameras[k].view.intrinsics;
    if (image.width != in.width || image.height != in.height) {
      throw InputError(path + ": image is " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + " but " + camera_path + " view \"" +
                       std::to_string(k) + "\" says width " + std::to_string(in.width) +
                       ", height " + std::to_string(in.height));
    }
    return image;
  };
  for (std::size_t k = 0; k < out.cameras.size(); ++k) {
    out.depth_mm.push_back(read_checked(kDepthDir, k));
    if (with_labels) out.label.push_back(read_checked(kLabelDir, k));
  }
  return out;
}

std::vector<LabeledPoint> BackProjectView(const RecordedCamera& camera, const Image16& depth,
                                          const Image16* label) {
  const CameraIntrinsics& in = camera.view.intrinsics;
  if (depth.width != in.width || depth.height != in.height ||
      (label && (label->width != depth.width || label->height != depth.height))) {
    throw std::invalid_argument("BackProjectView: image sizes disagree with the camera");
  }
  std::vector<LabeledPoint> points;
  points.reserve(depth.pixels.size());
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const std::uint16_t d = depth.at(u, v);
      if (d == 0) continue;
      const double depth_m = d * camera.depth_scale / 1000.0;
      points.push_back({BackProjectToWorld(camera.view, u, v, depth_m).cast<float>(),
                        label ? label->at(u, v) : 0u});
    }
  }
  return points;
}

std::string EncodePcd(const std::vector<LabeledPoint>& points) {
  // Header: world-frame cloud, so the viewpoint is the identity.
  std::string out =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS x y z label\n"
      "SIZE 4 4 4 4\n"
      "TYPE F F F U\n"
      "COUNT 1 1 1 1\n"
      "WIDTH " +
      std::to_string(points.size()) +
      "\n"
      "HEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS " +
      std::to_string(points.size()) +
      "\n"
      "DATA binary\n";
  // Body: packed little-endian records of 16 bytes.
  const std::size_t header = out.size();
  out.resize(header + 16 * points.size());
  char* dst = &out[header];
  for (const LabeledPoint& p : points) {
    std::memcpy(dst, p.p_W.data(), 12);
    std::memcpy(dst + 12, &p.label, 4);
    dst += 16;
  }
  return out;
}

// A PCD file is read only as far as its header declares: the header (at most 4 KiB), then
// 16 bytes per POINTS (the only layout accepted, EncodePcd's). A header without POINTS and
// "DATA binary" in its first 4 KiB is refused by ParseCloudPcd from those bytes alone.
std::vector<LabeledPoint> ReadCloudPcd(const std::string& path) {
  constexpr std::size_t kMaxHeaderBytes = 4096;
  const std::string head = ReadFileHead(path, kMaxHeaderBytes);
  const std::size_t data_at = head.find("\nDATA binary\n");
  const std::size_t points_at = head.find("\nPOINTS ");
  if (data_at == std::string::npos || points_at == std::string::npos || points_at > data_at) {
    return ParseCloudPcd(head, path);
  }
  const unsigned long long points = std::strtoull(head.c_str() + points_at + 8, nullptr, 10);
  std::uintmax_t max_bytes = data_at + 13;  // through "\nDATA binary\n"
  if (points <= kMaxInputFileBytes / 16) max_bytes += 16 * points;
  return ParseCloudPcd(ReadBinaryFile(path, max_bytes), path);
}

std::vector<LabeledPoint> ParseCloudPcd(const std::string& data, const std::string& path) {
  // Header lines up to and including DATA; only the layout EncodePcd writes is accepted.
  std::size_t pos = 0, points = 0;
  bool fields_ok = false, types_ok = false, sizes_ok = false;
  while (true) {
    const std::size_t end = data.find('\n', pos);
    if (end == std::string::npos) throw InputError(path + ": PCD header has no DATA line");
    const std::string line = data.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "FIELDS") fields_ok = line == "FIELDS x y z label";
    if (key == "SIZE") sizes_ok = line == "SIZE 4 4 4 4";
    if (key == "TYPE") types_ok = line == "TYPE F F F U";
    if (key == "POINTS") ls >> points;
    if (key == "DATA") {
      if (line != "DATA binary") {
        throw InputError(path + ": PCD must be binary, got \"" + Excerpt(line) + "\"");
      }
      break;
    }
  }
  if (!fields_ok || !sizes_ok || !types_ok) {
    throw InputError(path + ": PCD fields must be x y z label, sizes 4 4 4 4, types F F F U");
  }
  // Compared by division: 16 * points could wrap around for a forged POINTS line.
  if ((data.size() - pos) % 16 != 0 || points != (data.size() - pos) / 16) {
    throw InputError(path + ": PCD says " + std::to_string(points) + " points but holds " +
                     std::to_string(data.size() - pos) + " data bytes");
  }
  std::vector<LabeledPoint> out(points);
  for (std::size_t i = 0; i < points; ++i) {
    std::memcpy(out[i].p_W.data(), data.data() + pos + 16 * i, 12);
    std::memcpy(&out[i].label, data.data() + pos + 16 * i + 12, 4);
  }
  return out;
}

}  // namespace supportbench
