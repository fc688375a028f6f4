// The least hand load of a held object (core/sea/hand_load.h) on scenes whose answer is known
// by hand: a plank leaning on a box, a box on a box, a cantilevered board, a box beside another.
#include "core/sea/hand_load.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/test_scenes.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

using testing::AxisAngleDeg;
using testing::MakeBox;
using testing::MakeTable;

HandLoad Load(const Scene& s, int held, const Eigen::Vector3d& p_WG, int removed,
              bool whole = false, double mu = 0.5) {
  HandLoadOptions o;
  o.mu = mu;
  o.whole_scene = whole;
  return LeastHandLoad(s, ComputeContacts(s, ContactOptions{}), held, p_WG, removed, o);
}

// A plank (length L, thickness t) at theta from the table, its lower edge on the table at x0,
// resting on the top edge of a box; the hand holds the middle of the plank's top end.
struct Leaning {
  Scene scene;
  Eigen::Vector3d foot_W, com_W, grip_W;
};
Leaning LeaningPlank(double theta_deg) {
  const double theta = theta_deg * M_PI / 180, L = 0.3, t = 0.01, frac = 0.8, sx = 0.1;
  const Eigen::Vector3d u(std::cos(theta), 0, std::sin(theta)),
      n(-std::sin(theta), 0, std::cos(theta));
  const double h = L * frac * std::sin(theta), xe = h / std::tan(theta), x0 = -0.5 * (xe + sx);
  Leaning out;
  out.scene.objects.push_back(MakeTable());
  out.scene.objects.push_back(MakeBox("box", {sx, 0.2, h}, {x0 + xe + 0.5 * sx, 0, 0.5 * h}));
  out.foot_W = Eigen::Vector3d(x0, 0, 0);
  out.com_W = out.foot_W + 0.5 * L * u + 0.5 * t * n;
  out.grip_W = out.foot_W + L * u + 0.5 * t * n;
  out.scene.objects.push_back(
      MakeBox("plank", {L, 0.1, t}, out.com_W, AxisAngleDeg(Eigen::Vector3d::UnitY(), -theta_deg)));
  return out;
}

// Without the box the plank turns about its foot: the cheapest hand force at the top end is
// horizontal, back toward the foot (the plank falls away from it), W (x_com - x_foot) / z_grip (a
// vertical one costs W (x_com - x_foot) / (x_grip - x_foot), more for a plank steeper than 45
// degrees), and the foot's friction carries it.
TEST(LeastHandLoad, APlankLeaningOnABoxNeedsTheBoxsPushAtItsTop) {
  const Leaning p = LeaningPlank(60);
  const double W = p.scene.objects[2].mass_kg * 9.81;
  const double lever_m = p.com_W.x() - p.foot_W.x();
  const double expected_N = W * lever_m / (p.grip_W.z() - p.foot_W.z());
  ASSERT_LT(expected_N, W * lever_m / (p.grip_W.x() - p.foot_W.x()));
  const HandLoad h = Load(p.scene, 2, p.grip_W, 1);
  ASSERT_TRUE(h.ok) << h.status;
  EXPECT_NEAR(h.weight_N, W, 1e-9);
  EXPECT_NEAR(h.force_W_N.x(), -expected_N, 1e-3 * W);
  EXPECT_NEAR(h.force_W_N.y(), 0, 1e-6 * W);
  EXPECT_NEAR(h.force_W_N.z(), 0, 1e-3 * W);
  EXPECT_NEAR(h.torque_W_Nm.norm(), 0, 1e-6);
  EXPECT_NEAR(h.residual, 0, 1e-9);
  // With the box in place, or the whole scene balanced around it, nothing is needed.
  EXPECT_NEAR(Load(p.scene, 2, p.grip_W, -1).force_W_N.norm(), 0, 1e-9);
  const HandLoad whole = Load(p.scene, 2, p.grip_W, 1, true);
  ASSERT_TRUE(whole.ok) << whole.status;
  EXPECT_NEAR(whole.force_W_N.x(), -expected_N, 1e-3 * W);
  // At mu 0.1 the foot cannot carry that push: the hand then lifts some of the plank too.
  const HandLoad slippery = Load(p.scene, 2, p.grip_W, 1, false, 0.1);
  ASSERT_TRUE(slippery.ok);
  EXPECT_GT(slippery.force_W_N.z(), 0.01 * W);
  EXPECT_GT(slippery.force_W_N.cwiseAbs().sum(), h.force_W_N.cwiseAbs().sum());
}

