// Progress: the lines a log and a terminal get, on a clock the test moves (no wall-clock
// asserts), the heartbeat thread's line while no item finishes, and whole lines from many
// threads.
#include "bench/progress.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using Clock = ProgressOptions::Clock;

// A clock the test moves by hand, and every text a Progress wrote, one entry per write.
struct Fixture {
  Clock::time_point t0 = Clock::now();
  double now_s = 0;
  std::vector<std::string> writes;

  ProgressOptions Options(bool terminal) {
    ProgressOptions o;
    o.terminal = terminal;
    o.heartbeat = false;  // Beat() by hand
    o.now = [this] {
      return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(now_s));
    };
    o.write = [this](const std::string& text) { writes.push_back(text); };
    return o;
  }
  std::string Take() {
    std::string all;
    for (const std::string& w : writes) all += w;
    writes.clear();
    return all;
  }
};

TEST(ProgressTest, DurationsReadAsClockTimes) {
  EXPECT_EQ(FormatDuration(9.4), "0:09");
  EXPECT_EQ(FormatDuration(725), "12:05");
  EXPECT_EQ(FormatDuration(3723), "1:02:03");
  EXPECT_EQ(FormatDuration(-1), "0:00");
}

// In a log: silent for the first 2 s; then, with no item done, a heartbeat line every 10 s
// with the elapsed time and "ETA unknown"; a line at each new 10 %; the rate and ETA from the
// items done so far; the last line on Done(), and nothing after it.
TEST(ProgressTest, LogsGetALineEveryPeriodEvenWithoutFinishedItems) {
  Fixture f;
  Progress p("scenes", 4, f.Options(/*terminal=*/false));
  f.now_s = 1.5;
  p.Beat();
  EXPECT_EQ(f.Take(), "") << "the silent start";
  f.now_s = 9.9;
  p.Beat();
  EXPECT_EQ(f.Take(), "") << "not due yet";
  f.now_s = 10.2;
  p.Beat();
  EXPECT_EQ(f.Take(), "scenes: 0/4 (0 %), 0:10 elapsed, ETA unknown\n");
  f.now_s = 12;
  p.Tick();  // 25 %: a line, the rate of one scene in 12 s
  EXPECT_EQ(f.Take(), "scenes: 1/4 (25 %), 12 s each, 0:12 elapsed, ETA 0:36\n");
  f.now_s = 21.9;
  p.Beat();
  EXPECT_EQ(f.Take(), "") << "10 s after the last line, not after the last heartbeat";
  f.now_s = 22;
  p.Beat();
  EXPECT_EQ(f.Take(), "scenes: 1/4 (25 %), 22 s each, 0:22 elapsed, ETA 1:06\n");
  f.now_s = 24;
  p.Tick();
  p.Tick();
  EXPECT_EQ(f.Take(),
            "scenes: 2/4 (50 %), 12 s each, 0:24 elapsed, ETA 0:24\n"
            "scenes: 3/4 (75 %), 8 s each, 0:24 elapsed, ETA 0:08\n");
  f.now_s = 30;
  p.Done();
  EXPECT_EQ(f.writes, std::vector<std::string>{"scenes: 3/4 in 0:30\n"}) << "one write per line";
  f.Take();
  p.Tick();
  p.Beat();
  p.Done();
  EXPECT_EQ(f.Take(), "") << "nothing after Done()";
}

// A quick run in a log prints nothing; a resumed run's skipped items count as done but not in
// the rate; a rate of 1/s or more reads as items per second.
TEST(ProgressTest, QuickRunsAreSilentAndSkippedItemsAreNotARate) {
  Fixture f;
  {
    Progress quick("scenes", 3, f.Options(false));
    f.now_s = 0.5;
    for (int i = 0; i < 3; ++i) quick.Tick();
  }
  EXPECT_EQ(f.Take(), "");
  f.now_s = 0;
  Progress p("scenes", 20, f.Options(false));
  for (int i = 0; i < 10; ++i) p.Skip();
  EXPECT_EQ(f.Take(), "") << "the silent start";
  f.now_s = 2.4;
  p.Tick();  // one scene of work in 2.4 s, whatever the skipped ten
  EXPECT_EQ(f.Take(), "scenes: 11/20 (55 %), 2.4 s each, 0:02 elapsed, ETA 0:22\n");
  f.now_s = 12.3;
  p.Beat();
  EXPECT_EQ(f.Take(), "");
  f.now_s = 12.6;
  p.Beat();
  EXPECT_EQ(f.Take(), "scenes: 11/20 (55 %), 13 s each, 0:13 elapsed, ETA 1:53\n");
  f.now_s = 13;
  Progress fast("things", 1000, f.Options(false));
  f.now_s = 15;
  for (int i = 0; i < 150; ++i) fast.Tick();  // a line at 10 %, none at 150
  EXPECT_EQ(f.Take(), "things: 100/1000 (10 %), 50/s, 0:02 elapsed, ETA 0:18\n");
}

// The live line's 30-character bar with `filled` of it done.
std::string Bar(int filled) { return std::string(filled, '#') + std::string(30 - filled, '.'); }

