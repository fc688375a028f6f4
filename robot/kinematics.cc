#include "robot/kinematics.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/check.h"
#include "core/random.h"
#include "robot/kdl_chain.h"

namespace supportbench {
namespace {

KDL::Frame ToKdl(const urdf::Pose& pose) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w),
      KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

Eigen::Isometry3d ToEigen(const KDL::Frame& F) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()(r) = F.p(r);
  }
  return X;
}

// A URDF joint as a KDL joint expressed in the parent link frame (as kdl_parser does it).
KDL::Joint ToKdlJoint(const urdf::Joint& joint) {
  const KDL::Frame F_parent_joint = ToKdl(joint.parent_to_joint_origin_transform);
  const KDL::Vector axis(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, F_parent_joint.p, F_parent_joint.M * axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, F_parent_joint.p, F_parent_joint.M * axis,
                        KDL::Joint::TransAxis);
    default:
      return KDL::Joint(joint.name, KDL::Joint::Fixed);
  }
}

// Link inertia for the tree (mass and centre of mass; kinematics does not need the rest).
KDL::RigidBodyInertia ToKdlInertia(const urdf::Link& link) {
  if (!link.inertial) return KDL::RigidBodyInertia();
  const auto& p = link.inertial->origin.position;
  return KDL::RigidBodyInertia(link.inertial->mass, KDL::Vector(p.x, p.y, p.z));
}

