// The median-derivative filter of the paper (§IV-B, eq. 4-5):
//   f_hat(k) = median(F_v(k)) - median(F_w(k)),  F_n(k) = {f(k), ..., f(k-n+1)},
// which stays near zero under noise and slow drift and shows a clear peak when an object falls
// into the securing hand; a fall is detected when f_hat exceeds F_max (F_max_units: in the
// sensor's filter units, newtons / WristSensorConfig::scale_N_per_unit).
//
// Warm-up (the paper leaves it open): while fewer than v samples exist f_hat is 0; from then on
// F_w holds all samples so far until there are w of them. A step is therefore seen as soon as
// more than half of F_v is past the step, provided more than half of F_w is still before it,
// i.e. a change is detected only after at least v/2 + 1 quiet samples; callers should start the
// sensor well before acting (w samples, about 3 s at 33 Hz, makes the filter exactly eq. 5).
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

namespace supportbench {

struct MedianFilterConfig {
  int v = 11;                // short window (samples)
  int w = 101;               // long window (samples), w > v
  double F_max_units = 0.2;  // F_max, the detection threshold in filter units (0.3 N at 1.5 N/unit)
  // Throws std::invalid_argument naming the offending value.
  void Validate() const;
};

// Median of a non-empty set (mean of the two middle values for an even count).
double Median(std::vector<double> values);

class MedianDerivativeFilter {
 public:
  explicit MedianDerivativeFilter(const MedianFilterConfig& config = {});

  // Adds f(k) and returns f_hat(k).
  double Push(double f);
  // Clears the history and the peak.
  void Reset();

  const MedianFilterConfig& config() const { return config_; }
  std::size_t count() const { return count_; }
  double last() const { return last_; }
  // Largest f_hat so far (the paper's MaxForceValue), and whether it exceeded F_max_units.
  double peak() const { return peak_; }
  bool detected() const { return first_detection_ >= 0; }
  // Sample index k (0-based) at which f_hat first exceeded F_max_units, or -1.
  long first_detection() const { return first_detection_; }

 private:
  MedianFilterConfig config_;
  std::deque<double> history_;  // the latest w samples, newest at the back
  std::size_t count_ = 0;
  double last_ = 0;
  double peak_ = 0;
  long first_detection_ = -1;
};

}  // namespace supportbench
