// `supportbench manipulate` on the command line: exit codes, the report's fields and --out.
// Runs the built binary (tools/supportbench under the build folder); fails when it is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "robot/robot_description.h"
#include "scenes/scene_io.h"

#define SUPPORTBENCH_CLI SUPPORTBENCH_BINARY_DIR "/tools/supportbench"
#include "tests/core/test_scenes.h"
#include "tests/robot/bridge_scene.h"
#include "tests/tools/cli_test.h"

namespace supportbench {
namespace {

using testing::RunCli;

const std::string kScenes = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";

class ManipulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // A missing binary is a broken build, not a reason to pass: fail.
    ASSERT_TRUE(std::filesystem::exists(SUPPORTBENCH_CLI)) << "no " SUPPORTBENCH_CLI;
  }
};

TEST_F(ManipulateCli, UnknownTargetExitsTwoNamingIt) {
  const auto r = RunCli("manipulate " + kScenes + "vl_shifted.json --action lift --target Nope",
                        "manip_bad_target");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--target 'Nope'"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(ManipulateCli, BadFlagsExitTwo) {
  const std::string scene = kScenes + "vl_shifted.json";
  for (const std::string& flags : {std::string("--action wave --target B"),
                                   std::string("--action lift --target B --mode rash"),
                                   std::string("--action push --target B --direction 0,0,1"),
                                   std::string("--action push --target B --direction 1,x"),
                                   std::string("--action lift --target B --from Nobody")}) {
    const auto r = RunCli("manipulate " + scene + " " + flags, "manip_bad_flags");
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << flags;
  }
  EXPECT_EQ(
      RunCli("manipulate /nonexistent.json --action lift --target B", "manip_nofile").exit_code, 2);
}