// Rotation error as an angle-axis vector w with R_target = exp(w) R_current (world frame).
Eigen::Vector3d RotationErrorVector(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_target * R.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace

double PositionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

void IkOptions::Validate() const {
  ThrowUnless(tolerance_m > 0, "IkOptions: tolerance_m", "> 0", tolerance_m);
  ThrowUnless(tolerance_rad > 0, "IkOptions: tolerance_rad", "> 0", tolerance_rad);
  ThrowUnless(max_iterations >= 1, "IkOptions: max_iterations", ">= 1", max_iterations);
  ThrowUnless(max_restarts >= 0, "IkOptions: max_restarts", ">= 0", max_restarts);
  ThrowUnless(max_step_rad > 0, "IkOptions: max_step_rad", "> 0", max_step_rad);
  ThrowUnless(initial_damping > 0, "IkOptions: initial_damping", "> 0", initial_damping);
}

// A KDL chain from the root to one link with the q index of each of its movable joints.
struct LinkChain {
  KDL::Chain chain;
  std::vector<int> q_index;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
};

// *qc := the chain's joint values taken from the full joint vector q (qc sized by the chain).
void FillChainQ(const LinkChain& c, const Eigen::VectorXd& q, KDL::JntArray* qc) {
  for (size_t i = 0; i < c.q_index.size(); ++i) (*qc)(i) = q(c.q_index[i]);
}

// Root-frame pose of a chain's tip at the full joint vector q.
KDL::Frame ChainFk(const LinkChain& c, const Eigen::VectorXd& q) {
  KDL::JntArray qc(c.chain.getNrOfJoints());
  FillChainQ(c, q, &qc);
  KDL::Frame F;
  c.fk->JntToCart(qc, F);
  return F;
}

namespace {

// The origins and unit axes of a chain's movable joints in the root frame at q, in chain order:
// the first `count` of them (all by default), the segments after the last one not computed.
struct JointFrameB {
  Eigen::Vector3d o_B, axis_B;
};
std::vector<JointFrameB> JointFramesB(const LinkChain& c, const Eigen::VectorXd& q,
                                      std::size_t count = std::numeric_limits<std::size_t>::max()) {
  std::vector<JointFrameB> out;
  KDL::Frame F = KDL::Frame::Identity();
  std::size_t j = 0;
  for (const KDL::Segment& s : c.chain.segments) {
    double q_j = 0;
    if (s.getJoint().getType() != KDL::Joint::Fixed) {
      const KDL::Vector o = F * s.getJoint().JointOrigin();
      KDL::Vector a = F.M * s.getJoint().JointAxis();
      a.Normalize();
      out.push_back({Eigen::Vector3d(o.x(), o.y(), o.z()), Eigen::Vector3d(a.x(), a.y(), a.z())});
      if (out.size() == count) break;
      q_j = q(c.q_index[j++]);
    }
    F = F * s.pose(q_j);
  }
  return out;
}

// The origins of a chain's movable joints in the root frame at q, in chain order (JointFramesB's
// o_B). A revolute joint's origin lies on its axis, so it stays put when that joint turns.
std::vector<Eigen::Vector3d> JointOriginsB(const LinkChain& c, const Eigen::VectorXd& q) {
  std::vector<Eigen::Vector3d> out;
  for (const JointFrameB& f : JointFramesB(c, q)) out.push_back(f.o_B);
  return out;
}

// The arm past the shared joints as a spherical shoulder, an elbow and a spherical wrist
// (armar.urdf's arms): three revolute joints whose origins meet at the shoulder S, an elbow at
// E whose axis is normal to S-E and E-W, a joint turning the forearm about E-W, and two wrist
// joints meeting at the wrist centre W (the chain's last joint, p_last_P in the palm frame),
// the first (pitch) normal to the forearm, the second (roll) normal to both at zero pitch.
// Then the wrist centre lies between reach_lo_m and reach_hi_m from S (the elbow's range), the
// forearm direction u = (E - W) / |E - W| makes with W->S the angle alpha of the triangle of
// sides upper_m, fore_m and |S - W|, and in the palm frame u can only point where the wrist's
// pitch and roll put it: u . n = z . Ry(pitch) Rx(roll) R_EP n_P for a unit n (palm frame n_P;
// E the wrist basis x = pitch axis x forearm, y = pitch axis, z = u at zero pitch and roll,
// roll_sign the roll axis' sign along x). `valid` is false for any other arm.
struct ArmShape {
  bool valid = false;
  double upper_m = 0, fore_m = 0;
  double reach_lo_m = 0, reach_hi_m = 0;
  Eigen::Matrix3d R_EP = Eigen::Matrix3d::Identity();
  double pitch_lo = 0, pitch_hi = 0, roll_lo = 0, roll_hi = 0;
};

// Whether the joints of `f` (indices k of the arm part) fit ArmShape's pattern at this q.
bool ShapeFits(const std::vector<JointFrameB>& f, std::size_t root) {
  constexpr double kTol = 1e-9;
  const auto at = [&](int k) -> const JointFrameB& { return f[root + k]; };
  const Eigen::Vector3d S = at(0).o_B, E = at(3).o_B, W = at(6).o_B;
  const Eigen::Vector3d se = (E - S).normalized(), ew = (W - E).normalized();
  const bool shoulder = (at(1).o_B - S).norm() < kTol && (at(2).o_B - S).norm() < kTol;
  const bool lengths = (E - S).norm() > 1e-3 && (W - E).norm() > 1e-3;
  const bool elbow = std::abs(at(3).axis_B.dot(se)) < kTol && std::abs(at(3).axis_B.dot(ew)) < kTol;
  const bool yaw =
      at(4).axis_B.cross(ew).norm() < kTol && ((at(4).o_B - E).cross(ew)).norm() < kTol;
  const bool wrist = (at(5).o_B - W).norm() < kTol && std::abs(at(5).axis_B.dot(ew)) < kTol &&
                     std::abs(at(6).axis_B.dot(at(5).axis_B)) < kTol &&
                     std::abs(at(6).axis_B.dot(ew)) < kTol;
  return shoulder && lengths && elbow && yaw && wrist;
}

// The ArmShape of chain c, whose movable joints from index root on are the arm's.
ArmShape MakeArmShape(const RobotDescription& d, const LinkChain& c, std::size_t root) {
  ArmShape out;
  if (c.q_index.size() != root + 7) return out;
  for (const KDL::Segment& s : c.chain.segments) {
    const KDL::Joint::JointType type = s.getJoint().getType();
    if (type != KDL::Joint::Fixed && type != KDL::Joint::RotAxis) return out;
  }
  const int i_elbow = c.q_index[root + 3], i_pitch = c.q_index[root + 5],
            i_roll = c.q_index[root + 6];
  out.pitch_lo = d.lower(i_pitch);
  out.pitch_hi = d.upper(i_pitch);
  if (out.pitch_lo <= -M_PI / 2 || out.pitch_hi >= M_PI / 2) return out;  // cos(pitch) > 0
  // The pattern must hold wherever the joints are: checked at the mid-range and at two more
  // configurations, the wrist's pitch and roll at zero (where the wrist basis is defined).
  Eigen::VectorXd q = d.MidRange();
  q(i_pitch) = q(i_roll) = 0;
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd q_k = q;
    for (int i = 0; i < q_k.size() && k > 0; ++i) {
      if (i == i_pitch || i == i_roll) continue;
      q_k(i) = d.lower(i) + (d.upper(i) - d.lower(i)) * (k == 1 ? 0.2 : 0.7);
    }
    if (!ShapeFits(JointFramesB(c, q_k), root)) return out;
  }
  const std::vector<JointFrameB> f = JointFramesB(c, q);
  const Eigen::Vector3d S = f[root].o_B, E = f[root + 3].o_B, W = f[root + 6].o_B;
  out.upper_m = (E - S).norm();
  out.fore_m = (W - E).norm();
  // The wrist basis at zero pitch and roll, and the palm's rotation in it.
  Eigen::Matrix3d R_BE;
  R_BE.col(2) = (E - W).normalized();
  R_BE.col(1) = f[root + 5].axis_B;
  R_BE.col(0) = R_BE.col(1).cross(R_BE.col(2));
  out.R_EP = R_BE.transpose() * ToEigen(ChainFk(c, q)).linear();
  const double roll_sign = f[root + 6].axis_B.dot(R_BE.col(0)) > 0 ? 1.0 : -1.0;
  out.roll_lo = roll_sign > 0 ? d.lower(i_roll) : -d.upper(i_roll);
  out.roll_hi = roll_sign > 0 ? d.upper(i_roll) : -d.lower(i_roll);
  // |S - W| over the elbow's range, sampled finely: W moves at most fore_m per radian of the
  // elbow, so the extremes lie within fore_m h / 2 of the samples' (h the step).
  constexpr int kElbowSamples = 2000;
  const double h = (d.upper(i_elbow) - d.lower(i_elbow)) / kElbowSamples;
  out.reach_lo_m = std::numeric_limits<double>::infinity();
  out.reach_hi_m = 0;
  for (int k = 0; k <= kElbowSamples; ++k) {
    Eigen::VectorXd q_k = q;
    q_k(i_elbow) = d.lower(i_elbow) + k * h;
    const std::vector<JointFrameB> g = JointFramesB(c, q_k);
    const double s_m = (g[root + 6].o_B - g[root].o_B).norm();
    out.reach_lo_m = std::min(out.reach_lo_m, s_m);
    out.reach_hi_m = std::max(out.reach_hi_m, s_m);
  }
  out.reach_lo_m = std::max(0.0, out.reach_lo_m - out.fore_m * h / 2 - 1e-9);
  out.reach_hi_m += out.fore_m * h / 2 + 1e-9;
  out.valid = true;
  return out;
}

// The largest A sin(x) + B cos(x) over x in [lo, hi].
double MaxSinusoid(double A, double B, double lo, double hi) {
  const double phase = std::atan2(A, B);  // A sin x + B cos x = R cos(x - phase)
  for (int k = -1; k <= 1; ++k) {
    const double x = phase + 2 * M_PI * k;
    if (x >= lo && x <= hi) return std::hypot(A, B);
  }
  return std::max(A * std::sin(lo) + B * std::cos(lo), A * std::sin(hi) + B * std::cos(hi));
}

// The largest cosine between the forearm direction and unit vector c (wrist basis), over the
// wrist's pitch and roll: z . Ry(p) Rx(r) c = -c_x sin p + (c_y sin r + c_z cos r) cos p,
// maximised over r first (cos p > 0 on the pitch range).
double WristCosMax(const ArmShape& a, const Eigen::Vector3d& c) {
  const double m = MaxSinusoid(c.y(), c.z(), a.roll_lo, a.roll_hi);
  return MaxSinusoid(-c.x(), m, a.pitch_lo, a.pitch_hi);
}

// The triangle's angle at W (between W->E and W->S) at shoulder distance s_m, as a cosine.
double ElbowCos(const ArmShape& a, double s_m) {
  const double c = (a.fore_m * a.fore_m + s_m * s_m - a.upper_m * a.upper_m) / (2 * a.fore_m * s_m);
  return std::clamp(c, -1.0, 1.0);
}

// A palm target for the arm's shape: the wrist centre W_B and the map M_EB of root-frame
// vectors into the wrist basis (R_EP R_BP^T).
struct ShapeTarget {
  int hand;
  Eigen::Vector3d W_B;
  Eigen::Matrix3d M_EB;
};

// Whether arm a may put its wrist centre at t.W_B with the palm at its target's rotation, the
// shoulder anywhere within delta_m of S_B (delta_m also covering the wrist centre's own
// tolerance) and the palm's rotation within tol_rad: the distance within the elbow's range,
// and the forearm direction the wrist allows within the triangle's angle (both the angle
// between W->S and its sample and the palm's rotation error widen it).
bool ShapeAllows(const ArmShape& a, const ShapeTarget& t, const Eigen::Vector3d& S_B,
                 double delta_m, double tol_rad) {
  const Eigen::Vector3d v = S_B - t.W_B;
  const double s_m = v.norm();
  if (s_m <= delta_m) return true;
  const double lo = std::max(s_m - delta_m, a.reach_lo_m),
               hi = std::min(s_m + delta_m, a.reach_hi_m);
  if (lo > hi) return false;
  double cos_alpha = std::min(ElbowCos(a, lo), ElbowCos(a, hi));
  const double d_star2 = a.fore_m * a.fore_m - a.upper_m * a.upper_m;  // the cosine's minimum
  if (d_star2 > lo * lo && d_star2 < hi * hi) cos_alpha = ElbowCos(a, std::sqrt(d_star2));
  const double alpha_max = std::acos(cos_alpha);
  const double least_rad = std::acos(std::clamp(WristCosMax(a, t.M_EB * (v / s_m)), -1.0, 1.0));
  return least_rad <= alpha_max + std::asin(delta_m / s_m) + tol_rad + 1e-9;
}

// A conservative reach bound of both palms' chains, from the chain's lengths alone. Each
// chain's last movable joint has its origin o_last fixed in the palm frame (at p_last_P), and
// o_last lies within reach_m of o_root, the origin of the arm's first joint that the other
// palm's chain does not share (the shoulder; the shared joints are the hip): the sum of the
// distances between consecutive joint origins from o_root on, which no joint value changes.
// Where the shared joints put both o_root is sampled on one grid over their limits (root_B[h]
// per hand, the same samples; the one nearest mid-range first), every pair of o_root that the
// range gives within slack_m[h] of one sample's pair. So palm poses whose o_last are not all
// within reach_m + slack_m of one sample's o_root have no joint solution together.
// `valid` is false for a robot with a prismatic joint on a palm's chain or an arm without an
// unshared movable joint: then nothing is ever ruled out.
struct ReachBounds {
  bool valid = false;
  Eigen::Vector3d p_last_P[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double reach_m[2] = {0, 0};
  double slack_m[2] = {0, 0};
  std::vector<Eigen::Vector3d> root_B[2];
  // Consecutive samples in blocks of block_size, each with the bounding sphere of its o_root
  // per hand (for passing a block over at once).
  struct Block {
    Eigen::Vector3d centre_B[2];
    double radius_m[2] = {0, 0};
  };
  std::size_t block_size = 1;
  std::vector<Block> blocks;
  // Each arm's shape (ArmShape), and the samples again in tiles of neighbouring grid points
  // (kTileSide per shared joint), each with the bounding sphere of its o_root per hand: the
  // shape test passes a tile over when one target fails it from the sphere.
  ArmShape shape[2];
  struct Tile {
    std::vector<std::size_t> samples;
    Eigen::Vector3d centre_B[2];
    double radius_m[2] = {0, 0};
  };
  std::vector<Tile> tiles;
};

// A palm target for the bound: the hand and its pose in the root frame.
struct ReachTarget {
  int hand;
  Eigen::Isometry3d X_BP;
};

// Each target's o_last and how far from its o_root it may lie: reach_m + slack_m, and the
// IK's tolerances (a converged palm is within tolerance_m and tolerance_rad of its target, so
// its o_last within tolerance_m + tolerance_rad |p_last_P| of the target's).
struct ReachLimits {
  Eigen::Vector3d p_B[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double limit_m[2] = {0, 0};
};
ReachLimits LimitsOf(const ReachBounds& r, const std::vector<ReachTarget>& targets,
                     const IkOptions& o) {
  ReachLimits out;
  for (const ReachTarget& t : targets) {
    out.p_B[t.hand] = t.X_BP * r.p_last_P[t.hand];
    out.limit_m[t.hand] = r.reach_m[t.hand] + r.slack_m[t.hand] + o.tolerance_m +
                          o.tolerance_rad * r.p_last_P[t.hand].norm() + 1e-9;
  }
  return out;
}

// Whether sample g reaches every target.
bool SampleReaches(const ReachBounds& r, const std::vector<ReachTarget>& targets,
                   const ReachLimits& l, std::size_t g) {
  for (const ReachTarget& t : targets) {
    if ((l.p_B[t.hand] - r.root_B[t.hand][g]).squaredNorm() >
        l.limit_m[t.hand] * l.limit_m[t.hand]) {
      return false;
    }
  }
  return true;
}

// Whether the bound rules `targets` out together: no sample reaches them all. The mid-range
// sample first (most targets end there), then block by block, a block passed over when one
// target lies beyond reach of its bounding sphere.
bool RuledOut(const ReachBounds& r, const std::vector<ReachTarget>& targets, const IkOptions& o) {
  if (!r.valid || targets.empty()) return false;
  const ReachLimits l = LimitsOf(r, targets, o);
  if (SampleReaches(r, targets, l, 0)) return false;
  const std::size_t n = r.root_B[0].size();
  for (std::size_t b = 0; b < r.blocks.size(); ++b) {
    bool maybe = true;
    for (const ReachTarget& t : targets) {
      const ReachBounds::Block& k = r.blocks[b];
      maybe = maybe &&
              (l.p_B[t.hand] - k.centre_B[t.hand]).norm() - k.radius_m[t.hand] <= l.limit_m[t.hand];
    }
    if (!maybe) continue;
    for (std::size_t g = b * r.block_size; g < std::min(n, (b + 1) * r.block_size); ++g) {
      if (SampleReaches(r, targets, l, g)) return false;
    }
  }
  return true;
}

// Whether the arms' shapes (ArmShape) rule `targets` out together: at no sample do they all
// pass both the reach bound and their arm's ShapeAllows, the shoulder anywhere within the
// sampling's slack of the sample's and the wrist centre within the IK's tolerances of the
// target's. The mid-range sample first, then tile by tile, a tile passed over when one target
// fails from its bounding sphere. False (nothing proved) for an arm whose shape is not known.
bool ShapeRuledOut(const ReachBounds& r, const std::vector<ReachTarget>& targets,
                   const IkOptions& o) {
  if (!r.valid || targets.empty()) return false;
  std::vector<ShapeTarget> shape_targets;
  double delta_m[2] = {0, 0};
  for (const ReachTarget& t : targets) {
    if (!r.shape[t.hand].valid) return false;
    shape_targets.push_back(
        {t.hand, t.X_BP * r.p_last_P[t.hand], r.shape[t.hand].R_EP * t.X_BP.linear().transpose()});
    delta_m[t.hand] =
        r.slack_m[t.hand] + o.tolerance_m + o.tolerance_rad * r.p_last_P[t.hand].norm() + 1e-9;
  }
  const ReachLimits l = LimitsOf(r, targets, o);
  auto sample_passes = [&](std::size_t g) {
    if (!SampleReaches(r, targets, l, g)) return false;
    for (const ShapeTarget& t : shape_targets) {
      if (!ShapeAllows(r.shape[t.hand], t, r.root_B[t.hand][g], delta_m[t.hand], o.tolerance_rad)) {
        return false;
      }
    }
    return true;
  };
  if (sample_passes(0)) return false;
  for (const ReachBounds::Tile& k : r.tiles) {
    bool maybe = true;
    for (const ShapeTarget& t : shape_targets) {
      maybe = maybe && ShapeAllows(r.shape[t.hand], t, k.centre_B[t.hand],
                                   delta_m[t.hand] + k.radius_m[t.hand], o.tolerance_rad);
    }
    if (!maybe) continue;
    for (std::size_t g : k.samples) {
      if (sample_passes(g)) return false;
    }
  }
  return true;
}

// For a message: at the sample whose worst excess is least, how far (m) each target's o_last
// lies beyond its limit (excess_m, <= 0 within it) and from its o_root (distance_m).
struct ReachExcess {
  double excess_m[2] = {0, 0};
  double distance_m[2] = {0, 0};
};
ReachExcess LeastExcess(const ReachBounds& r, const std::vector<ReachTarget>& targets,
                        const IkOptions& o) {
  const ReachLimits l = LimitsOf(r, targets, o);
  ReachExcess out;
  double least_worst = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < r.root_B[0].size(); ++g) {
    double worst = -std::numeric_limits<double>::infinity(), d[2] = {0, 0};
    for (const ReachTarget& t : targets) {
      d[t.hand] = (l.p_B[t.hand] - r.root_B[t.hand][g]).norm();
      worst = std::max(worst, d[t.hand] - l.limit_m[t.hand]);
    }
    if (worst >= least_worst) continue;
    least_worst = worst;
    for (const ReachTarget& t : targets) {
      out.distance_m[t.hand] = d[t.hand];
      out.excess_m[t.hand] = d[t.hand] - l.limit_m[t.hand];
    }
  }
  return out;
}

// Samples per shared joint so that each o_root moves at most kReachSlackPerJoint_m from the
// nearest sample along that joint, at most kReachSamplesMax in all (coarser, with more slack,
// beyond that).
constexpr double kReachSlackPerJoint_m = 0.005;
constexpr double kReachSamplesMax = 20000;
// Grid points per shared joint in a tile of the shape test.
constexpr int kTileSide = 4;

// The tiles of the shape test: samples (o_root per hand, root_B) grouped by their grid point
// (grid) divided by kTileSide, each with its bounding spheres.
std::vector<ReachBounds::Tile> MakeTiles(const std::vector<Eigen::Vector3d> root_B[2],
                                         const std::vector<std::vector<int>>& grid) {
  std::vector<ReachBounds::Tile> tiles;
  std::map<std::vector<int>, std::size_t> tile_of;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    std::vector<int> key = grid[g];
    for (int& k : key) k /= kTileSide;
    const auto [it, added] = tile_of.emplace(key, tiles.size());
    if (added) tiles.emplace_back();
    tiles[it->second].samples.push_back(g);
  }
  for (ReachBounds::Tile& k : tiles) {
    for (int h = 0; h < 2; ++h) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t g : k.samples) sum += root_B[h][g];
      k.centre_B[h] = sum / static_cast<double>(k.samples.size());
      for (std::size_t g : k.samples) {
        k.radius_m[h] = std::max(k.radius_m[h], (root_B[h][g] - k.centre_B[h]).norm());
      }
    }
  }
  return tiles;
}

