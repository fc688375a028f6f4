// `supportbench groundtruth` and `supportbench generate` run as a user would: through the
// built binary, checking exit codes, output files, determinism, shards and resume.
#include "tests/tools/cli_test.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "scenes/scene_io.h"
#include "tests/sim/test_scenes.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = SUPPORTBENCH_CLI;
const std::string kBundled = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/";

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("supportbench_sim_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `supportbench ARGS`, keeping stdout and stderr; returns the exit code.
  int Run(const std::string& args) {
    const testing::CliResult r = testing::RunCli(args);
    out_ = r.out;
    err_ = r.err;
    return r.exit_code;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Read(const std::string& path) { return testing::Slurp(path); }
  static std::map<std::string, std::string> Tree(const fs::path& root) {
    return testing::FileTree(root);
  }

  fs::path dir_;
  std::string out_, err_;
};

// Ground truth of a bundled scene: graph JSON of kind ground_truth with top-down support.
TEST_F(CliTest, GroundTruthBundled) {
  ASSERT_EQ(Run("groundtruth " + kBundled + "fig3b.json --threads 2"), 0) << err_;
  const nlohmann::json j = nlohmann::json::parse(out_);
  EXPECT_EQ(j["kind"], "ground_truth");
  EXPECT_EQ(j["gt_mode"], "direct");
  bool top_down = false;
  for (const auto& e : j["edges"]) top_down |= e["from"] == "B" && e["to"] == "A";
  EXPECT_TRUE(top_down) << out_;
  for (const char* mode : {"reduced", "closure"}) {
    ASSERT_EQ(Run("groundtruth " + kBundled + "fig3a.json --gt " + mode), 0) << err_;
    EXPECT_EQ(nlohmann::json::parse(out_)["gt_mode"], mode);
  }
  // --details: R, contacts, rest forces, motions per removal.
  ASSERT_EQ(Run("groundtruth " + kBundled + "fig3a.json --details " + Path("d.json")), 0);
  const nlohmann::json d = nlohmann::json::parse(Read(Path("d.json")));
  for (const char* key : {"R", "contact_pairs", "rest_forces", "removals"}) {
    EXPECT_TRUE(d.contains(key)) << key;
  }
  EXPECT_EQ(d["removals"].size(), 5u);
}

// Output does not depend on the thread count.
TEST_F(CliTest, GroundTruthThreadsIdentical) {
  const std::string scene = kBundled + "fig4.json";
  ASSERT_EQ(Run("groundtruth " + scene + " --threads 1 --details " + Path("d1")), 0);
  const std::string one = out_;
  ASSERT_EQ(Run("groundtruth " + scene + " --threads 2 --details " + Path("d2")), 0);
  EXPECT_EQ(out_, one);
  EXPECT_EQ(Read(Path("d1")), Read(Path("d2")));
}

// --full-removals (every removal simulates the whole world) prints the same graph; its details
// record the option and that every removal simulated all other dynamic objects.
TEST_F(CliTest, GroundTruthFullRemovalsSameGraph) {
  const std::string scene = kBundled + "fig3c.json";
  ASSERT_EQ(Run("groundtruth " + scene), 0) << err_;
  const std::string bounded = out_;
  ASSERT_EQ(Run("groundtruth " + scene + " --full-removals --details " + Path("full")), 0) << err_;
  EXPECT_EQ(out_, bounded);
  const nlohmann::json d = nlohmann::json::parse(Read(Path("full")));
  EXPECT_FALSE(d["options"]["bounded_removals"].get<bool>());
  // fig3c: a static table and five dynamic objects.
  for (const auto& run : d["removals"]) {
    EXPECT_EQ(run["simulated_objects"].get<int>(), run["removed"] == "table" ? 5 : 4)
        << run["removed"];
  }
}

// Bad arguments and bad files exit 2 with a message naming the problem.
TEST_F(CliTest, GroundTruthBadArguments) {
  const std::string scene = kBundled + "fig3a.json";
  EXPECT_EQ(Run("groundtruth " + scene + " --gt transitive"), 2);
  EXPECT_NE(err_.find("--gt: unknown ground truth mode 'transitive'"), std::string::npos) << err_;
  EXPECT_EQ(Run("groundtruth " + scene + " --t-gt -1"), 2);
  EXPECT_NE(err_.find("t_gt"), std::string::npos) << err_;
  EXPECT_EQ(Run("groundtruth " + scene + " --move-mm 0"), 2);
  EXPECT_EQ(Run("groundtruth " + scene + " --threads -2"), 2);
  EXPECT_EQ(Run("groundtruth " + scene + " --t-gt abc"), 2);
  // The ensemble's K: 0, negative and absurd values name the flag and the value.
  for (const char* k : {"0", "-3", "65", "1000000000000"}) {
    EXPECT_EQ(Run("groundtruth " + scene + " --gt-ensemble " + k), 2) << k;
    EXPECT_NE(err_.find(std::string("--gt-ensemble '") + k + "'"), std::string::npos) << err_;
  }
  EXPECT_EQ(Run("groundtruth " + scene + " --gt-ensemble 2 --no-gt-ensemble"), 2);
  EXPECT_NE(err_.find("--no-gt-ensemble: cannot be combined with --gt-ensemble 2"),
            std::string::npos)
      << err_;
  EXPECT_EQ(Run("groundtruth"), 2);
  EXPECT_EQ(Run("groundtruth " + Path("missing.json")), 2);
  EXPECT_NE(err_.find("missing.json"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
}

// --engine mujoco: the same graph file (format and, on a bundled scene, edges) as Bullet's;
// the details say which engine; --gt-engines adds MuJoCo's nominal run as a member.
TEST_F(CliTest, GroundTruthInMujoco) {
  const std::string scene = kBundled + "fig3a.json";
  ASSERT_EQ(Run("groundtruth " + scene + " --no-gt-ensemble"), 0) << err_;
  const nlohmann::json bullet = nlohmann::json::parse(out_);
  ASSERT_EQ(
      Run("groundtruth " + scene + " --no-gt-ensemble --engine mujoco --details " + Path("d.json")),
      0)
      << err_;
  const nlohmann::json mujoco = nlohmann::json::parse(out_);
  EXPECT_EQ(mujoco, bullet);
  EXPECT_EQ(nlohmann::json::parse(Read(Path("d.json")))["options"]["engine"], "mujoco");
  ASSERT_EQ(Run("groundtruth " + scene + " --gt-ensemble 2 --gt-engines bullet,mujoco"), 0) << err_;
  const nlohmann::json both = nlohmann::json::parse(out_);
  EXPECT_EQ(both["ensemble"]["engines"], (nlohmann::json{{"bullet", 2}, {"mujoco", 1}}));
  EXPECT_EQ(both["edges"], bullet["edges"]);
}

// Unknown engines, malformed engine lists, local removals in MuJoCo and a body MuJoCo cannot
// take exit 2 naming the flag (or the object) and the value.
TEST_F(CliTest, GroundTruthEngineBadInput) {
  const std::string scene = kBundled + "fig3a.json";
  EXPECT_EQ(Run("groundtruth " + scene + " --engine ode"), 2);
  EXPECT_NE(err_.find("--engine: unknown engine 'ode' (expected bullet or mujoco)"),
            std::string::npos)
      << err_;
  EXPECT_EQ(Run("groundtruth " + scene + " --gt-engines bullet,physx"), 2);
  EXPECT_NE(err_.find("--gt-engines: unknown engine 'physx'"), std::string::npos) << err_;
  EXPECT_EQ(Run("groundtruth " + scene + " --gt-engines bullet,mujoco,mujoco"), 2);
  EXPECT_NE(err_.find("--gt-engines: engine 'mujoco' given twice"), std::string::npos) << err_;
  EXPECT_EQ(Run("groundtruth " + scene + " --gt-engines mujoco"), 2);
  EXPECT_NE(err_.find("leaves out the nominal engine 'bullet'"), std::string::npos) << err_;
  EXPECT_EQ(Run("groundtruth " + scene + " --engine mujoco --local-removals"), 2);
  EXPECT_NE(err_.find("--local-removals"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());

  // A 0.1 mm grain of default mass: Bullet takes it, MuJoCo's compiler cannot.
  const Scene s = testing::Stack3WithGrain();
  WriteSceneFile(s, Path("grain.json"));
  EXPECT_EQ(Run("groundtruth " + Path("grain.json") + " --engine mujoco --no-gt-ensemble"), 2);
  EXPECT_NE(err_.find("grain.json: object 'grain' (index 4): field 'shape': MuJoCo cannot"),
            std::string::npos)
      << err_;
  EXPECT_TRUE(out_.empty());
}

// A scene that is not at rest exits 2 naming the objects that moved.
TEST_F(CliTest, GroundTruthNotAtRest) {
  Scene s = testing::Stack3();
  s.objects[3].position_WB.z() += 0.05;  // C floats 5 cm above B
  WriteSceneFile(s, Path("floating.json"));
  EXPECT_EQ(Run("groundtruth " + Path("floating.json")), 2);
  EXPECT_NE(err_.find("not at rest"), std::string::npos) << err_;
  EXPECT_NE(err_.find("C ("), std::string::npos) << err_;
  EXPECT_EQ(err_.find("B ("), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
}

// Two runs (and two thread counts) give byte-identical folders; the stored ground truth is
// what `groundtruth` computes again; scene i equals `--count 1 --seed S+i`.
TEST_F(CliTest, GenerateDeterministicAndReplayable) {
  const std::string groups = " --family groups";
  ASSERT_EQ(Run("generate --count 2 --seed 7 --out " + Path("a") + " --threads 2" + groups), 0)
      << err_;
  EXPECT_NE(err_.find("2 scenes written"), std::string::npos) << err_;
  ASSERT_EQ(Run("generate --count 2 --seed 7 --out " + Path("b") + " --threads 1" + groups), 0)
      << err_;
  const auto a = Tree(Path("a"));
  EXPECT_EQ(a, Tree(Path("b")));
  // manifest + 2 x (6 files + 3 views x depth/label/rgb + scene_camera.json + cloud.pcd)
  EXPECT_EQ(a.size(), 35u);
  for (const char* f :
       {"manifest.json", "scenes/000000/scene.json", "scenes/000001/groundtruth.json",
        "scenes/000001/depth/000002.png", "scenes/000001/label/000000.png",
        "scenes/000001/rgb/000001.png", "scenes/000001/scene_camera.json",
        "scenes/000001/cloud.pcd", "scenes/000001/groundtruth_reduced.json",
        "scenes/000001/groundtruth_closure.json", "scenes/000001/groundtruth_details.json",
        "scenes/000001/stats.json"}) {
    EXPECT_TRUE(a.count(f)) << f;
  }
  const nlohmann::json manifest = nlohmann::json::parse(a.at("manifest.json"));
  EXPECT_EQ(manifest["seed"], 7);
  EXPECT_EQ(manifest["count"], 2);
  // Every command's manifest fields (BaseManifest), then generate's own; nothing that differs
  // between runs (no time, host, threads or output folder), as the identical trees show.
  std::set<std::string> keys;
  for (const auto& [key, value] : manifest.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{
                      "arguments", "bullet_version", "command", "count", "format", "git_commit",
                      "ground_truth_ensemble", "layout", "not_recorded", "parameters", "perception",
                      "project_version", "render", "renderer", "scene_seed", "seed", "version"}));
  EXPECT_EQ(manifest["command"], "generate");
  EXPECT_EQ(manifest["renderer"], "osmesa");
  EXPECT_EQ(manifest["perception"], "pcl");

  // Scene 1 has seed 8 and replays alone.
  const Scene scene1 = ReadSceneFile(Path("a/scenes/000001/scene.json"));
  ASSERT_TRUE(scene1.seed.has_value());
  EXPECT_EQ(*scene1.seed, 8u);
  ASSERT_EQ(Run("generate --count 1 --seed 8 --out " + Path("c") + groups), 0) << err_;
  EXPECT_EQ(Tree(Path("c/scenes/000000")), Tree(Path("a/scenes/000001")));

  // Ground truth again on the written scene gives what was stored.
  ASSERT_EQ(
      Run("groundtruth " + Path("a/scenes/000001/scene.json") + " --details " + Path("d.json")), 0)
      << err_;
  EXPECT_EQ(out_, a.at("scenes/000001/groundtruth.json"));
  EXPECT_EQ(Read(Path("d.json")), a.at("scenes/000001/groundtruth_details.json"));
  ASSERT_EQ(Run("groundtruth " + Path("a/scenes/000001/scene.json") + " --gt reduced"), 0);
  EXPECT_EQ(out_, a.at("scenes/000001/groundtruth_reduced.json"));
}

// Shards 0/2 and 1/2 into one folder equal one unsharded run.
TEST_F(CliTest, GenerateShards) {
  const std::string args = "generate --count 3 --seed 11 --family groups --out ";
  ASSERT_EQ(Run(args + Path("full")), 0) << err_;
  ASSERT_EQ(Run(args + Path("sh") + " --shard 0/2"), 0) << err_;
  EXPECT_NE(err_.find("2 scenes written"), std::string::npos) << err_;
  ASSERT_EQ(Run(args + Path("sh") + " --shard 1/2"), 0) << err_;
  EXPECT_EQ(Tree(Path("full")), Tree(Path("sh")));
}

// Resume: complete scenes are skipped; a scene deleted or left half-written (no scene.json,
// a stray temporary) is written again, identically; a killed run leaves no partial file.
TEST_F(CliTest, GenerateResume) {
  const std::string groups = " --family groups";
  ASSERT_EQ(Run("generate --count 3 --seed 3 --out " + Path("r") + groups), 0) << err_;
  const auto reference = Tree(Path("r"));
  fs::remove_all(Path("r/scenes/000001"));
  fs::remove(Path("r/scenes/000002/scene.json"));
  std::ofstream(Path("r/scenes/000002/groundtruth.json.tmp.12345")) << "{ partial";
  // One in a subfolder too (depth/, label/, rgb/ hold the views), from another machine.
  fs::create_directories(Path("r/scenes/000002/depth"));
  std::ofstream(Path("r/scenes/000002/depth/000000.png.tmp.elsewhere.12345")) << "partial";
  ASSERT_EQ(Run("generate --count 3 --seed 3 --out " + Path("r") + groups), 0) << err_;
  EXPECT_NE(err_.find("2 scenes written, 1 already complete"), std::string::npos) << err_;
  EXPECT_EQ(Tree(Path("r")), reference);
  EXPECT_FALSE(fs::exists(Path("r/scenes/000002/depth/000000.png.tmp.elsewhere.12345")));

  // A run killed at some point, then resumed, ends with the same files.
  const std::string kill = "timeout -s KILL 0.4 " + kBinary +
                           " generate --count 3 --seed 3 --out " + Path("k") + groups +
                           " --threads 1 >/dev/null 2>&1";
  std::system(kill.c_str());
  for (const auto& [name, content] : Tree(Path("k"))) {
    EXPECT_TRUE(reference.count(name) || name.find(".tmp.") != std::string::npos) << name;
    if (reference.count(name)) {
      EXPECT_EQ(content, reference.at(name)) << name;
    }
  }
  ASSERT_EQ(Run("generate --count 3 --seed 3 --out " + Path("k") + groups), 0) << err_;
  EXPECT_EQ(Tree(Path("k")), reference);
}

// A complete scene whose scene.json was damaged afterwards is neither skipped nor
// overwritten: exit 2 naming the file, and the file stays as it was.
TEST_F(CliTest, GenerateRefusesACompleteSceneWhoseSceneJsonIsDamaged) {
  const std::string args = "generate --count 2 --seed 3 --family groups --out " + Path("d");
  ASSERT_EQ(Run(args), 0) << err_;
  const std::string scene = Path("d/scenes/000001/scene.json");
  std::string text;
  {
    std::ifstream in(scene);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(scene, std::ios::trunc) << text.substr(0, text.size() / 2);
  EXPECT_EQ(Run(args), 2);
  EXPECT_NE(err_.find("000001/scene.json"), std::string::npos) << err_;
  EXPECT_NE(err_.find("to generate it again"), std::string::npos) << err_;
  std::ifstream in(scene);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), text.substr(0, text.size() / 2));
}

// Bad arguments exit 2; a folder made with other arguments is refused.
TEST_F(CliTest, GenerateBadArguments) {
  const std::string out = " --out " + Path("x");
  EXPECT_EQ(Run("generate --count 0" + out), 2);
  EXPECT_NE(err_.find("--count"), std::string::npos) << err_;
  EXPECT_EQ(Run("generate --count 2 --objects 5:3" + out), 2);
  EXPECT_NE(err_.find("5:3"), std::string::npos) << err_;
  EXPECT_EQ(Run("generate --count 2 --objects many" + out), 2);
  EXPECT_EQ(Run("generate --count 2 --shard 2/2" + out), 2);
  EXPECT_EQ(Run("generate --count 2 --shard half" + out), 2);
  EXPECT_EQ(Run("generate --count 2 --threads -1" + out), 2);
  EXPECT_EQ(Run("generate --count 2"), 2);  // --out missing
  EXPECT_EQ(Run("generate --count 2 --family pyramid" + out), 2);
  EXPECT_NE(err_.find("--family: unknown scene family 'pyramid'"), std::string::npos) << err_;
  EXPECT_EQ(Run("generate --count 2 --family heap --objects 1:70" + out), 2);
  EXPECT_NE(err_.find("--objects '1:70'"), std::string::npos) << err_;
  EXPECT_NE(err_.find("2 to 60"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Path("x")));  // nothing written for bad arguments
  ASSERT_EQ(Run("generate --count 1 --seed 1 --views 0 --objects 2:3" + out), 0) << err_;
  EXPECT_EQ(Run("generate --count 1 --seed 2 --views 0 --objects 2:3" + out), 2);
  EXPECT_NE(err_.find("arguments"), std::string::npos) << err_;
}

// Heaps by default: the manifest and every scene's stats.json record the family, the summary
// reports the statistics, and a mixed set holds both families.
TEST_F(CliTest, GenerateHeapsAndMixed) {
  ASSERT_EQ(Run("generate --count 2 --seed 40 --objects 6:8 --views 0 --out " + Path("h")), 0)
      << err_;
  EXPECT_NE(err_.find("mean layers"), std::string::npos) << err_;
  const nlohmann::json manifest = nlohmann::json::parse(Read(Path("h/manifest.json")));
  EXPECT_EQ(manifest["arguments"]["family"], "heap");
  EXPECT_EQ(manifest["parameters"]["family"], "heap");
  for (const char* scene : {"000000", "000001"}) {
    const std::string dir = Path("h/scenes/") + scene;
    const nlohmann::json stats = nlohmann::json::parse(Read(dir + "/stats.json"));
    EXPECT_EQ(stats["format"], "supportbench.scene_stats");
    EXPECT_EQ(stats["family"], "heap");
    EXPECT_GE(stats["dynamic_objects"].get<int>(), 6);
    EXPECT_GE(stats["layers"].get<int>(), 1);
    // The stored scene is at rest: groundtruth accepts it and agrees with the stored graph.
    ASSERT_EQ(Run("groundtruth " + dir + "/scene.json"), 0) << err_;
    EXPECT_EQ(out_, Read(dir + "/groundtruth.json"));
  }
  ASSERT_EQ(
      Run("generate --count 6 --seed 0 --objects 3:5 --views 0 --family mixed --out " + Path("m")),
      0)
      << err_;
  std::set<std::string> families;
  for (int i = 0; i < 6; ++i) {
    const std::string path = Path("m/scenes/00000") + std::to_string(i) + "/stats.json";
    families.insert(nlohmann::json::parse(Read(path))["family"].get<std::string>());
  }
  EXPECT_EQ(families, (std::set<std::string>{"groups", "heap"}));
}

// settle: a dropped scene comes to rest and groundtruth accepts it; a scene with an object
// that falls off is refused naming it, and nothing is written; bad input exits 2.
TEST_F(CliTest, SettleThenGroundTruth) {
  Scene dropped = testing::Stack3();
  for (std::size_t i = 1; i < dropped.objects.size(); ++i) {
    dropped.objects[i].position_WB.z() += 0.02 * i;
  }
  WriteSceneFile(dropped, Path("dropped.json"));
  EXPECT_EQ(Run("groundtruth " + Path("dropped.json")), 2);  // not at rest as it is
  ASSERT_EQ(Run("settle " + Path("dropped.json") + " --out " + Path("settled.json")), 0) << err_;
  EXPECT_NE(err_.find("at rest"), std::string::npos) << err_;
  ASSERT_EQ(Run("groundtruth " + Path("settled.json")), 0) << err_;
  EXPECT_NE(out_.find("\"from\": \"B\""), std::string::npos) << out_;

  Scene stray = dropped;
  stray.objects.push_back(testing::MakeBox("stray", 0.05, 0.05, 0.05, 0.9, 0, 0.1, 0.2));
  WriteSceneFile(stray, Path("stray.json"));
  EXPECT_EQ(Run("settle " + Path("stray.json") + " --out " + Path("s2.json")), 2);
  EXPECT_NE(err_.find("off table"), std::string::npos) << err_;
  EXPECT_NE(err_.find("stray"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Path("s2.json")));

  // --report lists every object that moved past 10 mm or 5 deg, written also on failure.
  Scene raised = testing::Stack3();
  raised.objects[1].position_WB.z() += 0.002;
  raised.objects[2].position_WB.z() += 0.004;
  raised.objects[3].position_WB.z() += 0.03;
  WriteSceneFile(raised, Path("raised.json"));
  ASSERT_EQ(Run("settle " + Path("raised.json") + " --out " + Path("r.json") + " --report " +
                Path("report.json")),
            0)
      << err_;
  const nlohmann::json report = nlohmann::json::parse(Read(Path("report.json")));
  EXPECT_EQ(report["format"], "supportbench.settle_report");
  EXPECT_EQ(report["status"], "settled");
  EXPECT_EQ(report["dynamic_objects"], 3);
  ASSERT_EQ(report["moved"].size(), 1u) << report.dump();
  EXPECT_EQ(report["moved"][0]["id"], "C");
  EXPECT_GT(report["moved"][0]["move_mm"].get<double>(), 20.0);
  EXPECT_NE(err_.find("1 of 3 objects moved more than 10 mm or turned more than 5 deg: C ("),
            std::string::npos)
      << err_;
  EXPECT_EQ(Run("settle " + Path("stray.json") + " --out " + Path("s2.json") + " --report " +
                Path("report2.json")),
            2);
  const nlohmann::json failed = nlohmann::json::parse(Read(Path("report2.json")));
  EXPECT_EQ(failed["status"], "off table");
  EXPECT_EQ(failed["offenders"], nlohmann::json::array({"stray"}));
  EXPECT_FALSE(fs::exists(Path("s2.json")));
  std::ofstream(Path("plain")) << "x";
  EXPECT_EQ(Run("settle " + Path("raised.json") + " --out " + Path("r.json") + " --report " +
                Path("plain/report.json")),
            2);
  EXPECT_NE(err_.find("plain/report.json"), std::string::npos) << err_;

  std::ofstream(Path("notascene.json")) << "{\"format\": \"supportbench.graph\"}";
  EXPECT_EQ(Run("settle " + Path("notascene.json") + " --out " + Path("s3.json")), 2);
  EXPECT_NE(err_.find("notascene.json"), std::string::npos) << err_;
  EXPECT_EQ(Run("settle " + Path("dropped.json") + " --out " + Path("s4.json") + " --max-s -1"), 2);
  EXPECT_NE(err_.find("--max-s"), std::string::npos) << err_;
  std::ofstream(Path("file")) << "x";
  EXPECT_EQ(Run("settle " + Path("dropped.json") + " --out " + Path("file/out.json")), 2);
  EXPECT_NE(err_.find("file/out.json"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Path("s3.json")));
}

// --time-limit: past it groundtruth, settle and extract (sea) exit 2 saying what finished and
// write nothing; a bad value is a usage error naming the flag; a generous one changes nothing.
TEST_F(CliTest, TimeLimitStopsWithWhatFinishedAndWritesNothing) {
  const std::string scene = kBundled + "fig3b.json";
  EXPECT_EQ(Run("groundtruth " + scene + " --time-limit 0.000001 --details " + Path("d.json")), 2);
  EXPECT_NE(err_.find("stopped at --time-limit 1e-06 s after 0 of 5 runs"), std::string::npos)
      << err_;
  EXPECT_NE(err_.find("nothing written"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
  EXPECT_FALSE(fs::exists(Path("d.json")));

  Scene dropped = testing::Stack3();
  for (Object& o : dropped.objects) {
    if (!o.is_static) o.position_WB.z() += 0.02;
  }
  WriteSceneFile(dropped, Path("dropped.json"));
  EXPECT_EQ(
      Run("settle " + Path("dropped.json") + " --out " + Path("s.json") + " --time-limit 0.000001"),
      2);
  EXPECT_NE(err_.find("stopped at --time-limit 1e-06 s after 0 of at most 4 rounds"),
            std::string::npos)
      << err_;
  EXPECT_FALSE(fs::exists(Path("s.json")));

  EXPECT_EQ(
      Run("extract " + scene + " --strategy sea --time-limit 0.000001 --details " + Path("x.json")),
      2);
  EXPECT_NE(err_.find("stopped at --time-limit 1e-06 s after 0 of 11 samples"), std::string::npos)
      << err_;
  EXPECT_FALSE(fs::exists(Path("x.json")));

  for (const std::string& command : {"groundtruth " + scene, "extract " + scene,
                                     "settle " + scene + " --out " + Path("s.json")}) {
    EXPECT_EQ(Run(command + " --time-limit -1"), 2) << command;
    EXPECT_NE(err_.find("--time-limit: time limit must be 0 (none) or in (0, 1e6] seconds, got -1"),
              std::string::npos)
        << err_;
  }

  ASSERT_EQ(Run("groundtruth " + scene), 0) << err_;
  const std::string free = out_;
  ASSERT_EQ(Run("groundtruth " + scene + " --time-limit 3600"), 0) << err_;
  EXPECT_EQ(out_, free);
  ASSERT_EQ(Run("extract " + scene + " --strategy sea"), 0) << err_;
  const std::string sea = out_;
  ASSERT_EQ(Run("extract " + scene + " --strategy sea --time-limit 3600"), 0) << err_;
  EXPECT_EQ(out_, sea);
}

}  // namespace
}  // namespace supportbench
