// Hostile and careless command-line values and mismatched inputs, run through the built binary:
// every numeric flag is parsed strictly (exit 2 naming the flag and a bounded value, before any
// file is read), seeds are 64-bit unsigned integers whose range must hold the set, a set without
// its manifest is not resumed, ground truth and perceived scenes must belong to their scene, and
// valid nonsense is warned about.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_test.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using testing::FileTree;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;

const std::string kFig3b = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/fig3b.json";

// A fresh folder for one test.
std::string TempFolder(const std::string& name) {
  return testing::FreshFolder("supportbench_hostile_flags_", name);
}

// A flag and the command line it is tried in (the rest of that line is valid and does not
// hold the flag; folders that do not exist are fine: the value must be refused before
// anything is read).
struct FlagCase {
  std::string command;  // "extract FILE"
  std::string flag;     // "--rs-min"
  bool integer;
};

std::vector<FlagCase> NumericFlags(const std::string& dir) {
  const std::string out = " --out " + dir + "/out";
  return {
      {"extract " + kFig3b, "--contact-margin", false},
      {"extract " + kFig3b, "--rs-min", false},
      {"extract " + kFig3b, "--lp-iteration-limit", true},
      {"extract " + kFig3b, "--threads", true},
      {"groundtruth " + kFig3b, "--t-gt", false},
      {"groundtruth " + kFig3b, "--move-mm", false},
      {"groundtruth " + kFig3b, "--move-deg", false},
      {"groundtruth " + kFig3b, "--threads", true},
      {"groundtruth " + kFig3b, "--gt-ensemble", true},
      {"generate" + out, "--count", true},
      {"generate --count 1" + out, "--seed", true},
      {"generate --count 1" + out, "--heap-fill", false},
      {"generate --count 1" + out, "--threads", true},
      {"generate --count 1" + out, "--views", true},
      {"generate --count 1" + out, "--gt-ensemble", true},
      {"settle " + kFig3b + out, "--max-s", false},
      {"settle " + kFig3b + out, "--rounds", true},
      {"render " + kFig3b + out, "--views", true},
      {"render " + kFig3b + out, "--seed", true},
      {"render " + kFig3b + out, "--distance", false},
      {"render " + kFig3b + out, "--elevation", false},
      {"perceive " + dir + "/none", "--gate-mm", false},
      {"perceive " + dir + "/none", "--threads", true},
      {"manipulate " + kFig3b + " --action lift --target B", "--f-max", false},
      {"manipulate " + kFig3b + " --action lift --target B", "--grasp-force-limit", false},
      {"manipulate " + kFig3b + " --action lift --target B", "--load-threshold", false},
      {"manipulate " + kFig3b + " --action lift --target B", "--approach-clearance", false},
      {"table " + dir + "/none --robot off", "--grasp-force-limit", false},
      {"table " + dir + "/none --robot off", "--load-threshold", false},
      {"table " + dir + "/none --robot off", "--approach-clearance", false},
      {"table " + dir + "/none --robot off", "--contact-margin", false},
      {"table " + dir + "/none --robot off", "--rs-min", false},
      {"table " + dir + "/none --robot off", "--threads", true},
      {"replay" + out, "--seed", true},
      {"replay --seed 1" + out, "--heap-fill", false},
      {"report " + dir + "/none", "--worst", true},
      {"report " + dir + "/none", "--threads", true},
  };
}

