#include "robot/kdl_chain.h"

#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

namespace supportbench {
namespace {

// A chain with every kind of joint the URDF reader makes (fixed, revolute about a principal
// or an arbitrary axis with an offset origin, prismatic), fixed segments first, between and
// last, and segment offsets with rotations, so that no product is trivial.
KDL::Chain MixedChain() {
  using KDL::Frame;
  using KDL::Joint;
  using KDL::Rotation;
  using KDL::Segment;
  using KDL::Vector;
  KDL::Chain c;
  c.addSegment(Segment("base_fixed", Joint(Joint::None),
                       Frame(Rotation::RPY(0.1, -0.2, 0.3), Vector(0.05, 0.0, 0.4))));
  c.addSegment(Segment("yaw", Joint("yaw", Joint::RotZ), Frame(Vector(0.0, 0.22, 0.1))));
  c.addSegment(Segment("pitch", Joint("pitch", Joint::RotY),
                       Frame(Rotation::RotX(0.7), Vector(0.0, 0.0, -0.3))));
  c.addSegment(
      Segment("mount", Joint(Joint::None),
              Frame(Rotation::Quaternion(0.1, 0.2, 0.3, 0.927362), Vector(0.01, 0.02, 0))));
  const Vector axis = Vector(0.3, -0.5, 0.8) / Vector(0.3, -0.5, 0.8).Norm();
  c.addSegment(Segment("tilted", Joint("tilted", Vector(0.02, -0.01, 0.03), axis, Joint::RotAxis),
                       Frame(Vector(0.0, 0.0, -0.25))));
  c.addSegment(Segment("slide", Joint("slide", Joint::TransX), Frame(Vector(0.1, 0.0, 0.0))));
  c.addSegment(Segment(
      "slide_axis", Joint("slide_axis", Vector(0, 0, 0), Vector(0.6, 0.0, 0.8), Joint::TransAxis),
      Frame(Rotation::RotZ(-0.4), Vector(0.0, 0.03, 0.0))));
  c.addSegment(Segment("roll", Joint("roll", Joint::RotX), Frame(Vector(0.0, 0.0, -0.06))));
  c.addSegment(Segment("palm_fixed", Joint(Joint::None),
                       Frame(Rotation::RPY(0.0, 1.5707963, 0.0), Vector(0.015, 0.0, -0.08))));
  return c;
}

bool SameBits(const KDL::Frame& a, const KDL::Frame& b) {
  for (int i = 0; i < 9; ++i) {
    if (a.M.data[i] != b.M.data[i]) return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (a.p.data[i] != b.p.data[i]) return false;
  }
  return true;
}

// ChainFramesAt's frames equal KDL's JntToCart up to every segment, and ChainJacobianAt equals
// KDL's JntToJac, exactly (not within a tolerance): the IK's results are KDL's, bit for bit.
TEST(KdlChain, FramesAndJacobianEqualKdlsSolversExactly) {
  const KDL::Chain chain = MixedChain();
  const unsigned int n = chain.getNrOfJoints();
  ASSERT_EQ(n, 6u);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<KDL::Frame> after;
  KDL::Jacobian J(n), J_kdl(n);
  for (int trial = 0; trial < 200; ++trial) {
    KDL::JntArray q(n);
    for (unsigned int i = 0; i < n; ++i) q(i) = u(rng);
    ChainFramesAt(chain, q, &after);
    ASSERT_EQ(after.size(), chain.getNrOfSegments());
    for (unsigned int s = 0; s < chain.getNrOfSegments(); ++s) {
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(q, F, static_cast<int>(s) + 1), 0);
      EXPECT_TRUE(SameBits(after[s], F)) << "trial " << trial << ", segment " << s;
    }
    ChainJacobianAt(chain, q, after, &J);
    ASSERT_GE(jac.JntToJac(q, J_kdl), 0);
    EXPECT_TRUE(J.data == J_kdl.data) << "trial " << trial << "\n"
                                      << J.data << "\nKDL:\n"
                                      << J_kdl.data;
  }
}

// A chain of fixed segments only has no columns, and its frames are the offsets' products.
TEST(KdlChain, AllFixedChain) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(0, 0, 1))));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Rotation::RotZ(1))));
  std::vector<KDL::Frame> after;
  ChainFramesAt(chain, KDL::JntArray(0), &after);
  ASSERT_EQ(after.size(), 2u);
  KDL::Frame F;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(KDL::JntArray(0), F);
  EXPECT_TRUE(SameBits(after.back(), F));
  KDL::Jacobian J(0);
  ChainJacobianAt(chain, KDL::JntArray(0), after, &J);
  EXPECT_EQ(J.columns(), 0u);
}

}  // namespace
}  // namespace supportbench
