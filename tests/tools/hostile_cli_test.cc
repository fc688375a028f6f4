// Hostile inputs at the command line: values far outside sane bounds,
// floods of text, unusable output paths, a symlink loop and a scene of thousands of objects.
// Each must end with exit 2 and a message naming file, object, field and value, never a
// crash, a hang or a partial file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_test.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunCli;

const std::string kCorpus = std::string(SUPPORTBENCH_SOURCE_DIR) + "/tests/fuzz/corpus/scene/";
const std::string kFig3b = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/fig3b.json";

// A fresh folder for one test.
std::string TempFolder(const std::string& name) {
  return testing::FreshFolder("supportbench_hostile_", name);
}

// Seven scenes of finite numbers far outside the bounds (each once crashed extract or
// groundtruth). Exit 2, naming file, object "A", field and value.
TEST(HostileCli, ScenesThatCrashedAreRejectedWithTheField) {
  const struct {
    const char* file;
    const char* field;
    const char* value;
  } cases[] = {
      {"crash_pos_1e308.json", "field \"position[0]\"", "got 1e+308"},
      {"crash_pos_m1e308.json", "field \"position[1]\"", "got -1e+308"},
      {"crash_pos_max.json", "field \"position[2]\"", "got 1.7976931348623157e+308"},
      {"crash_pos_max_neg.json", "field \"position[0]\"", "got -1.7976931348623157e+308"},
      {"crash_box_1e308.json", "field \"shape.size[0]\"", "got 1e+308"},
      {"crash_box_1e300x3.json", "field \"shape.size[0]\"", "got 1e+300"},
      {"crash_sphere_1e154.json", "field \"shape.radius\"", "got 1e+154"},
  };
  for (const auto& c : cases) {
    for (const char* command : {"extract", "groundtruth"}) {
      SCOPED_TRACE(std::string(command) + " " + c.file);
      const auto r = RunCli(std::string(command) + " " + kCorpus + c.file);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_THAT(r.err, HasSubstr(kCorpus + c.file + ": object \"A\" (index 1): "));
      EXPECT_THAT(r.err, HasSubstr(c.field));
      EXPECT_THAT(r.err, HasSubstr(c.value));
      EXPECT_THAT(r.err, HasSubstr("must be in ["));
      EXPECT_TRUE(r.out.empty());
    }
  }
}

// Values that gave wrong or unlocated messages now name their field and bound.
TEST(HostileCli, OutOfBoundsValuesNameTheirField) {
  const struct {
    const char* file;
    const char* expected;
  } cases[] = {
      {"msg_box_5e-324.json",
       "object \"A\" (index 1): field \"shape.size[0]\": must be in [0.0001, 1000.0] m, got "
       "5e-324"},
      {"msg_box_1.8e19.json",
       "object \"A\" (index 1): field \"shape.size[0]\": must be in [0.0001, 1000.0] m, got "
       "1.8e+19"},
      {"msg_grav_1e308.json", "field \"gravity\": must have a norm in [0.001, 1000.0] m/s^2"},
      {"msg_quat_1e200.json",
       "object \"A\" (index 1): field \"orientation_wxyz\": must have a norm in [0.001, 1000.0] "
       "(norm 1e+200)"},
      {"msg_objects_1e6_apart.json", "field \"position[0]\": must be in [-10000.0, 10000.0] m"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const auto r = RunCli(std::string("extract ") + kCorpus + c.file);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(kCorpus + c.file + ": "));
    EXPECT_THAT(r.err, HasSubstr(c.expected));
    EXPECT_THAT(r.err, Not(HasSubstr("HullAreaRatio")));
  }
}

// An unterminated 10 MB string is quoted in a few hundred characters, not echoed whole.
TEST(HostileCli, HugeTokenIsNotEchoed) {
  const std::string path = TempFolder("flood") + "/flood.json";
  {
    std::ofstream out(path, std::ios::binary);
    out << R"({"format": "supportbench.scene", "version": 1, "name": ")"
        << std::string(10 * 1000 * 1000, 'a');
  }
  const auto r = RunCli("extract " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(path + ": not valid JSON"));
  EXPECT_LT(r.err.size(), 600u) << r.err.substr(0, 600);
}

