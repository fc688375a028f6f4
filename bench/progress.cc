// Progress lines on stderr: the live line on a terminal, plain lines in logs, a heartbeat.
#include "bench/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace supportbench {

namespace {

// Seconds as the clock's duration.
ProgressOptions::Clock::duration Duration(double seconds) {
  return std::chrono::duration_cast<ProgressOptions::Clock::duration>(
      std::chrono::duration<double>(seconds));
}

// The options, checked: the periods must be positive (a zero period would spin the heartbeat).
ProgressOptions Checked(ProgressOptions options) {
  if (!(options.plain_every_s > 0) || !(options.live_every_s > 0)) {
    throw std::invalid_argument("progress: plain_every_s and live_every_s must be > 0, got " +
                                std::to_string(options.plain_every_s) + " and " +
                                std::to_string(options.live_every_s));
  }
  return options;
}

// All of `text` to fd 2 in as few write(2) calls as the kernel allows (one, for a line).
void WriteToStderr(const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(2, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // stderr closed or full: progress is not worth failing for
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string FormatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

Progress::Progress(std::string label, long total, ProgressOptions options)
    : label_(std::move(label)),
      total_(total),
      options_(Checked(std::move(options))),
      terminal_(!options_.sink && (options_.terminal ? *options_.terminal : ::isatty(2) == 1)),
      silent_for_s_(std::min(ProgressOptions::kSilentFor_s, options_.plain_every_s)),
      // A sink sees every change (even of an empty total); stderr only a positive total.
      finished_(options_.sink ? false : options_.quiet || total <= 0),
      created_(Now()),
      last_line_(created_) {
  if (!finished_ && !options_.sink && options_.heartbeat) {
    heartbeat_ = std::thread([this] { Heartbeat(); });
  }
}

Progress::~Progress() { Done(); }

Progress::Clock::time_point Progress::Now() const {
  return options_.now ? options_.now() : Clock::now();
}

void Progress::Write(const std::string& text) const {
  if (options_.write) {
    options_.write(text);
  } else {
    WriteToStderr(text);
  }
}

void Progress::Tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  ++done_;
  Changed();
}

void Progress::Skip() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  ++done_;
  ++skipped_;
  Changed();
}

void Progress::Set(long done) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  done_ = done;
  Changed();
}

std::string Progress::Figures(const std::string& separator, Clock::time_point now) const {
  const double elapsed_s = std::chrono::duration<double>(now - created_).count();
  std::string out = std::to_string(done_) + "/" + std::to_string(total_);
  if (separator != "  ") out += " (" + std::to_string(100 * done_ / total_) + " %)";
  // The rate of the items that needed work, over the whole run so far.
  const long worked = done_ - skipped_;
  const double rate = worked > 0 && elapsed_s > 0 ? worked / elapsed_s : 0.0;
  if (rate > 0) {
    char text[32];
    if (rate >= 10) {
      std::snprintf(text, sizeof(text), "%.0f/s", rate);
    } else if (rate >= 1) {
      std::snprintf(text, sizeof(text), "%.2g/s", rate);
    } else {
      std::snprintf(text, sizeof(text), "%.2g s each", 1 / rate);
    }
    out += separator + text;
  }
  out += separator + FormatDuration(elapsed_s) + " elapsed";
  if (done_ < total_) {
    out +=
        separator + (rate > 0 ? "ETA " + FormatDuration((total_ - done_) / rate) : "ETA unknown");
  }
  return out;
}

bool Progress::PlainDue(Clock::time_point now) const {
  return now - created_ >= Duration(silent_for_s_) &&
         now - last_line_ >= Duration(options_.plain_every_s);
}

std::string Progress::Line(Clock::time_point now) {
  last_line_ = now;
  last_decile_ = 10 * std::clamp(done_, 0L, total_) / total_;
  printed_ = true;
  if (terminal_) {
    const int width = 30;
    const int filled = static_cast<int>(width * std::clamp(done_, 0L, total_) / total_);
    return "\r[" + std::string(filled, '#') + std::string(width - filled, '.') + "] " + label_ +
           "  " + Figures("  ", now) + "\033[K";
  }
  return label_ + ": " + Figures(", ", now) + "\n";
}

void Progress::Draw(Clock::time_point now) { Write(Line(now)); }

void Progress::Changed() {
  if (options_.sink) {
    options_.sink(label_, done_, total_);
    return;
  }
  const Clock::time_point now = Now();
  if (terminal_) {
    // At most 10 redraws a second, but always the first and the last.
    if (printed_ && done_ < total_ && now - last_line_ < Duration(0.1)) return;
    Draw(now);
    return;
  }
  // A log: a line when one is due or another 10 % is done, past the silent start; the last
  // line is Done()'s.
  const long decile = 10 * std::clamp(done_, 0L, total_) / total_;
  const bool past_silence = now - created_ >= Duration(silent_for_s_);
  if (done_ < total_ && past_silence && (PlainDue(now) || decile > last_decile_)) Draw(now);
}

void Progress::Beat() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || options_.sink) return;
  const Clock::time_point now = Now();
  const bool due = terminal_ ? now - last_line_ >= Duration(options_.live_every_s) : PlainDue(now);
  if (due) Draw(now);
}

void Progress::Heartbeat() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!finished_) {
    // The next line is due a period after the last one (and, in a log, after the silent start).
    const Clock::time_point due = terminal_
                                      ? last_line_ + Duration(options_.live_every_s)
                                      : std::max(created_ + Duration(silent_for_s_),
                                                 last_line_ + Duration(options_.plain_every_s));
    const Clock::time_point now = Now();
    if (now < due) {
      wake_.wait_for(lock, due - now);
      continue;
    }
    Draw(now);
  }
}

void Progress::Done() {
  std::thread heartbeat;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    heartbeat = std::move(heartbeat_);  // joined once, by whichever call gets it
    if (!finished_) {
      finished_ = true;
      const Clock::time_point now = Now();
      // A log gets the last line of any run that printed or outlasted the silent start.
      const bool shown =
          !options_.sink && (printed_ || (!terminal_ && now - created_ >= Duration(silent_for_s_)));
      if (shown && terminal_) {
        Write(Line(now) + "\n");  // the final figures, and the line ended: one write
      } else if (shown) {
        Write(label_ + ": " + std::to_string(done_) + "/" + std::to_string(total_) + " in " +
              FormatDuration(std::chrono::duration<double>(now - created_).count()) + "\n");
      }
    }
  }
  wake_.notify_all();
  if (heartbeat.joinable()) heartbeat.join();
}

ProgressFactory MakeProgressFactory(ProgressOptions options) {
  return [options = std::move(options)](const std::string& label, long total) {
    return std::make_unique<Progress>(label, total, options);
  };
}

}  // namespace supportbench
