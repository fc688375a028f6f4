#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_test.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using ::testing::HasSubstr;
using testing::RunCli;

const std::string kFig3b = std::string(SUPPORTBENCH_SOURCE_DIR) + "/scenes/bundled/fig3b.json";

TEST(ExtractCli, PrintsTheGraphJson) {
  const auto r = RunCli("extract " + kFig3b);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const GraphDocument doc = ParseGraph(r.out, "stdout");
  EXPECT_EQ(doc.strategy, "a10N+UD");
  EXPECT_EQ(doc.graph.nodes(), (std::vector<std::string>{"table", "C", "A", "B"}));
  EXPECT_EQ(doc.graph.num_edges(), 4);
  EXPECT_EQ(doc.graph.Kind(3, 2), EdgeKind::kUncertain);
}

TEST(ExtractCli, StrategyMarginAndDotOptions) {
  const std::string dot = ::testing::TempDir() + "supportbench_extract_cli_fig3b.dot";
  std::filesystem::remove(dot);
  const auto r =
      RunCli("extract " + kFig3b + " --strategy A10S --contact-margin 0.005 --dot " + dot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ParseGraph(r.out, "stdout").strategy, "a10S");
  EXPECT_THAT(testing::Slurp(dot), HasSubstr("digraph"));
}

TEST(ExtractCli, SeaWritesRegionsLpStatusAndSlacks) {
  const std::string details = ::testing::TempDir() + "supportbench_extract_cli_sea.json";
  std::filesystem::remove(details);
  const auto r = RunCli("extract " + kFig3b + " --strategy sea --details " + details);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const GraphDocument doc = ParseGraph(r.out, "stdout");
  EXPECT_EQ(doc.strategy, "sea");
  EXPECT_EQ(doc.graph.Kind(3, 2), EdgeKind::kUncertain);  // (B, A)
  const std::string text = testing::Slurp(details);
  EXPECT_THAT(text, HasSubstr("\"lp_status\": \"optimal\""));
  EXPECT_THAT(text, HasSubstr("\"object_slack\""));
  EXPECT_THAT(text, HasSubstr("\"kind\": \"polygon\""));
  // Samples on three threads: the same graph and the same details, LP work included.
  const std::string details3 = ::testing::TempDir() + "supportbench_extract_cli_sea3.json";
  const auto threads =
      RunCli("extract " + kFig3b + " --strategy sea --threads 3 --details " + details3);
  ASSERT_EQ(threads.exit_code, 0) << threads.err;
  EXPECT_EQ(threads.out, r.out);
  EXPECT_EQ(testing::Slurp(details3), text);
  const auto certain = RunCli("extract " + kFig3b + " --strategy sea-certain");
  ASSERT_EQ(certain.exit_code, 0) << certain.err;
  EXPECT_FALSE(ParseGraph(certain.out, "stdout").graph.HasEdge(3, 2));
}

TEST(ExtractCli, AFailedStrategyExitsOneWithTheReasonAndWritesTheDetails) {
  const std::string details = ::testing::TempDir() + "supportbench_extract_cli_sea_failed.json";
  std::filesystem::remove(details);
  const auto r =
      RunCli("extract " + kFig3b + " --strategy sea --lp-iteration-limit 0 --details " + details);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("strategy sea failed: sample nominal, at rest: Clp status 3"));
  EXPECT_THAT(r.err, HasSubstr("the iteration limit was reached"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("internal error")));
  EXPECT_EQ(r.out, "");
  const nlohmann::json j = nlohmann::json::parse(testing::Slurp(details));
  EXPECT_EQ(j["sea"]["failed"], true);
}

TEST(ExtractCli, BadInputExitsTwoWithAMessage) {
  const auto missing = RunCli("extract /nonexistent/scene.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent/scene.json"));
  const auto strategy = RunCli("extract " + kFig3b + " --strategy a10Q");
  EXPECT_EQ(strategy.exit_code, 2);
  EXPECT_THAT(strategy.err, HasSubstr("a10Q"));
  const auto margin = RunCli("extract " + kFig3b + " --contact-margin -1");
  EXPECT_EQ(margin.exit_code, 2);
  EXPECT_THAT(margin.err, HasSubstr("contact margin"));
  const auto rs = RunCli("extract " + kFig3b + " --rs-min 2");
  EXPECT_EQ(rs.exit_code, 2);
  const auto threads = RunCli("extract " + kFig3b + " --strategy sea --threads -1");
  EXPECT_EQ(threads.exit_code, 2);
  EXPECT_THAT(threads.err, HasSubstr("--threads '-1': must be in [0, 1024]"));
  const auto flag = RunCli("extract " + kFig3b + " --bogus");
  EXPECT_EQ(flag.exit_code, 2);
  const auto none = RunCli("");
  EXPECT_EQ(none.exit_code, 2);
  // Bad scene content names the field; nothing on stdout.
  const std::string bad = ::testing::TempDir() + "supportbench_extract_cli_bad_scene.json";
  WriteFileAtomic(bad, R"({"format": "supportbench.scene", "version": 1, "name": "x",
    "objects": [{"id": "A", "shape": {"type": "sphere", "radius": -1}, "position": [0,0,0],
                 "orientation_wxyz": [1,0,0,0]}]})");
  const auto content = RunCli("extract " + bad);
  EXPECT_EQ(content.exit_code, 2);
  EXPECT_THAT(content.err, HasSubstr("radius"));
  EXPECT_TRUE(content.out.empty());
}

TEST(ExtractCli, HelpOnEverySubcommand) {
  const auto top = RunCli("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_THAT(top.out, HasSubstr("extract"));
  for (const std::string sub : {"extract", "groundtruth", "settle", "generate", "render",
                                "perceive", "manipulate", "table", "replay", "report"}) {
    EXPECT_THAT(top.out, HasSubstr(sub));
    const auto r = RunCli(sub + " --help", "help_" + sub);
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_THAT(r.out, HasSubstr("Usage")) << sub;
  }
}

}  // namespace
}  // namespace supportbench
