// Progress in a redirected log (stderr a file, as under nohup or Slurm): `generate` and `table`
// (its robot executions on a fresh cache) print lines while the work runs, before any item
// has finished, with the heartbeat's period shortened to 10 ms by
// $SUPPORTBENCH_PROGRESS_EVERY_S; the summary starts on its own line; --quiet prints none; a
// bad value of the variable is a usage error naming it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test.h"

namespace supportbench {
namespace {

using testing::FreshFolder;
using testing::RunCli;

// The lines of a log.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The index of the first line matching `pattern` (-1: none).
int Find(const std::vector<std::string>& lines, const std::string& pattern) {
  const std::regex re(pattern);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (std::regex_match(lines[i], re)) return static_cast<int>(i);
  }
  return -1;
}

// $SUPPORTBENCH_PROGRESS_EVERY_S for the commands a test runs (they inherit it).
struct ProgressEvery {
  explicit ProgressEvery(const char* seconds) {
    ::setenv("SUPPORTBENCH_PROGRESS_EVERY_S", seconds, 1);
  }
  ~ProgressEvery() { ::unsetenv("SUPPORTBENCH_PROGRESS_EVERY_S"); }
};

TEST(ProgressCli, RedirectedLogsOfGenerateAndTableShowProgressWhileWorkRuns) {
  const std::string dir = FreshFolder("progress_cli_", "log");
  const ProgressEvery every("0.01");
  // One small scene: its settle and ground truth take far longer than 10 ms, so the heartbeat
  // speaks while no scene is done yet.
  const auto gen = RunCli(
      "generate --count 1 --seed 3 --objects 3:4 --views 0 --out " + dir + "/set", "generate");
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const std::vector<std::string> g = Lines(gen.err);
  const int waiting = Find(g, "scenes: 0/1 \\(0 %\\), [0-9:]+ elapsed, ETA unknown");
  const int last = Find(g, "scenes: 1/1 in [0-9:]+");
  const int summary = Find(g, "supportbench generate: 1 scenes written, .*");
  EXPECT_GE(waiting, 0) << "no line before the scene finished:\n" << gen.err;
  EXPECT_GT(last, waiting) << gen.err;
  EXPECT_EQ(summary, last + 1) << "the summary on its own line after the last one:\n" << gen.err;
  EXPECT_EQ(gen.err.find('\r'), std::string::npos) << "no live line in a log";

  // table: the robot's executions on a fresh cache run inside the first (only) scene.
  const auto table = RunCli("table " + dir + "/set", "table");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  const std::vector<std::string> t = Lines(table.err);
  const int scoring =
      Find(t, "scenes scored \\(oracle shapes\\): 0/1 \\(0 %\\), [0-9:]+ elapsed, ETA unknown");
  EXPECT_GE(scoring, 0) << table.err;
  EXPECT_GT(Find(t, "scenes scored \\(oracle shapes\\): 1/1 in [0-9:]+"), scoring) << table.err;
  EXPECT_EQ(table.err.find('\r'), std::string::npos);
  EXPECT_NE(table.out.find("## Support hypotheses, oracle shapes"), std::string::npos)
      << "stdout keeps the table";

  // --quiet: no progress lines at all, the same table.
  const auto quiet = RunCli("table " + dir + "/set --quiet", "quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("scenes scored"), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.out, table.out);
}

TEST(ProgressCli, ABadPeriodIsAUsageErrorNamingTheVariable) {
  const std::string dir = FreshFolder("progress_cli_", "bad");
  for (const char* bad : {"soon", "0", "-1", "1e9"}) {
    const ProgressEvery every(bad);
    const auto r = RunCli("generate --count 1 --views 0 --out " + dir + "/set", bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("supportbench generate: usage error: SUPPORTBENCH_PROGRESS_EVERY_S '" +
                         std::string(bad) + "': "),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/set")) << "stopped before any work";
  }
}

}  // namespace
}  // namespace supportbench