// --direction takes a push key's direction name as well as X,Y,Z: az45 is the diagonal.
TEST_F(ManipulateCli, DirectionNameIsTheKeysDirection) {
  const auto r =
      RunCli("manipulate " + kScenes +
                 "vl_shifted.json --action push --target B --mode naive --direction az45",
             "manip_direction_name");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json d = nlohmann::json::parse(r.out).at("direction");
  EXPECT_NEAR(d[0].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(d[1].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(d[2].get<double>(), 0.0);
}

// A robot description without collision shapes is bad input: exit 2 naming the file.
TEST_F(ManipulateCli, RobotWithoutCollisionShapesExitsTwoNamingTheFile) {
  std::string urdf = testing::Slurp(DefaultRobotUrdfPath());
  for (size_t a; (a = urdf.find("<collision>")) != std::string::npos;) {
    const size_t b = urdf.find("</collision>", a);
    ASSERT_NE(b, std::string::npos);
    urdf.erase(a, b + std::string("</collision>").size() - a);
  }
  const std::string dir = ::testing::TempDir() + "supportbench_robot_without_collisions";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/armar.urdf") << urdf;
  const char* before = std::getenv("SUPPORTBENCH_ROBOT_DIR");
  const std::string saved = before ? before : "";
  setenv("SUPPORTBENCH_ROBOT_DIR", dir.c_str(), 1);
  const auto r = RunCli("manipulate " + kScenes + "vl_shifted.json --action lift --target B",
                        "manip_no_collisions");
  if (before) {
    setenv("SUPPORTBENCH_ROBOT_DIR", saved.c_str(), 1);
  } else {
    unsetenv("SUPPORTBENCH_ROBOT_DIR");
  }
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("URDF '" + dir + "/armar.urdf': no link has a <collision> shape"),
            std::string::npos)
      << r.err;
}

// Bad tasks exit 2 with a message naming the flag and its value, before anything runs.
TEST_F(ManipulateCli, BadTasksExitTwoNamingFlagAndValue) {
  const std::string scene = kScenes + "vl_shifted.json";
  const std::pair<std::string, std::string> cases[] = {
      {"--action lift --target table", "--target 'table'"},
      {"--action push --target B --direction 0,0,0", "--direction '0,0,0'"},
      // Direction names as the robot table's push keys spell them (robot/push_direction.h).
      {"--action push --target B --direction az360", "--direction 'az360'"},
      {"--action push --target B --direction north", "--direction 'north'"},
      {"--action push --target B --direction az-45", "--direction 'az-45'"},
      {"--action lift --target B --strategy a10N --mode safe", "--mode 'safe'"},
      {"--action lift --target B --secure A", "--secure needs --mode safe"},
      {"--action lift --target B --mode safe --secure Nope", "--secure 'Nope'"},
      {"--action lift --target B --mode safe --secure table", "--secure 'table'"},
      {"--action lift --target B --mode safe --secure B", "--secure 'B'"},
      // The planner's time budget must be > 0.
      {"--action lift --target B --planner-time-budget 0",
       "--planner-time-budget '0': must be finite and > 0 (seconds)"},
      {"--action lift --target B --planner-time-budget -1", "--planner-time-budget '-1'"},
      // The securing grasp's force limit and the detection threshold must be finite and > 0.
      {"--action lift --target B --grasp-force-limit 0", "--grasp-force-limit '0'"},
      {"--action lift --target B --grasp-force-limit -3", "--grasp-force-limit '-3'"},
      {"--action lift --target B --grasp-force-limit inf", "--grasp-force-limit 'inf'"},
      {"--action lift --target B --load-threshold 0", "--load-threshold '0'"},
      {"--action lift --target B --load-threshold -0.5", "--load-threshold '-0.5'"},
      {"--action lift --target B --load-threshold nan", "--load-threshold 'nan'"},
      // The approach clearance too.
      {"--action lift --target B --approach-clearance 0",
       "--approach-clearance '0': must be finite and > 0 (metres)"},
      {"--action lift --target B --approach-clearance -0.002", "--approach-clearance '-0.002'"}};
  for (const auto& [flags, named] : cases) {
    const auto r = RunCli("manipulate " + scene + " " + flags, "manip_bad_task");
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << flags << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << flags;
  }
}

TEST_F(ManipulateCli, ShiftedLiftReportAndTraces) {
  const std::string out = ::testing::TempDir() + "manip_out";
  std::filesystem::remove_all(out);
  const auto r =
      RunCli("manipulate " + kScenes + "vl_shifted.json --action lift --target B --out " + out,
             "manip_ok");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // Versioned JSON with sorted keys: the text is what a sorted dump of it gives.
  EXPECT_EQ(j.at("format"), "supportbench.manipulation_report");
  EXPECT_EQ(j.at("version"), 1);
  EXPECT_EQ(r.out, j.dump(2) + "\n");
  EXPECT_TRUE(j.at("safe_strategy").get<bool>());
  EXPECT_FALSE(j.at("why").get<std::string>().empty());
  EXPECT_EQ(j.at("hands").at("acting"), "right");
  EXPECT_EQ(j.at("hands").at("securing"), "left");
  EXPECT_EQ(j.at("secured_object"), "A");
  EXPECT_TRUE(j.at("peak_filtered_force_N").is_number());
  EXPECT_FALSE(j.at("fall_detected").get<bool>());
  EXPECT_TRUE(j.at("action_succeeded").get<bool>());
  EXPECT_EQ(j.at("graph_new").at("format"), "supportbench.graph");
  // G_corr has lost the uncertain edge (B, A).
  for (const auto& e : j.at("graph_corrected").at("edges")) {
    EXPECT_FALSE(e.at("from") == "B" && e.at("to") == "A");
  }
  const auto& objects = j.at("objects");
  EXPECT_EQ(objects.size(), 4u);
  EXPECT_GT(objects.at("B").at("displacement_m").get<double>(), 0.07);
  const auto touches = objects.at("B").at("touches").get<std::vector<std::string>>();
  EXPECT_NE(std::find(touches.begin(), touches.end(), "hand_right"), touches.end());
  const std::string csv = testing::Slurp(out + "/force_trace.csv");
  EXPECT_EQ(csv.rfind("t_s,raw_N,filtered_units\n", 0), 0u);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 150);
  EXPECT_NE(testing::Slurp(out + "/force_trace.svg").find("<polyline"), std::string::npos);
}