// Item 12: "" was 0 for about 17 flags (CLI11 2.1.2); partial numbers, words, non-finite and
// out-of-range values are refused too. Exit 2 naming the flag and the value, nothing on
// stdout, nothing written, and an 800-digit value is not echoed whole.
TEST(HostileFlags, NumericFlagsRefuseEmptyPartialAndHugeValues) {
  const std::string dir = TempFolder("numbers");
  const std::string nines(800, '9');
  for (const FlagCase& c : NumericFlags(dir)) {
    std::vector<std::pair<std::string, std::string>> values = {
        {"''", c.flag + " '': empty"},
        {"1e", c.flag + " '1e': "},
        {"3x", c.flag + " '3x': "},
        {nines, c.flag + " '" + nines.substr(0, 200) + "... (800 characters)': "}};
    if (!c.integer) values.push_back({"nan", c.flag + " 'nan': "});
    if (!c.integer) values.push_back({"1e999", c.flag + " '1e999': out of range"});
    if (c.integer) values.push_back({"2.5", c.flag + " '2.5': "});
    for (const auto& [value, expected] : values) {
      SCOPED_TRACE(c.command + " " + c.flag + " " + value.substr(0, 20));
      const auto r = RunCli(c.command + " " + c.flag + " " + value);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr(expected));
      EXPECT_THAT(r.err, HasSubstr("usage error"));
      EXPECT_LT(r.err.size(), 700u) << r.err.substr(0, 700);
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

// The help still shows each default.
TEST(HostileFlags, HelpShowsTheDefaults) {
  const auto r = RunCli("extract --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("--rs-min FLOAT=0.7"));
  EXPECT_THAT(r.out, HasSubstr("--contact-margin FLOAT=0.01"));
  EXPECT_THAT(r.out, HasSubstr("--threads INT=0"));
}

// Item 3: `report --threads 100000` was a segmentation fault inside TBB and -1 was taken;
// every subcommand with --threads takes 0 to 1024 only.
TEST(HostileFlags, ThreadsAreValidatedByEverySubcommand) {
  const std::string dir = TempFolder("threads");
  std::set<std::string> commands;
  for (const FlagCase& c : NumericFlags(dir)) {
    if (c.flag != "--threads") continue;
    commands.insert(c.command.substr(0, c.command.find(' ')));
    for (const char* value : {"100000", "-1", "1025"}) {
      SCOPED_TRACE(c.command + " --threads " + value);
      const auto r = RunCli(c.command + " --threads " + value);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr(std::string("--threads '") + value + "': must be in [0, 1024]"));
    }
  }
  EXPECT_EQ(commands, (std::set<std::string>{"extract", "generate", "groundtruth", "perceive",
                                             "report", "table"}));
}

// Item 6: seeds are read as the scene reader reads them; -1 and 2^64 saturated to 2^64 - 1.
// A set's seeds S .. S + N - 1 must all be seeds.
TEST(HostileFlags, SeedsAreStrictAndTheSetMustFit) {
  const std::string dir = TempFolder("seeds");
  const std::string out = " --out " + dir + "/out";
  for (const std::string& command :
       {"generate --count 1" + out, "render " + kFig3b + out, "replay" + out}) {
    for (const char* seed : {"-1", "18446744073709551616", "1e3", ""}) {
      SCOPED_TRACE(command + " --seed " + seed);
      const auto r = RunCli(command + " --seed '" + seed + "'");
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr(std::string("--seed '") + seed + "': "));
      EXPECT_THAT(r.err, HasSubstr("an unsigned integer in [0, 18446744073709551615]"));
    }
  }
  const auto r = RunCli("generate --count 2 --seed 18446744073709551615 --views 0" + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--seed 18446744073709551615 with --count 2: "));
  EXPECT_THAT(r.err, HasSubstr("passes the largest seed"));
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

// Item 13: values that failed with messages naming no flag, or an 800-character number.
TEST(HostileFlags, AbsurdRigAndDirectionValuesNameTheFlag) {
  const std::string dir = TempFolder("absurd");
  const auto distance = RunCli("render " + kFig3b + " --out " + dir + "/r --distance 1e308");
  EXPECT_EQ(distance.exit_code, 2) << distance.err;
  EXPECT_THAT(distance.err, HasSubstr("--distance '1e308': must be in [0.01, 100]"));
  const auto elevation = RunCli("render " + kFig3b + " --out " + dir + "/r --elevation 90");
  EXPECT_EQ(elevation.exit_code, 2) << elevation.err;
  EXPECT_THAT(elevation.err, HasSubstr("--elevation 90: must be strictly between -90 and 90"));
  EXPECT_FALSE(fs::exists(dir + "/r"));
  const std::string scene = kFig3b + " --action push --target B --direction ";
  const auto huge = RunCli("manipulate " + scene + "1e300,1e300,0");
  EXPECT_EQ(huge.exit_code, 2) << huge.err;
  EXPECT_THAT(huge.err, HasSubstr("--direction '1e300,1e300,0': component 1: must be in "
                                  "[-1000000, 1000000]"));
  const auto bad = RunCli("manipulate " + scene + "'" + std::string(800, '7') + "x,0,0'");
  EXPECT_EQ(bad.exit_code, 2) << bad.err.substr(0, 700);
  EXPECT_THAT(bad.err, HasSubstr("(805 characters)': component 1: out of range"));
  EXPECT_LT(bad.err.size(), 700u) << bad.err.substr(0, 700);
}

// A small generated set (seeds 700 and 701, no views) shared by the tests below, which copy
// it before changing anything.
class HostileSetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Every test runs in a process of its own (ctest): one folder per process.
    root_ = TempFolder("sets_" + std::to_string(::getpid()));
    const auto r = RunCli(
        "generate --count 2 --seed 700 --objects 3:4 --views 0 --threads 2 --out " + root_ + "/set",
        "set_setup");
    generate_status_ = r.exit_code;
    generate_err_ = r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  // Checked here: a failure in SetUpTestSuite would make ctest report the tests as skipped.
  void SetUp() override { ASSERT_EQ(generate_status_, 0) << generate_err_; }

  // A copy of the set under ROOT/NAME.
  static std::string Copy(const std::string& name) {
    const std::string dir = root_ + "/" + name;
    fs::remove_all(dir);
    fs::copy(root_ + "/set", dir, fs::copy_options::recursive);
    return dir;
  }
  // The object ids of a scene folder's scene.json.
  static std::set<std::string> Ids(const std::string& scene_dir) {
    std::set<std::string> ids;
    for (const Object& o : ReadSceneFile(scene_dir + "/scene.json").objects) ids.insert(o.id);
    return ids;
  }

  static std::string root_;
  static int generate_status_;
  static std::string generate_err_;
};
std::string HostileSetTest::root_;
int HostileSetTest::generate_status_ = -1;
std::string HostileSetTest::generate_err_;

// Item 7: without manifest.json, `generate --seed 800` over seed-700 scenes said "2 already
// complete" and wrote a manifest claiming seed 800. Refused, naming the folder and the seed
// the scenes record; nothing changes.
TEST_F(HostileSetTest, ResumingASetWithoutItsManifestIsRefused) {
  const std::string set = Copy("no_manifest");
  fs::remove(set + "/manifest.json");
  const auto before = FileTree(set);
  const auto r = RunCli("generate --count 2 --seed 800 --objects 3:4 --views 0 --out " + set);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(set + ": holds 2 scene folder(s) in scenes/ but no manifest.json"));
  EXPECT_THAT(r.err, HasSubstr("records seed 700"));
  EXPECT_THAT(r.err, Not(HasSubstr("already complete")));
  EXPECT_EQ(FileTree(set), before);
  // The same arguments as the set's own are refused as well: nothing says they were.
  EXPECT_EQ(RunCli("generate --count 2 --seed 700 --objects 3:4 --views 0 --out " + set).exit_code,
            2);
  EXPECT_EQ(FileTree(set), before);
}

// Item 5: a groundtruth.json copied from another scene was scored as P = R = 0 with exit 0.
TEST_F(HostileSetTest, GroundTruthOfAnotherSceneIsRefused) {
  const std::string set = Copy("foreign_gt");
  const std::string a = set + "/scenes/000000", b = set + "/scenes/000001";
  ASSERT_NE(Ids(a), Ids(b)) << "the two scenes must differ for this test";
  EXPECT_EQ(RunCli("table " + set + " --robot off").exit_code, 0);
  for (const char* file : {"groundtruth.json", "groundtruth_reduced.json"}) {
    SCOPED_TRACE(file);
    const std::string copy = Copy(std::string("foreign_") + file);
    fs::copy_file(copy + "/scenes/000001/" + file, copy + "/scenes/000000/" + file,
                  fs::copy_options::overwrite_existing);
    const std::string gt = std::string(file) == "groundtruth.json" ? "direct" : "reduced";
    const auto r = RunCli("table " + copy + " --robot off --gt " + gt);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(copy + "/scenes/000000/" + file + ": does not belong to " + copy +
                                 "/scenes/000000/scene.json"));
    EXPECT_THAT(r.err, HasSubstr("copied from another scene"));
    EXPECT_TRUE(r.out.empty());
  }
}

