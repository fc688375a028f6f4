#include "robot/kdl_chain.h"

namespace supportbench {

void ChainFramesAt(const KDL::Chain& chain, const KDL::JntArray& q,
                   std::vector<KDL::Frame>* after) {
  after->resize(chain.getNrOfSegments());
  KDL::Frame T = KDL::Frame::Identity();
  unsigned int j = 0;
  for (unsigned int i = 0; i < chain.getNrOfSegments(); ++i) {
    const KDL::Segment& s = chain.getSegment(i);
    T = s.getJoint().getType() != KDL::Joint::None ? T * s.pose(q(j++)) : T * s.pose(0.0);
    (*after)[i] = T;
  }
}

void ChainJacobianAt(const KDL::Chain& chain, const KDL::JntArray& q,
                     const std::vector<KDL::Frame>& after, KDL::Jacobian* J) {
  SetToZero(*J);
  KDL::Frame T = KDL::Frame::Identity();
  unsigned int j = 0, set = 0;
  for (unsigned int i = 0; i < chain.getNrOfSegments(); ++i) {
    const KDL::Segment& s = chain.getSegment(i);
    const bool moves = s.getJoint().getType() != KDL::Joint::None;
    KDL::Twist t_B;
    if (moves) t_B = T.M * s.twist(q(j), 1.0);
    const KDL::Vector p_TT2_B = after[i].p - T.p;
    for (unsigned int c = 0; c < set; ++c) J->setColumn(c, J->getColumn(c).RefPoint(p_TT2_B));
    if (moves) {
      J->setColumn(set++, t_B);
      ++j;
    }
    T = after[i];
  }
}

}  // namespace supportbench