// A box resting on a box alone: without the lower one the hand carries its whole weight,
// straight up, and no torque when it holds it at its centre of mass.
TEST(LeastHandLoad, ABoxOnABoxHangsFromTheHand) {
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("T", {0.1, 0.1, 0.1}, {0, 0, 0.05}));
  s.objects.push_back(MakeBox("S", {0.08, 0.08, 0.08}, {0, 0, 0.14}));
  const double W = s.objects[2].mass_kg * 9.81;
  const HandLoad h = Load(s, 2, {0, 0, 0.14}, 1);
  ASSERT_TRUE(h.ok) << h.status;
  EXPECT_NEAR(h.force_W_N.z(), W, 1e-6 * W);
  EXPECT_NEAR(h.force_W_N.head<2>().norm(), 0, 1e-6 * W);
  EXPECT_NEAR(h.torque_W_Nm.norm(), 0, 1e-6);
}

// A board on two pillars, one of them removed: it tips about the other pillar's edge at
// x = a; the hand at the free end x = l holds it with W (x_com - a) / (l - a).
TEST(LeastHandLoad, ACantileveredBoardIsHeldAtItsFreeEnd) {
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("left", {0.1, 0.1, 0.1}, {-0.1, 0, 0.05}));
  s.objects.push_back(MakeBox("right", {0.1, 0.1, 0.1}, {0.2, 0, 0.05}));
  s.objects.push_back(MakeBox("board", {0.4, 0.1, 0.02}, {0.05, 0, 0.11}));
  const double W = s.objects[3].mass_kg * 9.81;
  const double a = -0.05, l = 0.25, x_com = 0.05;
  const HandLoad h = Load(s, 3, {l, 0, 0.12}, 2);
  ASSERT_TRUE(h.ok) << h.status;
  EXPECT_NEAR(h.force_W_N.z(), W * (x_com - a) / (l - a), 1e-4 * W);
  EXPECT_NEAR(h.force_W_N.head<2>().norm(), 0, 1e-4 * W);
}

// A box beside another on the table: removing the neighbour asks nothing of the hand.
TEST(LeastHandLoad, ANeighbourThatDoesNotSupportAsksNothing) {
  Scene s;
  s.objects.push_back(MakeTable());
  s.objects.push_back(MakeBox("T", {0.1, 0.1, 0.1}, {-0.05, 0, 0.05}));
  s.objects.push_back(MakeBox("S", {0.1, 0.1, 0.1}, {0.05, 0, 0.05}));
  const HandLoad h = Load(s, 2, {0.1, 0, 0.05}, 1);
  ASSERT_TRUE(h.ok) << h.status;
  EXPECT_NEAR(h.force_W_N.norm() + h.torque_W_Nm.norm(), 0, 1e-9);
}

TEST(LeastHandLoad, BadInputIsRefused) {
  const Leaning p = LeaningPlank(60);
  const std::vector<Contact> c = ComputeContacts(p.scene, ContactOptions{});
  EXPECT_THROWS_WITH(LeastHandLoad(p.scene, c, 0, p.grip_W, 1, {}), std::invalid_argument,
                     "held must be a dynamic object of the 3 in the scene, got 0");
  EXPECT_THROWS_WITH(LeastHandLoad(p.scene, c, 2, p.grip_W, 2, {}), std::invalid_argument,
                     "removed must be -1 or another of the 3 objects of the scene, got 2");
  HandLoadOptions bad;
  bad.mu = std::nan("");
  EXPECT_THROWS_WITH(LeastHandLoad(p.scene, c, 2, p.grip_W, 1, bad), std::invalid_argument, "mu");
}

}  // namespace
}  // namespace supportbench
