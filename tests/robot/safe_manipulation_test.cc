// Manipulate, the stages run together (robot/safe_manipulation.h; each stage's own tests are
// tests/robot/decide_test.cc, motion_plan_test.cc, secure_pose_test.cc, assess_test.cc).
// Algorithm 1 in simulation on the validation scenes, with the
// outcomes pinned (not compared with another simulation): counterweight scenes, S falls when
// run one-handed and is held by the securing grasp and detected when run safe; shifted
// scenes, S stays put either way and G_corr drops the uncertain edge. Unreachable targets are
// reported infeasible.
#include "robot/safe_manipulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "core/extractor.h"
#include "robot/base_placement.h"
#include "robot/force_trace.h"
#include "robot/motion_plan.h"
#include "scenes/scene_io.h"
#include "tests/expect_throws.h"
#include "tests/robot/robot_fixtures.h"

namespace supportbench {
namespace {

using testing::BundledScene;  // tests/robot/robot_fixtures.h
using testing::StaticTable;   // tests/robot/robot_fixtures.h
using testing::TaskOf;        // tests/robot/robot_fixtures.h

SupportGraph Estimate(const Scene& scene) {
  return ExtractSupport(scene, ExtractorOptions{}).graph;  // a10N+UD
}

bool Has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The validation task of each scene: target, the object it rests on, action and direction.
struct Case {
  std::string scene;
  ActionType action;
  std::string target, secured;
  Eigen::Vector3d direction_W;
  bool counterweight;  // T holds S down: S falls when T leaves
};

// gtest prints a parameter by its scene name.
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene; }

ManipulationTask TaskOf(const Scene& scene, const Case& c) {
  return TaskOf(scene, c.action, c.target, c.secured, c.direction_W);
}

class ValidationScene : public ::testing::TestWithParam<Case> {};

TEST_P(ValidationScene, PinnedOutcomesNaiveAndSafe) {
  const Case& c = GetParam();
  const Scene scene = BundledScene(c.scene);
  const int T = scene.IndexOf(c.target), S = scene.IndexOf(c.secured);
  const SupportGraph graph = Estimate(scene);
  ASSERT_TRUE(graph.HasEdge(T, S)) << c.scene;
  EXPECT_EQ(graph.Kind(T, S), EdgeKind::kUncertain);

  // One hand: S falls onto the table (counterweight) or stays put (shifted).
  const ManipulationResult naive =
      Manipulate(scene, graph, TaskOf(scene, c), ManipulationMode::kNaive);
  ASSERT_TRUE(naive.executed) << naive.why;
  EXPECT_TRUE(naive.action_succeeded) << naive.why;
  EXPECT_FALSE(naive.securing.has_value());
  EXPECT_EQ(naive.objects[S].fell, c.counterweight) << c.scene;
  EXPECT_EQ(naive.objects[S].moved, c.counterweight) << c.scene;
  if (c.counterweight) {
    EXPECT_TRUE(Has(naive.objects[S].touches, "table")) << c.scene;
  }
  EXPECT_FALSE(naive.objects[S].robot_contact) << c.scene;

  // Auto: the uncertain edge (T, S) makes the check run Algorithm 1 securing S.
  const ManipulationResult r = Manipulate(scene, graph, TaskOf(scene, c), ManipulationMode::kAuto);
  std::printf(
      "%s: naive S drop %.4f m; safe peak %.3f N (F_max %.2f N), detection %.3f, detected "
      "%d, S moved %.4f m %.2f deg, %.1f s simulated in %.2f s\n",
      c.scene.c_str(), naive.objects[S].drop_m, r.sensor.peak_filtered_force_N, r.sensor.F_max_N,
      r.sensor.detection_fraction, r.sensor.fall_detected, r.objects[S].displacement_m,
      r.objects[S].rotation_deg, r.simulated_s, r.wall_s);
  ASSERT_TRUE(r.executed) << r.why;
  EXPECT_TRUE(r.safe_strategy);
  EXPECT_EQ(r.secured_object, S);
  ASSERT_TRUE(r.securing.has_value());
  EXPECT_EQ(*r.securing, Hand::kLeft);  // targets lie right of the base
  EXPECT_EQ(r.acting, Hand::kRight);
  EXPECT_TRUE(r.action_succeeded) << r.why;
  EXPECT_NEAR(r.sensor.F_max_N, 0.3, 1e-12);
  EXPECT_NEAR(r.sensor.peak_filtered_force_N, 1.5 * r.sensor.peak_filtered_force_units, 1e-12);
  EXPECT_EQ(r.sensor.fall_detected, c.counterweight)
      << "peak " << r.sensor.peak_filtered_force_N << " N";
  const std::string hand = HandNodeName(Hand::kLeft);
  const std::vector<std::string>& touches = r.objects[S].touches;
  if (c.counterweight) {
    // Held: S stays in the securing hand's grasp, pressing on the palm, off the table;
    // G_new gains (H_S, S).
    EXPECT_FALSE(r.objects[S].fell);
    EXPECT_LT(r.objects[S].displacement_m, 0.01);
    EXPECT_TRUE(Has(touches, hand));
    EXPECT_FALSE(Has(touches, "table"));
    EXPECT_GT(r.sensor.peak_filtered_force_N, r.sensor.F_max_N);
    EXPECT_TRUE(r.graph_new.HasEdge(r.graph_new.IndexOf(hand), S));
    EXPECT_TRUE(r.graph_corrected.HasEdge(T, S));
  } else {
    // Nothing fell: S stayed, and G_corr drops (T, S).
    EXPECT_FALSE(r.objects[S].moved);
    EXPECT_FALSE(r.graph_corrected.HasEdge(T, S));
    EXPECT_EQ(r.graph_new, graph);
    EXPECT_LT(r.sensor.peak_filtered_force_N, r.sensor.F_max_N);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Bundled, ValidationScene,
    ::testing::Values(Case{"vl_counterweight", ActionType::kLift, "B", "A", {1, 0, 0}, true},
                      Case{"vl_shifted", ActionType::kLift, "B", "A", {1, 0, 0}, false},
                      Case{"vp_counterweight", ActionType::kPush, "T", "S", {0, 1, 0}, true},
                      Case{"vp_shifted", ActionType::kPush, "T", "S", {0, 1, 0}, false}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.scene; });

// A perceived decision secures S as the decision source sees it: with the decision scene's A
// 15 mm off its true pose and twice as heavy, the securing grasp is one of the poses
// computed in that scene (none of the true scene's) and the detection signal is scaled by
// that scene's weight of A; the run itself is simulated in the true scene. The decision
// scene's objects come in reverse order under other ids: only the correspondence says which
// is which.
TEST(SafeManipulation, TheSecuringPoseAndWeightComeFromTheDecisionScene) {
  const Scene truth = BundledScene("vl_counterweight");
  const int A = truth.IndexOf("A"), B = truth.IndexOf("B");
  const int n = static_cast<int>(truth.objects.size());
  Scene seen = truth;
  std::reverse(seen.objects.begin(), seen.objects.end());
  SceneCorrespondence match;
  for (int i = 0; i < n; ++i) {
    seen.objects[i].id = "seen_" + std::to_string(i);
    match.true_of_seen.push_back(n - 1 - i);
    match.seen_of_true.push_back(n - 1 - i);
  }
  const int A_seen = n - 1 - A, B_seen = n - 1 - B;
  seen.objects[A_seen].position_WB += Eigen::Vector3d(0.015, 0, 0);
  seen.objects[A_seen].mass_kg *= 2;
  ManipulationTask task;
  task.target = B;
  task.from = A;
  task.secure = A;
  const ManipulationOptions options;
  const SeenScene decision{seen, match};
  const ManipulationResult r =
      Manipulate(truth, Estimate(truth), task, ManipulationMode::kSafe, options, &decision);
  ASSERT_TRUE(r.executed) << r.why;
  EXPECT_NEAR(r.sensor.S_weight_N, 2 * truth.objects[A].mass_kg * 9.81, 1e-9);
  const std::vector<double> yaws = testing::PlanFingerYaws();
  auto nearest_mm = [&](const Scene& scene, int S, int T) {
    double best = 1e9;
    for (const SecurePose& p : SecurePoseCandidates(scene, S, T, *r.securing, yaws, options)) {
      best =
          std::min(best, 1e3 * (p.X_WP_grasp.translation() - r.X_WP_secure.translation()).norm());
    }
    return best;
  };
  EXPECT_LT(nearest_mm(seen, A_seen, B_seen), 1e-6);
  EXPECT_GT(nearest_mm(truth, A, B), 5.0);
}

// A scene of one static table (size_x_m x size_y_m, top at z = 0) and 6 cm cubes at p_W.
Scene TableWithCubes(double size_x_m, double size_y_m, const std::vector<Eigen::Vector3d>& p_W) {
  Scene scene;
  scene.objects.push_back(StaticTable(size_x_m, size_y_m));
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    Object cube = MakeObject("cube" + std::to_string(i), Box{Eigen::Vector3d(0.06, 0.06, 0.06)},
                             p_W[i] + Eigen::Vector3d(0, 0, 0.03));
    cube.mass_kg = 0.2;
    scene.objects.push_back(cube);
  }
  return scene;
}

ManipulationTask LiftOffTable(const Scene& scene, const std::string& target) {
  return TaskOf(scene, ActionType::kLift, target, "table");
}

TEST(SafeManipulation, UnreachableTargetIsInfeasible) {
  // A box in the middle of a 2.6 m table, 1.3 m from every edge: out of reach from every
  // side the robot may stand at, each of which is tried.
  const Scene scene = TableWithCubes(2.6, 2.6, {Eigen::Vector3d(0.1, -0.1, 0)});
  const SupportGraph graph = Estimate(scene);
  const ManipulationTask task = LiftOffTable(scene, "cube0");
  for (ManipulationMode mode : {ManipulationMode::kNaive, ManipulationMode::kAuto}) {
    const ManipulationResult r = Manipulate(scene, graph, task, mode);
    EXPECT_FALSE(r.feasible);
    EXPECT_FALSE(r.executed);
    EXPECT_FALSE(r.action_succeeded);
    EXPECT_NE(r.why.find("unreachable"), std::string::npos) << r.why;
    EXPECT_NE(r.why.find("; stands tried: behind no IK, far side no IK, left side no IK, right "
                         "side no IK"),
              std::string::npos)
        << r.why;
    EXPECT_EQ(r.stand, "behind");
    EXPECT_LT(r.objects[task.target].displacement_m, 0.005);
  }
}

// On the 1.6 m table of the recipe groups a cube on the far half (x = 0.6 m, 1.5 m from the
// robot behind the table) is out of reach from behind: the robot lifts it from the far side,
// having tried behind first. A cube on the near half is lifted from behind, as before the
// base could move, and no other stand is tried.
TEST(SafeManipulation, ATaskOutOfReachFromBehindIsDoneFromTheFarSide) {
  const Scene scene =
      TableWithCubes(1.6, 1.1, {Eigen::Vector3d(0.6, 0.1, 0), Eigen::Vector3d(-0.5, -0.1, 0)});
  const SupportGraph graph = Estimate(scene);
  const std::vector<Stand> stands = Stands(scene, DefaultRobotBasePose());
  const ManipulationResult far =
      Manipulate(scene, graph, LiftOffTable(scene, "cube0"), ManipulationMode::kNaive);
  ASSERT_TRUE(far.executed) << far.why;
  EXPECT_TRUE(far.action_succeeded) << far.why;
  EXPECT_EQ(far.stand, "far side");
  EXPECT_TRUE(far.X_WB_stand.isApprox(stands[1].X_WB, 1e-12));
  EXPECT_NE(far.acting_candidate.find(", standing at the far side"), std::string::npos)
      << far.acting_candidate;
  // Behind's attempts come first, unprefixed; none of the far side's failed before it planned
  // or they carry its name.
  ASSERT_FALSE(far.plan_attempts.empty());
  EXPECT_EQ(far.plan_attempts.front().rfind("no IK: ", 0), 0u) << far.plan_attempts.front();
  const ManipulationResult near =
      Manipulate(scene, graph, LiftOffTable(scene, "cube1"), ManipulationMode::kNaive);
  ASSERT_TRUE(near.executed) << near.why;
  EXPECT_TRUE(near.action_succeeded) << near.why;
  EXPECT_EQ(near.stand, "behind");
  EXPECT_TRUE(near.X_WB_stand.isApprox(stands[0].X_WB, 1e-12));
  EXPECT_EQ(near.acting_candidate.find("standing at"), std::string::npos) << near.acting_candidate;
  for (const std::string& a : near.plan_attempts) {
    EXPECT_EQ(a.find("side: "), std::string::npos) << a;
  }
}

// A task refused by the geometry of T and the heap alone (no grasp clear of the heap) is not
// tried from the other stands: no robot changes it.
TEST(SafeManipulation, AGeometricRefusalTriesNoOtherStand) {
  Scene scene = TableWithCubes(1.6, 1.1, {Eigen::Vector3d(0.6, 0.1, 0)});
  // A static slab 5 mm above the cube's top and walls 5 mm from its sides: no hand fits.
  const Eigen::Vector3d c(0.6, 0.1, 0);
  scene.objects.push_back(MakeObject("slab", Box{Eigen::Vector3d(0.3, 0.3, 0.02)},
                                     c + Eigen::Vector3d(0, 0, 0.075),
                                     Eigen::Quaterniond::Identity(), true));
  for (int k = 0; k < 4; ++k) {
    const double a = k * M_PI / 2;
    const Eigen::Vector3d u(std::cos(a), std::sin(a), 0);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    scene.objects.push_back(MakeObject("wall" + std::to_string(k),
                                       Box{Eigen::Vector3d(0.01, 0.3, 0.06)},
                                       c + 0.04 * u + Eigen::Vector3d(0, 0, 0.03), q, true));
  }
  const ManipulationResult r =
      Manipulate(scene, Estimate(scene), LiftOffTable(scene, "cube0"), ManipulationMode::kNaive);
  EXPECT_FALSE(r.executed);
  EXPECT_EQ(r.unreachable_stage, "no clear pose") << r.why;
  EXPECT_EQ(r.why.find("stands tried"), std::string::npos) << r.why;
  EXPECT_EQ(r.stand, "behind");
}

// The control run: nothing moves in a validation scene left alone; a ball set on a static
// ramp rolls, and it is the only object reported.
TEST(SafeManipulation, ControlRunFindsWhatMovesUnaided) {
  Scene scene = BundledScene("vl_shifted");
  for (double t : UnaidedMotionTimes(scene, 3.0)) EXPECT_TRUE(std::isinf(t));
  Object ramp;
  ramp.id = "ramp";
  ramp.is_static = true;
  ramp.shape = Box{Eigen::Vector3d(0.3, 0.1, 0.02)};
  ramp.position_WB = Eigen::Vector3d(0.1, 0.35, 0.05);
  ramp.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  Object ball;
  ball.id = "ball";
  ball.shape = Sphere{0.02};
  ball.position_WB = Eigen::Vector3d(0.1, 0.35, 0.05 + 0.01 / std::cos(0.2) + 0.0205);
  ball.mass_kg = 0.1;
  scene.objects.push_back(ramp);
  scene.objects.push_back(ball);
  const std::vector<double> t = UnaidedMotionTimes(scene, 3.0);
  for (int i = 0; i < static_cast<int>(t.size()); ++i) {
    EXPECT_EQ(std::isfinite(t[i]), i == scene.IndexOf("ball")) << scene.objects[i].id;
  }
  // It has rolled 10 mm down the 0.2 rad ramp within a second, not at once.
  EXPECT_GT(t[scene.IndexOf("ball")], 0.05);
  EXPECT_LT(t[scene.IndexOf("ball")], 1.0);
  EXPECT_THROWS_WITH(UnaidedMotionTimes(scene, -1.0), std::invalid_argument,
                     "UnaidedMotionTimes: duration_s must be finite and >= 0, got -1");
  EXPECT_THROWS_WITH(UnaidedMotionTimes(scene, 1.0, {}, 0.0), std::invalid_argument,
                     "UnaidedMotionTimes: check_interval_s must be finite and > 0, got 0");
}

// The acting hand's candidates: clear above the shifted board's top box; once a static slab
// hangs 10 cm above its centre (5 cm above its top) no top grasp is left, only side grasps;
// once static walls close in on every side as well, nothing is.
TEST(SafeManipulation, ActingPathClearSeesABlockedDescent) {
  Scene scene = BundledScene("vl_shifted");
  const ManipulationTask task = TaskOf(scene, ActionType::kLift, "B", "A");
  EXPECT_TRUE(ActingPathClear(scene, task));
  const Eigen::Vector3d p_T = scene.objects[task.target].position_WB;
  auto add_static = [](Scene& scene, const std::string& id, const Eigen::Vector3d& size,
                       const Eigen::Vector3d& p) {
    Object o;
    o.id = id;
    o.is_static = true;
    o.shape = Box{size};
    o.position_WB = p;
    scene.objects.push_back(o);
  };
  // A slab 4.5 cm above B's top: no top grasp, and B cannot rise 10 cm at any tilt.
  Scene low = scene;
  add_static(low, "slab", Eigen::Vector3d(0.4, 0.4, 0.01), p_T + Eigen::Vector3d(0, 0, 0.10));
  EXPECT_FALSE(ActingPathClear(low, task));
  for (const ActingCandidate& c : ActingCandidates(low, task, {})) {
    EXPECT_EQ(c.name.rfind("side", 0), 0u) << c.name;
  }
  // 8 cm above B's top and over its +x half: still no top grasp, but a side grasp can raise B
  // at a tilt away from the slab.
  add_static(scene, "slab", Eigen::Vector3d(0.4, 0.4, 0.01), p_T + Eigen::Vector3d(0.2, 0, 0.135));
  EXPECT_TRUE(ActingPathClear(scene, task));
  const std::vector<ActingCandidate> tilted = ActingCandidates(scene, task, {});
  ASSERT_FALSE(tilted.empty());
  for (const ActingCandidate& c : tilted) {
    EXPECT_EQ(c.name.rfind("side", 0), 0u) << c.name;
    // The first clear direction: 45 degrees from vertical toward azimuth 135 (-x, +y).
    EXPECT_NE(c.name.find(", raised 45 deg toward az135"), std::string::npos) << c.name;
    const Eigen::Vector3d rise = c.p_end.translation() - c.p_T.translation();
    EXPECT_TRUE(rise.isApprox(Eigen::Vector3d(-std::sqrt(0.005), std::sqrt(0.005), 0.1), 1e-9))
        << c.name << ": " << rise.transpose();
  }
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d n(std::cos(k * M_PI / 2), std::sin(k * M_PI / 2), 0);
    add_static(scene, "wall" + std::to_string(k), Eigen::Vector3d(0.01, 0.3, 0.09).cwiseAbs(),
               p_T + 0.06 * n);
    scene.objects.back().orientation_WB =
        Eigen::Quaterniond(Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()));
  }
  EXPECT_FALSE(ActingPathClear(scene, task));
}

