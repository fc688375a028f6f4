// Kinematics of armar.urdf: FK landmarks, bimanual IK reach and accuracy over the tabletop,
// joint limits, and clear failure for unreachable targets.
#include "robot/kinematics.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "core/random.h"
#include "tests/robot/robot_postures.h"

namespace supportbench {
namespace {

using testing::RandomQ;
using testing::Ready;

constexpr double kDeg = M_PI / 180.0;

Kinematics MakeKinematics() {
  return Kinematics(LoadRobotDescription(DefaultRobotUrdfPath()), DefaultRobotBasePose());
}

bool OverTabletop(const Eigen::Isometry3d& X_WP) {
  const Eigen::Vector3d p = X_WP.translation();
  return std::abs(p.x()) < 0.5 && std::abs(p.y()) < 0.5 && p.z() > 0.02 && p.z() < 0.4;
}

// A palm facing down (z_P = -z_W) with its fingers along yaw.
Eigen::Isometry3d PalmDown(const Eigen::Vector3d& p_W, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = p_W;
  return X;
}

TEST(Kinematics, JointOrderAndZeroPose) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  ASSERT_EQ(d.num_joints(), 16);
  EXPECT_EQ(d.joint_names[0], "hip_yaw");
  EXPECT_EQ(d.joint_names[1], "hip_pitch");
  EXPECT_EQ(d.joint_names[2], "left_shoulder_pitch");
  EXPECT_EQ(d.joint_names[8], "left_wrist_roll");
  EXPECT_EQ(d.joint_names[9], "right_shoulder_pitch");
  // At q = 0 the arms hang straight down: shoulder 0.43 m up, palm centre 0.715 m below it,
  // 0.015 m in front of the arm axis, palm normal +x.
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(16);
  const Eigen::Isometry3d X_WP = k.PalmPose(Hand::kLeft, q0);
  EXPECT_NEAR((X_WP.translation() - Eigen::Vector3d(-0.585, 0.22, 0.43 - 0.715)).norm(), 0, 1e-12);
  EXPECT_NEAR((X_WP.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR(k.LinkPose("right_shoulder_link1", q0).translation().y(), -0.22, 1e-12);
  EXPECT_THROW(k.LinkPose("no_such_link", q0), std::invalid_argument);
  EXPECT_THROW(k.LinkPose("palm_left", Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

// The IK's Jacobian (PalmJacobian_W) against central differences of PalmPose at random
// configurations: linear rows the palm origin's velocity, angular rows the rotation's, in W;
// joints off the palm's chain (the other arm) have zero columns.
TEST(Kinematics, PalmJacobianMatchesFiniteDifferences) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomQ(d, rng);
    for (Hand hand : {Hand::kLeft, Hand::kRight}) {
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J = k.PalmJacobian_W(hand, q);
      ASSERT_EQ(J.cols(), d.num_joints());
      for (int i = 0; i < d.num_joints(); ++i) {
        Eigen::VectorXd q_plus = q, q_minus = q;
        q_plus[i] += h;
        q_minus[i] -= h;
        const Eigen::Isometry3d X_plus = k.PalmPose(hand, q_plus);
        const Eigen::Isometry3d X_minus = k.PalmPose(hand, q_minus);
        Eigen::Matrix<double, 6, 1> fd;
        fd.head<3>() = (X_plus.translation() - X_minus.translation()) / (2 * h);
        const Eigen::AngleAxisd turn(X_plus.linear() * X_minus.linear().transpose());
        fd.tail<3>() = turn.angle() * turn.axis() / (2 * h);
        worst = std::max(worst, (J.col(i) - fd).cwiseAbs().maxCoeff());
      }
      // The other arm's joints do not move this palm.
      const std::string other = hand == Hand::kLeft ? "right_" : "left_";
      for (int i = 0; i < d.num_joints(); ++i) {
        if (d.joint_names[i].rfind(other, 0) == 0) EXPECT_TRUE(J.col(i).isZero(0)) << i;
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_THROW(k.PalmJacobian_W(Hand::kLeft, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

// Random reachable targets: both palms from one random configuration over the tabletop,
// solved together from the ready posture to < 1 mm and < 1 degree, within the joint limits.
TEST(Kinematics, BimanualIkReachesRandomTabletopPoses) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  std::mt19937_64 rng(7);
  const int kPoses = 100;
  int solved = 0, tried = 0, iterations = 0;
  double worst_mm = 0, worst_deg = 0, total_ms = 0;
  while (tried < kPoses) {
    const Eigen::VectorXd q_true = RandomQ(d, rng);
    const Eigen::Isometry3d X_left = k.PalmPose(Hand::kLeft, q_true);
    const Eigen::Isometry3d X_right = k.PalmPose(Hand::kRight, q_true);
    if (!OverTabletop(X_left) || !OverTabletop(X_right)) continue;
    ++tried;
    const auto start = std::chrono::steady_clock::now();
    const IkResult r = k.SolveBimanual(X_left, X_right, Ready(d));
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    iterations += r.iterations;
    EXPECT_TRUE(r.success) << r.message;
    if (!r.success) continue;
    ++solved;
    // Independent check of the returned q by FK.
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      const Eigen::Isometry3d& target = h == Hand::kLeft ? X_left : X_right;
      const Eigen::Isometry3d X = k.PalmPose(h, r.q);
      worst_mm = std::max(worst_mm, 1000 * PositionError(X, target));
      worst_deg = std::max(worst_deg, RotationError(X, target) / kDeg);
    }
    EXPECT_TRUE((r.q.array() >= d.lower.array()).all() && (r.q.array() <= d.upper.array()).all());
  }
  EXPECT_EQ(solved, kPoses);
  EXPECT_LT(worst_mm, 1.0);
  EXPECT_LT(worst_deg, 1.0);
  std::printf("bimanual IK: %d/%d solved, worst %.4f mm / %.4f deg, mean %.2f ms, %.0f it\n",
              solved, tried, worst_mm, worst_deg, total_ms / tried,
              static_cast<double>(iterations) / tried);
}

// Palm-down targets mirrored about the robot's midplane over x in [-0.2, 0.3] m, solved for both
// hands at once. (Both palms at x = 0.4 m are out of reach together, though each alone is
// reachable: they pull the shared hip their own ways.)
TEST(Kinematics, BimanualIkPalmDownOverTheTable) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  int solved = 0, total = 0;
  for (double x : {-0.2, -0.1, 0.0, 0.15, 0.3}) {
    for (double y : {0.05, 0.2, 0.35}) {
      for (double z : {0.05, 0.15, 0.3}) {
        const IkResult r =
            k.SolveBimanual(PalmDown({x, y, z}, 0.0), PalmDown({x, -y, z}, 0.0), Ready(d));
        ++total;
        solved += r.success;
        EXPECT_TRUE(r.success) << "x " << x << " y +-" << y << " z " << z << ": " << r.message;
      }
    }
  }
  std::printf("palm-down grid: %d/%d solved\n", solved, total);
}

// The poses Algorithm 1 asks for: a securing palm facing up low beside or under an object
// (z = 3 or 8 cm, turned by 0 or +-0.8 rad) and the acting palm facing down 20 cm up at the
// same x, 17 cm to its right, over the pile region x in [-0.3, 0.2] m.
TEST(Kinematics, SecureAndPreposePairs) {
  const Kinematics k = MakeKinematics();
  int solved = 0, total = 0;
  for (double x : {-0.3, -0.2, -0.1, 0.0, 0.1, 0.2}) {
    for (double y : {0.0, 0.1, 0.2}) {
      for (double z : {0.03, 0.08}) {
        for (double yaw : {0.0, 0.8, -0.8}) {
          Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
          up.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
          up.translation() = Eigen::Vector3d(x, y + 0.12, z);
          const IkResult r =
              k.SolveBimanual(up, PalmDown({x, y - 0.05, 0.2}, 0.0), k.description().MidRange());
          ++total;
          solved += r.success;
          EXPECT_TRUE(r.success) << x << " " << y << " " << z << " " << yaw << ": " << r.message;
        }
      }
    }
  }
  std::printf("secure + prepose pairs: %d/%d solved\n", solved, total);
}

// An out-of-reach target fails clearly (never a fake success), and so does a reachable one
// paired with an unreachable one.
TEST(Kinematics, UnreachablePoseReportsFailure) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  const auto start = std::chrono::steady_clock::now();
  const IkResult far = k.SolveBimanual(PalmDown({0.9, 0.2, 0.1}, 0.0), std::nullopt, Ready(d));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(far.success);
  EXPECT_NE(far.message.find("no joint configuration"), std::string::npos) << far.message;
  EXPECT_GT(far.position_error_m[0], 0.1);
  std::printf("unreachable: %s (%.1f ms)\n", far.message.c_str(), ms);

  const IkResult mixed =
      k.SolveBimanual(PalmDown({0.0, 0.2, 0.15}, 0.0), PalmDown({0.0, -1.5, 0.1}, 0.0), Ready(d));
  EXPECT_FALSE(mixed.success);
  EXPECT_NE(mixed.message.find("right"), std::string::npos) << mixed.message;

  // Both hands at the same point cannot be told apart from reachable by distance alone, but
  // a palm-up pose under the table top far in front of the robot is out of reach too.
  Eigen::Isometry3d up = PalmDown({0.45, 0.0, 0.02}, 0.0);
  up.linear() = Eigen::Matrix3d::Identity();
  EXPECT_FALSE(k.SolveBimanual(up, std::nullopt, Ready(d)).success);
}

// The reach bound proves unreachability only: the palms of 3000 seeded random configurations
// within the limits (half of them with the elbows straight, the arms at full stretch, and the
// hip at a limit), moved by just under the IK's position tolerance, are never ruled out,
// alone or together.
TEST(Kinematics, ReachBoundNeverRulesOutAReachablePose) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  const IkOptions options;
  std::mt19937_64 rng(2605);
  for (int n = 0; n < 3000; ++n) {
    Eigen::VectorXd q = RandomQ(d, rng);
    if (n % 2 == 1) {
      q(d.JointIndex("left_elbow")) = q(d.JointIndex("right_elbow")) = 0;
      const int hip = d.JointIndex(n % 4 == 1 ? "hip_yaw" : "hip_pitch");
      q(hip) = (n % 8 < 4) ? d.lower(hip) : d.upper(hip);
    }
    Eigen::Isometry3d X[2] = {k.PalmPose(Hand::kLeft, q), k.PalmPose(Hand::kRight, q)};
    for (Eigen::Isometry3d& x : X) {
      const Eigen::Vector3d away =
          Eigen::Vector3d(UniformIn(rng, -1, 1), UniformIn(rng, -1, 1), UniformIn(rng, -1, 1))
              .normalized();
      x.translation() += 0.99 * options.tolerance_m * away;
    }
    ASSERT_FALSE(k.OutOfReach(X[0], X[1], options)) << "q " << q.transpose();
    ASSERT_FALSE(k.OutOfReach(X[0], std::nullopt, options));
    ASSERT_FALSE(k.OutOfReach(std::nullopt, X[1], options));
  }
}

// Far palms fail at once, with no attempt, saying which palm lies how far beyond reach; two
// palms each within reach alone but at opposite limits of the hip's yaw are ruled out together.
TEST(Kinematics, ReachBoundRulesOutFarPalmsAtOnce) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  const IkResult far = k.SolveBimanual(PalmDown({0.9, 0.2, 0.1}, 0.0), std::nullopt, Ready(d));
  EXPECT_FALSE(far.success);
  EXPECT_EQ(far.attempts, 0);
  EXPECT_NE(far.message.find("out of reach: the left palm's last joint would lie"),
            std::string::npos)
      << far.message;
  EXPECT_GT(far.position_error_m[0], 0.3);
  const IkResult mixed =
      k.SolveBimanual(PalmDown({0.0, 0.2, 0.15}, 0.0), PalmDown({0.0, -1.5, 0.1}, 0.0), Ready(d));
  EXPECT_EQ(mixed.attempts, 0);
  EXPECT_EQ(mixed.message.find("the left palm"), std::string::npos) << mixed.message;
  EXPECT_NE(mixed.message.find("the right palm"), std::string::npos) << mixed.message;
  EXPECT_EQ(mixed.position_error_m[0], 0.0);

  // Arms straight out sideways at full stretch, the hip yawed to either limit.
  auto stretched = [&](double hip_yaw) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(d.num_joints());
    q(d.JointIndex("hip_yaw")) = hip_yaw;
    q(d.JointIndex("left_shoulder_roll")) = 1.57;
    q(d.JointIndex("right_shoulder_roll")) = -1.57;
    return q;
  };
  const Eigen::Isometry3d left = k.PalmPose(Hand::kLeft, stretched(d.upper(0)));
  const Eigen::Isometry3d right = k.PalmPose(Hand::kRight, stretched(d.lower(0)));
  EXPECT_FALSE(k.OutOfReach(left, std::nullopt));
  EXPECT_FALSE(k.OutOfReach(std::nullopt, right));
  EXPECT_TRUE(k.OutOfReach(left, right));
  const IkResult apart = k.SolveBimanual(left, right, Ready(d));
  EXPECT_FALSE(apart.success);
  EXPECT_NE(apart.message.find("at the best hip position for both palms"), std::string::npos)
      << apart.message;
}

// The arms' shape bound proves unreachability only: the palms of 4000 seeded random
// configurations, half of them with the elbows, the wrists' pitch and roll and the hip at
// limits (where the bound is tightest), moved by just under the IK's position and rotation
// tolerances, are never ruled out, alone or together.
TEST(Kinematics, ShapeBoundNeverRulesOutAReachablePose) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  const IkOptions options;
  std::mt19937_64 rng(2606);
  const auto at_limit = [&](Eigen::VectorXd* q, const std::string& joint) {
    const int i = d.JointIndex(joint);
    (*q)(i) = Chance(rng, 0.5) ? d.lower(i) : d.upper(i);
  };
  for (int n = 0; n < 4000; ++n) {
    Eigen::VectorXd q = RandomQ(d, rng);
    if (n % 2 == 1) {
      for (const char* side : {"left_", "right_"}) {
        for (const char* joint : {"elbow", "wrist_pitch", "wrist_roll"}) {
          if (Chance(rng, 0.6)) at_limit(&q, std::string(side) + joint);
        }
      }
      if (Chance(rng, 0.5)) at_limit(&q, Chance(rng, 0.5) ? "hip_yaw" : "hip_pitch");
    }
    Eigen::Isometry3d X[2] = {k.PalmPose(Hand::kLeft, q), k.PalmPose(Hand::kRight, q)};
    for (Eigen::Isometry3d& x : X) {
      const auto unit = [&] {
        return Eigen::Vector3d(UniformIn(rng, -1, 1), UniformIn(rng, -1, 1), UniformIn(rng, -1, 1))
            .normalized();
      };
      x.translation() += 0.99 * options.tolerance_m * unit();
      x.linear() =
          Eigen::AngleAxisd(0.99 * options.tolerance_rad, unit()).toRotationMatrix() * x.linear();
    }
    ASSERT_FALSE(k.OutOfRange(X[0], X[1], options)) << "q " << q.transpose();
    ASSERT_FALSE(k.OutOfRange(X[0], std::nullopt, options)) << "q " << q.transpose();
    ASSERT_FALSE(k.OutOfRange(std::nullopt, X[1], options)) << "q " << q.transpose();
  }
}

// Palm poses over the tabletop and near the body at random orientations: every one the shape
// bound rules out also defeats the IK with 40 restarts from the ready pose and from the
// mid-range (the bound off), and the bound catches a good share of the IK's failures that the
// reach bound passes (measured: printed).
TEST(Kinematics, ShapeBoundRulesOutPosesTheIkCannotReach) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  IkOptions full;
  full.max_restarts = 40;
  full.shape_bound = false;
  std::mt19937_64 rng(2607);
  int ruled_out = 0, ik_failed = 0, ik_failed_ruled_out = 0;
  for (int n = 0; n < 100; ++n) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() =
        k.X_WB() * Eigen::Vector3d(UniformIn(rng, 0.0, 0.7), UniformIn(rng, -0.2, 0.6),
                                   UniformIn(rng, 0.0, 0.8));
    X.linear() = Eigen::Quaterniond(UniformIn(rng, -1, 1), UniformIn(rng, -1, 1),
                                    UniformIn(rng, -1, 1), UniformIn(rng, -1, 1))
                     .normalized()
                     .toRotationMatrix();
    if (k.OutOfReach(X, std::nullopt)) continue;
    const bool out = k.OutOfRange(X, std::nullopt);
    bool solved = false;
    for (const Eigen::VectorXd& q0 : {Ready(d), d.MidRange()}) {
      solved = solved || k.SolveBimanual(X, std::nullopt, q0, full).success;
    }
    ASSERT_FALSE(out && solved) << "ruled out but solved: " << X.translation().transpose();
    ruled_out += out;
    ik_failed += !solved;
    ik_failed_ruled_out += !solved && out;
  }
  std::printf("shape bound: %d ruled out; the IK failed %d, of them %d ruled out\n", ruled_out,
              ik_failed, ik_failed_ruled_out);
  EXPECT_GT(ik_failed, 15);
  EXPECT_GT(ik_failed_ruled_out, ik_failed / 3);
}

