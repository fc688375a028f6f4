#include "robot/median_filter.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace supportbench {

void MedianFilterConfig::Validate() const {
  ThrowUnless(v >= 1, "MedianFilterConfig: v", ">= 1", v);
  ThrowUnless(w > v, "MedianFilterConfig: w", "> v = " + std::to_string(v), w);
  ThrowUnless(F_max_units > 0, "MedianFilterConfig: F_max_units", "> 0", F_max_units);
}

double Median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("Median: empty set");
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

MedianDerivativeFilter::MedianDerivativeFilter(const MedianFilterConfig& config) : config_(config) {
  config_.Validate();
}

double MedianDerivativeFilter::Push(double f) {
  // Keep the latest w samples.
  history_.push_back(f);
  if (history_.size() > static_cast<size_t>(config_.w)) history_.pop_front();
  const long k = static_cast<long>(count_++);

  // Warm-up: no output until F_v is full; F_w grows up to w samples.
  if (history_.size() < static_cast<size_t>(config_.v)) {
    last_ = 0;
    return last_;
  }
  const std::vector<double> short_window(history_.end() - config_.v, history_.end());
  const std::vector<double> long_window(history_.begin(), history_.end());
  last_ = Median(short_window) - Median(long_window);

  // Track the peak and the first crossing of F_max_units.
  peak_ = std::max(peak_, last_);
  if (first_detection_ < 0 && last_ > config_.F_max_units) first_detection_ = k;
  return last_;
}

void MedianDerivativeFilter::Reset() {
  history_.clear();
  count_ = 0;
  last_ = 0;
  peak_ = 0;
  first_detection_ = -1;
}

}  // namespace supportbench
