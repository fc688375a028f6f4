// Where the securing palm goes (robot/secure_pose.h) on the bundled counterweight lift: A, a
// board on the box C, overhangs C towards +y and is held down by the target B on its C end.
#include "robot/secure_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "core/contacts.h"
#include "robot/manipulation_geometry.h"
#include "robot/safe_manipulation.h"
#include "scenes/scene_io.h"
#include "tests/expect_throws.h"
#include "tests/robot/heap_crops.h"
#include "tests/robot/robot_fixtures.h"

namespace supportbench {
namespace {

// Highest world z of a box (its top face when level).
double MaxZTop(const Object& o) {
  return o.position_WB.z() +
         ShapeSupport(o.shape, o.orientation_WB.inverse() * Eigen::Vector3d::UnitZ());
}

using testing::BundledScene;  // tests/robot/robot_fixtures.h
using testing::HandBoxShape;  // tests/robot/robot_fixtures.h

// A (x in [-0.2, -0.1], y in [-0.17, 0.23], bottom z = 0.12) rests on C (y in [-0.17, -0.05],
// top z = 0.12); B, the target, is left out of the supporters. C covers 0.12 of A's 0.4 m,
// and A would tip towards +y.
TEST(SecurePose, AnalyseSupportFindsTheOverhangAndTipSide) {
  const Scene scene = BundledScene("vl_counterweight");
  const int A = scene.IndexOf("A"), B = scene.IndexOf("B");
  const SecurePoseConfig config;
  const SupportOfS a = AnalyseSupport(scene, A, B, config);
  ASSERT_EQ(a.supporters.size(), 1u);
  EXPECT_NEAR(a.z_bottom_S, 0.12, 1e-9);
  EXPECT_NEAR(a.uncovered_fraction, 1.0 - 0.12 / 0.4, 0.02);
  EXPECT_NEAR(a.u.y(), 1.0, 1e-9);
  EXPECT_NEAR(a.c_S.y(), 0.03, 0.005);
  EXPECT_NEAR(a.c_cov.y(), -0.11, 0.005);
  // With C taken for the target, nothing supports A: no covered part, A tips away from C.
  const SupportOfS none = AnalyseSupport(scene, A, scene.IndexOf("C"), config);
  EXPECT_TRUE(none.supporters.empty());
  EXPECT_NEAR(none.uncovered_fraction, 1.0, 1e-12);
}

TEST(SecurePose, PalmUpUnderTheOverhang) {
  const Scene scene = BundledScene("vl_counterweight");
  const ManipulationOptions options;
  const int A = scene.IndexOf("A"), B = scene.IndexOf("B");
  const SecurePose p = CalculateSecurePose(scene, A, B, Hand::kLeft, 0.0, options);
  EXPECT_EQ(p.how, "under the overhang");
  EXPECT_NEAR(p.X_WP.linear().col(2).dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-12);
  // A's bottom is at z = 0.12; its overhang is y in [-0.05, 0.23] (C ends at y = -0.05).
  EXPECT_NEAR(p.X_WP.translation().z(), 0.12 - options.secure_gap_m, 1e-9);
  EXPECT_GT(p.X_WP.translation().y() - 0.045, -0.05 + 0.01);
  EXPECT_LT(p.X_WP.translation().y(), 0.23);
  // First approach: from the robot's side (-x), out of A's footprint (x >= -0.2) by 2 cm.
  ASSERT_FALSE(p.approaches_W.empty());
  EXPECT_LT(p.approaches_W[0].x(), -0.2 - 0.02 - 0.07 + 1e-9);
  EXPECT_NEAR(p.approaches_W[0].y(), p.X_WP.translation().y(), 1e-9);
}

// Nothing overhangs a box standing on the table: the palm stands beside it, facing it,
// secure_gap_m off its face, on the side away from the target.
TEST(SecurePose, BesideWhatDoesNotOverhang) {
  const Scene scene = BundledScene("vl_counterweight");
  const ManipulationOptions options;
  const int C = scene.IndexOf("C"), B = scene.IndexOf("B");
  const SecurePose q = CalculateSecurePose(scene, C, B, Hand::kLeft, 0.0, options);
  EXPECT_EQ(q.how, "beside");
  const SupportOfS a = AnalyseSupport(scene, C, B, options.secure);
  EXPECT_FALSE(UnderOverhang(scene, C, a, Hand::kLeft, 0.0, options).has_value());
  const Eigen::Vector3d u(a.u.x(), a.u.y(), 0);
  EXPECT_NEAR(q.X_WP.linear().col(2).dot(-u), 1.0, 1e-9);
  const Eigen::Vector3d p_C = scene.objects[C].position_WB;
  EXPECT_NEAR((q.X_WP.translation() - p_C).dot(u), 0.06 + options.secure_gap_m, 1e-9);
  ASSERT_EQ(q.approaches_W.size(), 1u);
  EXPECT_NEAR((q.approaches_W[0] - q.X_WP.translation()).dot(u), options.secure.beside_approach_m,
              1e-9);
}

// Every securing pose has a grasp pose: the same palm, closed along its normal to grasp_gap_m
// from S (under the overhang: up to A's bottom; beside: onto C's face).
TEST(SecurePose, GraspPoseClosesOnS) {
  const Scene scene = BundledScene("vl_counterweight");
  const ManipulationOptions options;
  const int A = scene.IndexOf("A"), B = scene.IndexOf("B"), C = scene.IndexOf("C");
  const SecurePose under = CalculateSecurePose(scene, A, B, Hand::kLeft, 0.0, options);
  EXPECT_EQ(under.secured, A);
  EXPECT_NEAR(under.X_WP_grasp.translation().z(), 0.12 - options.grasp_gap_m, 1e-9);
  EXPECT_TRUE(under.X_WP_grasp.linear().isApprox(under.X_WP.linear(), 1e-12));
  const SecurePose beside = CalculateSecurePose(scene, C, B, Hand::kLeft, 0.0, options);
  const SupportOfS a = AnalyseSupport(scene, C, B, options.secure);
  const Eigen::Vector3d u(a.u.x(), a.u.y(), 0);
  EXPECT_NEAR((beside.X_WP_grasp.translation() - scene.objects[C].position_WB).dot(u),
              0.06 + options.grasp_gap_m, 1e-9);
}

// A palm beside a board leaning at 29 deg stands secure_gap_m off the board's extent, a
// corner above the hand; closed by the plain secure_gap_m - grasp_gap_m it would stop 18 mm
// (measured) short of the board, where no grip reaches (robot/execute.h: 1 cm). The grasp
// pose closes on until the hand box lies within 5 mm of the board (measured 5.0), never into
// it.
TEST(SecurePose, GraspPoseClosesUntilTheHandMeetsALeaningS) {
  const ManipulationOptions options;
  Object board;
  board.id = "S";
  board.shape = Box{Eigen::Vector3d(0.3, 0.08, 0.015)};
  board.position_WB = Eigen::Vector3d(0.0, 0.0, 0.1);
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()));
  const SecurePose beside = WithGrasp(Beside(board, {1, 0}, 0.0, options), board, 0, options);
  const Shape hand = HandBoxShape();
  auto gap = [&](const Eigen::Isometry3d& X_WP) {
    return ComputeSeparation(hand, manipulation::HandBoxPose(X_WP), board.shape, board.X_WB())
        .distance_m;
  };
  Eigen::Isometry3d plain = beside.X_WP;
  plain.translation() += (options.secure_gap_m - options.grasp_gap_m) * plain.linear().col(2);
  EXPECT_GT(gap(plain), 0.015);
  EXPECT_LE(gap(beside.X_WP_grasp), 0.0052);
  EXPECT_GE(gap(beside.X_WP_grasp), options.grasp_gap_m);
  EXPECT_TRUE(beside.X_WP_grasp.linear().isApprox(beside.X_WP.linear(), 1e-12));
}

