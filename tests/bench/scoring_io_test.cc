// Scene folders read for scoring: ground truths and perceived scenes of another scene refused,
// graph files read onto scene indices, folders reached twice kept once, errors naming the file, and
// the strategy and input lists.
#include "bench/scoring_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/table_output.h"
#include "scenes/scene_io.h"
#include "tests/bench/scoring_fixture.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using testing::GtJson;
using testing::ScoringTest;
using testing::Stack;

// A ground-truth graph of another scene (other ids) is refused naming both files, for each
// of the three graphs a scene folder holds; so is a perceived scene of another scene.
TEST_F(ScoringTest, GraphsAndPerceivedScenesOfAnotherSceneAreRefused) {
  const std::string dir = WriteScene("s", 1);
  Scene other = Stack(2);
  other.objects[1].id = "c";
  for (const auto& [file, mode] : {std::pair{"groundtruth.json", GtMode::kDirect},
                                   std::pair{"groundtruth_reduced.json", GtMode::kReduced},
                                   std::pair{"groundtruth_closure.json", GtMode::kReduced}}) {
    SCOPED_TRACE(file);
    const std::string mode_name = std::string(file) == "groundtruth_closure.json" ? "closure"
                                  : mode == GtMode::kDirect                       ? "direct"
                                                                                  : "reduced";
    WriteFileAtomic(dir + "/" + file, GtJson(other, {{"c", "b"}}, mode_name.c_str()));
    EXPECT_THROWS_WITH(LoadScene(dir, mode, false), InputError,
                       dir + "/" + file + ": does not belong to " + dir + "/scene.json",
                       "lacks the objects \"a\"",
                       "has nodes that are no objects of the scene: \"c\"");
    WriteScene("s", 1);
  }
  Scene perceived = other;
  perceived.name = "stack-2_perceived";
  WriteSceneFile(perceived, dir + "/perceived_scene.json");
  EXPECT_THROWS_WITH(LoadScene(dir, GtMode::kDirect, true), InputError,
                     dir + "/perceived_scene.json: does not belong to " + dir + "/scene.json",
                     "neither objects of the scene nor unmatched_K: \"c\"");
  // Same ids, but named after another scene by perception.
  perceived = Stack(1);
  perceived.name = "stack-2_perceived";
  WriteSceneFile(perceived, dir + "/perceived_scene.json");
  EXPECT_THROWS_WITH(LoadScene(dir, GtMode::kDirect, true), InputError,
                     "is named \"stack-2_perceived\", not \"stack-1_perceived\"");
  perceived.name = "stack-1_perceived";
  WriteSceneFile(perceived, dir + "/perceived_scene.json");
  EXPECT_TRUE(LoadScene(dir, GtMode::kDirect, true).perceived.has_value());
}

// LoadScene reads the perceived ids into the correspondence once; a perceived scene made in
// memory without one is refused by PerceivedMatch rather than scored by accident.
TEST_F(ScoringTest, LoadSceneBuildsThePerceivedCorrespondence) {
  const std::string dir = WriteScene("s", 1);
  Scene perceived = Stack(1);  // table, a, b
  std::reverse(perceived.objects.begin(), perceived.objects.end());
  perceived.objects[0].id = "unmatched_0";  // b, not matched
  WriteSceneFile(perceived, dir + "/perceived_scene.json");
  SceneData data = LoadScene(dir, GtMode::kDirect, true);
  EXPECT_EQ(PerceivedMatch(data).true_of_seen, (std::vector<int>{-1, 1, 0}));
  EXPECT_EQ(PerceivedMatch(data).seen_of_true, (std::vector<int>{2, 1, -1}));
  data.perceived_match = SceneCorrespondence{};
  EXPECT_THROWS_WITH(PerceivedMatch(data), std::invalid_argument, "perceived_match does not fit");
  data.perceived.reset();
  EXPECT_THROW(PerceivedMatch(data), std::invalid_argument);
}

