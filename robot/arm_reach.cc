#include "robot/arm_reach.h"

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace supportbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Grid nodes per shared joint (1 or 2 shared joints; 3 get kGridNodes3).
constexpr int kGridNodes = 13;
constexpr int kGridNodes3 = 7;
// Beyond the IK's own position tolerance (0.1 mm): a pose this close to the bound may still be
// reported as reached.
constexpr double kTolerance_m = 1e-3;

// The joints from the root to `link`, root first.
std::vector<urdf::JointConstSharedPtr> ChainTo(const urdf::ModelInterface& urdf,
                                               const std::string& link) {
  std::vector<urdf::JointConstSharedPtr> out;
  for (urdf::LinkConstSharedPtr l = urdf.getLink(link); l && l->parent_joint;
       l = urdf.getLink(l->parent_joint->parent_link_name)) {
    out.push_back(l->parent_joint);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

bool Movable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
         j.type == urdf::Joint::PRISMATIC;
}

// The length of a joint's origin offset in its parent frame: the fixed distance between the
// parent frame's origin and the joint's (= its child link's) frame origin.
double Offset(const urdf::Joint& j) {
  const urdf::Vector3& p = j.parent_to_joint_origin_transform.position;
  return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
}

// The motion of a joint at position q (identity for a fixed joint).
Eigen::Isometry3d Motion(const urdf::Joint& j, double q) {
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    X.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
  } else if (j.type == urdf::Joint::PRISMATIC) {
    X.translation() = q * axis;
  }
  return X;
}

// Forward kinematics along `chain` up to joint `upto`'s frame (its motion left out: the
// frame's origin does not depend on it), root at X_WB, joint positions from q.
Eigen::Isometry3d FrameOf(const std::vector<urdf::JointConstSharedPtr>& chain, int upto,
                          const RobotDescription& d, const Eigen::Isometry3d& X_WB,
                          const Eigen::VectorXd& q) {
  Eigen::Isometry3d X = X_WB;
  for (int k = 0; k <= upto; ++k) {
    X = X * ToIsometry(chain[k]->parent_to_joint_origin_transform);
    const int i = d.JointIndex(chain[k]->name);
    if (k < upto && i >= 0) X = X * Motion(*chain[k], q[i]);
  }
  return X;
}

}  // namespace

ArmReach::ArmReach(const Kinematics& kin) {
  const RobotDescription& d = kin.description();
  std::vector<urdf::JointConstSharedPtr> chain[2];
  for (int h = 0; h < 2; ++h) chain[h] = ChainTo(*d.urdf, d.PalmLink(static_cast<Hand>(h)));
  std::set<std::string> names[2];
  for (int h = 0; h < 2; ++h) {
    for (const auto& j : chain[h]) names[h].insert(j->name);
  }
  for (int h = 0; h < 2; ++h) {
    const auto& c = chain[h];
    // Shared movable joints come first; a is the first of this arm's own.
    std::vector<int> shared;
    int a = -1, last = -1;
    for (int i = 0; i < static_cast<int>(c.size()); ++i) {
      if (!Movable(*c[i])) continue;
      const bool is_shared = names[1 - h].count(c[i]->name) > 0;
      if (is_shared && a < 0) shared.push_back(i);
      if (!is_shared && a < 0) a = i;
      last = i;
    }
    Arm& arm = arm_[h];
    if (a < 0 || last < a || shared.size() > 3) continue;
    // Offsets are fixed distances only between revolute joints.
    bool revolute = true;
    for (int i = 0; i <= last; ++i) revolute = revolute && c[i]->type != urdf::Joint::PRISMATIC;
    if (!revolute) continue;
    // The arm's length from the shoulder point to the wrist point, and each shared joint's
    // lever arm to the shoulder point (both by the triangle inequality over joint offsets).
    for (int i = a + 1; i <= last; ++i) arm.length_m += Offset(*c[i]);
    const int nodes = shared.size() <= 2 ? kGridNodes : kGridNodes3;
    std::vector<double> lo, step;
    std::vector<int> index;
    for (int i : shared) {
      double lever = 0;
      for (int k = i + 1; k <= a; ++k) lever += Offset(*c[k]);
      const int q = d.JointIndex(c[i]->name);
      const bool finite = q >= 0 && std::isfinite(d.lower[q]) && std::isfinite(d.upper[q]);
      const double l = finite ? d.lower[q] : -kPi, u = finite ? d.upper[q] : kPi;
      lo.push_back(l);
      step.push_back((u - l) / (nodes - 1));
      index.push_back(q);
      arm.slack_m += lever * step.back() / 2;
    }
    // The shoulder point at every grid node of the shared joints (the others at mid-range).
    Eigen::VectorXd q = d.MidRange();
    const int total = static_cast<int>(std::pow(nodes, static_cast<double>(shared.size())));
    for (int node = 0; node < total; ++node) {
      int rest = node;
      for (std::size_t k = 0; k < shared.size(); ++k) {
        if (index[k] >= 0) q[index[k]] = lo[k] + step[k] * (rest % nodes);
        rest /= nodes;
      }
      arm.p_WS.push_back(FrameOf(c, a, d, kin.X_WB(), q).translation());
    }
    // The wrist point in the palm frame: only fixed joints lie between them.
    Eigen::Isometry3d X_WristP = Eigen::Isometry3d::Identity();
    for (std::size_t k = last + 1; k < c.size(); ++k) {
      X_WristP = X_WristP * ToIsometry(c[k]->parent_to_joint_origin_transform);
    }
    arm.p_PW = X_WristP.inverse().translation();
    arm.applies = true;
  }
}

double ArmReach::Excess(Hand hand, const Eigen::Isometry3d& X_WP) const {
  const Arm& arm = arm_[static_cast<int>(hand)];
  if (!arm.applies) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d p_WW = X_WP * arm.p_PW;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& s : arm.p_WS) nearest = std::min(nearest, (p_WW - s).norm());
  return nearest - arm.length_m - arm.slack_m - kTolerance_m;
}

}  // namespace supportbench
