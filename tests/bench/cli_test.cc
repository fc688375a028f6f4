// `supportbench table`, `replay` and `report` run as a user runs them: through the built
// binary on a small generated set, checking exit codes, files, determinism and errors.
#include "tests/tools/cli_test.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace supportbench {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = SUPPORTBENCH_CLI;
using testing::Slurp;

// A 3-scene set (seeds 7..9, 3-5 objects) shared by every test of the suite.
class BenchCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("supportbench_bench_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    const std::string cmd = kBinary + " generate --count 3 --seed 7 --objects 3:5 --out " +
                            (root_ / "set").string() + " 2>/dev/null";
    generate_status_ = std::system(cmd.c_str());
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  // Checked here, not in SetUpTestSuite: a failure there makes gtest skip every test of the
  // suite, and ctest reports skipped tests as skipped, not failed.
  void SetUp() override { ASSERT_EQ(generate_status_, 0) << "generating the suite's set failed"; }

  // Runs `supportbench ARGS`; keeps stdout and stderr; returns the exit code.
  int Run(const std::string& args) {
    const testing::CliResult r = testing::RunCli(args);
    out_ = r.out;
    err_ = r.err;
    return r.exit_code;
  }
  static std::string Set() { return (root_ / "set").string(); }

  static fs::path root_;
  static int generate_status_;
  std::string out_, err_;
};
fs::path BenchCliTest::root_;
int BenchCliTest::generate_status_ = -1;