// Groups out->root_B's samples into blocks of about the square root of their count, each with
// the bounding sphere of its samples per hand (out->blocks, out->block_size).
void AddBlocks(ReachBounds* out) {
  const std::size_t n = out->root_B[0].size();
  out->block_size = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(n))));
  for (std::size_t b = 0; b * out->block_size < n; ++b) {
    ReachBounds::Block k;
    const std::size_t end = std::min(n, (b + 1) * out->block_size);
    for (int h = 0; h < 2; ++h) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t g = b * out->block_size; g < end; ++g) sum += out->root_B[h][g];
      k.centre_B[h] = sum / static_cast<double>(end - b * out->block_size);
      for (std::size_t g = b * out->block_size; g < end; ++g) {
        k.radius_m[h] = std::max(k.radius_m[h], (out->root_B[h][g] - k.centre_B[h]).norm());
      }
    }
    out->blocks.push_back(k);
  }
}

// The ReachBounds of the two palms' chains (chains[h] of hand h).
ReachBounds MakeReachBounds(const RobotDescription& d, const LinkChain* chains[2]) {
  ReachBounds out;
  for (int h = 0; h < 2; ++h) {
    for (const KDL::Segment& s : chains[h]->chain.segments) {
      if (s.getJoint().getType() == KDL::Joint::TransAxis) return out;
    }
  }
  // The shared joints lead both chains (a tree): their count is the common prefix.
  const std::vector<int>& q0 = chains[0]->q_index;
  const std::vector<int>& q1 = chains[1]->q_index;
  int root = 0;
  while (root < static_cast<int>(std::min(q0.size(), q1.size())) && q0[root] == q1[root]) ++root;
  if (root >= static_cast<int>(q0.size()) || root >= static_cast<int>(q1.size())) return out;
  const Eigen::VectorXd mid = d.MidRange();
  // Per shared joint i and hand: o_root moves at most L_i per radian of joint i (its distance
  // from o_i is at most the chain's length from o_i to o_root); samples h_i apart leave it
  // within L_i h_i / 2 of the nearest.
  std::vector<double> L[2], range(root, 0.0);
  std::vector<int> intervals(root, 1);
  for (int h = 0; h < 2; ++h) {
    const std::vector<Eigen::Vector3d> o = JointOriginsB(*chains[h], mid);
    const int n = static_cast<int>(o.size());
    for (int k = root; k + 1 < n; ++k) out.reach_m[h] += (o[k + 1] - o[k]).norm();
    out.p_last_P[h] = ToEigen(ChainFk(*chains[h], mid)).inverse() * o[n - 1];
    L[h].assign(root, 0.0);
    for (int i = 0; i < root; ++i) {
      for (int k = i; k < root; ++k) L[h][i] += (o[k + 1] - o[k]).norm();
    }
  }
  double samples = 1;
  for (int i = 0; i < root; ++i) {
    range[i] = std::min(d.upper(q0[i]) - d.lower(q0[i]), 2 * M_PI);
    const double L_i = std::max(L[0][i], L[1][i]);
    intervals[i] =
        std::max(1, static_cast<int>(std::ceil(range[i] * L_i / (2 * kReachSlackPerJoint_m))));
    samples *= intervals[i] + 1;
  }
  const double coarsen =
      samples > kReachSamplesMax ? std::pow(samples / kReachSamplesMax, 1.0 / root) : 1.0;
  samples = 1;
  for (int i = 0; i < root; ++i) {
    intervals[i] = std::max(1, static_cast<int>(std::floor(intervals[i] / coarsen)));
    for (int h = 0; h < 2; ++h) out.slack_m[h] += L[h][i] * range[i] / intervals[i] / 2;
    samples *= intervals[i] + 1;
  }
  // Every grid point (odometer order over the shared joints), then the mid-range one first.
  std::vector<int> at(root, 0);
  std::vector<std::vector<int>> grid;  // each sample's grid point
  Eigen::VectorXd q = mid;
  std::size_t nearest = 0;
  double nearest_rad = std::numeric_limits<double>::infinity();
  for (long k = 0; k < static_cast<long>(samples); ++k) {
    double from_mid_rad = 0;
    for (int i = 0; i < root; ++i) {
      q(q0[i]) = d.lower(q0[i]) + range[i] * at[i] / intervals[i];
      from_mid_rad += std::abs(q(q0[i]) - mid(q0[i]));
    }
    for (int h = 0; h < 2; ++h) {
      out.root_B[h].push_back(JointFramesB(*chains[h], q, root + 1)[root].o_B);
    }
    grid.push_back(at);
    if (from_mid_rad < nearest_rad) nearest_rad = from_mid_rad, nearest = out.root_B[0].size() - 1;
    for (int i = 0; i < root && ++at[i] > intervals[i]; ++i) at[i] = 0;
  }
  for (int h = 0; h < 2; ++h) std::swap(out.root_B[h][0], out.root_B[h][nearest]);
  std::swap(grid[0], grid[nearest]);
  AddBlocks(&out);
  out.tiles = MakeTiles(out.root_B, grid);
  for (int h = 0; h < 2; ++h) out.shape[h] = MakeArmShape(d, *chains[h], root);
  out.valid = true;
  return out;
}

}  // namespace

