// The default-set cache: generated once (same files as `generate`), reused while its key
// matches, regenerated when the parameters change.
#include "bench/dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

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
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    EXPECT_EQ(e.path().string().find(dir.string() + ".tmp."), std::string::npos) << e.path();
  }
  ::unsetenv("SUPPORTBENCH_DEFAULT_SET");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace supportbench