// --secure picks the object Algorithm 1 secures, as the robot table's "safe:ID" runs do, even
// where the strategy's graph names another or none.
TEST_F(ManipulateCli, SecureChoosesTheSecuredObject) {
  const auto r = RunCli("manipulate " + kScenes +
                            "vl_shifted.json --action lift --target B --strategy a10N "
                            "--mode safe --secure C",
                        "manip_secure");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("secured_object"), "C");
  EXPECT_TRUE(j.at("safe_strategy").get<bool>());
}

// The report names the acting candidate the plan used and how T left the held S: the bridge
// of extraction_test (board S on brick T's last 3 cm and on cube U) lifted with S secured
// slides T out from under S, one via pose, and executes; a one-hand lift of the same T has an
// acting candidate and no extraction.
TEST_F(ManipulateCli, ReportNamesTheActingCandidateAndTheExtraction) {
  const Scene scene = testing::Bridge();
  const std::string path = ::testing::TempDir() + "manip_bridge.json";
  WriteSceneFile(scene, path);

  const auto safe =
      RunCli("manipulate " + path + " --action lift --target T --from table --mode safe --secure S",
             "manip_bridge_safe");
  ASSERT_EQ(safe.exit_code, 0) << safe.err;
  const nlohmann::json j = nlohmann::json::parse(safe.out);
  ASSERT_TRUE(j.at("executed").get<bool>()) << j.at("why");
  const nlohmann::json& e = j.at("extraction");
  ASSERT_TRUE(e.is_object()) << j.dump(1);
  EXPECT_EQ(e.at("action"), "lift");
  EXPECT_EQ(e.at("kind"), "slide, then raise");
  EXPECT_EQ(e.at("via_poses"), 1);
  EXPECT_GE(e.at("tried").get<int>(), 1);
  EXPECT_EQ(e.at("outcome"), "executed");
  EXPECT_NE(e.at("name").get<std::string>().find("slid 0.030 m toward -x"), std::string::npos)
      << e.at("name");
  const nlohmann::json& c = j.at("acting_candidate");
  ASSERT_TRUE(c.is_object());
  // The candidate's name ends with the extraction's; its kind is a top or a side grasp.
  const std::string name = c.at("name");
  EXPECT_NE(name.find(e.at("name").get<std::string>()), std::string::npos) << name;
  const std::string kind = c.at("kind");
  EXPECT_TRUE(kind == "top" || kind == "top offset" || kind == "side") << kind;
  EXPECT_EQ(name.rfind(kind + " ", 0), 0u) << name << " / " << kind;

  const auto naive =
      RunCli("manipulate " + path + " --action lift --target T --from table " + "--mode naive",
             "manip_bridge_naive");
  ASSERT_EQ(naive.exit_code, 0) << naive.err;
  const nlohmann::json n = nlohmann::json::parse(naive.out);
  EXPECT_TRUE(n.at("extraction").is_null());
  // "fallen" lists, in scene order, exactly the objects whose outcome says they fell.
  std::vector<std::string> fell;
  for (const char* id : {"table", "T", "U", "S"}) {
    if (n.at("objects").at(id).at("fell").get<bool>()) fell.push_back(id);
  }
  EXPECT_EQ(n.at("fallen").get<std::vector<std::string>>(), fell);
  ASSERT_TRUE(n.at("acting_candidate").is_object()) << n.at("why");
  EXPECT_FALSE(n.at("acting_candidate").at("kind").get<std::string>().empty());
}

}  // namespace
}  // namespace supportbench