// A board leaning at 30 deg: the palm goes down on its upward face (normal tilted 30 deg),
// facing into it, secure_gap_m off the face centre, approached along the face normal; a
// level board gets no top pose (lean_deg 10), and nor does a cylinder.
TEST(SecurePose, OnTopOfALeaningBoard) {
  ManipulationOptions options;
  Object board;
  board.id = "S";
  board.shape = Box{Eigen::Vector3d(0.3, 0.1, 0.02)};
  board.position_WB = Eigen::Vector3d(0.1, 0.0, 0.08);
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-0.5236, Eigen::Vector3d::UnitY()));
  const std::optional<SecurePose> top = OnTop(board, 0.0, options);
  ASSERT_TRUE(top.has_value());
  EXPECT_EQ(top->how, "on top");
  const Eigen::Vector3d n_W = board.orientation_WB * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(n_W.z(), std::cos(0.5236), 1e-9);
  EXPECT_NEAR(top->X_WP.linear().col(2).dot(-n_W), 1.0, 1e-9);
  EXPECT_NEAR((top->X_WP.translation() - board.position_WB).dot(n_W), 0.01 + options.secure_gap_m,
              1e-9);
  ASSERT_EQ(top->approaches_W.size(), 1u);
  EXPECT_NEAR((top->approaches_W[0] - top->X_WP.translation()).dot(n_W),
              options.secure.beside_approach_m, 1e-9);
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  EXPECT_FALSE(OnTop(board, 0.0, options).has_value());
  board.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(-0.5236, Eigen::Vector3d::UnitY()));
  board.shape = Cylinder{};
  EXPECT_FALSE(OnTop(board, 0.0, options).has_value());
}

