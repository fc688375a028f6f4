// Per-scene outputs: PNG and camera JSON round trips, the registered cloud, readers'
// errors on bad inputs (matched by message).
#include "sim/render/outputs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scenes/scene_io.h"
#include "tests/expect_throws.h"
#include "tests/render/render_test_util.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using test::MakeBox;
using test::MakeTable;

// A box pile (boxes only, so every point can be checked against an exact surface).
Scene BoxPile() {
  Scene scene;
  scene.name = "box_pile";
  scene.objects.push_back(MakeTable());
  scene.objects.push_back(
      MakeBox("a", {0.12, 0.08, 0.06}, {0, 0, 0.03},
              Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))));
  scene.objects.push_back(MakeBox("b", {0.1, 0.1, 0.1}, {0.15, 0.05, 0.05}));
  scene.objects.push_back(MakeBox("c", {0.08, 0.08, 0.04}, {0.0, 0.0, 0.08}));
  return scene;
}

// Distance of p_W from the surface of a box (positive outside, negative inside).
double BoxSignedDistance(const Object& box, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = box.X_WB().inverse() * p_W;
  const Eigen::Vector3d q = p.cwiseAbs() - 0.5 * std::get<Box>(box.shape).size;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// One folder per test run; the scene is rendered once (noise off) for the read tests.
class OutputsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = (fs::temp_directory_path() / ("supportbench_render_test_" + std::to_string(getpid())))
                .string();
    fs::remove_all(root_);
    clean_dir_ = root_ + "/clean";
    RenderOptions options;
    options.sensor.noise = false;
    WriteRenderedViews(BoxPile(), options, clean_dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // A copy of the clean folder to damage.
  static std::string CopyOfClean(const std::string& name) {
    const std::string dir = root_ + "/" + name;
    fs::remove_all(dir);
    fs::copy(clean_dir_, dir, fs::copy_options::recursive);
    return dir;
  }

  static std::string root_, clean_dir_;
};
std::string OutputsTest::root_, OutputsTest::clean_dir_;

// Every file of the layout is there; three views by default.
TEST_F(OutputsTest, WritesTheLayout) {
  for (int k = 0; k < 3; ++k) {
    for (const char* folder : {"depth", "label", "rgb"}) {
      EXPECT_TRUE(fs::exists(clean_dir_ + "/" + folder + "/" + ViewFileName(k)))
          << folder << " " << k;
    }
  }
  EXPECT_FALSE(fs::exists(clean_dir_ + "/depth/000003.png"));
  EXPECT_TRUE(fs::exists(clean_dir_ + "/scene_camera.json"));
  EXPECT_TRUE(fs::exists(clean_dir_ + "/cloud.pcd"));
  EXPECT_EQ(ViewFileName(12), "000012.png");
}

TEST(PngTest, Png16RoundTripKeepsEveryValue) {
  Image16 image{5, 3, {0, 1, 255, 256, 65535, 1000, 4000, 123, 42, 7, 9, 65534, 3, 2, 1}};
  const std::string path =
      (fs::temp_directory_path() / ("supportbench_png16_" + std::to_string(getpid()) + ".png"))
          .string();
  WriteFileAtomic(path, EncodePng16(image));
  const Image16 back = ReadDepthPng(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, image.pixels);
  fs::remove(path);
}

// BOP fields with the conventions: cam_K row-major, R and t world-to-camera, t in mm.
// A known world point projects through them to the right pixel; its depth read back from
// the PNG back-projects to the same point within 1 mm.
TEST_F(OutputsTest, CameraJsonRoundTrip) {
  const nlohmann::json root =
      nlohmann::json::parse(ReadTextFile(clean_dir_ + "/scene_camera.json"));
  ASSERT_EQ(root.size(), 3u);
  const Scene scene = BoxPile();
  const Object& top_box = scene.objects[3];  // "c", top at z = 0.1
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& cam = root.at(std::to_string(k));
    EXPECT_EQ(cam.at("depth_scale").get<double>(), 1.0);
    EXPECT_EQ(cam.at("width").get<int>(), 640);
    EXPECT_EQ(cam.at("height").get<int>(), 480);
    Eigen::Matrix3d K, R;
    for (int i = 0; i < 9; ++i) {
      K(i / 3, i % 3) = cam.at("cam_K")[i].get<double>();
      R(i / 3, i % 3) = cam.at("cam_R_w2c")[i].get<double>();
    }
    const Eigen::Vector3d t_mm(cam.at("cam_t_w2c")[0], cam.at("cam_t_w2c")[1],
                               cam.at("cam_t_w2c")[2]);
    EXPECT_EQ(K(0, 0), 570.3);
    EXPECT_EQ(K(0, 2), 319.5);
    EXPECT_EQ(K(1, 2), 239.5);
    // A point on the top face of box "c": first the pixel nearest its centre's image,
    // then the exact point of that face seen through the centre of that pixel.
    auto project = [&](const Eigen::Vector3d& p_W) {
      const Eigen::Vector3d p_C_mm = R * (1000.0 * p_W) + t_mm;
      const Eigen::Vector3d uvw = K * p_C_mm;
      return Eigen::Vector3d(uvw.x() / uvw.z(), uvw.y() / uvw.z(), p_C_mm.z());
    };
    const Eigen::Vector3d guess = project(top_box.position_WB + Eigen::Vector3d(0, 0, 0.02));
    const int u = static_cast<int>(std::lround(guess.x())),
              v = static_cast<int>(std::lround(guess.y()));
    const Eigen::Vector3d ray_C = K.inverse() * Eigen::Vector3d(u, v, 1);
    const Eigen::Vector3d p_WCam = -R.transpose() * t_mm / 1000.0;
    const Eigen::Vector3d ray_W = R.transpose() * ray_C;
    const double s = (0.1 - p_WCam.z()) / ray_W.z();
    const Eigen::Vector3d p_WKnown = p_WCam + s * ray_W;
    const Eigen::Vector3d uvz = project(p_WKnown);
    EXPECT_NEAR(uvz.x(), u, 1e-6);
    EXPECT_NEAR(uvz.y(), v, 1e-6);
    // The depth PNG there holds the point's depth in mm; back-projection recovers it.
    const Image16 depth = ReadDepthPng(clean_dir_ + "/depth/" + ViewFileName(k));
    const Image16 label = ReadLabelPng(clean_dir_ + "/label/" + ViewFileName(k));
    EXPECT_EQ(label.at(u, v), 4);
    const double depth_mm = depth.at(u, v) * cam.at("depth_scale").get<double>();
    EXPECT_NEAR(depth_mm, uvz.z(), 0.5 + 1e-6);
    const Eigen::Vector3d p_C_mm = depth_mm * ray_C;
    const Eigen::Vector3d p_WBack = R.transpose() * (p_C_mm - t_mm) / 1000.0;
    EXPECT_LT((p_WBack - p_WKnown).norm(), 0.001);
  }
  // The reader gives back the same cameras.
  const std::vector<RecordedCamera> cameras = ReadCameraJson(clean_dir_ + "/scene_camera.json");
  const std::vector<CameraView> views = DefaultViews(scene, ViewRig{});
  ASSERT_EQ(cameras.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((cameras[k].view.X_WC.matrix() - views[k].X_WC.matrix()).norm(), 1e-12);
    EXPECT_EQ(cameras[k].view.intrinsics.fx, 570.3);
  }
  // Writing what was read gives the same numbers (up to the last bit of a pose inverse).
  const nlohmann::json again = nlohmann::json::parse(CameraJson(cameras));
  for (int k = 0; k < 3; ++k) {
    for (const char* field : {"cam_K", "cam_R_w2c", "cam_t_w2c"}) {
      const auto& a = again.at(std::to_string(k)).at(field);
      const auto& b = root.at(std::to_string(k)).at(field);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(a[i].get<double>(), b[i].get<double>(), 1e-9) << field << i;
      }
    }
  }
}