// A graph file listing the scene's objects in another order is read onto the scene's indices:
// node i is the scene's object i, and the edges keep their named ends and kinds.
TEST_F(ScoringTest, GraphFilesAreReadOntoSceneIndices) {
  const std::string dir = WriteScene("s", 1);
  Scene reversed = Stack(1);
  std::reverse(reversed.objects.begin(), reversed.objects.end());
  WriteFileAtomic(dir + "/groundtruth.json",
                  GtJson(reversed, {{"a", "b"}, {"table", "a"}}, "direct"));
  const SceneData data = LoadScene(dir, GtMode::kDirect, false);
  const std::vector<std::string> ids = {"table", "a", "b"};
  for (const SupportGraph* g : {&data.gt, &data.gt_direct, &data.removal}) {
    EXPECT_EQ(g->nodes(), ids);
  }
  EXPECT_EQ(data.gt.Edges(),
            (std::vector<Edge>{{0, 1, EdgeKind::kCertain}, {1, 2, EdgeKind::kCertain}}));
}

// Folders reached twice (named twice, or a set and one of its scenes) are kept once, in the
// order they first came, and the later ones are reported.
TEST_F(ScoringTest, RepeatedSceneFoldersAreKeptOnce) {
  const std::string a = WriteScene("set/scenes/000000", 1);
  const std::string b = WriteScene("set/scenes/000001", 2);
  const std::string set = (root_ / "set").string();
  std::vector<std::string> repeated;
  EXPECT_EQ(ResolveSceneDirs({set, b, set + "/", set + "/scenes/../scenes/000000"}, &repeated),
            (std::vector<std::string>{a, b}));
  EXPECT_EQ(repeated.size(), 4u);
  repeated.clear();
  EXPECT_EQ(ResolveSceneDirs({b, a}, &repeated), (std::vector<std::string>{b, a}));
  EXPECT_TRUE(repeated.empty());
}

TEST_F(ScoringTest, ErrorsNameTheFile) {
  const std::string dir = WriteScene("s", 1);
  fs::remove(dir + "/groundtruth_reduced.json");
  try {
    LoadScene(dir, GtMode::kReduced, false);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/groundtruth_reduced.json"), std::string::npos)
        << e.what();
  }
  try {
    LoadScene(dir, GtMode::kDirect, true);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("perceived_scene.json: missing"), std::string::npos)
        << e.what();
  }
  // A graph file with the wrong kind.
  WriteFileAtomic(dir + "/groundtruth.json", "{\"format\": \"supportbench.graph\"}");
  EXPECT_THROW(LoadScene(dir, GtMode::kDirect, false), InputError);
  fs::create_directories(root_ / "empty/scenes");
  EXPECT_THROW(ResolveSceneDirs({(root_ / "empty").string()}), InputError);
  EXPECT_THROW(ResolveSceneDirs({(root_ / "nope").string()}), InputError);
}

TEST(ParseTest, StrategiesAndInputs) {
  const auto s = ParseStrategyList("a0,A10n+ud");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].Name(), "a10N+UD");
  EXPECT_EQ(ParseStrategyList("paper").size(), 6u);
  const auto d = ParseStrategyList("default");
  ASSERT_EQ(d.size(), 8u);
  EXPECT_EQ(d[6].Name(), "sea");
  EXPECT_EQ(ParseStrategyList("").size(), 8u);
  EXPECT_EQ(ParseStrategyList("sea-certain,a0")[0].Name(), "sea-certain");
  EXPECT_THROW(ParseStrategyList("a0,a0"), std::invalid_argument);
  EXPECT_THROW(ParseStrategyList("b7"), std::invalid_argument);
  EXPECT_THROW(ParseStrategyList("a0,"), std::invalid_argument);
  EXPECT_EQ(ParseInputKinds("both").size(), 2u);
  EXPECT_THROW(ParseInputKinds("truth"), std::invalid_argument);
}

// Library messages name the value, never a command-line flag (the command line adds those).
TEST(ParseTest, MessagesNameTheValueNotAFlag) {
  const auto message = [](auto&& parse) {
    try {
      parse();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::pair<std::string, std::string> cases[] = {
      {message([] { ParseInputKinds("truth"); }), "input kinds 'truth'"},
      {message([] { ParseStrategyList("a0,b7"); }), "strategy list 'a0,b7': bad strategy 'b7'"},
      {message([] { ParseStrategyList("a0,a0"); }), "'a0' given twice"},
      {message([] { ParseSplitBy("colour"); }), "split key 'colour'"},
      {message([] { ParseTableLayout("tall"); }), "table layout 'tall'"},
  };
  for (const auto& [text, named] : cases) {
    EXPECT_NE(text.find(named), std::string::npos) << text;
    EXPECT_EQ(text.find("--"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace supportbench
