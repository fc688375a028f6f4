// Camera model: look-at in the OpenCV convention, the default rig, projection round trips,
// the rig's fields as a set's manifest records them.
#include "scenes/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/json_archive.h"
#include "tests/render/render_test_util.h"

namespace supportbench {
namespace {

// A generated set's rig under the manifest's "render" names, written and read back.
TEST(CameraTest, ViewRigSerializesUnderTheManifestNames) {
  const nlohmann::json j = ToJson(GeneratedSetRig(2));
  EXPECT_EQ(j, nlohmann::json::parse(R"({"views": 2, "distance_m": 1.1, "elevation_deg": 55,
      "azimuth_offset_deg": 30, "distance": "fitted to the pile", "fit_margin": 1.15,
      "min_distance_m": 0.7, "max_distance_m": 1.6})"));
  ViewRig fixed;
  fixed.distance_m = 0.9;
  const ViewRig back = FromJson<ViewRig>(ToJson(fixed), "manifest.json: render");
  EXPECT_FALSE(back.fit_to_scene);
  EXPECT_EQ(back.distance_m, 0.9);
  EXPECT_EQ(back.num_views, 3);
  nlohmann::json bad = j;
  bad["distance"] = "near";
  try {
    FromJson<ViewRig>(bad, "manifest.json: render");
    ADD_FAILURE() << "no throw for an unknown distance rule";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("render.distance"), std::string::npos) << e.what();
  }
}

// +z_C points at the target, +y_C has a downward component, the frame is right-handed.
TEST(CameraTest, LookAtIsOpenCvConvention) {
  const Eigen::Vector3d eye(0.5, -0.7, 0.9), target(0.05, 0.02, 0.1), up(0, 0, 1);
  const Eigen::Isometry3d X_WC = LookAt(eye, target, up);
  const Eigen::Matrix3d R = X_WC.linear();
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  EXPECT_NEAR((R.col(2) - (target - eye).normalized()).norm(), 0, 1e-12);
  EXPECT_LT(R.col(1).dot(up), 0);           // image down is world down
  EXPECT_NEAR(R.col(0).dot(up), 0, 1e-12);  // image rows are horizontal
  // The target projects to the principal point.
  CameraView view;
  view.X_WC = X_WC;
  double depth = 0;
  const Eigen::Vector2d uv = ProjectToPixel(view, target, &depth);
  EXPECT_NEAR(uv.x(), 319.5, 1e-9);
  EXPECT_NEAR(uv.y(), 239.5, 1e-9);
  EXPECT_NEAR(depth, (target - eye).norm(), 1e-12);
  // A point above the target appears higher in the image (smaller v).
  EXPECT_LT(ProjectToPixel(view, target + 0.05 * up).y(), 239.5);
}

TEST(CameraTest, LookAtRejectsDegenerateInput) {
  EXPECT_THROW(LookAt({0, 0, 1}, {0, 0, 1}, {0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(LookAt({0, 0, 1}, {0, 0, 0}, {0, 0, 1}), std::invalid_argument);
}

// The pile centre ignores the table; the default rig circles it at the configured
// distance and elevation, azimuths 360/K apart, every camera looking at it.
TEST(CameraTest, DefaultRigCirclesThePile) {
  Scene scene;
  scene.objects.push_back(test::MakeTable());
  scene.objects.push_back(test::MakeBox("a", {0.1, 0.1, 0.1}, {0.1, 0.0, 0.05}));
  scene.objects.push_back(test::MakeBox("b", {0.1, 0.1, 0.1}, {-0.1, 0.2, 0.05}));
  const Eigen::Vector3d centre = PileCentre(scene);
  EXPECT_NEAR((centre - Eigen::Vector3d(0, 0.1, 0.05)).norm(), 0, 1e-12);
  for (int K : {1, 3, 5}) {
    ViewRig rig;
    rig.num_views = K;
    const std::vector<CameraView> views = DefaultViews(scene, rig);
    ASSERT_EQ(views.size(), static_cast<std::size_t>(K));
    std::vector<double> azimuths;
    for (const CameraView& view : views) {
      const Eigen::Vector3d offset = view.X_WC.translation() - centre;
      EXPECT_NEAR(offset.norm(), rig.distance_m, 1e-12);
      EXPECT_NEAR(std::asin(offset.z() / offset.norm()) * 180 / M_PI, rig.elevation_deg, 1e-9);
      const Eigen::Vector2d uv = ProjectToPixel(view, centre);
      EXPECT_NEAR(uv.x(), 319.5, 1e-9);
      EXPECT_NEAR(uv.y(), 239.5, 1e-9);
      azimuths.push_back(std::atan2(offset.y(), offset.x()) * 180 / M_PI);
    }
    for (int k = 1; k < K; ++k) {
      const double step = std::remainder(azimuths[k] - azimuths[k - 1], 360.0);
      EXPECT_NEAR(std::remainder(step - 360.0 / K, 360.0), 0, 1e-9);
    }
  }
  // Zero views is allowed (no rendering); negative counts are not.
  ViewRig none;
  none.num_views = 0;
  EXPECT_TRUE(DefaultViews(scene, none).empty());
  ViewRig bad;
  bad.num_views = -1;
  try {
    DefaultViews(scene, bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("num_views must be in 0..999, got -1"), std::string::npos)
        << e.what();
  }
}

// Gravity along world -y: the rig's up follows -gravity.
TEST(CameraTest, DefaultRigFollowsGravity) {
  Scene scene;
  scene.gravity_W = {0, -9.81, 0};
  scene.objects.push_back(test::MakeBox("a", {0.1, 0.1, 0.1}, {0, 0, 0}));
  for (const CameraView& view : DefaultViews(scene, ViewRig{})) {
    EXPECT_NEAR(view.X_WC.translation().y() / 1.1, std::sin(55 * M_PI / 180), 1e-9);
    EXPECT_LT(view.X_WC.linear().col(1).y(), 0);
  }
}

// Projection and back-projection are inverse to each other.
TEST(CameraTest, ProjectBackProjectRoundTrip) {
  CameraView view;
  view.X_WC = LookAt({1, 0.3, 0.8}, {0, 0, 0}, {0, 0, 1});
  const Eigen::Vector3d p_W(0.1, -0.05, 0.07);
  double depth = 0;
  const Eigen::Vector2d uv = ProjectToPixel(view, p_W, &depth);
  EXPECT_NEAR((BackProjectToWorld(view, uv.x(), uv.y(), depth) - p_W).norm(), 0, 1e-12);
}

TEST(CameraTest, IntrinsicsDefaultsAndValidation) {
  const CameraIntrinsics k;
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_EQ(k.fx, 570.3);
  EXPECT_EQ(k.fy, 570.3);
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
  EXPECT_EQ(k.min_depth_m, 0.4);
  EXPECT_EQ(k.max_depth_m, 4.0);
  EXPECT_NO_THROW(k.Validate());
  CameraIntrinsics bad = k;
  bad.max_depth_m = 0.3;
  try {
    bad.Validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_depth_m 0.4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace supportbench
