// The median-derivative filter (eq. 4-5) on synthetic signals: steps are detected within v
// samples, slow drift and sensor noise are not.
#include "robot/median_filter.h"

#include <gtest/gtest.h>

#include <random>

#include "robot/wrist_sensor.h"

namespace supportbench {
namespace {

TEST(MedianFilter, Median) {
  EXPECT_EQ(Median({3, 1, 2}), 2);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(Median({7}), 7);
  EXPECT_THROW(Median({}), std::invalid_argument);
}

TEST(MedianFilter, ConstantSignalIsZero) {
  MedianDerivativeFilter filter;
  for (int k = 0; k < 300; ++k) EXPECT_EQ(filter.Push(6.0), 0.0);
  EXPECT_FALSE(filter.detected());
}

// A step larger than F_max_units after a full long window is detected within v samples, at
// sample v/2 + 1 after the step, and f_hat then equals the step height.
TEST(MedianFilter, StepIsDetectedWithinVSamples) {
  const MedianFilterConfig config;  // v = 11, w = 101, F_max_units = 0.2
  for (double step : {0.21, 0.3, 1.0, 5.0}) {
    MedianDerivativeFilter filter(config);
    const int k_step = 200;
    for (int k = 0; k < k_step; ++k) filter.Push(4.0);
    double f_hat = 0;
    for (int k = k_step; k < k_step + config.v; ++k) f_hat = filter.Push(4.0 + step);
    ASSERT_TRUE(filter.detected()) << "step " << step;
    EXPECT_EQ(filter.first_detection() - k_step, config.v / 2);
    EXPECT_LT(filter.first_detection() - k_step, config.v);
    EXPECT_DOUBLE_EQ(f_hat, step);
    EXPECT_DOUBLE_EQ(filter.peak(), step);
  }
}

// A step below F_max_units is not a fall, and a downward step (an object leaving the hand) is not
// either.
TEST(MedianFilter, SmallAndNegativeStepsAreNotDetected) {
  for (double step : {0.19, -1.0}) {
    MedianDerivativeFilter filter;
    for (int k = 0; k < 200; ++k) filter.Push(4.0);
    for (int k = 0; k < 200; ++k) filter.Push(4.0 + step);
    EXPECT_FALSE(filter.detected()) << "step " << step;
  }
}

// A slow ramp r per sample gives f_hat = (w - v) / 2 * r = 45 r once the long window is full:
// 0.1 units/s at 33 Hz (r = 0.003) stays at 0.136 < F_max_units, for as long as it lasts.
TEST(MedianFilter, SlowDriftIsNotDetected) {
  MedianDerivativeFilter filter;
  const double r = 0.1 / 33.0;
  double f_hat = 0;
  for (int k = 0; k < 3300; ++k) f_hat = filter.Push(2.0 + r * k);
  EXPECT_FALSE(filter.detected());
  EXPECT_NEAR(f_hat, 45 * r, 1e-9);
  EXPECT_LT(filter.peak(), 0.2);
  // The same ramp at 0.2 units/s would cross F_max_units: drift up to about 0.14 units/s is tolerated.
  MedianDerivativeFilter fast;
  for (int k = 0; k < 330; ++k) fast.Push(2.0 * 0.2 / 33.0 * k);
  EXPECT_TRUE(fast.detected());
}

// sigma = 0.05 N of white noise alone (taken as filter units, i.e. scale 1, the worst case)
// stays below F_max_units over 10 minutes at 33 Hz; so does noise on top of a step's far side.
TEST(MedianFilter, NoiseAloneIsNotDetected) {
  std::mt19937_64 rng(3);
  MedianDerivativeFilter filter;
  for (int k = 0; k < 20000; ++k) filter.Push(6.0 + 0.05 * StandardNormal(rng));
  EXPECT_FALSE(filter.detected());
  EXPECT_LT(filter.peak(), 0.2);
  std::printf("noise sigma 0.05: peak f_hat %.4f over 20000 samples\n", filter.peak());

  // A 0.33-unit step (a 0.05 kg catch at scale 1.5 N/unit) in the same noise is still seen.
  MedianDerivativeFilter step;
  for (int k = 0; k < 200; ++k) step.Push(6.0 + 0.05 * StandardNormal(rng));
  for (int k = 0; k < 11; ++k) step.Push(6.33 + 0.05 * StandardNormal(rng));
  EXPECT_TRUE(step.detected());
}

// Warm-up: no output before v samples; with fewer than w samples F_w is all samples so far, so
// a step after at least v quiet samples is still detected.
TEST(MedianFilter, WarmUp) {
  MedianDerivativeFilter filter;
  for (int k = 0; k < 10; ++k) EXPECT_EQ(filter.Push(k == 0 ? 100.0 : 1.0), 0.0);
  filter.Reset();
  for (int k = 0; k < 11; ++k) filter.Push(1.0);
  for (int k = 0; k < 11; ++k) filter.Push(2.0);
  EXPECT_TRUE(filter.detected());
  EXPECT_EQ(filter.first_detection(), 16);
}

TEST(MedianFilter, ConfigIsValidated) {
  const auto message = [](MedianFilterConfig c) {
    try {
      c.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({0, 101, 0.2}).find("v must be >= 1, got 0"), std::string::npos);
  EXPECT_NE(message({11, 11, 0.2}).find("w must be > v = 11, got 11"), std::string::npos);
  EXPECT_NE(message({11, 101, 0}).find("F_max_units must be > 0, got 0"), std::string::npos);
  EXPECT_THROW(MedianDerivativeFilter({5, 3, 0.2}), std::invalid_argument);
}

}  // namespace
}  // namespace supportbench
