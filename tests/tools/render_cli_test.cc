#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_test.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunCli;

const std::string kFig3a = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/fig3a.json";

TEST(RenderCli, WritesTheViewsAndIsSeeded) {
  const std::string a = ::testing::TempDir() + "supportbench_render_cli_a";
  const std::string b = ::testing::TempDir() + "supportbench_render_cli_b";
  fs::remove_all(a);
  fs::remove_all(b);
  ASSERT_EQ(RunCli("render " + kFig3a + " --out " + a + " --views 2 --seed 5").exit_code, 0);
  ASSERT_EQ(RunCli("render " + kFig3a + " --out " + b + " --views 2 --seed 5").exit_code, 0);
  for (const char* f : {"depth/000000.png", "depth/000001.png", "label/000001.png",
                        "rgb/000000.png", "scene_camera.json", "cloud.pcd"}) {
    ASSERT_TRUE(fs::exists(a + "/" + f)) << f;
    EXPECT_EQ(testing::Slurp(a + "/" + f), testing::Slurp(b + "/" + f)) << f;
  }
  EXPECT_FALSE(fs::exists(a + "/depth/000002.png"));
}

TEST(RenderCli, BadFlagsExitTwo) {
  const std::string out = ::testing::TempDir() + "supportbench_render_cli_bad";
  const auto views = RunCli("render " + kFig3a + " --out " + out + " --views -1");
  EXPECT_EQ(views.exit_code, 2);
  const auto noise = RunCli("render " + kFig3a + " --out " + out + " --noise maybe");
  EXPECT_EQ(noise.exit_code, 2);
  EXPECT_THAT(noise.err, HasSubstr("maybe"));
  const auto missing = RunCli("render /nonexistent.json --out " + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.json"));
}

}  // namespace
}  // namespace supportbench