struct Kinematics::Impl {
  RobotDescription description;
  Eigen::Isometry3d X_WB;
  KDL::Tree tree;
  std::map<std::string, std::unique_ptr<LinkChain>> chains;
  ReachBounds reach;

  const LinkChain& Chain(const std::string& link) const {
    const auto it = chains.find(link);
    if (it == chains.end()) {
      throw std::invalid_argument("Kinematics: unknown link '" + link + "' in " +
                                  description.source);
    }
    return *it->second;
  }

  void CheckSize(const Eigen::VectorXd& q) const {
    if (q.size() != description.num_joints()) {
      throw std::invalid_argument("Kinematics: q has " + std::to_string(q.size()) +
                                  " entries, the robot has " +
                                  std::to_string(description.num_joints()) + " joints");
    }
  }

  KDL::Frame Fk(const LinkChain& c, const Eigen::VectorXd& q) const { return ChainFk(c, q); }
};

Kinematics::Kinematics(RobotDescription description, const Eigen::Isometry3d& X_WB)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.description = std::move(description);
  m.X_WB = X_WB;
  const urdf::ModelInterface& model = *m.description.urdf;
  const std::string root = model.getRoot()->name;
  m.tree = KDL::Tree(root);

  // Tree: one segment per non-root link, added parent first.
  std::vector<urdf::LinkConstSharedPtr> stack = {model.getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (const auto& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
      const KDL::Segment segment(child->name, ToKdlJoint(*joint),
                                 ToKdl(joint->parent_to_joint_origin_transform),
                                 ToKdlInertia(*child));
      if (!m.tree.addSegment(segment, link->name)) {
        throw std::runtime_error("Kinematics: cannot add link '" + child->name +
                                 "' to the KDL tree of " + m.description.source);
      }
      stack.push_back(child);
    }
  }

  // One chain (with solvers) from the root to every link.
  for (const auto& [name, element] : m.tree.getSegments()) {
    auto c = std::make_unique<LinkChain>();
    if (name != root && !m.tree.getChain(root, name, c->chain)) {
      throw std::runtime_error("Kinematics: no chain from '" + root + "' to '" + name + "'");
    }
    for (const KDL::Segment& s : c->chain.segments) {
      if (s.getJoint().getType() == KDL::Joint::Fixed) continue;
      const int index = m.description.JointIndex(s.getJoint().getName());
      if (index < 0) {
        throw std::runtime_error("Kinematics: joint '" + s.getJoint().getName() +
                                 "' is not in the description");
      }
      c->q_index.push_back(index);
    }
    c->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(c->chain);
    m.chains[name] = std::move(c);
  }

  // The reach bound of both palms' chains (their shared joints the hip).
  const auto palm = [&](int h) { return m.chains.find(m.description.palm_link[h]); };
  if (palm(0) != m.chains.end() && palm(1) != m.chains.end()) {
    const LinkChain* chains[2] = {palm(0)->second.get(), palm(1)->second.get()};
    m.reach = MakeReachBounds(m.description, chains);
  }
}

