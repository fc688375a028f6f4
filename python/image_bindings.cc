// Rendered views and clouds of a scene folder as numpy arrays, with the camera matrices, read
// by the same readers as perception (scenes/image_io.h, BOP conventions).
#include <png.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <string>

#include "python/bindings.h"
#include "scenes/image_io.h"

namespace supportbench::python {
namespace {

// A 16-bit image as a (height, width) uint16 array (a copy, row 0 at the top).
py::array_t<std::uint16_t> ImageArray(const Image16& image) {
  py::array_t<std::uint16_t> out({image.height, image.width});
  std::memcpy(out.mutable_data(), image.pixels.data(), image.pixels.size() * sizeof(std::uint16_t));
  return out;
}

// One view: images and the scene_camera.json entry as matrices. p_C[mm] = R_w2c p_W[mm] +
// t_w2c_mm, OpenCV camera frame; X_WC is the camera pose in metres.
py::dict ViewDict(const RecordedCamera& camera, const Image16& depth, const Image16* label) {
  const Eigen::Isometry3d X_CW = camera.view.X_CW();
  py::dict d;
  d["depth_mm"] = ImageArray(depth);
  d["label"] = label != nullptr ? py::object(ImageArray(*label)) : py::object(py::none());
  d["K"] = Eigen::Matrix3d(camera.view.intrinsics.K());
  d["R_w2c"] = Eigen::Matrix3d(X_CW.linear());
  d["t_w2c_mm"] = Eigen::Vector3d(X_CW.translation() * 1000.0);
  d["X_WC"] = Eigen::Matrix4d(camera.view.X_WC.matrix());
  d["depth_scale"] = camera.depth_scale;
  d["width"] = camera.view.intrinsics.width;
  d["height"] = camera.view.intrinsics.height;
  return d;
}

py::list ReadViews(const py::object& scene_dir, bool labels) {
  const std::string dir = PathArgument(scene_dir, "read_views");
  RequireExists(dir);
  RenderedViews views;
  {
    py::gil_scoped_release release;
    views = ReadRenderedViews(dir, labels);
  }
  py::list out;
  for (std::size_t k = 0; k < views.cameras.size(); ++k) {
    out.append(ViewDict(views.cameras[k], views.depth_mm[k], labels ? &views.label[k] : nullptr));
  }
  return out;
}

// cloud.pcd as (points (N, 3) float32 metres world frame, labels (N,) uint32).
py::tuple ReadCloud(const py::object& path) {
  const std::string p = PathArgument(path, "read_cloud");
  RequireExists(p);
  std::vector<LabeledPoint> points;
  {
    py::gil_scoped_release release;
    points = ReadCloudPcd(p);
  }
  const py::ssize_t n = static_cast<py::ssize_t>(points.size());
  py::array_t<float> xyz({n, py::ssize_t{3}});
  py::array_t<std::uint32_t> labels(n);
  auto x = xyz.mutable_unchecked<2>();
  auto l = labels.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) x(i, c) = points[i].p_W[c];
    l(i) = points[i].label;
  }
  return py::make_tuple(xyz, labels);
}

// An 8-bit RGB PNG (rgb/NNNNNN.png) as a (height, width, 3) uint8 array, by libpng's
// simplified reader (any PNG converts to RGB; the renderer writes RGB8). InputError naming the
// file if it is not a PNG or too large.
py::array_t<std::uint8_t> ReadRgb(const py::object& path) {
  const std::string p = PathArgument(path, "read_png_rgb8");
  RequireExists(p);
  const std::string data = ReadBinaryFile(p);
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, data.data(), data.size())) {
    throw InputError(p + ": not a PNG image (" + image.message + ")");
  }
  if (static_cast<int>(image.width) > kMaxImageSide ||
      static_cast<int>(image.height) > kMaxImageSide) {
    png_image_free(&image);
    throw InputError(p + ": image of " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " pixels, larger than " +
                     std::to_string(kMaxImageSide) + " on a side");
  }
  image.format = PNG_FORMAT_RGB;
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(image.height),
                                 static_cast<py::ssize_t>(image.width), py::ssize_t{3}});
  if (!png_image_finish_read(&image, nullptr, out.mutable_data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw InputError(p + ": bad PNG data (" + why + ")");
  }
  return out;
}

}  // namespace

void BindImages(py::module_& m) {
  m.def("_read_views", &ReadViews, py::arg("scene_dir"), py::arg("labels") = true,
        "Per view: depth_mm, label (uint16 arrays), K, R_w2c, t_w2c_mm, X_WC, depth_scale.");
  m.def("_read_rgb", &ReadRgb, py::arg("path"), "rgb/NNNNNN.png as (height, width, 3) uint8.");
  m.def("read_cloud", &ReadCloud, py::arg("path"),
        "cloud.pcd: (points (N, 3) float32 in metres, world frame; labels (N,) uint32).");
}

}  // namespace supportbench::python
