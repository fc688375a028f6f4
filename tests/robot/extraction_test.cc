// T out from under a held S (robot/extraction.h): where the held-S rule refuses the task's
// motion, the lift slides T away from S before its raise and the push goes away from S; the
// rule is never relaxed (no extraction moves T into S, and a T boxed in has none).
#include "robot/extraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/graph.h"
#include "tests/core/test_scenes.h"
#include "tests/robot/bridge_scene.h"

namespace supportbench {
namespace {

using testing::Bridge;     // tests/robot/bridge_scene.h
using testing::TableOnly;  // tests/robot/bridge_scene.h

SupportGraph BridgeGraph(const Scene& scene) {
  SupportGraph graph({"table", "T", "U", "S"});
  const int T = scene.IndexOf("T"), U = scene.IndexOf("U"), S = scene.IndexOf("S");
  graph.AddEdge(0, T, EdgeKind::kCertain);
  graph.AddEdge(0, U, EdgeKind::kCertain);
  graph.AddEdge(T, S, EdgeKind::kCertain);
  graph.AddEdge(U, S, EdgeKind::kCertain);
  return graph;
}

ManipulationTask Lift(const Scene& scene, const char* target, const char* from, int S) {
  ManipulationTask task;
  task.action = ActionType::kLift;
  task.target = scene.IndexOf(target);
  task.from = scene.IndexOf(from);
  task.secure = S;
  return task;
}

// The held S refuses the lift (every raise meets S); the extraction slides T toward -x (the
// way from S's centre to T's) just far enough for T's raise to clear S at zero margin, and
// neither the slide nor the raise meets S or U.
TEST(Extraction, ALiftSlidesTOutFromUnderTheHeldS) {
  const Scene scene = Bridge();
  const int S = scene.IndexOf("S");
  const ManipulationTask task = Lift(scene, "T", "table", S);
  const ManipulationOptions options;
  EXPECT_TRUE(HeldSRefuses(scene, task, S, {}, options));
  EXPECT_FALSE(HeldSRefuses(scene, task, S, {S}, options));  // S riding: the raise is clear
  const std::optional<Extraction> e = FindExtraction(scene, task, S, {}, options);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->action, ActionType::kLift);
  // T's +x face (x = 0.13) must pass S's -x end (x = 0.10) less the 1 mm inset: 30 mm, in
  // 5 mm steps.
  EXPECT_NEAR(e->slide_W.x(), -0.030, 1e-9);
  EXPECT_NEAR(e->slide_W.y(), 0.0, 1e-9);
  EXPECT_NEAR(e->raise_u_W.z(), 1.0, 1e-12);
  EXPECT_NE(e->name.find("slid 0.030 m toward -x, then raised straight up"), std::string::npos)
      << e->name;
  EXPECT_NE(e->name.find("held S"), std::string::npos) << e->name;
  // Not the task's motion: no extraction for a one-hand run or an S that rides on T.
  EXPECT_FALSE(FindExtraction(scene, task, -1, {}, options));
  EXPECT_FALSE(FindExtraction(scene, task, S, {S}, options));
}

// A board T lying tilted 15 degrees (rising toward +x), board S on its top face over its
// upper end: sliding T horizontally toward -x lifts T's face into S, and rising slides too;
// sliding along T's own faces (down the slope) keeps the gap, and comes first.
TEST(Extraction, ATiltedTSlidesAlongItsFaces) {
  Scene scene = TableOnly();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-15 * M_PI / 180, Eigen::Vector3d::UnitY()).matrix();
  Object T = testing::MakeBoxOfMass("T", Eigen::Vector3d(0.20, 0.10, 0.02), {0.05, 0.12, 0.10});
  T.orientation_WB = Eigen::Quaterniond(R);
  Object S = testing::MakeBoxOfMass("S", Eigen::Vector3d(0.10, 0.06, 0.02),
                                    T.position_WB + R * Eigen::Vector3d(0.08, 0, 0.02), 0.1);
  S.orientation_WB = T.orientation_WB;
  scene.objects.push_back(T);
  scene.objects.push_back(S);
  const int iS = scene.IndexOf("S");
  const ManipulationTask task = Lift(scene, "T", "table", iS);
  const ManipulationOptions options;
  ASSERT_TRUE(HeldSRefuses(scene, task, iS, {}, options));
  const std::optional<Extraction> e = FindExtraction(scene, task, iS, {}, options);
  ASSERT_TRUE(e);
  EXPECT_NE(e->name.find("toward -x along T's faces (tilted 15 deg)"), std::string::npos)
      << e->name;
  EXPECT_NEAR(e->slide_W.dot(R.col(2)), 0.0, 1e-9);  // in T's face plane
  EXPECT_LT(e->slide_W.x(), 0.0);
}