Kinematics::~Kinematics() = default;
Kinematics::Kinematics(Kinematics&&) noexcept = default;
Kinematics& Kinematics::operator=(Kinematics&&) noexcept = default;

const RobotDescription& Kinematics::description() const { return impl_->description; }
const Eigen::Isometry3d& Kinematics::X_WB() const { return impl_->X_WB; }
int Kinematics::num_joints() const { return impl_->description.num_joints(); }

Eigen::Isometry3d Kinematics::LinkPose(const std::string& link, const Eigen::VectorXd& q) const {
  impl_->CheckSize(q);
  return impl_->X_WB * ToEigen(impl_->Fk(impl_->Chain(link), q));
}

Eigen::Isometry3d Kinematics::PalmPose(Hand hand, const Eigen::VectorXd& q) const {
  return LinkPose(impl_->description.PalmLink(hand), q);
}

namespace {

// A palm target in the root frame B (the KDL chains work there), on its hand's chain.
struct PalmTarget {
  int hand;
  const LinkChain* chain;
  Eigen::Isometry3d X_BP;
};

// Where one descent ended: the joints, the squared residual and the per-hand errors.
struct Descent {
  Eigen::VectorXd q;
  double cost = 0;
  double pos_err[2] = {0, 0};
  double rot_err[2] = {0, 0};
};

}  // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> Kinematics::PalmJacobian_W(
    Hand hand, const Eigen::VectorXd& q) const {
  impl_->CheckSize(q);
  const LinkChain& c = impl_->Chain(impl_->description.PalmLink(hand));
  KDL::JntArray qc(c.chain.getNrOfJoints());
  FillChainQ(c, q, &qc);
  std::vector<KDL::Frame> after;
  ChainFramesAt(c.chain, qc, &after);
  KDL::Jacobian J_B(c.chain.getNrOfJoints());
  ChainJacobianAt(c.chain, qc, after, &J_B);
  const Eigen::Matrix3d R_WB = impl_->X_WB.linear();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_W = Eigen::MatrixXd::Zero(6, num_joints());
  for (size_t i = 0; i < c.q_index.size(); ++i) {
    J_W.block<3, 1>(0, c.q_index[i]) = R_WB * J_B.data.block<3, 1>(0, i);
    J_W.block<3, 1>(3, c.q_index[i]) = R_WB * J_B.data.block<3, 1>(3, i);
  }
  return J_W;
}

