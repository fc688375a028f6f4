// Sensor model: noise statistics against sigma(z), seeded replay, dropout rules.
#include "sim/render/sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/render/renderer.h"
#include "tests/render/render_test_util.h"

namespace supportbench {
namespace {

using test::MakeBox;
using test::TopDownView;

// A 4 m x 4 m floor whose top is z = 0, filling the view of a camera looking down.
Scene Floor(const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Scene scene;
  scene.objects.push_back(MakeBox("floor", {4, 4, 0.02}, {0, 0, -0.01}, q, true));
  return scene;
}

RenderedImages RenderTopDown(const Scene& scene, double height_m) {
  Renderer& renderer = SharedRenderer();
  renderer.SetScene(scene);
  return renderer.Render(TopDownView({0, 0, height_m}), kRenderDepth);
}

// Mean and standard deviation of noisy - clean over pixels valid in both.
struct Stats {
  double mean = 0, sigma = 0;
  std::size_t count = 0;
};
Stats NoiseStats(const RenderedImages& clean, const std::vector<float>& noisy) {
  double sum = 0, sum2 = 0;
  Stats s;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    if (noisy[i] <= 0 || clean.depth_m[i] <= 0) continue;
    const double e = noisy[i] - clean.depth_m[i];
    sum += e;
    sum2 += e * e;
    ++s.count;
  }
  s.mean = sum / s.count;
  s.sigma = std::sqrt(sum2 / s.count - s.mean * s.mean);
  return s;
}

TEST(SensorTest, SigmaModelIsNguyen2012) {
  const SensorOptions options;
  EXPECT_NEAR(AxialNoiseSigma(0.4, options), 0.0012, 1e-15);
  EXPECT_NEAR(AxialNoiseSigma(1.0, options), 0.0012 + 0.0019 * 0.36, 1e-15);
  EXPECT_NEAR(AxialNoiseSigma(3.0, options), 0.0012 + 0.0019 * 6.76, 1e-15);
}

// Raw mt19937_64 output mapped by hand: uniform in [0, 1), standard normal moments.
TEST(SensorTest, SeededRandomMoments) {
  SeededRandom random(7);
  double u_sum = 0, n_sum = 0, n_sum2 = 0;
  const int N = 200000;
  for (int i = 0; i < N; ++i) {
    const double u = random.Uniform01();
    ASSERT_TRUE(u >= 0 && u < 1);
    u_sum += u;
    const double n = random.Normal();
    n_sum += n;
    n_sum2 += n * n;
  }
  EXPECT_NEAR(u_sum / N, 0.5, 0.005);
  EXPECT_NEAR(n_sum / N, 0, 0.01);
  EXPECT_NEAR(n_sum2 / N, 1, 0.015);
  // The uniform is the engine's top 53 bits: the standard's 10000th output check.
  std::mt19937_64 engine(5489);
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
  SeededRandom first(5489);
  EXPECT_EQ(first.Uniform01(), static_cast<double>(std::mt19937_64(5489)() >> 11) * 0x1.0p-53);
}

// Over a plane at 1 m and 2 m, sigma is within 20 % of the model (quantization included).
TEST(SensorTest, NoiseSigmaOnPlanesMatchesModel) {
  SensorOptions options;
  options.seed = 11;
  for (double z : {1.0, 2.0}) {
    const RenderedImages clean = RenderTopDown(Floor(), z);
    const std::vector<float> noisy = ApplySensorModel(clean, CameraIntrinsics{}, options, 0);
    const Stats s = NoiseStats(clean, noisy);
    const double model = AxialNoiseSigma(z, options);
    EXPECT_GT(s.count, 300000u) << "almost every pixel is valid on a plane facing the camera";
    EXPECT_NEAR(s.sigma, model, 0.2 * model) << "z = " << z;
    EXPECT_NEAR(s.mean, 0, 0.05 * model) << "z = " << z;
    // Readings are whole millimetres.
    for (float d : noisy) {
      if (d > 0) {
        ASSERT_NEAR(d * 1000.0, std::round(d * 1000.0), 1e-3);
      }
    }
  }
}

// Same seed and view: identical; another seed or view: different. Noise off: exact.
TEST(SensorTest, SeededDeterminismAndNoiseOff) {
  const RenderedImages clean = RenderTopDown(Floor(), 1.0);
  SensorOptions options;
  options.seed = 3;
  const std::vector<float> a = ApplySensorModel(clean, CameraIntrinsics{}, options, 0);
  const std::vector<float> b = ApplySensorModel(clean, CameraIntrinsics{}, options, 0);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, ApplySensorModel(clean, CameraIntrinsics{}, options, 1));
  options.seed = 4;
  EXPECT_NE(a, ApplySensorModel(clean, CameraIntrinsics{}, options, 0));
  options.noise = false;
  EXPECT_EQ(ApplySensorModel(clean, CameraIntrinsics{}, options, 0), clean.depth_m);
}

