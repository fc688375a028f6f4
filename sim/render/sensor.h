// Depth sensor model for structured-light cameras (Kinect / Xtion class): axial noise
// sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 m (Nguyen, Izadi, Lovell 2012), quantization to
// 1 mm, missing readings (0) at depth discontinuities, at grazing angles and outside the
// working range. Seeded; random draws come from std::mt19937_64's raw output mapped to
// uniform and normal values here, so a seed replays identically with any standard library.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/random.h"
#include "scenes/camera.h"
#include "sim/render/renderer.h"

namespace supportbench {

struct SensorOptions {
  bool noise = true;       // false: clean depth (only the working range applies)
  std::uint64_t seed = 0;  // mixed with the view index, see ViewSeed
  // Axial noise sigma(z) = sigma_base_m + sigma_quadratic_per_m2 * (z - sigma_offset_m)^2.
  double sigma_base_m = 0.0012;
  double sigma_quadratic_per_m2 = 0.0019;
  double sigma_offset_m = 0.4;
  double quantization_m = 0.001;  // readings are multiples of this
  // A pixel is missing if a 4-neighbour is background or differs in depth by more than
  // discontinuity_jump_m + discontinuity_jump_per_m * z.
  double discontinuity_jump_m = 0.01;
  double discontinuity_jump_per_m = 0.02;
  // A pixel is missing if the angle between surface normal and view ray exceeds this.
  double grazing_max_deg = 80;

  // Throws std::invalid_argument naming the field and value if not usable.
  void Validate() const;
};

// sigma(z) of the axial noise in metres.
double AxialNoiseSigma(double depth_m, const SensorOptions& options);

// Seed of one view's generator: a SplitMix64 mix of the sensor seed and the view index.
std::uint64_t ViewSeed(std::uint64_t seed, int view_index);

// Uniform and standard normal draws from std::mt19937_64's raw 64-bit output.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return ::supportbench::Uniform01(engine_); }
  // Standard normal by Box-Muller; the second value of each pair is kept for the next call.
  double Normal();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// Applies the sensor model to clean rendered depth (RenderedImages::depth_m and
// cos_incidence; cos_incidence may be empty, then no grazing-angle dropout). Returns depth
// in metres, row-major, 0 = no reading; with noise on, values are multiples of
// quantization_m. `view_index` selects the view's random stream (ViewSeed).
std::vector<float> ApplySensorModel(const RenderedImages& clean, const CameraIntrinsics& intrinsics,
                                    const SensorOptions& options, int view_index);

}  // namespace supportbench