namespace {

// The bimanual IK problem over one or two palm targets: residual, Jacobian, convergence, the
// start point of each attempt and one damped least-squares (Levenberg-Marquardt) descent.
// Holds per-call scratch (KDL joint arrays and Jacobians, the Jacobian at the descent's
// current point), so one instance serves one SolveBimanual call on one thread.
class BimanualIk {
 public:
  BimanualIk(const RobotDescription& d, std::vector<PalmTarget> targets, const IkOptions& options)
      : d_(d),
        targets_(std::move(targets)),
        options_(options),
        n_(d.num_joints()),
        rows_(6 * static_cast<int>(targets_.size())),
        shared_(n_, false) {
    // Joints on the chains of both palms (the hip).
    if (targets_.size() == 2) {
      for (int i : targets_[0].chain->q_index) {
        for (int j : targets_[1].chain->q_index) shared_[i] = shared_[i] || i == j;
      }
    }
    for (const PalmTarget& t : targets_) {
      const unsigned int n = t.chain->chain.getNrOfJoints();
      chain_q_.emplace_back(n);
      chain_J_.emplace_back(n);
      frames_.emplace_back();
      trial_frames_.emplace_back();
    }
  }

  // *e := the residual (position, rotation per target) at q; also the per-hand errors, and
  // each target chain's segment frames at q in (*frames)[t].
  void Residual(const Eigen::VectorXd& q, Eigen::VectorXd* e, double* pos_err, double* rot_err,
                std::vector<std::vector<KDL::Frame>>* frames) {
    e->resize(rows_);
    for (size_t t = 0; t < targets_.size(); ++t) {
      ChainFramesAt(targets_[t].chain->chain, ChainJoints(t, q), &(*frames)[t]);
      const Eigen::Isometry3d X = ToEigen((*frames)[t].back());
      e->segment<3>(6 * t) = targets_[t].X_BP.translation() - X.translation();
      e->segment<3>(6 * t + 3) = RotationErrorVector(targets_[t].X_BP.linear(), X.linear());
      pos_err[targets_[t].hand] = e->segment<3>(6 * t).norm();
      rot_err[targets_[t].hand] = e->segment<3>(6 * t + 3).norm();
    }
  }

  // The per-hand errors at result->q, into result->position_error_m and rotation_error_rad.
  void ErrorsAt(IkResult* result) {
    Residual(result->q, &e_, result->position_error_m, result->rotation_error_rad, &frames_);
  }

  bool Converged(const double* pos_err, const double* rot_err) const {
    for (const PalmTarget& t : targets_) {
      if (pos_err[t.hand] > options_.tolerance_m || rot_err[t.hand] > options_.tolerance_rad) {
        return false;
      }
    }
    return true;
  }

  // Attempt 0 starts at the seed; odd restarts keep the best attempt so far (`best`), redraw
  // the joints of the arms still off target and nudge the hip; even restarts draw every joint.
  Eigen::VectorXd StartPoint(int attempt, const Eigen::VectorXd& q_seed, const IkResult& best,
                             std::mt19937_64& rng) const {
    Eigen::VectorXd q = best.q;
    if (attempt == 0) {
      q = d_.Clamp(q_seed);
    } else if (attempt % 2 == 1) {
      for (const PalmTarget& t : targets_) {
        if (best.position_error_m[t.hand] <= options_.tolerance_m &&
            best.rotation_error_rad[t.hand] <= options_.tolerance_rad) {
          continue;
        }
        for (int i : t.chain->q_index) {
          // Shared joints move only a little, so that the arm on target stays close to it.
          const double u = Uniform01(rng);
          q(i) = shared_[i] ? q(i) + (u - 0.5) * 0.3 * (d_.upper(i) - d_.lower(i))
                            : d_.lower(i) + u * (d_.upper(i) - d_.lower(i));
        }
        q = d_.Clamp(q);
      }
    } else {
      for (int i = 0; i < n_; ++i)
        q(i) = d_.lower(i) + Uniform01(rng) * (d_.upper(i) - d_.lower(i));
    }
    return q;
  }

