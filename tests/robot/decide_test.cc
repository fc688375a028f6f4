// The Decide stage (robot/decide.h) on the bundled shifted-board lift, where the reference
// extractor (a10N+UD) leaves the edge (B, A) uncertain: refusal, one hand and Algorithm 1 by
// mode and check. Nothing is simulated.
#include "robot/decide.h"

#include <gtest/gtest.h>

#include <string>

#include "core/extractor.h"
#include "tests/expect_throws.h"
#include "tests/robot/robot_fixtures.h"

namespace supportbench {
namespace {

using testing::BundledScene;  // tests/robot/robot_fixtures.h
using testing::TaskOf;        // tests/robot/robot_fixtures.h

class DecideTest : public ::testing::Test {
 protected:
  DecideTest()
      : scene_(BundledScene("vl_shifted")),
        graph_(ExtractSupport(scene_, ExtractorOptions{}).graph) {}
  ManipulationTask Lift(const std::string& target, const std::string& from) const {
    return TaskOf(scene_, ActionType::kLift, target, from);
  }
  Scene scene_;
  SupportGraph graph_;
};

// B does not rest on the table: lift(B, table) fails SUPP(table, B). Auto refuses; naive
// runs it one-handed anyway.
TEST_F(DecideTest, AutoRefusesWhatTheCheckRefuses) {
  const Decision d = Decide(scene_, graph_, Lift("B", "table"), ManipulationMode::kAuto);
  EXPECT_EQ(d.check.verdict, ActionVerdict::kRefused);
  EXPECT_EQ(d.kind, Decision::Kind::kRefused);
  EXPECT_FALSE(d.act());
  EXPECT_EQ(d.secured, -1);
  EXPECT_EQ(d.why.rfind("action check: refused: ", 0), 0u) << d.why;
  const Decision n = Decide(scene_, graph_, Lift("B", "table"), ManipulationMode::kNaive);
  EXPECT_EQ(n.kind, Decision::Kind::kOneHand);
  EXPECT_TRUE(n.act());
  EXPECT_EQ(n.why, "mode naive: one hand (action check: refused)");
}

// The uncertain (B, A): auto secures A with Algorithm 1; naive acts one-handed.
TEST_F(DecideTest, UnsafeCheckRunsAlgorithm1) {
  ASSERT_EQ(graph_.Kind(scene_.IndexOf("B"), scene_.IndexOf("A")), EdgeKind::kUncertain);
  const Decision d = Decide(scene_, graph_, Lift("B", "A"), ManipulationMode::kAuto);
  EXPECT_EQ(d.check.verdict, ActionVerdict::kUnsafe);
  EXPECT_EQ(d.kind, Decision::Kind::kAlgorithm1);
  EXPECT_EQ(d.secured, scene_.IndexOf("A"));
  EXPECT_TRUE(d.act());
  EXPECT_NE(d.why.find("; Algorithm 1 secures A"), std::string::npos) << d.why;
  const Decision n = Decide(scene_, graph_, Lift("B", "A"), ManipulationMode::kNaive);
  EXPECT_EQ(n.kind, Decision::Kind::kOneHand);
  EXPECT_EQ(n.secured, -1);
}

// Safe mode secures the task's object; a static one makes the task infeasible; a graph
// without doubts and no object given leaves nothing to secure.
TEST_F(DecideTest, SafeModeSecuresTheGivenObject) {
  ManipulationTask task = Lift("B", "A");
  task.secure = scene_.IndexOf("C");
  const Decision d = Decide(scene_, graph_, task, ManipulationMode::kSafe);
  EXPECT_EQ(d.kind, Decision::Kind::kAlgorithm1);
  EXPECT_EQ(d.secured, scene_.IndexOf("C"));
  EXPECT_EQ(d.not_secured, std::vector<int>{scene_.IndexOf("A")});
  EXPECT_EQ(d.why, "mode safe: Algorithm 1 forced, securing C (also at risk, not secured: A)");
  task.secure = scene_.IndexOf("table");
  const Decision s = Decide(scene_, graph_, task, ManipulationMode::kSafe);
  EXPECT_FALSE(s.feasible);
  EXPECT_FALSE(s.act());
  EXPECT_NE(s.why.find("; infeasible: secured object table is static"), std::string::npos);
  ExtractorOptions certain;
  certain.strategy = Strategy::Parse("a10N");
  EXPECT_THROWS_WITH(Decide(scene_, ExtractSupport(scene_, certain).graph, Lift("B", "A"),
                            ManipulationMode::kSafe),
                     std::invalid_argument, "names no object to secure for target B");
  task.secure = 7;
  EXPECT_THROWS_WITH(Decide(scene_, graph_, task, ManipulationMode::kSafe), std::invalid_argument,
                     "Manipulate: secured object index must be within a scene of 4 objects, got 7");
}

}  // namespace
}  // namespace supportbench