// On a terminal: the live line, redrawn by the heartbeat every second while nothing
// changes, and ended with a newline in the same write as its last redraw.
TEST(ProgressTest, TerminalsGetALiveLineRedrawnEverySecond) {
  Fixture f;
  Progress p("scenes", 4, f.Options(/*terminal=*/true));
  f.now_s = 0.5;
  p.Beat();
  EXPECT_EQ(f.Take(), "") << "nothing to redraw before the first second";
  f.now_s = 1;
  p.Beat();
  EXPECT_EQ(f.Take(), "\r[" + Bar(0) + "] scenes  0/4  0:01 elapsed  ETA unknown\033[K");
  f.now_s = 2;
  p.Tick();
  EXPECT_EQ(f.Take(), "\r[" + Bar(7) + "] scenes  1/4  2 s each  0:02 elapsed  ETA 0:06\033[K");
  f.now_s = 2.05;
  p.Tick();
  EXPECT_EQ(f.Take(), "") << "at most 10 redraws a second";
  f.now_s = 3.05;
  p.Beat();
  EXPECT_NE(f.Take().find("] scenes  2/4  1.5 s each  0:03 elapsed  ETA 0:03"), std::string::npos);
  f.now_s = 4;
  p.Done();
  ASSERT_EQ(f.writes.size(), 1u);
  EXPECT_EQ(f.writes[0],
            "\r[" + Bar(15) + "] scenes  2/4  2 s each  0:04 elapsed  ETA 0:04\033[K\n");
}

// With a sink, every Tick and Set reaches it with the label and total, in order, from any
// thread (the sink runs under the progress lock), and nothing is printed; quiet: nothing.
TEST(ProgressTest, SinkGetsEveryChangeAndQuietNothing) {
  std::vector<std::tuple<std::string, long, long>> calls;
  {
    ProgressOptions o;
    o.sink = [&calls](const std::string& label, long done, long total) {
      calls.emplace_back(label, done, total);
    };
    o.write = [](const std::string& text) { ADD_FAILURE() << "printed " << text; };
    Progress progress("scenes", 40, o);
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t) {
      workers.emplace_back([&progress] {
        for (int i = 0; i < 10; ++i) progress.Tick();
      });
    }
    for (std::thread& w : workers) w.join();
    progress.Set(7);
  }
  ASSERT_EQ(calls.size(), 41u);
  for (long k = 0; k < 40; ++k)
    EXPECT_EQ(calls[k], std::make_tuple(std::string("scenes"), k + 1, 40L));
  EXPECT_EQ(calls.back(), std::make_tuple(std::string("scenes"), 7L, 40L));

  Fixture f;
  ProgressOptions o = f.Options(false);
  o.quiet = true;
  Progress quiet("scenes", 4, o);
  f.now_s = 30;
  quiet.Tick();
  quiet.Beat();
  quiet.Done();
  EXPECT_EQ(f.Take(), "");
}

// The heartbeat thread (a 10 ms period) prints while the work is stuck in its first item: the
// worker waits on a latch that the test opens only after a heartbeat line came.
TEST(ProgressTest, TheHeartbeatPrintsWhileNoItemFinishes) {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> lines;
  bool open = false;
  ProgressOptions o;
  o.terminal = false;
  o.plain_every_s = 0.01;
  o.write = [&](const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex);
    lines.push_back(text);
    changed.notify_all();
  };
  {
    Progress p("scenes", 2, o);
    std::thread worker([&] {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return open; });
      lock.unlock();
      p.Tick();
      p.Tick();
    });
    std::string first;
    {
      std::unique_lock<std::mutex> lock(mutex);
      // A generous safety limit, not a timing assert: the line is due after 10 ms.
      changed.wait_for(lock, std::chrono::seconds(60), [&] { return !lines.empty(); });
      if (!lines.empty()) first = lines[0];
      open = true;  // the worker goes on either way
      changed.notify_all();
    }
    worker.join();
    EXPECT_TRUE(std::regex_match(
        first, std::regex("scenes: 0/2 \\(0 %\\), [0-9:]+ elapsed, ETA unknown\n")))
        << "the first line, before any item finished: '" << first << "'";
  }
  EXPECT_TRUE(std::regex_match(lines.back(), std::regex("scenes: 2/2 in [0-9:]+\n")))
      << lines.back();
}

// What `fn` writes to stderr (fd 2 sent to a file meanwhile: not a terminal, as in a log).
template <typename Fn>
std::string StderrOf(Fn fn) {
  const std::string path = ::testing::TempDir() + "progress_stderr.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  FILE* file = std::fopen(path.c_str(), "w");
  ::dup2(::fileno(file), 2);
  fn();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::fclose(file);
  return ReadTextFile(path);
}

// Four workers ticking while the heartbeat (10 ms) and other stderr output run: fd 2 gets
// whole lines only, each a progress line or the other output's.
TEST(ProgressTest, ManyThreadsAndTheHeartbeatWriteWholeLines) {
  const std::string log = StderrOf([] {
    ProgressOptions o;
    o.terminal = false;
    o.plain_every_s = 0.01;
    Progress p("things", 200, o);
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t) {
      workers.emplace_back([&p, t] {
        for (int i = 0; i < 50; ++i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          p.Tick();
          if (i % 10 == 0) {
            const std::string line = "worker " + std::to_string(t) + " note\n";
            if (::write(2, line.data(), line.size()) < 0) ADD_FAILURE() << "write failed";
          }
        }
      });
    }
    for (std::thread& w : workers) w.join();
  });
  const std::regex whole(
      "things: [0-9]+/200 \\([0-9]+ %\\)(, [0-9.]+(/s| s each))?, [0-9:]+ elapsed(, ETA "
      "([0-9:]+|unknown))?|things: 200/200 in [0-9:]+|worker [0-3] note");
  std::istringstream in(log);
  int lines = 0, notes = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    EXPECT_TRUE(std::regex_match(line, whole)) << "line " << lines << ": " << line;
    notes += line.rfind("worker ", 0) == 0;
  }
  EXPECT_EQ(notes, 20);
  EXPECT_GT(lines, notes) << log;  // the run outlasts the 10 ms silent start
  EXPECT_EQ(log.back(), '\n');
}

}  // namespace
}  // namespace supportbench