  // One Levenberg-Marquardt run from q; joints at a limit that the step pushes further out
  // are frozen for that step, and every iterate is clamped into the limits. Counts the
  // iterations in `iterations`. A rejected step leaves q where it was, so the Jacobian (and
  // J J^T) computed there serves the retries with more damping.
  Descent Descend(const Eigen::VectorXd& q0, int* iterations) {
    Descent r;
    r.q = q0;
    Residual(r.q, &e_, r.pos_err, r.rot_err, &frames_);
    r.cost = e_.squaredNorm();
    double lambda = options_.initial_damping;
    bool jacobian_at_q = false;
    for (int it = 0; it < options_.max_iterations && !Converged(r.pos_err, r.rot_err); ++it) {
      ++*iterations;
      if (!jacobian_at_q) {
        Jacobian(r.q);
        jacobian_at_q = true;
      }
      Step(r.q, e_, lambda);
      q_new_ = (r.q + dq_).cwiseMax(d_.lower).cwiseMin(d_.upper);
      double pos_new[2] = {0, 0}, rot_new[2] = {0, 0};
      Residual(q_new_, &e_new_, pos_new, rot_new, &trial_frames_);
      const double cost_new = e_new_.squaredNorm();
      if (cost_new < r.cost) {
        r.q.swap(q_new_);
        e_.swap(e_new_);
        frames_.swap(trial_frames_);
        r.cost = cost_new;
        std::copy(pos_new, pos_new + 2, r.pos_err);
        std::copy(rot_new, rot_new + 2, r.rot_err);
        lambda = std::max(lambda * 0.3, 1e-9);
        jacobian_at_q = false;
      } else {
        lambda *= 4.0;
        if (lambda > 1e4) break;  // stuck in a local minimum or at the limits
      }
    }
    return r;
  }

  // How far the best attempt stayed from the targets.
  std::string FailureMessage(const IkResult& result) const {
    std::ostringstream msg;
    msg << "IK: no joint configuration within limits reaches the palm target(s) after "
        << result.attempts << " attempts; best remaining error";
    for (const PalmTarget& t : targets_) {
      msg << " " << HandName(static_cast<Hand>(t.hand)) << " "
          << result.position_error_m[t.hand] * 1000 << " mm / "
          << result.rotation_error_rad[t.hand] * 180 / M_PI << " deg";
    }
    return msg.str();
  }

 private:
  // Target t's chain joints taken from the full q, in the chain's scratch array.
  const KDL::JntArray& ChainJoints(size_t t, const Eigen::VectorXd& q) {
    const LinkChain& c = *targets_[t].chain;
    FillChainQ(c, q, &chain_q_[t]);
    return chain_q_[t];
  }

  // J_ := the Jacobian of all targets with respect to the full q (reference point at each
  // palm), from the segment frames at q (frames_), and JJt_ := J_ J_^T.
  void Jacobian(const Eigen::VectorXd& q) {
    J_.setZero(rows_, n_);
    for (size_t t = 0; t < targets_.size(); ++t) {
      const LinkChain& c = *targets_[t].chain;
      ChainJacobianAt(c.chain, ChainJoints(t, q), frames_[t], &chain_J_[t]);
      for (size_t i = 0; i < c.q_index.size(); ++i) {
        J_.block<6, 1>(6 * t, c.q_index[i]) = chain_J_[t].data.col(i);
      }
    }
    JJt_ = J_ * J_.transpose();
  }

  // dq_ := the damped least-squares step for residual e with the Jacobian J_ at q, limited
  // to max_step_rad per joint; up to three passes freeze the joints it pushes past their limits.
  void Step(const Eigen::VectorXd& q, const Eigen::VectorXd& e, double lambda) {
    const Eigen::MatrixXd* J = &J_;
    for (int pass = 0; pass < 3; ++pass) {
      if (J == &J_) {
        A_ = JJt_ + lambda * Eigen::MatrixXd::Identity(rows_, rows_);
      } else {
        A_ = J_frozen_ * J_frozen_.transpose() + lambda * Eigen::MatrixXd::Identity(rows_, rows_);
      }
      ldlt_.compute(A_);
      y_ = ldlt_.solve(e);
      dq_.noalias() = J->transpose() * y_;
      bool frozen = false;
      for (int i = 0; i < n_; ++i) {
        const bool at_lower = q(i) <= d_.lower(i) + 1e-12 && dq_(i) < 0;
        const bool at_upper = q(i) >= d_.upper(i) - 1e-12 && dq_(i) > 0;
        if ((at_lower || at_upper) && J->col(i).squaredNorm() > 0) {
          if (J == &J_) {
            J_frozen_ = J_;
            J = &J_frozen_;
          }
          J_frozen_.col(i).setZero();
          frozen = true;
        }
      }
      if (!frozen) break;
    }
    const double step = dq_.cwiseAbs().maxCoeff();
    if (step > options_.max_step_rad) dq_ *= options_.max_step_rad / step;
  }