TEST_F(BenchCliTest, TablePrintsTableIAndWritesCsvJson) {
  const fs::path csv = root_ / "t.csv", json = root_ / "t.json";
  ASSERT_EQ(Run("table " + Set() + " --csv " + csv.string() + " --json " + json.string()), 0)
      << err_;
  EXPECT_NE(out_.find("| a10N+UD | Prec |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("| Mean |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("Micro F1"), std::string::npos);
  const std::string c = Slurp(csv);
  // Header, then per scene the eight strategies and the two robot bound rows.
  EXPECT_EQ(std::count(c.begin(), c.end(), '\n'), 1 + 3 * (8 + 2));
  const auto j = nlohmann::json::parse(Slurp(json));
  // The default rows: the paper's six, then sea and sea-certain.
  EXPECT_EQ(j["oracle"]["strategies"].size(), 8u);
  EXPECT_TRUE(j["oracle"]["strategies"]["a10S+UD"].contains("closure_recall"));
  EXPECT_EQ(j["strategy_order"].back(), "sea-certain");
  EXPECT_EQ(j["oracle"]["strategies"]["sea"]["failed_scenes"], 0);
  // Deterministic for any thread count.
  const std::string first = out_;
  ASSERT_EQ(Run("table " + Set() + " --threads 1 --csv " + csv.string() + "1"), 0);
  EXPECT_EQ(out_, first);
  EXPECT_EQ(Slurp(csv.string() + "1"), c);
}

TEST_F(BenchCliTest, TableOptions) {
  ASSERT_EQ(Run("table " + Set() + " --strategies a0,a10N+UD --gt reduced --layout compact"), 0)
      << err_;
  EXPECT_NE(out_.find("ground truth 'reduced'"), std::string::npos);
  EXPECT_NE(out_.find("| a0 |"), std::string::npos);
  EXPECT_EQ(out_.find("| a10S |"), std::string::npos);
  EXPECT_NE(out_.find("Mean Prec"), std::string::npos);
  // A single scene folder and the set that holds it: the scene is scored once, and
  // the repeat is said.
  ASSERT_EQ(Run("table " + Set() + "/scenes/000001 " + Set()), 0) << err_;
  EXPECT_EQ(out_.find("heap-8#2"), std::string::npos) << out_;
  EXPECT_NE(out_.find("3 scenes"), std::string::npos) << out_;
  EXPECT_NE(err_.find("warning: 1 scene folder(s) given more than once, each scored once: " +
                      Set() + "/scenes/000001"),
            std::string::npos)
      << err_;
  // --by family: the heaps get a table of their own.
  ASSERT_EQ(Run("table " + Set() + " --by family --robot off"), 0) << err_;
  EXPECT_NE(out_.find("### family = heap: 3 scenes"), std::string::npos) << out_;
  EXPECT_NE(out_.find("No-table F1"), std::string::npos) << out_;
  // The caption in place of the robot tables names the flag, not the library's terms.
  EXPECT_NE(out_.find("_Robot scoring: off (`--robot off`; the default, `--robot on`, adds the "
                      "robot tables)._"),
            std::string::npos)
      << out_;
  EXPECT_EQ(out_.find("executor"), std::string::npos) << out_;
  EXPECT_EQ(Run("table " + Set() + " --by colour"), 2);
  EXPECT_NE(err_.find("--by: unknown split key 'colour'"), std::string::npos) << err_;
  // --gt robust on the set (generated with the default ensemble): the contested share and
  // each strategy's F1 change.
  ASSERT_EQ(Run("table " + Set() + " --gt robust --robot off --strategies a0,sea"), 0) << err_;
  EXPECT_NE(out_.find("ground truth 'robust'"), std::string::npos) << out_;
  EXPECT_NE(out_.find("Robust ground truth: "), std::string::npos) << out_;
  EXPECT_NE(out_.find("| Strategy | Micro F1 direct | Micro F1 robust | Change |"),
            std::string::npos)
      << out_;
  EXPECT_EQ(Run("table " + Set() + " --gt certain"), 2);
  EXPECT_NE(err_.find("--gt 'certain': expected direct, reduced or robust"), std::string::npos)
      << err_;
}

TEST_F(BenchCliTest, TableErrorsExit2NamingTheFile) {
  EXPECT_EQ(Run("table " + (root_ / "nope").string()), 2);
  EXPECT_NE(err_.find("nope: not a folder"), std::string::npos) << err_;
  EXPECT_EQ(Run("table " + Set() + " --input perceived"), 2);
  EXPECT_NE(err_.find("perceived_scene.json: missing"), std::string::npos) << err_;
  EXPECT_NE(err_.find("--input perceived needs the perception output"), std::string::npos) << err_;
  EXPECT_EQ(Run("table " + Set() + " --strategies a0,zz"), 2);
  EXPECT_NE(err_.find("--strategies: strategy list 'a0,zz': bad strategy 'zz'"), std::string::npos)
      << err_;
  EXPECT_EQ(Run("table " + Set() + " --gt closure"), 2);
  EXPECT_EQ(Run("table " + Set() + " --input all"), 2);
  EXPECT_NE(err_.find("--input: input kinds 'all'"), std::string::npos) << err_;
  EXPECT_EQ(Run("table " + Set() + " --layout tall"), 2);
  EXPECT_NE(err_.find("--layout: unknown table layout 'tall'"), std::string::npos) << err_;
  // The detection threshold and the approach clearance must be finite and > 0, as on
  // `manipulate`.
  for (const std::string flag : {"--load-threshold", "--approach-clearance"}) {
    for (const std::string v : {"0", "-0.5", "nan"}) {
      EXPECT_EQ(Run("table " + Set() + " " + flag + " " + v), 2) << flag << " " << v;
      EXPECT_NE(err_.find(flag + " '" + v + "'"), std::string::npos) << err_;
      EXPECT_TRUE(out_.empty()) << out_;
    }
  }
  // A broken ground-truth file in a copy of one scene.
  const fs::path bad = root_ / "bad";
  fs::remove_all(bad);
  fs::copy(Set() + "/scenes/000000", bad);
  { std::ofstream(bad / "groundtruth.json") << "{ not json"; }
  EXPECT_EQ(Run("table " + bad.string()), 2);
  EXPECT_NE(err_.find((bad / "groundtruth.json").string()), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
  fs::remove(bad / "groundtruth_closure.json");
  std::ofstream(bad / "groundtruth.json") << Slurp(Set() + "/scenes/000000/groundtruth.json");
  EXPECT_EQ(Run("table " + bad.string()), 2);
  EXPECT_NE(err_.find("groundtruth_closure.json: missing"), std::string::npos) << err_;
}

TEST_F(BenchCliTest, ReplayRegeneratesSceneZeroExactly) {
  const fs::path out = root_ / "replay";
  ASSERT_EQ(Run("replay --seed 7 --objects 3:5 --out " + out.string()), 0) << err_;
  for (const char* f : {"scene.json", "groundtruth.json", "groundtruth_reduced.json",
                        "groundtruth_closure.json", "groundtruth_details.json"}) {
    EXPECT_EQ(Slurp(out / f), Slurp(Set() + "/scenes/000000/" + f)) << f;
  }
  // Rendered files too, when generate rendered them (its default: 3 views, noise on).
  for (const char* f : {"scene_camera.json", "cloud.pcd", "depth/000000.png", "rgb/000002.png"}) {
    if (fs::exists(Set() + "/scenes/000000/" + f)) {
      EXPECT_EQ(Slurp(out / f), Slurp(Set() + "/scenes/000000/" + f)) << f;
    }
  }
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "graphs/a10N+UD.dot"));
  EXPECT_TRUE(fs::exists(out / "graphs/groundtruth_reduced.dot"));
  const auto m = nlohmann::json::parse(Slurp(out / "manifest.json"));
  EXPECT_EQ(m["seed"], 7);
  EXPECT_EQ(m["arguments"]["objects"], "3:5");
  const std::string html = Slurp(out / "report.html");
  EXPECT_NE(html.find("Point cloud view"), std::string::npos);
  EXPECT_NE(html.find("Ground truth (reduced)"), std::string::npos);
  if (std::system("command -v dot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(out / "graphs/a10N+UD.svg"));
    EXPECT_NE(html.find("<svg"), std::string::npos);
  }
  EXPECT_EQ(Run("replay --seed 7 --objects 9:3 --out " + out.string()), 2);
}

TEST_F(BenchCliTest, ReportWritesHtmlWithPlots) {
  ASSERT_EQ(Run("report " + Set() + " --worst 2"), 0) << err_;
  const std::string html = Slurp(Set() + "/report.html");
  EXPECT_NE(html.find("precision</text>"), std::string::npos);  // a scatter plot
  EXPECT_NE(html.find("worst scenes of a10N+UD"), std::string::npos);
  EXPECT_EQ(Run("report " + (root_ / "nope").string()), 2);
}

}  // namespace
}  // namespace supportbench
