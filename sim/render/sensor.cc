#include "sim/render/sensor.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/check.h"
#include "core/format.h"

namespace supportbench {

void SensorOptions::Validate() const {
  ThrowUnless(sigma_base_m >= 0 && std::isfinite(sigma_base_m), "sensor options: sigma_base_m",
              "finite and >= 0", sigma_base_m);
  ThrowUnless(sigma_quadratic_per_m2 >= 0 && std::isfinite(sigma_quadratic_per_m2),
              "sensor options: sigma_quadratic_per_m2", "finite and >= 0", sigma_quadratic_per_m2);
  ThrowUnless(sigma_offset_m >= 0 && std::isfinite(sigma_offset_m),
              "sensor options: sigma_offset_m", "finite and >= 0", sigma_offset_m);
  ThrowUnless(discontinuity_jump_m >= 0 && std::isfinite(discontinuity_jump_m),
              "sensor options: discontinuity_jump_m", "finite and >= 0", discontinuity_jump_m);
  ThrowUnless(discontinuity_jump_per_m >= 0 && std::isfinite(discontinuity_jump_per_m),
              "sensor options: discontinuity_jump_per_m", "finite and >= 0",
              discontinuity_jump_per_m);
  ThrowUnless(quantization_m > 0 && quantization_m <= 0.1, "sensor options: quantization_m",
              "in (0, 0.1]", quantization_m);
  ThrowUnless(grazing_max_deg > 0 && grazing_max_deg <= 90, "sensor options: grazing_max_deg",
              "in (0, 90]", grazing_max_deg);
}

double AxialNoiseSigma(double depth_m, const SensorOptions& options) {
  const double d = depth_m - options.sigma_offset_m;
  return options.sigma_base_m + options.sigma_quadratic_per_m2 * d * d;
}

std::uint64_t ViewSeed(std::uint64_t seed, int view_index) {
  // SplitMix64 finaliser over seed and index, so neighbouring seeds give unrelated streams.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(view_index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SeededRandom::Normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller on u1 in (0, 1], u2 in [0, 1).
  const double u1 = 1.0 - Uniform01();
  const double u2 = Uniform01();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

std::vector<float> ApplySensorModel(const RenderedImages& clean, const CameraIntrinsics& intrinsics,
                                    const SensorOptions& options, int view_index) {
  options.Validate();
  const int W = clean.width, H = clean.height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  if (clean.depth_m.size() != n) {
    throw std::invalid_argument("sensor model: depth image has " +
                                std::to_string(clean.depth_m.size()) + " pixels, expected " +
                                std::to_string(W) + "x" + std::to_string(H));
  }
  const bool have_cos = clean.cos_incidence.size() == n;
  auto in_range = [&](double z) {
    return z >= intrinsics.min_depth_m && z <= intrinsics.max_depth_m;
  };
  std::vector<float> out(n, 0.0f);

  // Noise off: the clean depth, with only the working range applied.
  if (!options.noise) {
    for (std::size_t i = 0; i < n; ++i) {
      if (in_range(clean.depth_m[i])) out[i] = clean.depth_m[i];
    }
    return out;
  }

  // Noise on: dropout masks from the clean depth, then noise, quantization, range.
  const double cos_min = std::cos(options.grazing_max_deg * M_PI / 180.0);
  SeededRandom random(ViewSeed(options.seed, view_index));
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const double z = clean.depth_m[i];
      // One normal draw per pixel, whatever happens to it, so streams stay aligned.
      const double noise = random.Normal();
      if (z <= 0) continue;
      // Grazing angle: normal nearly perpendicular to the view ray.
      if (have_cos && clean.cos_incidence[i] < cos_min) continue;
      // Discontinuity: a 4-neighbour is background or jumps in depth.
      const double jump = options.discontinuity_jump_m + options.discontinuity_jump_per_m * z;
      bool edge = false;
      const int du[4] = {-1, 1, 0, 0}, dv[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4 && !edge; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || uu >= W || vv < 0 || vv >= H) continue;
        const double zn = clean.depth_m[static_cast<std::size_t>(vv) * W + uu];
        edge = zn <= 0 || std::abs(zn - z) > jump;
      }
      if (edge) continue;
      // Axial noise, quantization, working range.
      const double noisy = z + AxialNoiseSigma(z, options) * noise;
      const double quantized = std::round(noisy / options.quantization_m) * options.quantization_m;
      if (in_range(quantized)) out[i] = static_cast<float>(quantized);
    }
  }
  return out;
}

}  // namespace supportbench