// A T walled in on every side but the one S is on has no slide that leaves S: the rule stays.
TEST(Extraction, ABoxedInTHasNone) {
  Scene scene = Bridge();
  // Walls 0.5 mm off T's -x, +y and -y faces.
  scene.objects.push_back(testing::MakeBoxOfMass("wall_x", Eigen::Vector3d(0.01, 0.40, 0.10),
                                                 {0.05 - 0.08 - 0.0055, 0.12, 0.05}));
  scene.objects.push_back(testing::MakeBoxOfMass("wall_py", Eigen::Vector3d(0.30, 0.01, 0.10),
                                                 {0.05, 0.12 + 0.06 + 0.0055, 0.05}));
  scene.objects.push_back(testing::MakeBoxOfMass("wall_my", Eigen::Vector3d(0.30, 0.01, 0.10),
                                                 {0.05, 0.12 - 0.06 - 0.0055, 0.05}));
  const int S = scene.IndexOf("S");
  const ManipulationTask task = Lift(scene, "T", "table", S);
  EXPECT_TRUE(HeldSRefuses(scene, task, S, {}, ManipulationOptions{}));
  EXPECT_FALSE(FindExtraction(scene, task, S, {}, ManipulationOptions{}));
}

// T (10 x 8 x 5 cm) lies on plate U; board S hangs 3 mm over T's last 1 cm toward +x, held up
// by post P, so every raise of T meets the held S. Sliding T 1 cm toward -x clears S, but
// horizontally T bears on U all the way and the hand would drag U along: the slide rising
// 20 degrees (off U at its first step, still under S) comes first, the horizontal one after it
// (named for what it bears on). With U static (a table) the horizontal slide comes first.
TEST(Extraction, ASlideThatWouldDragWhatTRestsOnComesLast) {
  Scene scene = TableOnly();
  scene.objects.push_back(
      testing::MakeBoxOfMass("U", Eigen::Vector3d(0.30, 0.20, 0.02), {0.05, 0.12, 0.01}, 0.5));
  scene.objects.push_back(
      testing::MakeBoxOfMass("T", Eigen::Vector3d(0.10, 0.08, 0.05), {0.05, 0.12, 0.045}, 0.3));
  scene.objects.push_back(
      testing::MakeBoxOfMass("S", Eigen::Vector3d(0.16, 0.06, 0.01), {0.17, 0.12, 0.078}, 0.1));
  scene.objects.push_back(
      testing::MakeBoxOfMass("P", Eigen::Vector3d(0.04, 0.06, 0.073), {0.23, 0.12, 0.0365}, 0.3));
  const int iS = scene.IndexOf("S");
  const ManipulationTask task = Lift(scene, "T", "U", iS);
  const ManipulationOptions options;
  ASSERT_TRUE(HeldSRefuses(scene, task, iS, {}, options));
  const std::vector<Extraction> found = FindExtractions(scene, task, iS, {}, options, 40);
  ASSERT_FALSE(found.empty());
  EXPECT_NE(
      found.front().name.find("slid 0.010 m toward -x rising 20 deg, then raised straight up"),
      std::string::npos)
      << found.front().name;
  EXPECT_GT(found.front().slide_W.z(), 0.0);
  // The horizontal slide (5 mm, then the raise toward az135 clears S's -x edge) is still
  // found, after the rising one, and named for what it would drag.
  const std::string horizontal =
      "slid 0.005 m toward -x, bearing on U, then raised 45 deg toward az135 (T out from under "
      "the held S)";
  int at = -1;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i].name == horizontal) at = static_cast<int>(i);
  }
  EXPECT_GT(at, 0) << "not after the rising slide";
  for (const Extraction& e : found)
    EXPECT_EQ(e.name.find("rising") != std::string::npos,
              e.name.find("bearing on U") == std::string::npos)
        << e.name;
  // The same heap on a static U: sliding on it drags nothing, and the horizontal slide leads.
  scene.objects[scene.IndexOf("U")].is_static = true;
  const std::optional<Extraction> on_static = FindExtraction(scene, task, iS, {}, options);
  ASSERT_TRUE(on_static);
  EXPECT_EQ(on_static->name,
            "slid 0.005 m toward -x, then raised 45 deg toward az135 (T out from under the held "
            "S)");
  EXPECT_NEAR(on_static->slide_W.z(), 0.0, 1e-12);
}