// A held S does not ride on T: with S secured, a push that would sweep T into S is refused
// before any arm moves (the securing hand would take the push, not S's load), and here so is
// every extraction that pushes T another way; run one-handed, the same push carries S along
// as the graph says it rides on T.
TEST(SafeManipulation, PushIntoTheHeldObjectIsRefused) {
  Scene scene;
  scene.objects.push_back(StaticTable(1.0, 1.0));
  for (const auto& [id, x] : {std::make_pair("T", -0.1), std::make_pair("S", -0.1 + 0.0605)}) {
    Object o;
    o.id = id;
    o.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
    o.position_WB = Eigen::Vector3d(x, 0.1, 0.03);
    o.mass_kg = 0.2;
    scene.objects.push_back(o);
  }
  const int T = scene.IndexOf("T"), S = scene.IndexOf("S");
  SupportGraph graph({"table", "T", "S"});
  graph.AddEdge(0, T, EdgeKind::kCertain);
  graph.AddEdge(0, S, EdgeKind::kCertain);
  graph.AddEdge(T, S, EdgeKind::kUncertain);  // S would move with T
  ManipulationTask task;
  task.action = ActionType::kPush;
  task.target = T;
  task.from = 0;
  task.direction_W = Eigen::Vector3d::UnitX();
  task.secure = S;
  const ManipulationResult held = Manipulate(scene, graph, task, ManipulationMode::kSafe);
  EXPECT_FALSE(held.feasible);
  EXPECT_FALSE(held.executed);
  // The extractions (robot/extraction.h) are tried and fail: away from S (-x) has no palm
  // contact between T and S, sideways the pushing hand meets S, and the one that is left
  // leaves the securing arm no way in; the refusal names them.
  EXPECT_NE(held.why.find(" extractions tried, the last: pushed toward "), std::string::npos)
      << held.why;
  EXPECT_EQ(held.extraction.rfind("pushed toward ", 0), 0u) << held.extraction;
  const ManipulationResult one_hand = Manipulate(scene, graph, task, ManipulationMode::kNaive);
  EXPECT_EQ(one_hand.why.find("would hit"), std::string::npos) << one_hand.why;
  // Pushed away from S, the held S is no obstacle.
  task.direction_W = -Eigen::Vector3d::UnitX();
  const ManipulationResult away = Manipulate(scene, graph, task, ManipulationMode::kSafe);
  EXPECT_EQ(away.why.find("would hit"), std::string::npos) << away.why;
}