// The cloud: every valid depth pixel of every view, in the world frame, on the surface of
// the object its label names, within the 1 mm quantization.
TEST_F(OutputsTest, CloudIsRegisteredInTheWorld) {
  const RenderedViews views = ReadRenderedViews(clean_dir_);
  std::size_t valid = 0;
  for (const Image16& d : views.depth_mm) {
    for (auto mm : d.pixels) valid += mm > 0;
  }
  const std::vector<LabeledPoint> cloud = ReadCloudPcd(clean_dir_ + "/cloud.pcd");
  ASSERT_EQ(cloud.size(), valid);
  ASSERT_GT(valid, 300000u);
  const Scene scene = BoxPile();
  double max_dist = 0;
  std::size_t per_label[5] = {0, 0, 0, 0, 0};
  for (const LabeledPoint& p : cloud) {
    ASSERT_TRUE(p.label >= 1 && p.label <= 4) << p.label;
    ++per_label[p.label];
    max_dist = std::max(
        max_dist, std::abs(BoxSignedDistance(scene.objects[p.label - 1], p.p_W.cast<double>())));
  }
  EXPECT_LT(max_dist, 0.001);
  for (int l = 1; l <= 4; ++l) EXPECT_GT(per_label[l], 500u) << "label " << l;
  // Header: PCD v0.7 binary with a label field and a viewpoint.
  const std::string text = ReadBinaryFile(clean_dir_ + "/cloud.pcd");
  for (const char* line : {"VERSION 0.7\n", "FIELDS x y z label\n", "TYPE F F F U\n",
                           "VIEWPOINT 0 0 0 1 0 0 0\n", "DATA binary\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }
}

// Noise on: seeded, so the same seed writes the same depth images; labels are unaffected.
TEST_F(OutputsTest, NoisyOutputsReplayBySeed) {
  RenderOptions options;
  options.sensor.seed = 99;
  options.write_rgb = false;
  options.write_cloud = false;
  const std::string a = root_ + "/noisy_a", b = root_ + "/noisy_b";
  WriteRenderedViews(BoxPile(), options, a);
  WriteRenderedViews(BoxPile(), options, b);
  for (int k = 0; k < 3; ++k) {
    const std::string name = "/depth/" + ViewFileName(k);
    EXPECT_EQ(ReadBinaryFile(a + name), ReadBinaryFile(b + name));
    EXPECT_NE(ReadBinaryFile(a + name), ReadBinaryFile(clean_dir_ + name));
    EXPECT_EQ(ReadBinaryFile(a + "/label/" + ViewFileName(k)),
              ReadBinaryFile(clean_dir_ + "/label/" + ViewFileName(k)));
  }
  EXPECT_FALSE(fs::exists(a + "/rgb"));
  EXPECT_FALSE(fs::exists(a + "/cloud.pcd"));
}

// Fewer views than an earlier run: the extra views' files go; zero views writes nothing.
TEST_F(OutputsTest, ViewCountChangesAreClean) {
  const std::string dir = CopyOfClean("fewer");
  RenderOptions options;
  options.rig.num_views = 2;
  options.sensor.noise = false;
  WriteRenderedViews(BoxPile(), options, dir);
  EXPECT_FALSE(fs::exists(dir + "/depth/000002.png"));
  EXPECT_FALSE(fs::exists(dir + "/label/000002.png"));
  EXPECT_FALSE(fs::exists(dir + "/rgb/000002.png"));
  EXPECT_EQ(ReadRenderedViews(dir).cameras.size(), 2u);
  options.rig.num_views = 0;
  const std::string none = root_ + "/none";
  WriteRenderedViews(BoxPile(), options, none);
  EXPECT_FALSE(fs::exists(none));
}

// Bad images: missing, not a PNG, truncated, 8-bit, wrongly sized.
TEST_F(OutputsTest, BadImagesAreRejectedByMessage) {
  const std::string dir = CopyOfClean("bad_images");
  const std::string depth1 = dir + "/depth/000001.png";

  fs::remove(depth1);
  EXPECT_THROWS_WITH(ReadRenderedViews(dir), InputError, "cannot open " + depth1 + ": No such file");

  WriteFileAtomic(depth1, "not an image");
  EXPECT_THROWS_WITH(ReadDepthPng(depth1), InputError, depth1 + ": not a PNG file");

  const std::string good = ReadBinaryFile(clean_dir_ + "/depth/000001.png");
  WriteFileAtomic(depth1, good.substr(0, good.size() / 2));
  EXPECT_THROWS_WITH(ReadDepthPng(depth1), InputError, depth1 + ": cannot decode PNG");

  WriteFileAtomic(depth1, EncodePngRgb8(640, 480, std::vector<std::uint8_t>(640 * 480 * 3, 7)));
  EXPECT_THROWS_WITH(ReadRenderedViews(dir), InputError,
                     depth1 +
                         ": depth image must be a 16-bit single-channel (gray) PNG, got "
                         "8-bit RGB");

  Image16 small{320, 240, std::vector<std::uint16_t>(320 * 240, 1000)};
  WriteFileAtomic(depth1, EncodePng16(small));
  EXPECT_THROWS_WITH(ReadRenderedViews(dir), InputError,
                     depth1 + ": image is 320x240 but " + dir +
                         "/scene_camera.json view \"1\" "
                         "says width 640, height 480");

  // The same checks hold for label images.
  WriteFileAtomic(depth1, good);
  const std::string label2 = dir + "/label/000002.png";
  WriteFileAtomic(label2, EncodePng16(small));
  EXPECT_THROWS_WITH(ReadRenderedViews(dir), InputError, label2 + ": image is 320x240");
  EXPECT_NO_THROW(ReadRenderedViews(dir, /*with_labels=*/false));
}

// Camera JSON that is malformed or disagrees with the images.
TEST_F(OutputsTest, BadCameraJsonIsRejectedByMessage) {
  const std::string dir = CopyOfClean("bad_json");
  const std::string path = dir + "/scene_camera.json";
  const nlohmann::json good = nlohmann::json::parse(ReadTextFile(path));
  auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    WriteFileAtomic(path, j.dump(2));
  };
  const std::string v0 = path + ": view \"0\": ";

  with([](nlohmann::json& j) { j["0"]["width"] = 800; });
  EXPECT_THROWS_WITH(ReadRenderedViews(dir), InputError,
                     dir + "/depth/000000.png: image is 640x480 but " + path +
                         " view \"0\" says width 800, height 480");

  with([](nlohmann::json& j) { j["0"].erase("cam_K"); });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError, v0 + "missing field \"cam_K\"");

  with([](nlohmann::json& j) { j["0"]["cam_K"][1] = 0.5; });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     v0 + "field \"cam_K\" must be [fx, 0, cx, 0, fy, cy, 0, 0, 1]");

  with([](nlohmann::json& j) { j["0"]["cam_K"] = {570.3, 0, 319.5}; });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     v0 + "field \"cam_K\" must be an array of 9 numbers, got [570.3,0,319.5]");

  with([](nlohmann::json& j) { j["0"]["cam_R_w2c"][0] = 2.0; });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     v0 + "field \"cam_R_w2c\" is not a rotation");

  with([](nlohmann::json& j) { j["0"]["cam_t_w2c"][2] = "far"; });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     v0 + "field \"cam_t_w2c\"[2] must be a finite number, got \"far\"");

  with([](nlohmann::json& j) { j["0"]["depth_scale"] = -1; });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     v0 + "field \"depth_scale\" must be a number > 0, got -1");

  with([](nlohmann::json& j) { j["1"]["height"] = 0; });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     path + ": view \"1\": field \"height\" must be an integer in 1..16384, got 0");

  with([](nlohmann::json& j) {
    j["5"] = j["2"];
    j.erase("2");
  });
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError,
                     path + ": view key \"5\" is not a view index in 0..2");

  WriteFileAtomic(path, "{\"0\": ");
  EXPECT_THROWS_WITH(ReadCameraJson(path), InputError, path + ": not valid JSON");

  fs::remove(path);
  EXPECT_THROWS_WITH(ReadRenderedViews(dir), InputError, "cannot open " + path + ": No such file");
}

}  // namespace
}  // namespace supportbench