// Two cubes, S 10.5 cm off T's +x face: the push toward +x (12 cm here) is refused with S
// held; the extraction pushes T toward -x, straight away from S (the palm and its 6 cm prepose
// fit between them); with that way walled off, another with no component toward S.
TEST(Extraction, APushGoesAwayFromTheHeldS) {
  Scene scene = TableOnly();
  scene.objects.push_back(
      testing::MakeBoxOfMass("T", Eigen::Vector3d::Constant(0.06), {-0.1, 0.1, 0.03}));
  scene.objects.push_back(
      testing::MakeBoxOfMass("S", Eigen::Vector3d::Constant(0.06), {-0.1 + 0.165, 0.1, 0.03}));
  const int S = scene.IndexOf("S");
  ManipulationTask task;
  task.action = ActionType::kPush;
  task.target = scene.IndexOf("T");
  task.from = 0;
  task.direction_W = Eigen::Vector3d::UnitX();
  ManipulationOptions options;
  options.push_distance_m = 0.12;
  EXPECT_TRUE(HeldSRefuses(scene, task, S, {}, options));
  EXPECT_FALSE(HeldSRefuses(scene, task, S, {S}, options));
  const std::optional<Extraction> e = FindExtraction(scene, task, S, {}, options);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->action, ActionType::kPush);
  EXPECT_NEAR(e->push_W.x(), -1.0, 1e-12);
  EXPECT_EQ(e->name, "pushed toward -x instead of +x (T away from the held S)");
  // A wall 3 cm behind T: the push toward -x would hit it.
  scene.objects.push_back(testing::MakeBoxOfMass("wall", Eigen::Vector3d(0.01, 0.40, 0.10),
                                                 {-0.1 - 0.03 - 0.035, 0.1, 0.05}));
  const std::optional<Extraction> other = FindExtraction(scene, task, S, {}, options);
  ASSERT_TRUE(other);
  EXPECT_LE(other->push_W.x(), 1e-12);  // nothing toward S
  EXPECT_GT(other->push_W.x(), -0.99);  // not into the wall
  ManipulationTask chosen = task;
  chosen.direction_W = other->push_W;
  EXPECT_TRUE(ActingPathClear(scene, chosen, options, {}));
  chosen.direction_W = -Eigen::Vector3d::UnitX();
  EXPECT_FALSE(ActingPathClear(scene, chosen, options, {}));
}

// The whole Algorithm 1 run of the bridge: refused by the held-S rule without the extraction,
// it executes with it: T slides out from under the held S and is lifted; S stays on U and in
// the securing hand.
TEST(Extraction, Algorithm1RunsTheBridgeLift) {
  const Scene scene = Bridge();
  const int S = scene.IndexOf("S");
  const ManipulationTask task = Lift(scene, "T", "table", S);
  const ManipulationResult r = Manipulate(scene, BridgeGraph(scene), task, ManipulationMode::kSafe);
  std::string attempts;
  for (const std::string& a : r.plan_attempts) attempts += "\n  " + a;
  ASSERT_TRUE(r.executed) << r.why << attempts;
  EXPECT_EQ(r.secured_object, S);
  EXPECT_NE(r.extraction.find("slid 0.030 m toward -x"), std::string::npos) << r.extraction;
  EXPECT_NE(r.acting_candidate.find(r.extraction), std::string::npos) << r.acting_candidate;
  EXPECT_TRUE(r.action_succeeded);
  EXPECT_FALSE(r.objects[S].fell) << r.objects[S].displacement_m;
  EXPECT_FALSE(r.objects[scene.IndexOf("U")].moved);
  // The raise follows the slide in the action's one segment.
  bool raise = false;
  for (const MotionPhase& p : r.phases) raise = raise || p.name == "ExecuteAction (raise)";
  EXPECT_TRUE(raise);
}

}  // namespace
}  // namespace supportbench
