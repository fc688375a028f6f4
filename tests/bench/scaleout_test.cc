// Scale-out as docs/scale-out.md describes it: GNU parallel runs `generate --shard I/2` into
// one folder; the result must equal an unsharded run byte for byte, and `table` on shard
// folders scored together must print what it prints for the whole set.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/tools/cli_test.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = SUPPORTBENCH_CLI;
using testing::Slurp;

using testing::FileTree;

int Sh(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ScaleOutTest, GnuParallelShardsEqualAnUnshardedRun) {
  if (Sh("command -v parallel >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel not installed";
  const fs::path root =
      fs::temp_directory_path() / ("supportbench_scaleout_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string gen = kBinary + " generate --count 4 --seed 21 --objects 3:5 --threads 1";

  // Two shards at once into one folder, and the same set unsharded.
  const std::string sharded = (root / "sharded").string(), whole = (root / "whole").string();
  ASSERT_EQ(Sh("parallel --will-cite --halt now,fail=1 -j2 '" + gen + " --out " + sharded +
               " --shard {}/2' ::: 0 1 2>/dev/null"),
            0);
  ASSERT_EQ(Sh(gen + " --out " + whole + " 2>/dev/null"), 0);
  const auto a = FileTree(sharded), b = FileTree(whole);
  for (const char* s : {"000000", "000001", "000002", "000003"}) {
    EXPECT_TRUE(a.count(std::string("scenes/") + s + "/scene.json")) << s;
  }
  EXPECT_TRUE(a.count("manifest.json"));
  EXPECT_TRUE(a == b) << "sharded and unsharded sets differ";

  // Shards in separate folders, scored together, print what the whole set prints.
  ASSERT_EQ(Sh("parallel --will-cite --halt now,fail=1 -j2 '" + gen + " --out " +
               (root / "part").string() + "{} --shard {}/2' ::: 0 1 2>/dev/null"),
            0);
  // (The robot table is left out: its runs are cached per scene and tested elsewhere.)
  const std::string table = kBinary + " table --robot off ";
  ASSERT_EQ(Sh(table + whole + " > " + (root / "whole.md").string()), 0);
  ASSERT_EQ(Sh(table + sharded + " > " + (root / "sharded.md").string()), 0);
  ASSERT_EQ(Sh(table + (root / "part1").string() + " " + (root / "part0").string() + " > " +
               (root / "parts.md").string()),
            0);
  const std::string md = Slurp(root / "whole.md");
  EXPECT_NE(md.find("4 scenes"), std::string::npos) << md;
  EXPECT_EQ(Slurp(root / "sharded.md"), md);
  EXPECT_EQ(Slurp(root / "parts.md"), md);
  fs::remove_all(root);
}

}  // namespace
}  // namespace supportbench