// Seeded random palm poses in front of the robot until one that the reach bound passes and
// the shape bound rules out.
Eigen::Isometry3d ShapeRuledOutPose(const Kinematics& k, std::mt19937_64& rng) {
  for (;;) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() =
        k.X_WB() * Eigen::Vector3d(UniformIn(rng, 0.0, 0.7), UniformIn(rng, -0.2, 0.6),
                                   UniformIn(rng, 0.0, 0.8));
    X.linear() = Eigen::Quaterniond(UniformIn(rng, -1, 1), UniformIn(rng, -1, 1),
                                    UniformIn(rng, -1, 1), UniformIn(rng, -1, 1))
                     .normalized()
                     .toRotationMatrix();
    if (!k.OutOfReach(X, std::nullopt) && k.OutOfRange(X, std::nullopt)) return X;
  }
}

// A palm pose the reach bound passes but the shape bound rules out stops before any attempt,
// saying so, and proven unreachable; the same call without the bound runs every restart; with
// the other palm at a reachable pose the pair is ruled out by the first alone. Without
// restarts the bound is not asked: the one attempt runs.
TEST(Kinematics, ShapeBoundStopsBeforeTheAttempts) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  std::mt19937_64 rng(2608);
  const Eigen::Isometry3d X = ShapeRuledOutPose(k, rng);
  const IkResult r = k.SolveBimanual(X, std::nullopt, Ready(d));
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.proven_unreachable);
  EXPECT_EQ(r.attempts, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_NE(r.message.find("outside the arm's range: the left palm ("), std::string::npos)
      << r.message;
  // The result holds the seed and its own errors (the palm's distance there from X).
  EXPECT_EQ(r.q, d.Clamp(Ready(d)));
  EXPECT_NEAR(r.position_error_m[0], PositionError(k.PalmPose(Hand::kLeft, r.q), X), 1e-9);
  EXPECT_NEAR(r.rotation_error_rad[0], RotationError(k.PalmPose(Hand::kLeft, r.q), X), 1e-9);
  EXPECT_GT(r.position_error_m[0], 0);
  IkOptions once;
  once.max_restarts = 0;
  const IkResult one = k.SolveBimanual(X, std::nullopt, Ready(d), once);
  EXPECT_FALSE(one.success);
  EXPECT_FALSE(one.proven_unreachable);
  EXPECT_EQ(one.attempts, 1);
  IkOptions off;
  off.shape_bound = false;
  const IkResult all = k.SolveBimanual(X, std::nullopt, Ready(d), off);
  EXPECT_FALSE(all.success);
  EXPECT_FALSE(all.proven_unreachable);
  EXPECT_EQ(all.attempts, off.max_restarts + 1);
  const IkResult pair = k.SolveBimanual(X, k.PalmPose(Hand::kRight, Ready(d)), Ready(d));
  EXPECT_TRUE(pair.proven_unreachable);
  EXPECT_NE(pair.message.find("the left palm ("), std::string::npos) << pair.message;
  EXPECT_EQ(pair.message.find("right palm"), std::string::npos) << pair.message;
}

TEST(Kinematics, SolvesFromItsOwnSolutionImmediately) {
  const Kinematics k = MakeKinematics();
  const RobotDescription& d = k.description();
  const Eigen::VectorXd q = Ready(d);
  const IkResult r = k.SolveBimanual(k.PalmPose(Hand::kLeft, q), k.PalmPose(Hand::kRight, q), q);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_LT((r.q - q).norm(), 1e-12);
}

TEST(Kinematics, OptionsAreValidated) {
  IkOptions o;
  o.tolerance_m = -1;
  try {
    o.Validate();
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tolerance_m must be > 0, got -1"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace supportbench