// Item 5: a perceived scene of another scene (its objects carry the other scene's ids).
TEST_F(HostileSetTest, PerceivedSceneOfAnotherSceneIsRefused) {
  const std::string set = Copy("foreign_perceived");
  const std::string a = set + "/scenes/000000", b = set + "/scenes/000001";
  ASSERT_NE(Ids(a), Ids(b)) << "the two scenes must differ for this test";
  Scene own = ReadSceneFile(a + "/scene.json"), other = ReadSceneFile(b + "/scene.json");
  own.name += "_perceived";
  other.name += "_perceived";
  WriteSceneFile(own, a + "/perceived_scene.json");
  // Its own shapes as the perceived ones score; the other scene's do not.
  ASSERT_EQ(RunCli("table " + a + " --robot off --input perceived").exit_code, 0);
  WriteSceneFile(other, a + "/perceived_scene.json");
  const auto r = RunCli("table " + a + " --robot off --input perceived");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err,
              HasSubstr(a + "/perceived_scene.json: does not belong to " + a + "/scene.json"));
}

// Item 13: `table A A` counted every scene twice. Warned, and scored once: the same table.
TEST_F(HostileSetTest, RepeatedFoldersAreScoredOnce) {
  const std::string set = root_ + "/set";
  const auto once = RunCli("table " + set + " --robot off", "once");
  const auto twice =
      RunCli("table " + set + " " + set + " " + set + "/scenes/000001 --robot off", "twice");
  ASSERT_EQ(once.exit_code, 0) << once.err;
  ASSERT_EQ(twice.exit_code, 0) << twice.err;
  EXPECT_EQ(twice.out, once.out);
  EXPECT_THAT(twice.err,
              HasSubstr("warning: 3 scene folder(s) given more than once, each scored once"));
  EXPECT_THAT(once.err, Not(HasSubstr("more than once")));
}

