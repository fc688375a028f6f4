// The default-set cache: generated once (same files as `generate`), reused while its key
// matches, regenerated when the parameters change.
#include "bench/dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/scoring.h"
#include "bench/views.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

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