  const RobotDescription& d_;
  const std::vector<PalmTarget> targets_;
  const IkOptions& options_;
  const int n_;
  const int rows_;
  std::vector<bool> shared_;
  std::vector<KDL::JntArray> chain_q_;
  std::vector<KDL::Jacobian> chain_J_;
  // Each target chain's segment frames at the descent's current point and at the trial one.
  std::vector<std::vector<KDL::Frame>> frames_, trial_frames_;
  // Scratch of one descent: the Jacobian at its current point and J J^T, J with frozen
  // columns, the damped normal matrix and its factorization, the step and the residuals.
  Eigen::MatrixXd J_, JJt_, J_frozen_, A_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::VectorXd y_, dq_, q_new_, e_, e_new_;
};

// Why the bound rules the targets out: "; out of reach: the left palm's last joint would lie
// 742 mm from the arm's first joint, which reaches 600 mm" per hand beyond reach at the best
// sample (", with the shared joints anywhere within their limits" when several are targeted).
std::string OutOfReachMessage(const ReachBounds& r, const std::vector<ReachTarget>& targets,
                              const ReachExcess& v) {
  std::ostringstream msg;
  msg.precision(0);
  msg << std::fixed << "; out of reach:";
  const char* sep = " ";
  for (const ReachTarget& t : targets) {
    if (v.excess_m[t.hand] <= 0) continue;
    msg << sep << "the " << HandName(static_cast<Hand>(t.hand)) << " palm's last joint would lie "
        << v.distance_m[t.hand] * 1000 << " mm from the arm's first joint, which reaches "
        << (r.reach_m[t.hand] + r.slack_m[t.hand]) * 1000 << " mm";
    sep = "; ";
  }
  if (targets.size() > 1) msg << " (at the best hip position for both palms)";
  return msg.str();
}

// Why the arms' shapes rule the targets out: "; outside the arm's range: the left palm ..."
// naming each palm ruled out alone, or both together when neither is alone.
std::string OutOfShapeMessage(const ReachBounds& r, const std::vector<ReachTarget>& targets,
                              const IkOptions& o) {
  std::string alone;
  for (const ReachTarget& t : targets) {
    if (targets.size() > 1 && !ShapeRuledOut(r, {t}, o)) continue;
    alone += std::string(alone.empty() ? "the " : " and the ") +
             HandName(static_cast<Hand>(t.hand)) + " palm";
  }
  return "; outside the arm's range: " + (alone.empty() ? "the two palms together" : alone) +
         " (no shoulder position from the hip's range leaves the wrist centre within the "
         "elbow's range and the forearm where the wrist's pitch and roll limits allow)";
}

// The requested palms' targets in the root frame B (X_WB the robot's base pose).
std::vector<ReachTarget> TargetsB(const Eigen::Isometry3d& X_WB,
                                  const std::optional<Eigen::Isometry3d>& X_WP_left,
                                  const std::optional<Eigen::Isometry3d>& X_WP_right) {
  std::vector<ReachTarget> targets;
  const std::optional<Eigen::Isometry3d>* requested[2] = {&X_WP_left, &X_WP_right};
  for (int h = 0; h < 2; ++h) {
    if (*requested[h]) targets.push_back({h, X_WB.inverse() * **requested[h]});
  }
  return targets;
}

}  // namespace

bool Kinematics::OutOfReach(const std::optional<Eigen::Isometry3d>& X_WP_left,
                            const std::optional<Eigen::Isometry3d>& X_WP_right,
                            const IkOptions& options) const {
  const std::vector<ReachTarget> targets = TargetsB(impl_->X_WB, X_WP_left, X_WP_right);
  return RuledOut(impl_->reach, targets, options);
}

bool Kinematics::OutOfRange(const std::optional<Eigen::Isometry3d>& X_WP_left,
                            const std::optional<Eigen::Isometry3d>& X_WP_right,
                            const IkOptions& options) const {
  const std::vector<ReachTarget> targets = TargetsB(impl_->X_WB, X_WP_left, X_WP_right);
  return RuledOut(impl_->reach, targets, options) || ShapeRuledOut(impl_->reach, targets, options);
}

double Kinematics::ReachExcess_m(Hand hand, const Eigen::Isometry3d& X_WP,
                                 const IkOptions& options) const {
  if (!impl_->reach.valid) return -std::numeric_limits<double>::infinity();
  const int h = static_cast<int>(hand);
  return LeastExcess(impl_->reach, {{h, impl_->X_WB.inverse() * X_WP}}, options).excess_m[h];
}

IkResult Kinematics::SolveBimanual(const std::optional<Eigen::Isometry3d>& X_WP_left,
                                   const std::optional<Eigen::Isometry3d>& X_WP_right,
                                   const Eigen::VectorXd& q_seed, const IkOptions& options) const {
  options.Validate();
  const Impl& m = *impl_;
  m.CheckSize(q_seed);
  const RobotDescription& d = m.description;

  std::vector<PalmTarget> targets;
  const std::optional<Eigen::Isometry3d>* requested[2] = {&X_WP_left, &X_WP_right};
  for (int h = 0; h < 2; ++h) {
    if (*requested[h]) {
      targets.push_back({h, &m.Chain(d.palm_link[h]), m.X_WB.inverse() * **requested[h]});
    }
  }
  IkResult result;
  result.q = d.Clamp(q_seed);
  if (targets.empty()) {
    result.success = true;
    result.message = "no targets";
    return result;
  }
  // Targets that no joint values reach together (the reach bound) fail at once: no descent
  // could converge there.
  std::vector<ReachTarget> reach_targets;
  for (const PalmTarget& t : targets) reach_targets.push_back({t.hand, t.X_BP});
  if (RuledOut(m.reach, reach_targets, options)) {
    const ReachExcess excess = LeastExcess(m.reach, reach_targets, options);
    for (const ReachTarget& t : reach_targets) {
      result.position_error_m[t.hand] = std::max(0.0, excess.excess_m[t.hand]);
    }
    result.message = "IK: no joint configuration within limits reaches the palm target(s)" +
                     OutOfReachMessage(m.reach, reach_targets, excess);
    result.proven_unreachable = true;
    return result;
  }
  BimanualIk ik(d, std::move(targets), options);

  // When restarts would follow a failed seeded attempt, the arms' shapes may prove first that
  // no attempt could converge (ShapeRuledOut is a proof: the seeded attempt would fail too).
  // The result then holds the clamped seed and its errors.
  if (options.max_restarts > 0 && options.shape_bound &&
      ShapeRuledOut(m.reach, reach_targets, options)) {
    ik.ErrorsAt(&result);
    result.proven_unreachable = true;
    result.message = "IK: no joint configuration within limits reaches the palm target(s)" +
                     OutOfShapeMessage(m.reach, reach_targets, options);
    return result;
  }
  // Attempts from the seed, then restarts; the best one is kept.
  std::mt19937_64 rng(options.seed);
  double best_cost = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    const Eigen::VectorXd q0 = ik.StartPoint(attempt, q_seed, result, rng);
    ++result.attempts;
    const Descent r = ik.Descend(q0, &result.iterations);
    if (r.cost < best_cost) {
      best_cost = r.cost;
      result.q = r.q;
      std::copy(r.pos_err, r.pos_err + 2, result.position_error_m);
      std::copy(r.rot_err, r.rot_err + 2, result.rotation_error_rad);
    }
    if (ik.Converged(r.pos_err, r.rot_err)) {
      result.success = true;
      result.message = "converged";
      return result;
    }
  }
  result.message = ik.FailureMessage(result);
  return result;
}

}  // namespace supportbench