// Outside 0.4-4 m nothing is read, with or without noise.
TEST(SensorTest, WorkingRange) {
  for (bool noise : {true, false}) {
    SensorOptions options;
    options.noise = noise;
    for (double z : {0.3, 4.5}) {
      const std::vector<float> depth =
          ApplySensorModel(RenderTopDown(Floor(), z), CameraIntrinsics{}, options, 0);
      std::size_t valid = 0;
      for (float d : depth) valid += d > 0;
      EXPECT_EQ(valid, 0u) << "z = " << z << ", noise " << noise;
    }
  }
}

// A plane at 85 degrees to the view ray is lost, at 60 degrees it is kept.
TEST(SensorTest, GrazingAnglesAreMissing) {
  SensorOptions options;
  for (double tilt_deg : {60.0, 85.0}) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX()));
    const RenderedImages clean = RenderTopDown(Floor(q), 1.0);
    // Only the pixels whose ray makes more than 80 degrees with the normal must go.
    std::size_t seen = 0, kept = 0, grazing_kept = 0;
    const std::vector<float> depth = ApplySensorModel(clean, CameraIntrinsics{}, options, 0);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (clean.depth_m[i] <= 0) continue;
      ++seen;
      kept += depth[i] > 0;
      if (clean.cos_incidence[i] < std::cos(80 * M_PI / 180)) grazing_kept += depth[i] > 0;
    }
    ASSERT_GT(seen, 1000u);
    EXPECT_EQ(grazing_kept, 0u);
    if (tilt_deg == 60.0) {
      EXPECT_GT(kept, seen * 9 / 10);
    } else {
      EXPECT_LT(kept, seen / 2);
    }
  }
}

// Around a box seen from above, the pixels at the top's rim are missing; inside, not.
TEST(SensorTest, DepthDiscontinuitiesAreMissing) {
  Scene scene = Floor();
  scene.objects.push_back(MakeBox("box", {0.2, 0.2, 0.2}, {0, 0, 0.1}));
  const RenderedImages clean = RenderTopDown(scene, 1.0);
  SensorOptions options;
  const std::vector<float> depth = ApplySensorModel(clean, CameraIntrinsics{}, options, 0);
  // The top (z = 0.2, depth 0.8) spans |u - cx| < 0.1 * fx / 0.8 = 71.3 px.
  const int v = 240;
  int rim_missing = 0;
  for (int u = 300; u < 640; ++u) {
    const std::size_t i = static_cast<std::size_t>(v) * 640 + u;
    const std::size_t right = i + 1;
    if (clean.depth_m[i] < 0.85 && clean.depth_m[right] > 0.85) {
      rim_missing += depth[i] == 0 && depth[right] == 0;
    }
  }
  EXPECT_EQ(rim_missing, 1);
  EXPECT_GT(depth[240 * 640 + 320], 0.7f);  // the top's centre is read
}

TEST(SensorTest, OptionsValidation) {
  SensorOptions options;
  options.grazing_max_deg = 0;
  try {
    options.Validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grazing_max_deg must be in (0, 90], got 0"),
              std::string::npos)
        << e.what();
  }
  options = SensorOptions{};
  options.quantization_m = -1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace supportbench
