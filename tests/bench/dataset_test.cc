// The default-set cache: generated once (same files as `generate`), reused while its key
// matches, regenerated when the parameters change.
#include "bench/dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "bench/scoring.h"
#include "bench/views.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

// With a sink, every Tick and Set reaches it with the label and total, in order, from any
// thread (the sink runs under the progress lock), and nothing is printed.
TEST(ProgressTest, SinkGetsEveryChange) {
  std::vector<std::tuple<std::string, long, long>> calls;
  {
    Progress progress("scenes", 40, [&calls](const std::string& label, long done, long total) {
      calls.emplace_back(label, done, total);
    });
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

TEST(ProgressTest, DurationsReadAsClockTimes) {
  EXPECT_EQ(FormatDuration(9.4), "0:09");
  EXPECT_EQ(FormatDuration(725), "12:05");
  EXPECT_EQ(FormatDuration(3723), "1:02:03");
  EXPECT_EQ(FormatDuration(-1), "0:00");
}

// In a log: nothing for a quick run, then plain lines with the rate and ETA, and a last line;
// --quiet: nothing at all.
TEST(ProgressTest, LogsGetPlainLinesAfterTheSilentStart) {
  const std::string quick = StderrOf([] {
    Progress p("things", 4);
    for (int i = 0; i < 4; ++i) p.Tick();
  });
  EXPECT_EQ(quick, "");
  const std::string slow = StderrOf([] {
    Progress p("things", 4);
    p.Tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(2100));
    p.Tick();  // 50 %: a line
    p.Done();
    p.Tick();  // after Done: not shown
  });
  EXPECT_NE(slow.find("things: 2/4 (50 %), "), std::string::npos) << slow;
  EXPECT_NE(slow.find(" elapsed, ETA "), std::string::npos) << slow;
  EXPECT_NE(slow.find("things: 2/4 in 0:02\n"), std::string::npos) << slow;
  const std::string quiet = StderrOf([] {
    Progress p("things", 4, Progress::kPlainEvery_s, /*quiet=*/true);
    p.Tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(2100));
    p.Tick();
  });
  EXPECT_EQ(quiet, "");
}

TEST(DatasetTest, DefaultSetIsGeneratedOnceAndReused) {
  const fs::path dir =
      fs::temp_directory_path() / ("supportbench_default_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ::setenv("SUPPORTBENCH_DEFAULT_SET", dir.c_str(), 1);
  EXPECT_EQ(DefaultSetDir(), dir.string());
  DefaultSetSpec spec;
  spec.seed = 40;
  spec.count = 2;
  spec.min_objects = 3;
  spec.max_objects = 4;
  const RunInfo info{"test", nlohmann::json::object(), "0", "test"};

  // First call generates; the scenes are what GeneratePile gives for seeds 40 and 41.
  ASSERT_EQ(EnsureDefaultSet(info, 1, false, spec), dir.string());
  const auto scenes = ResolveSceneDirs({dir.string()});
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(ReadSceneFile(scenes[1] + "/scene.json").seed.value_or(0), 41u);
  EXPECT_TRUE(fs::exists(scenes[0] + "/groundtruth_closure.json"));
  EXPECT_TRUE(IsOwnedFolder(dir.string()));  // marked, so a later build may replace it
  const auto manifest = nlohmann::json::parse(ReadTextFile((dir / "manifest.json").string()));
  EXPECT_EQ(manifest["seed"], 40);
  EXPECT_NE(manifest["equivalent_command"].get<std::string>().find("--objects 3:4"),
            std::string::npos);

  // Second call reuses it untouched; other parameters regenerate it.
  const auto stamp = fs::last_write_time(dir / "manifest.json");
  EnsureDefaultSet(info, 1, false, spec);
  EXPECT_EQ(fs::last_write_time(dir / "manifest.json"), stamp);
  spec.count = 1;
  EnsureDefaultSet(info, 1, false, spec);
  EXPECT_EQ(ResolveSceneDirs({dir.string()}).size(), 1u);
  EXPECT_TRUE(IsOwnedFolder(dir.string()));
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    EXPECT_EQ(e.path().string().find(dir.string() + ".tmp."), std::string::npos) << e.path();
    EXPECT_EQ(e.path().string().find(dir.string() + ".old."), std::string::npos) << e.path();
  }

  // A set of an earlier version (no marker: exactly manifest.json and scenes/) is replaced;
  // with a file of the user's added it is refused, by name, and left as it is.
  fs::remove(dir / kOwnedFolderMarker);
  spec.count = 2;
  EnsureDefaultSet(info, 1, false, spec);
  EXPECT_EQ(ResolveSceneDirs({dir.string()}).size(), 2u);
  fs::remove(dir / kOwnedFolderMarker);
  WriteFileAtomic((dir / "notes.txt").string(), "mine");
  spec.count = 1;
  try {
    EnsureDefaultSet(info, 1, false, spec);
    ADD_FAILURE() << "a set holding a user's file was replaced";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("SUPPORTBENCH_DEFAULT_SET " + dir.string() +
                                         ": is a folder that supportbench did not create"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ReadTextFile((dir / "notes.txt").string()), "mine");
  EXPECT_EQ(ResolveSceneDirs({dir.string()}).size(), 2u);
  ::unsetenv("SUPPORTBENCH_DEFAULT_SET");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace supportbench