// Every subcommand's output path under a regular file is exit 2 naming the path; nothing
// half-written is left, and no temporary file either.
TEST(HostileCli, UnwritableOutputPathsExitTwo) {
  const std::string dir = TempFolder("outputs");
  const std::string file = dir + "/a_file";
  { std::ofstream(file) << "x"; }
  const std::string under = file + "/sub";
  const struct {
    std::string args;
    std::string path;
  } cases[] = {
      {"extract " + kFig3b + " --dot " + under + "/g.dot", under + "/g.dot"},
      {"extract " + kFig3b + " --details " + under + "/d.json", under + "/d.json"},
      {"groundtruth " + kFig3b + " --t-gt 0.2 --details " + under + "/d.json", under + "/d.json"},
      {"render " + kFig3b + " --views 1 --out " + under, under},
      {"replay --seed 5 --out " + under, under},
      {"generate --count 1 --seed 5 --views 0 --out " + under, under},
      {"manipulate " + kFig3b + " --action lift --target B --out " + under, under},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = RunCli(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(file));
    EXPECT_THAT(r.err, Not(HasSubstr("internal error")));
    EXPECT_THAT(r.err, Not(HasSubstr("filesystem error")));
  }
  // The folder holds only the file that was in the way.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"a_file"});
}

// The symlink loop in a set folder: tests/tools/hostile_paths_test.cc (exit 2 naming it).

// Thousands of objects that are not at rest: exit 2 naming the objects, from the rest check
// alone (the details file, written even then, holds that run and no removal). That the rest
// check runs first, so that the answer costs one run and not one per object, is counted in
// tests/sim/groundtruth_test.cc (ALargeSceneNotAtRestTakesOneRun); a hang is ctest's timeout.
TEST(HostileCli, LargeSceneNotAtRestFailsFast) {
  nlohmann::json doc = {{"format", "supportbench.scene"}, {"version", 1}, {"name", "rain"}};
  doc["objects"] = nlohmann::json::array();
  doc["objects"].push_back({{"id", "table"},
                            {"shape", {{"type", "box"}, {"size", {20, 20, 0.1}}}},
                            {"position", {0, 0, -0.05}},
                            {"orientation_wxyz", {1, 0, 0, 0}},
                            {"static", true}});
  for (int i = 0; i < 2000; ++i) {
    doc["objects"].push_back({{"id", "b" + std::to_string(i)},
                              {"shape", {{"type", "box"}, {"size", {0.05, 0.05, 0.05}}}},
                              {"position", {-9.5 + 0.4 * (i % 48), -9.5 + 0.4 * (i / 48), 0.5}},
                              {"orientation_wxyz", {1, 0, 0, 0}}});
  }
  const std::string dir = TempFolder("rain");
  const std::string path = dir + "/rain.json", details = dir + "/details.json";
  WriteFileAtomic(path, doc.dump());
  const auto r = RunCli("groundtruth " + path + " --t-gt 0.5 --threads 1 --details " + details);
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 500);
  EXPECT_THAT(r.err, HasSubstr(path + ": scene is not at rest"));
  EXPECT_THAT(r.err, HasSubstr(": b0 (moved "));
  EXPECT_TRUE(r.out.empty());
  // Every box fell in the one rest-check run of 0.5 s; no removal ran.
  const nlohmann::json d = nlohmann::json::parse(testing::Slurp(details));
  EXPECT_EQ(d.at("at_rest"), false);
  EXPECT_EQ(d.at("not_at_rest").size(), 2000u);
  EXPECT_NEAR(d.at("rest_check").at("simulated_s").get<double>(), 0.5, 1e-9);
  EXPECT_EQ(d.at("removals"), nlohmann::json::array());
}

}  // namespace
}  // namespace supportbench
