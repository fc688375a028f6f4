// A time budget for long computations: the ground truth by removal, settling
// and the sea strategy carry one in their options structs. The work checks it at natural
// boundaries (a simulation step, a removal, a settle round, an LP solve) and, once it has
// passed, throws DeadlineExceeded saying what had finished; the caller then writes nothing.
// A value type: copies share the same instant, so one budget covers every stage of a command.
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>

namespace supportbench {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  // The largest limit accepted: about 11.6 days.
  static constexpr double kMaxLimit_s = 1e6;

  // No limit: Passed() is always false.
  Deadline() = default;
  // `limit_s` seconds from now; 0 means no limit. Throws std::invalid_argument
  // ("time limit must be 0 (none) or in (0, 1e6] seconds, got -1") for anything else.
  static Deadline After(double limit_s);

  bool limited() const { return limited_; }
  // The limit it was made with, seconds (0 when unlimited).
  double limit_s() const { return limit_s_; }
  bool Passed() const { return limited_ && Clock::now() >= end_; }
  // Seconds left (never negative); +infinity when unlimited.
  double Remaining_s() const;
  // Seconds since the deadline was made (0 when unlimited).
  double Elapsed_s() const;
  // "the time limit of 60 s"
  std::string Describe() const;

 private:
  bool limited_ = false;
  double limit_s_ = 0;
  Clock::time_point start_{};
  Clock::time_point end_{};
};

// A number of seconds as a message shows it: "%g" ("60", "0.5", "1e-06").
std::string SecondsText(double seconds);

// Thrown when a deadline has passed. what(): "stopped at the time limit of 60 s after 812 of
// 2001 runs"; finished(): the part after "after" ("812 of 2001 runs"), for callers that
// phrase the limit their own way (a command line names its flag).
class DeadlineExceeded : public std::runtime_error {
 public:
  DeadlineExceeded(const Deadline& deadline, const std::string& finished);
  const std::string& finished() const { return finished_; }

 private:
  std::string finished_;
};

// Throws DeadlineExceeded(deadline, finished()) if the deadline has passed; `finished` is
// called only then, so building its text costs nothing on the common path.
template <typename Finished>
void ThrowIfPassed(const Deadline& deadline, Finished&& finished) {
  if (deadline.Passed()) throw DeadlineExceeded(deadline, finished());
}

}  // namespace supportbench
