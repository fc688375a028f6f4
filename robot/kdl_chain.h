// Forward kinematics and the Jacobian of one KDL chain, computed with the same floating-point
// operations in the same order as KDL's own solvers (ChainFkSolverPos_recursive::JntToCart and
// ChainJntToJacSolver::JntToJac, orocos-kdl 1.5), so that results are bit-identical to them,
// but sharing the segment frames between the two: the IK computes the frames at every trial
// point and the Jacobian only at accepted ones. Unlike KDL's Jacobian solver, these functions
// hold no state, so one chain serves any number of threads.
// (Internal to supportbench::robot: the public interface does not expose KDL.)
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <vector>

namespace supportbench {

// (*after)[i] := the chain base's pose of segment i's tip at joint values q (the chain's tip
// last), by the products of KDL's JntToCart in its order: the last one equals JntToCart's
// result bit for bit. q has one value per movable joint of the chain.
void ChainFramesAt(const KDL::Chain& chain, const KDL::JntArray& q, std::vector<KDL::Frame>* after);

// *J := the chain's Jacobian at q (reference point at the tip, base frame), from the frames
// ChainFramesAt computed at the same q: KDL's JntToJac arithmetic in its order (each segment's
// twist in the base frame, then every column so far moved to the new tip), bit-identical to
// it. The columns not set yet are left at zero instead of being moved while zero (KDL's moves
// of a zero column give zero). J must have one column per movable joint.
void ChainJacobianAt(const KDL::Chain& chain, const KDL::JntArray& q,
                     const std::vector<KDL::Frame>& after, KDL::Jacobian* J);

}  // namespace supportbench