// The lowest world z of the hand box at palm pose X_WP.
double HandLowestZ(const Eigen::Isometry3d& X_WP) {
  using namespace manipulation;  // NOLINT: the hand box
  double z = 1e9;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        const Eigen::Vector3d c(sx * kHandHalfLength_m, sy * kHandHalfWidth_m,
                                sz * kHandThickness_m / 2);
        z = std::min(z, (HandBoxPose(X_WP) * c).z());
      }
    }
  }
  return z;
}

// Beside S with the fingers turned upright (yaw pi/2), the hand's lower edge is still
// beside_floor_m above the table.
TEST(SecurePose, BesideKeepsTheTurnedHandOffTheTable) {
  const ManipulationOptions options;
  Object cube;
  cube.shape = Box{Eigen::Vector3d(0.04, 0.04, 0.04)};
  cube.position_WB = Eigen::Vector3d(0.1, 0, 0.02);
  for (double yaw : {0.0, 0.5, 1.5707963267948966}) {
    const SecurePose p = Beside(cube, Eigen::Vector2d(0, 1), yaw, options);
    EXPECT_GE(HandLowestZ(p.X_WP), options.secure.beside_floor_m - 1e-9) << yaw;
  }
}

// The Plan stage's candidates per yaw: the rule's pose first (under A's overhang), then the
// other grasps (on top, beside), each with its grasp pose; after those of both yaws, the
// level board's top off centre (4 per yaw), beside it on its other three sides, and beside
// it off centre on its four sides (4 per side and yaw).
TEST(SecurePose, CandidatesPutTheRuleFirst) {
  const Scene scene = BundledScene("vl_counterweight");
  const ManipulationOptions options;
  const int A = scene.IndexOf("A"), B = scene.IndexOf("B");
  const std::vector<SecurePose> c =
      SecurePoseCandidates(scene, A, B, Hand::kLeft, {0.0, 0.5}, options);
  ASSERT_EQ(c.size(), 6u + 8u + 6u + 32u);
  const char* kinds[] = {"under the overhang", "on top", "beside"};
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].how, i < 6    ? kinds[i % 3]
                        : i < 14 ? "on top, off centre"
                        : i < 20 ? "beside"
                                 : "beside, off centre")
        << i;
    EXPECT_EQ(c[i].secured, A);
    const double closed =
        (c[i].X_WP_grasp.translation() - c[i].X_WP.translation()).dot(c[i].X_WP.linear().col(2));
    EXPECT_NEAR(closed, options.secure_gap_m - options.grasp_gap_m, 1e-12);
  }
  // On top of the level board A: palm down, secure_gap_m above its top face.
  EXPECT_NEAR(c[1].X_WP.linear().col(2).z(), -1.0, 1e-9);
  EXPECT_NEAR(c[1].X_WP.translation().z(), MaxZTop(scene.objects[A]) + options.secure_gap_m, 1e-9);
  // Off centre: the same height and palm, a quarter of A's length or width from the centre.
  const Eigen::Vector3d size = std::get<Box>(scene.objects[A].shape).size;
  for (std::size_t i = 6; i < 14; ++i) {
    EXPECT_NEAR(c[i].X_WP.translation().z(), c[1].X_WP.translation().z(), 1e-9) << i;
    const double off = (c[i].X_WP.translation() - c[1].X_WP.translation()).norm();
    EXPECT_TRUE(std::abs(off - size.x() / 4) < 1e-9 || std::abs(off - size.y() / 4) < 1e-9) << i;
  }
  // Beside on the other sides: the palm faces A from -u, +u_perp, -u_perp (u: c[2]'s side).
  const Eigen::Vector3d n_u = c[2].X_WP.linear().col(2);
  EXPECT_NEAR(c[14].X_WP.linear().col(2).dot(n_u), -1.0, 1e-9);
  EXPECT_NEAR(c[15].X_WP.linear().col(2).dot(n_u), 0.0, 1e-9);
  EXPECT_NEAR(c[16].X_WP.linear().col(2).dot(n_u), 0.0, 1e-9);
}

