// RunReplay (bench/replay.h) on a small pile: the files it reports are the files it wrote,
// sorted, and the manifest lists them; one graph per strategy and input kind; scores.csv is
// this pile's Table I rows; a stale perception left in the folder is never scored.
#include "bench/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/scoring.h"
#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

TEST(Replay, WritesWhatItReportsAndNeverScoresAStalePerception) {
  const fs::path out =
      fs::temp_directory_path() / ("supportbench_replay_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  WriteFileAtomic((out / kPerceivedSceneFile).string(), "not a scene");  // stale, and broken
  ReplayOptions options;
  options.seed = 7;
  options.out_dir = out.string();
  options.pile.min_objects = 3;
  options.pile.max_objects = 4;
  options.strategies = ParseStrategyList("a10N,a10N+UD");
  const RunInfo info{"replay", nlohmann::json::object(), "test-version", "test-commit"};
  const ReplayResult result = RunReplay(options, info);

  // The files reported are those on disk (the manifest aside), sorted.
  std::vector<std::string> on_disk;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.is_regular_file() && e.path().filename() != kManifestFile) {
      on_disk.push_back(fs::relative(e.path(), out).string());
    }
  }
  std::sort(on_disk.begin(), on_disk.end());
  EXPECT_EQ(result.files, on_disk);
  EXPECT_TRUE(std::is_sorted(result.files.begin(), result.files.end()));
  const nlohmann::json manifest =
      nlohmann::json::parse(ReadTextFile((out / kManifestFile).string()));
  EXPECT_EQ(manifest["files"].get<std::vector<std::string>>(), result.files);
  EXPECT_EQ(manifest["seed"], 7);
  EXPECT_EQ(manifest["git_commit"], "test-commit");

  // The perception was redone (or is absent), never the stale file scored.
  const bool perceived = fs::exists(out / kPerceivedSceneFile);
  if (perceived) {
    EXPECT_NO_THROW(ReadSceneFile((out / kPerceivedSceneFile).string()));
  }
  const int inputs = perceived ? 2 : 1;
  for (const char* strategy : {"a10N", "a10N+UD"}) {
    EXPECT_TRUE(fs::exists(out / "graphs" / (std::string(strategy) + ".json"))) << strategy;
    EXPECT_TRUE(fs::exists(out / "graphs" / (std::string(strategy) + ".dot"))) << strategy;
    EXPECT_EQ(fs::exists(out / "graphs" / ("perceived_" + std::string(strategy) + ".json")),
              perceived)
        << strategy;
  }
  for (const char* mode : {"direct", "reduced", "closure"}) {
    EXPECT_TRUE(fs::exists(out / "graphs" / ("groundtruth_" + std::string(mode) + ".dot"))) << mode;
  }
  // scores.csv: a header and one row per input kind and strategy.
  const std::string csv = ReadTextFile((out / "scores.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + inputs * 2) << csv;
  const std::string html = ReadTextFile((out / "report.html").string());
  EXPECT_NE(html.find("Pile "), std::string::npos);
  EXPECT_NE(html.find("(seed 7)"), std::string::npos);
  if (!::getenv("SUPPORTBENCH_KEEP_TEST_DIRS")) fs::remove_all(out);
}

}  // namespace
}  // namespace supportbench
