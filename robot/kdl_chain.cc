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

namespace {

// Column c of J moved to a reference point p further on: KDL's
// J.setColumn(c, J.getColumn(c).RefPoint(p)), i.e. vel + rot x p with KDL's cross product
// term by term, written into J's data in place (KDL's setColumn and getColumn are calls into
// the library that copy the twist).
void MoveColumn(KDL::Jacobian* J, unsigned int c, const KDL::Vector& p) {
  double* col = J->data.col(c).data();  // vel (3), then rot (3)
  const double r0 = col[3], r1 = col[4], r2 = col[5];
  col[0] = col[0] + (r1 * p.data[2] - r2 * p.data[1]);
  col[1] = col[1] + (r2 * p.data[0] - r0 * p.data[2]);
  col[2] = col[2] + (r0 * p.data[1] - r1 * p.data[0]);
}

// Column c of J := the twist t (KDL's J.setColumn(c, t)).
void SetColumn(KDL::Jacobian* J, unsigned int c, const KDL::Twist& t) {
  double* col = J->data.col(c).data();
  for (int k = 0; k < 3; ++k) {
    col[k] = t.vel.data[k];
    col[3 + k] = t.rot.data[k];
  }
}

}  // namespace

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
    for (unsigned int c = 0; c < set; ++c) MoveColumn(J, c, p_TT2_B);
    if (moves) {
      SetColumn(J, set++, t_B);
      ++j;
    }
    T = after[i];
  }
}

}  // namespace supportbench