// A 30 cm brick lying along x with a 4 cm neighbour standing in front of its middle on the
// +y side: the palm beside the brick's middle (fingers up) meets the neighbour, and so does
// the palm a quarter of the way to either end, but half-way to either end (BesideOffsets) it
// stands clear, square to the same face, and closes onto it.
TEST(SecurePose, BesideOffCentreFindsRoomNextToANeighbour) {
  const ManipulationOptions options;
  Object brick;
  brick.id = "S";
  brick.shape = Box{Eigen::Vector3d(0.3, 0.06, 0.05)};
  brick.position_WB = Eigen::Vector3d(0.1, 0.0, 0.025);
  Object neighbour;
  neighbour.id = "N";
  neighbour.shape = Box{Eigen::Vector3d(0.04, 0.06, 0.08)};
  neighbour.position_WB = Eigen::Vector3d(0.1, 0.065, 0.04);
  const Shape hand = HandBoxShape();
  auto clear_of_neighbour = [&](const Eigen::Isometry3d& X_WP) {
    return !WithinDistance(hand, manipulation::HandBoxPose(X_WP), neighbour.shape, neighbour.X_WB(),
                           options.approach_clearance_m);
  };
  const Eigen::Vector2d u(0, 1);
  const double fingers_up = 1.5707963267948966;
  const SecurePose centre = Beside(brick, u, fingers_up, options);
  EXPECT_FALSE(clear_of_neighbour(centre.X_WP));
  const std::vector<SecurePose> off = BesideOffsets(brick, u, fingers_up, options);
  ASSERT_EQ(off.size(), 4u);
  int clear = 0;
  for (const SecurePose& p : off) {
    EXPECT_EQ(p.how, "beside, off centre");
    EXPECT_TRUE(p.X_WP.linear().isApprox(centre.X_WP.linear(), 1e-12));
    const Eigen::Vector3d shift = p.X_WP.translation() - centre.X_WP.translation();
    EXPECT_NEAR(shift.y(), 0.0, 1e-12);
    EXPECT_NEAR(shift.z(), 0.0, 1e-12);
    EXPECT_TRUE(std::abs(std::abs(shift.x()) - 0.0375) < 1e-9 ||
                std::abs(std::abs(shift.x()) - 0.075) < 1e-9)
        << shift.x();
    ASSERT_EQ(p.approaches_W.size(), 1u);
    EXPECT_TRUE((p.approaches_W[0] - p.X_WP.translation())
                    .isApprox(centre.approaches_W[0] - centre.X_WP.translation(), 1e-12));
    if (clear_of_neighbour(p.X_WP)) {
      ++clear;
      EXPECT_NEAR(std::abs(shift.x()), 0.075, 1e-9);
      const SecurePose g = WithGrasp(p, brick, 0, options);
      EXPECT_NEAR(g.X_WP_grasp.translation().y(), 0.03 + options.grasp_gap_m, 2e-4);
      EXPECT_TRUE(clear_of_neighbour(g.X_WP_grasp));
    }
  }
  EXPECT_EQ(clear, 2);
}

