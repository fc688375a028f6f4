// Progress of a long command on stderr: one component for every command.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace supportbench {

// In-process runs (the Python bindings' progress callback): every change as (label, done,
// total), called with the progress lock held, from the thread that made the change.
using ProgressSink = std::function<void(const std::string& label, long done, long total)>;

// How a Progress shows itself. The defaults are the command line's; the clock, the writer and
// the heartbeat can be replaced, so that tests check lines without waiting on the wall clock.
struct ProgressOptions {
  using Clock = std::chrono::steady_clock;
  static constexpr double kPlainEvery_s = 10;  // off a terminal: a line at least this often
  static constexpr double kLiveEvery_s = 1;    // on a terminal: the live line redrawn this often
  static constexpr double kSilentFor_s = 2;    // off a terminal: nothing before this

  bool quiet = false;                      // nothing at all (`--quiet`)
  double plain_every_s = kPlainEvery_s;    // > 0; the silent start is min(kSilentFor_s, this)
  double live_every_s = kLiveEvery_s;      // > 0
  ProgressSink sink;                       // non-empty: every change to it, nothing printed
  std::optional<bool> terminal;            // nullopt: whether fd 2 is a terminal
  std::function<Clock::time_point()> now;  // empty: Clock::now
  // Where the text goes, one call per line (or per redraw of the live line), so that lines
  // never interleave with other output mid-way. Empty: one write(2) to fd 2 per call.
  std::function<void(const std::string& text)> write;
  // A thread of the Progress's own that calls Beat() when a line is due (joined by Done());
  // false: only Tick, Set and explicit Beat() calls print.
  bool heartbeat = true;
};

// Progress of `total` items (label: what is counted, "scenes").
//  * On a terminal: a live line, redrawn at most 10 times a second on changes and every
//    live_every_s while work runs, "\r[#######.......] scenes  12/24  1.3/s  0:09 elapsed  ETA
//    0:09"; Done() ends it with a newline, so what the command prints next starts on its own line.
//  * Elsewhere (pipes, nohup, Slurm logs): nothing during the silent start (quick commands stay
//    silent), then a plain line "scenes: 12/24 (50 %), 1.3/s, 0:09 elapsed, ETA 0:09" every
//    plain_every_s seconds, whether or not an item finished, and each time another 10 % is
//    done; a last line "scenes: 24/24 in 0:18" if anything was printed or the run outlasted
//    the silent start.
//  * The rate is the items done (skipped ones left out) over the time since construction;
//    below 1/s it reads "20 s each". Before the first item: "ETA unknown".
//  * With a sink: every change goes to the sink instead (no thread, nothing printed).
//  * quiet, or total <= 0: nothing at all.
// Tick, Skip, Set and Done are thread-safe (worker threads may call them).
class Progress {
 public:
  using Clock = ProgressOptions::Clock;
  Progress(std::string label, long total, ProgressOptions options = {});
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();  // calls Done()

  void Tick();          // one more done
  void Skip();          // one more done that needed no work (a resumed run): not in the rate
  void Set(long done);  // this many done
  // What the heartbeat does when due: the live line redrawn, or off a terminal a plain line
  // (past the silent start, plain_every_s after the last line). Tests call it by hand.
  void Beat();
  // Ends the line (terminal) or prints the last line (elsewhere), stops the heartbeat and
  // joins it; later changes are not shown. Idempotent.
  void Done();

 private:
  Clock::time_point Now() const;
  void Write(const std::string& text) const;
  void Changed();                              // with the lock held
  bool PlainDue(Clock::time_point now) const;  // with the lock held
  // With the lock held: the live line's redraw or a plain line, now, marked as printed.
  std::string Line(Clock::time_point now);
  void Draw(Clock::time_point now);  // with the lock held: Write(Line(now))
  void Heartbeat();                  // the thread's loop
  // "12/24 (50 %), 1.3/s, 0:09 elapsed, ETA 0:09" (separator ", "; the live line uses "  ").
  std::string Figures(const std::string& separator, Clock::time_point now) const;

  const std::string label_;
  const long total_;
  const ProgressOptions options_;
  const bool terminal_;
  const double silent_for_s_;
  bool finished_;  // quiet from the start, or Done() called
  mutable std::mutex mutex_;
  std::condition_variable wake_;  // Done() wakes the heartbeat
  long done_ = 0;
  long skipped_ = 0;
  Clock::time_point created_;
  Clock::time_point last_line_;  // the last line printed (or the live line drawn)
  long last_decile_ = 0;
  bool printed_ = false;
  std::thread heartbeat_;
};

// A Progress made on demand for (label, total) with fixed options, as the library's long
// loops take it (TableOptions::progress, ReplayOptions::progress).
using ProgressFactory = std::function<std::unique_ptr<Progress>(const std::string&, long)>;
ProgressFactory MakeProgressFactory(ProgressOptions options);

// "0:09", "12:05", "1:02:03".
std::string FormatDuration(double seconds);

}  // namespace supportbench