TEST(SafeManipulation, RefusedActionIsNotExecuted) {
  // B does not rest on the table: lift(B, table) fails SUPP(table, B); nothing is simulated.
  const Scene scene = BundledScene("vl_shifted");
  const ManipulationTask task = TaskOf(scene, ActionType::kLift, "B", "table");
  const ManipulationResult r = Manipulate(scene, Estimate(scene), task, ManipulationMode::kAuto);
  EXPECT_EQ(r.check.verdict, ActionVerdict::kRefused);
  EXPECT_FALSE(r.executed);
  EXPECT_NE(r.why.find("refused"), std::string::npos) << r.why;
  EXPECT_EQ(r.simulated_s, 0);
  EXPECT_TRUE(r.sensor.trace.empty());
}

TEST(SafeManipulation, BadTasksThrowNamingTheValue) {
  const Scene scene = BundledScene("vl_shifted");
  const SupportGraph graph = Estimate(scene);
  auto message = [&](ManipulationTask task, ManipulationMode mode, const SupportGraph& g) {
    try {
      Manipulate(scene, g, task, mode);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  const ManipulationTask lift_table = TaskOf(scene, ActionType::kLift, "table", "C");
  EXPECT_NE(message(lift_table, ManipulationMode::kAuto, graph).find("table is static"),
            std::string::npos);
  const ManipulationTask push = TaskOf(scene, ActionType::kPush, "B", "A", Eigen::Vector3d::Zero());
  EXPECT_NE(message(push, ManipulationMode::kAuto, graph).find("no horizontal part"),
            std::string::npos);
}

// Options and indices are validated as every config is (core/check.h): the field, what it
// must be, the value.
TEST(SafeManipulation, OptionsAndIndicesThrowNamingTheField) {
  ManipulationOptions o;
  o.lift_height_m = 0;
  EXPECT_THROWS_WITH(o.Validate(), std::invalid_argument,
                     "ManipulationOptions: lift_height_m must be finite and > 0, got 0");
  o = ManipulationOptions{};
  o.hold_s = -1;
  EXPECT_THROWS_WITH(o.Validate(), std::invalid_argument,
                     "ManipulationOptions: hold_s must be >= 0, got -1");
  o = ManipulationOptions{};
  o.speed_fraction = 1.5;
  EXPECT_THROWS_WITH(o.Validate(), std::invalid_argument,
                     "ManipulationOptions: speed_fraction must be in (0, 1], got 1.5");
  const Scene scene = BundledScene("vl_shifted");
  ManipulationTask task;
  task.target = 9;
  task.from = 0;
  EXPECT_THROWS_WITH(Manipulate(scene, Estimate(scene), task, ManipulationMode::kNaive),
                     std::invalid_argument,
                     "Manipulate: target index must be within a scene of 4 objects, got 9");
}

// Nodes past the scene's objects are hands (UpdateGraphs appends them), whatever their names:
// the default supporter is the first certain object, else the first object of any kind.
TEST(SafeManipulation, DefaultFromSkipsHandNodesByIndex) {
  Scene scene;
  for (const char* id : {"table", "hand_box", "T"}) {
    scene.objects.push_back(MakeObject(id, Sphere{0.01}, Eigen::Vector3d::Zero()));
  }
  SupportGraph g({"table", "hand_box", "T", "grip"});
  g.AddEdge(3, 2, EdgeKind::kCertain);    // a hand node, under any name
  g.AddEdge(0, 2, EdgeKind::kUncertain);  // an object, uncertain
  EXPECT_EQ(DefaultFrom(scene, g, 2), 0);
  g.AddEdge(1, 2, EdgeKind::kCertain);  // an object whose id starts with "hand_"
  EXPECT_EQ(DefaultFrom(scene, g, 2), 1);
  EXPECT_EQ(DefaultFrom(scene, g, 0), -1);
}

TEST(SafeManipulation, ChooseHandsBySideOfTheBase) {
  const Eigen::Isometry3d X_WB(Eigen::Translation3d(-0.65, 0, 0));
  EXPECT_EQ(ChooseHands(X_WB, {0, -0.1, 0.1}).first, Hand::kRight);
  EXPECT_EQ(ChooseHands(X_WB, {0, -0.1, 0.1}).second, Hand::kLeft);
  EXPECT_EQ(ChooseHands(X_WB, {0, 0.1, 0.1}).first, Hand::kLeft);
}

TEST(SafeManipulation, TargetPoseAndPrepose) {
  const Scene scene = BundledScene("vp_counterweight");
  const ManipulationOptions options;
  const ManipulationTask push =
      TaskOf(scene, ActionType::kPush, "T", "S", Eigen::Vector3d(0, 2, 0));
  const Eigen::Isometry3d p_T = CalculateTargetPose(scene, push, Hand::kRight, 0.0, options);
  // T's back face is at y = -0.15; the palm faces +y just short of it.
  EXPECT_NEAR(p_T.translation().y(), -0.15 - options.push_clearance_m, 1e-9);
  EXPECT_NEAR(p_T.linear().col(2).y(), 1.0, 1e-12);
  const Eigen::Isometry3d pre = CalculatePrepose(push, p_T, options);
  EXPECT_NEAR(pre.translation().y(), p_T.translation().y() - options.push_prepose_m, 1e-12);
  ManipulationTask lift = push;
  lift.action = ActionType::kLift;
  const Eigen::Isometry3d g = CalculateTargetPose(scene, lift, Hand::kRight, 0.0, options);
  EXPECT_NEAR(g.translation().z(), 0.26 + options.grasp_clearance_m, 1e-9);
  EXPECT_NEAR(g.linear().col(2).z(), -1.0, 1e-12);
  EXPECT_THROW(HorizontalDirection({0, 0, 1}), std::invalid_argument);
}

TEST(ForceTrace, CsvAndSvg) {
  const std::vector<ForceTraceSample> trace{{0.0, 6.0, 0.0}, {0.03, 6.1, 0.05}, {0.06, 8.0, 1.3}};
  EXPECT_EQ(ForceTraceCsv(trace), "t_s,raw_N,filtered_units\n0,6,0\n0.03,6.1,0.05\n0.06,8,1.3\n");
  const std::string svg = ForceTraceSvg(trace, 0.2, 1.5, 0.03, "a <test>");
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("F_max = 0.2 (0.30 N)"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;test&gt;"), std::string::npos);
}

}  // namespace
}  // namespace supportbench