// A 6 cm cube S beside T, under a board 7.5 cm above the table that roofs the side S would
// move toward (+y): every palm-face pose there (the 9 cm hand facing S) meets the board, the
// edge-on brace (the hand's 3 cm side face toward S, palm down) passes under it. Its side face
// stands secure_gap_m off S along u, its width along u, and its grasp closes along -u to
// grasp_gap_m from S.
TEST(SecurePose, EdgeOnBraceFitsUnderARoofWhereThePalmFaceCannot) {
  const ManipulationOptions options;
  Scene scene;
  Object T, S, roof;
  T.id = "T";
  T.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
  T.position_WB = Eigen::Vector3d(0.1, -0.07, 0.03);
  S.id = "S";
  S.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
  S.position_WB = Eigen::Vector3d(0.1, 0.0, 0.03);
  roof.id = "roof";
  roof.shape = Box{Eigen::Vector3d(0.3, 0.2, 0.02)};
  roof.position_WB = Eigen::Vector3d(0.1, 0.14, 0.085);
  scene.objects = {T, S, roof};
  const SupportOfS a = AnalyseSupport(scene, 1, 0, options.secure);
  ASSERT_NEAR(a.u.y(), 1.0, 1e-9);
  const Shape hand = HandBoxShape();
  auto clear_of_roof = [&](const Eigen::Isometry3d& X_WP) {
    return !WithinDistance(hand, manipulation::HandBoxPose(X_WP), roof.shape, roof.X_WB(),
                           options.approach_clearance_m);
  };
  const std::vector<double> yaws = testing::PlanFingerYaws();
  for (double yaw : yaws) {
    EXPECT_FALSE(clear_of_roof(Beside(scene.objects[1], a.u, yaw, options).X_WP)) << yaw;
  }
  const std::vector<SecurePose> edge = EdgeOnCandidates(scene, 1, 0, yaws, options);
  // Per yaw centred, then 1.5 cm off centre either way (BesideOffsets: S is 6 cm wide, so the
  // quarter shifts, under 1 cm, are left out).
  ASSERT_EQ(edge.size(), yaws.size() * 3);
  const SecurePose& p = edge[0];
  EXPECT_EQ(p.how, "edge-on");
  EXPECT_EQ(edge[yaws.size()].how, "edge-on, off centre");
  EXPECT_EQ(p.secured, 1);
  // Palm down, fingers across u, the hand's width along u.
  EXPECT_NEAR(p.X_WP.linear().col(2).z(), -1.0, 1e-9);
  EXPECT_NEAR(std::abs(p.X_WP.linear().col(1).y()), 1.0, 1e-9);
  // The hand box's face toward S stands secure_gap_m off S's +y face (y = 0.03), at S's
  // centre height.
  const Eigen::Isometry3d X_WH = manipulation::HandBoxPose(p.X_WP);
  EXPECT_NEAR(X_WH.translation().y() - manipulation::kHandHalfWidth_m, 0.03 + options.secure_gap_m,
              1e-9);
  EXPECT_NEAR(X_WH.translation().z(), 0.03, 1e-9);
  EXPECT_TRUE(clear_of_roof(p.X_WP));
  ASSERT_EQ(p.approaches_W.size(), 1u);
  EXPECT_NEAR((p.approaches_W[0] - p.X_WP.translation()).y(), options.secure.beside_approach_m,
              1e-9);
  // The grasp closes along -u until the side face is grasp_gap_m from S, turning nothing.
  const Eigen::Vector3d close = p.X_WP_grasp.translation() - p.X_WP.translation();
  EXPECT_NEAR(close.x(), 0.0, 1e-12);
  EXPECT_NEAR(close.z(), 0.0, 1e-12);
  EXPECT_NEAR(
      manipulation::HandBoxPose(p.X_WP_grasp).translation().y() - manipulation::kHandHalfWidth_m,
      0.03 + options.grasp_gap_m, 2e-4);
  EXPECT_TRUE(p.X_WP_grasp.linear().isApprox(p.X_WP.linear(), 1e-12));
  EXPECT_TRUE(clear_of_roof(p.X_WP_grasp));
  // Fingers vertical: the palm faces across u and the hand's lowest corner stays off the table.
  for (const SecurePose& e : edge) {
    EXPECT_GE(HandLowestZ(e.X_WP), options.secure.beside_floor_m - 1e-9) << e.how;
  }
}