// `report --out FILE` writes the page (and its pictures' folder) there, and nothing into the
// set, so a shared or read-only set can be reported on.
TEST_F(HostileSetTest, ReportOutWritesOnlyTheNamedPage) {
  const std::string set = Copy("report_out");
  const std::string out = root_ + "/pages";
  fs::create_directories(out);
  const auto r = RunCli("report " + set + " --robot off --worst 1 --out " + out + "/mine.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out + "/mine.html"));
  EXPECT_FALSE(fs::exists(set + "/report.html"));
  EXPECT_FALSE(fs::exists(set + "/report_files"));
  const std::string html = ReadTextFile(out + "/mine.html");
  // The worst scene's pictures, linked relatively from the page's files folder.
  if (fs::exists(out + "/mine_files")) {
    EXPECT_THAT(html, HasSubstr("href=\"mine_files/worst_0_rgb.png\""));
    EXPECT_THAT(html, HasSubstr("src=\"mine_files/worst_0_depth.png\""));
    EXPECT_TRUE(fs::is_regular_file(out + "/mine_files/worst_0_label.png"));
  }
  const auto bad = RunCli("report " + set + " --robot off --out " + root_ + "/none/x.html");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_THAT(bad.err, HasSubstr("--out " + root_ + "/none/x.html: the folder"));
}

// Item 13: a depth scale 1000x off gave "0 objects perceived" and exit 0 without a word.
TEST(HostileFlags, DepthScaleOffBy1000IsWarned) {
  const std::string dir = TempFolder("depth_scale") + "/scene";
  ASSERT_EQ(RunCli("render " + kFig3b + " --views 2 --out " + dir).exit_code, 0);
  const auto good = RunCli("perceive " + dir, "good");
  ASSERT_EQ(good.exit_code, 0) << good.err;
  EXPECT_THAT(good.err, Not(HasSubstr("warning")));
  const std::string camera = dir + "/scene_camera.json";
  nlohmann::json cameras = nlohmann::json::parse(ReadTextFile(camera));
  for (auto& [key, entry] : cameras.items()) entry["depth_scale"] = 1000.0;
  WriteFileAtomic(camera, cameras.dump());
  const auto off = RunCli("perceive " + dir, "off");
  EXPECT_EQ(off.exit_code, 0) << off.err;
  EXPECT_THAT(off.err, HasSubstr("warning: " + camera + ": view 0: median depth"));
  EXPECT_THAT(off.err, HasSubstr("is depth_scale off by 1000"));
  EXPECT_THAT(off.err, HasSubstr("warning: " + dir + ": 0 objects perceived"));
}

// A named output whose folder is missing was written after creating the folders above it
// (`table --csv /nonexistent/dir/t.csv` made /nonexistent/dir). Exit 2; nothing is created.
TEST(HostileFlags, NamedOutputsNeverCreateTheFoldersAboveThem) {
  const std::string root = TempFolder("no_parent");
  const std::string missing = root + "/missing/deeper";
  const std::vector<std::string> commands = {
      "extract " + kFig3b + " --details " + missing + "/d.json",
      "extract " + kFig3b + " --dot " + missing + "/g.dot",
      "groundtruth " + kFig3b + " --details " + missing + "/d.json",
      "settle " + kFig3b + " --out " + missing + "/s.json",
      "render " + kFig3b + " --views 1 --out " + missing + "/scene",
      "generate --count 1 --views 0 --out " + missing + "/set"};
  for (const std::string& command : commands) {
    const auto r = RunCli(command, "no_parent");
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("the folder " + missing + " does not exist")) << command;
    EXPECT_FALSE(fs::exists(root + "/missing")) << command;
  }
  // A new file or folder in a folder that exists is still fine.
  EXPECT_EQ(RunCli("extract " + kFig3b + " --details " + root + "/d.json").exit_code, 0);
  EXPECT_TRUE(fs::exists(root + "/d.json"));
}

