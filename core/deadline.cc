#include "core/deadline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/check.h"

namespace supportbench {

Deadline Deadline::After(double limit_s) {
  ThrowUnless(limit_s == 0 || (std::isfinite(limit_s) && limit_s > 0 && limit_s <= kMaxLimit_s),
              "time limit", "0 (none) or in (0, 1e6] seconds", limit_s);
  Deadline d;
  if (limit_s == 0) return d;
  d.limited_ = true;
  d.limit_s_ = limit_s;
  d.start_ = Clock::now();
  d.end_ = d.start_ +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
  return d;
}

double Deadline::Remaining_s() const {
  if (!limited_) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::chrono::duration<double>(end_ - Clock::now()).count());
}

double Deadline::Elapsed_s() const {
  if (!limited_) return 0;
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

std::string SecondsText(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", seconds);
  return buf;
}

std::string Deadline::Describe() const {
  return limited_ ? "the time limit of " + SecondsText(limit_s_) + " s" : "no time limit";
}

DeadlineExceeded::DeadlineExceeded(const Deadline& deadline, const std::string& finished)
    : std::runtime_error("stopped at " + deadline.Describe() + " after " + finished),
      finished_(finished) {}

}  // namespace supportbench