// Beside a 50 cm board turned 45 degrees about z, the hand stands off its corner (its extent
// along u); shifted along the side, away from that corner, the side face closes on air: the
// board's side lies 20 cm back there, beyond the closing's reach. Those braces brace nothing
// and are left out; every brace kept ends within 5 mm of S.
TEST(SecurePose, EdgeOnBracesThatMissSAreLeftOut) {
  const ManipulationOptions options;
  Scene scene;
  Object T, S;
  T.id = "T";
  T.shape = Box{Eigen::Vector3d(0.06, 0.06, 0.06)};
  T.position_WB = Eigen::Vector3d(0.1, -0.3, 0.03);
  S.id = "S";
  S.shape = Box{Eigen::Vector3d(0.5, 0.04, 0.04)};
  S.position_WB = Eigen::Vector3d(0.1, 0.0, 0.02);
  S.orientation_WB = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  scene.objects = {T, S};
  const std::vector<double> yaws = testing::PlanFingerYaws();
  const std::vector<SecurePose> edge = EdgeOnCandidates(scene, 1, 0, yaws, options);
  const Shape hand = HandBoxShape();
  EXPECT_GT(edge.size(), 0u);
  EXPECT_LT(edge.size(), yaws.size() * 5);  // centred and 4 off centre per yaw before the test
  for (const SecurePose& e : edge) {
    EXPECT_TRUE(
        WithinDistance(hand, manipulation::HandBoxPose(e.X_WP_grasp), S.shape, S.X_WB(), 0.0051))
        << e.how;
  }
  std::printf("turned board: %zu of %zu braces kept\n", edge.size(), yaws.size() * 5);
}

TEST(SecurePose, ConfigThrowsNamingTheField) {
  SecurePoseConfig c;
  c.grid_step_m = 0;
  EXPECT_THROWS_WITH(c.Validate(), std::invalid_argument,
                     "SecurePoseConfig: grid_step_m must be finite and > 0, got 0");
  ManipulationOptions o;
  o.secure.approach_max_m = -1;
  EXPECT_THROWS_WITH(o.Validate(), std::invalid_argument,
                     "SecurePoseConfig: approach_max_m must be finite and > 0, got -1");
}

// A thin cylinder leaning on T (heap 5083): every securing candidate's closed hand lies within
// the grip's 1 cm of S, at every finger yaw the plan tries, for both hands; at 410de32 the
// plan's pose (beside, off centre) closed on air 4 cm from S and the grip let go at once.
TEST(SecurePose, CandidatesThatCloseOnAirAreLeftOut) {
  const Scene scene = ParseScene(test_scenes::kHeap5083, "heap_crops.h");
  const ManipulationOptions options;
  const int S = scene.IndexOf("cylinder05"), T = scene.IndexOf("brick07");
  ASSERT_GE(S, 0);
  ASSERT_GE(T, 0);
  const Shape hand = HandBoxShape();
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    const std::vector<SecurePose> c =
        SecurePoseCandidates(scene, S, T, h, {0.0, 0.5, -0.5, 1.0, -1.0, 1.5708, -1.5708}, options);
    EXPECT_GT(c.size(), 10u);
    int beside_off_centre = 0;
    for (const SecurePose& p : c) {
      beside_off_centre += p.how == "beside, off centre";
      EXPECT_TRUE(WithinDistance(hand, manipulation::HandBoxPose(p.X_WP_grasp),
                                 scene.objects[S].shape, scene.objects[S].X_WB(), 0.01))
          << p.how;
    }
    EXPECT_GT(beside_off_centre, 0);  // the off-centre grasps that do meet S stay
  }
}

}  // namespace
}  // namespace supportbench
