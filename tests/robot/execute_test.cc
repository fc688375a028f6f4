// The Execute stage's load-change signals (robot/execute.h PeakLoadChange_N): a step of the
// wrist force after the action starts reads as its size, whatever its direction; a change
// before the action is the baseline; nothing before or after the start reads 0. Along
// gravity (PeakLoadRiseDown_N) only a rise counts.
#include "robot/execute.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "robot/robot_model.h"

namespace supportbench {
namespace {

// n samples of force f_S before `step` and f_S + delta from it on.
std::vector<WristSample> Steps(int n, int step, const Eigen::Vector3d& f_S,
                               const Eigen::Vector3d& delta) {
  std::vector<WristSample> out(n);
  for (int k = 0; k < n; ++k) out[k].force_S_N = k < step ? f_S : Eigen::Vector3d(f_S + delta);
  return out;
}

TEST(PeakLoadChange, StepAfterTheActionReadsItsSize) {
  const Eigen::Vector3d f(0, 0, 6.0);
  // A 1.9 N step sideways and down, 20 samples into a 60-sample action after 120 quiet ones.
  const auto samples = Steps(180, 140, f, Eigen::Vector3d(0.6, 0, 1.8));
  EXPECT_NEAR(PeakLoadChange_N(samples, 120, 11, 101), Eigen::Vector3d(0.6, 0, 1.8).norm(), 1e-12);
  // Fewer than v samples after the step: the median of the last v has not turned yet.
  const auto short_run = Steps(145, 140, f, Eigen::Vector3d(0, 0, 2));
  EXPECT_NEAR(PeakLoadChange_N(short_run, 120, 11, 101), 0.0, 1e-12);
}

TEST(PeakLoadChange, ChangesBeforeTheActionAreTheBaseline) {
  // The force moved 3 N before the action (the grip settling) and stayed: no load change.
  const auto samples = Steps(300, 50, Eigen::Vector3d(0, 0, 6), Eigen::Vector3d(0, 0, -3));
  EXPECT_NEAR(PeakLoadChange_N(samples, 200, 11, 101), 0.0, 1e-12);
  // Single outliers are medians away.
  auto spiky = Steps(300, 300, Eigen::Vector3d(0, 0, 6), Eigen::Vector3d::Zero());
  spiky[250].force_S_N.z() = 20;
  EXPECT_NEAR(PeakLoadChange_N(spiky, 200, 11, 101), 0.0, 1e-12);
}

TEST(PeakLoadChange, NothingBeforeOrAfterTheStartReadsZero) {
  const auto samples = Steps(50, 10, Eigen::Vector3d(0, 0, 6), Eigen::Vector3d(0, 0, 5));
  EXPECT_EQ(PeakLoadChange_N(samples, 0, 11, 101), 0.0);
  EXPECT_EQ(PeakLoadChange_N(samples, 50, 11, 101), 0.0);
  EXPECT_EQ(PeakLoadChange_N({}, 0, 11, 101), 0.0);
}

// n samples whose force along gravity is `before` until `step` and `after` from it on.
std::vector<WristSample> DownSteps(int n, int step, double before, double after) {
  std::vector<WristSample> out(n);
  for (int k = 0; k < n; ++k) out[k].force_down_N = k < step ? before : after;
  return out;
}

// Along gravity only a rise counts (the hand taking up load): a 2 N rise reads 2 N, a 2 N
// drop (the hand unloaded, e.g. S pushing up on a palm above it) reads 0.
TEST(PeakLoadRiseDown, OnlyARiseAlongGravityCounts) {
  EXPECT_NEAR(PeakLoadRiseDown_N(DownSteps(200, 150, 6.0, 8.0), 120, 11, 101), 2.0, 1e-12);
  EXPECT_NEAR(PeakLoadRiseDown_N(DownSteps(200, 150, 6.0, 4.0), 120, 11, 101), 0.0, 1e-12);
  // A change before the action is the baseline; nothing before or after the start reads 0.
  EXPECT_NEAR(PeakLoadRiseDown_N(DownSteps(300, 50, 6.0, 9.0), 200, 11, 101), 0.0, 1e-12);
  EXPECT_EQ(PeakLoadRiseDown_N(DownSteps(50, 10, 6.0, 9.0), 0, 11, 101), 0.0);
  EXPECT_EQ(PeakLoadRiseDown_N(DownSteps(50, 10, 6.0, 9.0), 50, 11, 101), 0.0);
}

// n samples of world force f_W before `step` and f_W + delta from it on.
std::vector<WristSample> WorldSteps(int n, int step, const Eigen::Vector3d& f_W,
                                    const Eigen::Vector3d& delta) {
  std::vector<WristSample> out(n);
  for (int k = 0; k < n; ++k) out[k].force_W_N = k < step ? f_W : Eigen::Vector3d(f_W + delta);
  return out;
}

// The change that stays: a load that came and went reads nothing at the end, one that stays
// reads its size.
TEST(EndLoadChange, OnlyTheChangeThatStaysCounts) {
  const Eigen::Vector3d f(0, 0, 6.0);
  auto passing = Steps(300, 150, f, Eigen::Vector3d(0, 0, 3));
  for (int k = 200; k < 300; ++k) passing[k].force_S_N = f;
  EXPECT_NEAR(PeakLoadChange_N(passing, 120, 11, 101), 3.0, 1e-12);
  EXPECT_NEAR(EndLoadChange_N(passing, 120, 11, 101), 0.0, 1e-12);
  EXPECT_NEAR(EndLoadChange_N(Steps(300, 150, f, Eigen::Vector3d(0, 2, 0)), 120, 11, 101), 2.0,
              1e-12);
  EXPECT_EQ(EndLoadChange_N(Steps(50, 10, f, Eigen::Vector3d(0, 0, 5)), 50, 11, 101), 0.0);
}

// The detection signal: a torque step that stays reads torque / (W r), a force step force / W,
// and the larger wins; the grip settling before the last second ahead of the action is
// baseline, and a change that came and went reads nothing.
TEST(EndWrenchChange, TheLargerOfForceAndTorqueThatStays) {
  const int n = 300, start = 200, baseline = 33;
  const double W = 2.0, r = kGripRadius_m;
  std::vector<WristSample> samples(n);
  for (int k = 0; k < n; ++k) {
    samples[k].force_S_N = Eigen::Vector3d(0, 0, 6);
    samples[k].torque_S_Nm = Eigen::Vector3d(0.1, 0, 0);
    // Settling after the grip closed: 1 N and 0.05 N m off until 1.2 s (40 samples) before.
    if (k < start - 40) {
      samples[k].force_S_N.z() += 1.0;
      samples[k].torque_S_Nm.x() += 0.05;
    }
    // From 40 samples into the action on: 0.2 N and 0.09 N m more.
    if (k >= start + 40) {
      samples[k].force_S_N.x() += 0.2;
      samples[k].torque_S_Nm.y() += 0.09;
    }
  }
  const WrenchChange w = EndWrenchChange(samples, start, 11, baseline, W, r);
  EXPECT_NEAR(w.force_N, 0.2, 1e-12);
  EXPECT_NEAR(w.torque_Nm, 0.09, 1e-12);
  EXPECT_NEAR(w.fraction, std::max(0.2 / W, 0.09 / (W * r)), 1e-12);
  EXPECT_NEAR(w.fraction, 1.0, 1e-12);  // the torque's share: 0.09 / (2 x 0.045)
  // The whole filter window as baseline would read the settling as a change.
  EXPECT_GT(EndLoadChange_N(samples, start, 11, 101), 0.9);
  // A change that came and went reads nothing; no weight or no samples, nothing either.
  std::vector<WristSample> passing = samples;
  for (int k = start + 60; k < n; ++k) passing[k] = samples[start - 1];
  EXPECT_NEAR(EndWrenchChange(passing, start, 11, baseline, W, r).fraction, 0.0, 1e-12);
  EXPECT_EQ(EndWrenchChange(samples, start, 11, baseline, 0.0, r).fraction, 0.0);
  EXPECT_EQ(EndWrenchChange(samples, n, 11, baseline, W, r).fraction, 0.0);
}

// The torque about the grip point: a force change applied at the grip point p (sensor frame)
// reads at the sensor origin as p x F, the lever along the hand; about p itself it reads no
// torque, and a moment S puts on the grip reads as itself either way.
TEST(EndWrenchChange, TheTorqueAboutTheGripPointLeavesOutTheForcesLever) {
  const int n = 300, start = 200, baseline = 33;
  const double W = 2.0, r = kGripRadius_m;
  const Eigen::Vector3d p_SG(0.015, 0.0, -0.12);
  const Eigen::Vector3d dF(0.3, 0.0, 0.0), moment(0.02, 0, 0);
  std::vector<WristSample> samples(n);
  for (int k = 0; k < n; ++k) {
    samples[k].force_S_N = Eigen::Vector3d(0, 0, 6);
    samples[k].torque_S_Nm = p_SG.cross(samples[k].force_S_N);
    if (k >= start + 20) {
      samples[k].force_S_N += dF;
      samples[k].torque_S_Nm += p_SG.cross(dF) + moment;
    }
  }
  const WrenchChange at_origin = EndWrenchChange(samples, start, 11, baseline, W, r);
  const WrenchChange at_grip = EndWrenchChange(samples, start, 11, baseline, W, r, p_SG);
  EXPECT_NEAR(at_origin.torque_Nm, (p_SG.cross(dF) + moment).norm(), 1e-12);
  EXPECT_NEAR(at_grip.torque_Nm, moment.norm(), 1e-12);
  EXPECT_NEAR(at_grip.force_N, dF.norm(), 1e-12);
  EXPECT_NEAR(at_grip.fraction, std::max(0.3 / W, 0.02 / (W * r)), 1e-12);
  EXPECT_GT(at_origin.fraction, 1.5 * at_grip.fraction);
}

// The model part: the change that stays along the pull the scene model expects (-E / |E|)
// over max(|E|, floor x W); none without an expected load.
TEST(ExpectedLoadFraction, TheChangeAlongTheExpectedPullOverItsSize) {
  const Eigen::Vector3d f(0, 0, -6.0);
  // The hand is expected to push S back along -x with 0.3 N: S then pulls the hand along +x.
  const Eigen::Vector3d E_W(-0.3, 0, 0);
  const auto samples = WorldSteps(300, 150, f, {0.24, 0, 0.5});
  EXPECT_NEAR(ExpectedLoadFraction(samples, 120, 11, 101, E_W, 2.0, 0.1), 0.24 / 0.3, 1e-12);
  // A small expected load is floored at a tenth of S's weight: 0.24 / 0.2.
  EXPECT_NEAR(ExpectedLoadFraction(samples, 120, 11, 101, E_W / 3, 2.0, 0.1), 0.24 / 0.2, 1e-12);
  // The opposite pull reads negative; no expected load, no weight or no samples read 0.
  EXPECT_NEAR(ExpectedLoadFraction(samples, 120, 11, 101, -E_W, 2.0, 0.1), -0.8, 1e-12);
  EXPECT_EQ(ExpectedLoadFraction(samples, 120, 11, 101, Eigen::Vector3d::Zero(), 2.0, 0.1), 0.0);
  EXPECT_EQ(ExpectedLoadFraction(samples, 120, 11, 101, E_W, 0.0, 0.1), 0.0);
  EXPECT_EQ(ExpectedLoadFraction(samples, 300, 11, 101, E_W, 2.0, 0.1), 0.0);
}

// Along a direction only the rise along it counts: a load step of (1, 0, -2) N read along +x
// is 1 N, along -x nothing; no direction reads nothing.
TEST(PeakLoadAlong, OnlyTheRiseAlongTheDirectionCounts) {
  const Eigen::Vector3d f(0, 0, -6.0), delta(1.0, 0, -2.0);
  const auto samples = WorldSteps(200, 150, f, delta);
  EXPECT_NEAR(PeakLoadAlong_N(samples, 120, 11, 101, Eigen::Vector3d::UnitX()), 1.0, 1e-12);
  EXPECT_NEAR(PeakLoadAlong_N(samples, 120, 11, 101, -Eigen::Vector3d::UnitX()), 0.0, 1e-12);
  EXPECT_NEAR(PeakLoadAlong_N(samples, 120, 11, 101, -Eigen::Vector3d::UnitZ()), 2.0, 1e-12);
  EXPECT_EQ(PeakLoadAlong_N(samples, 120, 11, 101, Eigen::Vector3d::Zero()), 0.0);
  EXPECT_EQ(PeakLoadAlong_N(samples, 0, 11, 101, Eigen::Vector3d::UnitX()), 0.0);
}

// Without the push's share: a hand loaded along the push (T driven into it) reads only what
// is across the push; a load against the push, or with no push, reads whole.
TEST(PeakLoadOffPush, TheLoadAlongThePushIsLeftOut) {
  const Eigen::Vector3d f(0, 0, -6.0), d = Eigen::Vector3d::UnitX();
  EXPECT_NEAR(PeakLoadOffPush_N(WorldSteps(200, 150, f, {80, 0, -0.5}), 120, 11, 101, d), 0.5,
              1e-12);
  EXPECT_NEAR(PeakLoadOffPush_N(WorldSteps(200, 150, f, {-3, 0, 4}), 120, 11, 101, d), 5.0, 1e-12);
  EXPECT_NEAR(
      PeakLoadOffPush_N(WorldSteps(200, 150, f, {80, 0, 0}), 120, 11, 101, Eigen::Vector3d::Zero()),
      80.0, 1e-12);
  EXPECT_EQ(PeakLoadOffPush_N(WorldSteps(50, 10, f, {0, 0, 5}), 50, 11, 101, d), 0.0);
}

// A scene of one cube (edge edge_m, mass_kg) whose face lies gap_m in front of the left palm
// of the robot at rest (q = 0), its centre offset_P (palm frame, in the palm plane) from the
// palm's normal, and the run, with the cube grasped by that palm.
struct GraspedCube {
  Scene scene;
  std::unique_ptr<supportbench::Run> run;  // qualified: gtest's Test::Run shadows it
};
GraspedCube GraspCubeAt(double gap_m, double edge_m = 0.04, double mass_kg = 0.1,
                        const Eigen::Vector3d& offset_P = Eigen::Vector3d::Zero()) {
  GraspedCube g;
  const ManipulationOptions options;
  Object cube;
  cube.id = "cube";
  cube.shape = Box{Eigen::Vector3d::Constant(edge_m)};
  cube.mass_kg = mass_kg;
  g.scene.objects.push_back(cube);
  {
    supportbench::Run probe(g.scene, options);
    probe.Reset(probe.robot().JointPositions());
    const Eigen::Isometry3d X_WP = probe.robot().PalmPose(Hand::kLeft);
    g.scene.objects[0].position_WB = X_WP * (offset_P + Eigen::Vector3d(0, 0, gap_m + edge_m / 2));
    g.scene.objects[0].orientation_WB = Eigen::Quaterniond(X_WP.linear());
  }
  g.run = std::make_unique<supportbench::Run>(g.scene, options);
  g.run->Reset(g.run->robot().JointPositions());
  g.run->Grasp(Hand::kLeft, 0, 24.0);
  return g;
}

// The grip holds a cube closed on the palm (1 mm) against gravity; a grip point more than
// 1 cm off the cube's surface (the palm 3 cm away) is no grasp: released at the first step,
// and the cube falls.
TEST(Grasp, HoldsWhatThePalmClosedOnAndReleasesWhatItCannotReach) {
  GraspedCube held = GraspCubeAt(0.001);
  held.run->Hold(0.5);
  EXPECT_EQ(held.run->grasped(), 0);
  EXPECT_FALSE(held.run->released());
  // The soft grip (500 N/m) and the arm settling at its motors let the cube move 13.6 mm
  // (measured) in 0.5 s; held, it stays within 2 cm, where a free fall drops 1.2 m.
  EXPECT_LT((held.run->sim().X_WB(0).translation() - held.scene.objects[0].position_WB).norm(),
            0.02);
  GraspedCube far = GraspCubeAt(0.03);
  far.run->Hold(0.5);
  EXPECT_EQ(far.run->grasped(), -1);
  EXPECT_TRUE(far.run->released());
  // Free fall for 0.5 s: 1.2 m.
  EXPECT_LT(far.run->sim().X_WB(0).translation().z(), far.scene.objects[0].position_WB.z() - 1.0);
}

// The grip's spring acts at the grip point, off S's centre of mass: a light S held far from
// its centre moves there as a much lighter body (0.03 kg, 4.7 cm cube held 3.9 cm from its
// centre: 0.005 kg, as 000003's cube02 was by a palm beside it). Its stiffness and damping are
// capped by that effective mass, so the explicit spring stays stable: the cube hangs in the
// grip, slow, and is still held after 1 s. (Capped by the cube's mass alone, the damping
// overshot: the force flipped sign every step, grew to the 24 N limit within 5 steps, the
// grip slipped 8.7 cm, let go, and the cube left at 1.1 m/s sideways and 3.9 m/s up.)
TEST(Grasp, ALightObjectHeldOffItsCentreStaysInTheGrip) {
  GraspedCube g = GraspCubeAt(0.001, 0.047, 0.03, Eigen::Vector3d(0, 0.03, 0));
  double top_speed_mps = 0;
  for (int k = 0; k < 24; ++k) {
    g.run->Hold(1.0 / 24);
    const btVector3 v = g.run->sim().body(0)->getLinearVelocity();
    top_speed_mps = std::max(top_speed_mps, static_cast<double>(v.length()));
  }
  EXPECT_EQ(g.run->grasped(), 0);
  EXPECT_FALSE(g.run->released());
  EXPECT_LT(g.run->grasp_slip_m(), 0.005);
  EXPECT_LT(top_speed_mps, 0.3);
  // Measured 5.7 mm (the grip's sag and the arm settling), 0.16 m/s at most.
  EXPECT_LT((g.run->sim().X_WB(0).translation() - g.scene.objects[0].position_WB).norm(), 0.015);
}

// The grip holds S where the hand meets it, not only at the palm centre: a cube closed on by
// the palm (1 mm) under its fingers' end, 5 cm from the palm centre along the fingers (the
// centre 3 cm from the cube, as a palm beside a leaning board meets it off its centre), is
// held. (When the grip point was the palm centre, this grasp let go at the first step: the
// centre lay more than 1 cm off the cube, and the cube fell 1.2 m in 0.5 s. So did 3 of the 5
// support falls of the default set's hazards, S "held" beside a leaning board or a cylinder.)
TEST(Grasp, HoldsWhereTheHandMeetsS) {
  GraspedCube g = GraspCubeAt(0.001, 0.04, 0.1, Eigen::Vector3d(0.05, 0, 0));
  EXPECT_NEAR(g.run->grasp_meet_distance_m(), 0.001, 1e-6);
  g.run->Hold(0.5);
  EXPECT_EQ(g.run->grasped(), 0);
  EXPECT_FALSE(g.run->released());
  EXPECT_LT((g.run->sim().X_WB(0).translation() - g.scene.objects[0].position_WB).norm(), 0.02);
}

// The step tally counts every step under the part it ran in, in order, consecutive steps of
// one part in one entry: a hold before any part is named goes to "", Track to the segment's
// name (its hold included), Observe to "observe"; together they are the simulated time.
TEST(StepTally, CountsEveryStepUnderItsPart) {
  GraspedCube g = GraspCubeAt(0.001);
  supportbench::Run& run = *g.run;
  run.Hold(0.1);
  run.BeginPart("settle");
  run.Hold(0.05);
  run.BeginPart("settle");  // the same part again: one entry
  run.Hold(0.05);
  Segment seg;
  seg.what = "MoveBody (test)";
  const Eigen::VectorXd q0 = run.robot().JointPositions();
  Eigen::VectorXd q1 = q0;
  q1(3) += 0.1;
  seg.q = {q0, q1};
  seg.palm_path_m = 0.02;
  std::vector<MotionPhase> phases;
  run.Track(seg, &phases);
  run.Observe(0.5);
  const std::vector<StepTally>& tally = run.step_tally();
  ASSERT_EQ(tally.size(), 4u);
  EXPECT_EQ(tally[0].part, "");
  EXPECT_EQ(tally[1].part, "settle");
  EXPECT_EQ(tally[2].part, "MoveBody (test)");
  EXPECT_EQ(tally[3].part, "observe");
  const double dt = ManipulationOptions{}.world.time_step_s;
  EXPECT_EQ(tally[0].steps, 24);
  EXPECT_EQ(tally[1].steps, 24);
  int steps = 0;
  for (const StepTally& t : tally) {
    steps += t.steps;
    EXPECT_GE(t.wall_s, 0.0);
  }
  EXPECT_NEAR(steps * dt, run.sim().time_s(), 1e-9);
  // The phase's duration is the longer of its two bounds (and at least 0.3 s): 0.02 m at the
  // segment's default 0.1 m/s cap asks for 1.875 x 0.2 = 0.375 s.
  ASSERT_EQ(phases.size(), 1u);
  EXPECT_NEAR(phases[0].palm_bound_s, 0.375, 1e-12);
  EXPECT_NEAR(phases[0].duration_s,
              std::max({0.3, phases[0].joint_bound_s, phases[0].palm_bound_s}), dt + 1e-9);
}

}  // namespace

// The held trace (diagnosis): one entry per sensor sample while S is gripped, with the
// sample's wrench in both frames (the world torque the sensor torque turned into W), S's
// centre of mass where the simulation has it and its turn since the first sample; empty
// without a grip.
TEST(HeldTrace, OneEntryPerSensorSampleWithTheHeldObject) {
  GraspedCube g = GraspCubeAt(0.001);
  supportbench::Run& run = *g.run;
  run.StartSensor(Hand::kLeft);
  run.Hold(1.0);
  const std::vector<WristSample>& samples = run.sensor()->samples();
  const std::vector<HeldTraceSample>& held = run.held_trace();
  ASSERT_GE(samples.size(), 30u);
  ASSERT_EQ(held.size(), samples.size());
  for (std::size_t k = 0; k < held.size(); ++k) {
    EXPECT_EQ(held[k].t_s, samples[k].t_s);
    EXPECT_EQ(held[k].force_S_N, samples[k].force_S_N);
    EXPECT_EQ(held[k].force_W_N, samples[k].force_W_N);
    EXPECT_NEAR(held[k].torque_W_Nm.norm(), samples[k].torque_S_Nm.norm(), 1e-12);
    EXPECT_TRUE(held[k].gripped);
  }
  EXPECT_EQ(held.front().S_turn_deg, 0.0);
  const btVector3 com = run.sim().body(0)->getWorldTransform().getOrigin();
  EXPECT_NEAR((held.back().p_WScm_m - Eigen::Vector3d(com.x(), com.y(), com.z())).norm(), 0.0,
              1e-12);
  // Held, the cube turns little (a free cube would not be in the grip at all).
  EXPECT_LT(held.back().S_turn_deg, 10.0);

  Scene empty_scene = g.scene;
  supportbench::Run bare(empty_scene, ManipulationOptions{});
  bare.Reset(bare.robot().JointPositions());
  bare.StartSensor(Hand::kLeft);
  bare.Hold(0.2);
  EXPECT_FALSE(bare.sensor()->samples().empty());
  EXPECT_TRUE(bare.held_trace().empty());
}

}  // namespace supportbench