// A mistyped subcommand said "A subcommand is required". Now it is named, with the nearest.
TEST(HostileFlags, AMistypedSubcommandIsNamedWithTheNearest) {
  const auto typo = RunCli("extrct " + kFig3b);
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_THAT(typo.err, HasSubstr("supportbench: usage error: unknown subcommand 'extrct'; did "
                                  "you mean 'extract'?"));
  const auto swapped = RunCli("tabel");
  EXPECT_THAT(swapped.err, HasSubstr("did you mean 'table'?"));
  const auto prefix = RunCli("gen --count 1");
  EXPECT_THAT(prefix.err, HasSubstr("did you mean 'generate'?"));
  const auto far = RunCli("frobnicate");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_THAT(far.err, HasSubstr("unknown subcommand 'frobnicate'; the subcommands are extract, "));
  // CLI11's own parse errors carry the same prefix as every other message.
  const auto bogus = RunCli("table --bogus");
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_THAT(bogus.err, HasSubstr("supportbench table: usage error: The following argument was "
                                   "not expected: --bogus"));
  const auto none = RunCli("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("supportbench: usage error: A subcommand is required"));
}

// `perceive A A` perceived A twice. Warned, and perceived once.
TEST(HostileFlags, RepeatedFoldersArePerceivedOnce) {
  const std::string dir = TempFolder("perceive_twice") + "/scene";
  ASSERT_EQ(RunCli("render " + kFig3b + " --views 1 --out " + dir).exit_code, 0);
  const auto twice = RunCli("perceive " + dir + " " + dir + "/ " + dir, "twice");
  ASSERT_EQ(twice.exit_code, 0) << twice.err;
  EXPECT_EQ(std::count(twice.out.begin(), twice.out.end(), '\n'), 1) << twice.out;
  EXPECT_THAT(twice.err, HasSubstr("supportbench perceive: warning: 2 scene folder(s) given more "
                                   "than once, each perceived once"));
}

}  // namespace
}  // namespace supportbench
