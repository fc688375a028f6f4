// The hand geometry the planners share (robot/manipulation_geometry.h) against armar.urdf.
#include "robot/manipulation_geometry.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry.h"
#include "robot/collision_model.h"
#include "robot/kinematics.h"
#include "robot/robot_description.h"

namespace supportbench {
namespace {

using manipulation::WristParts;

// The support of a shape at X_PS along unit direction d_P (the farthest point's offset).
double SupportAlong(const Shape& shape, const Eigen::Isometry3d& X_PS, const Eigen::Vector3d& d_P) {
  return d_P.dot(X_PS.translation()) + ShapeSupport(shape, X_PS.linear().transpose() * d_P);
}

// WristParts are the collision shapes of each sensor link (ft_left, ft_right), in URDF order,
// where the palm frame sees them at any posture: the same support along the palm axes and the
// diagonals (so the same box or sphere), the same kind, at two seeded random postures.
TEST(ManipulationGeometry, WristPartsAreTheSensorLinksShapesInThePalmFrame) {
  const RobotDescription d = LoadRobotDescription(DefaultRobotUrdfPath());
  const Kinematics kin(d, DefaultRobotBasePose());
  const RobotCollisionModel collision(kin);
  std::mt19937_64 rng(25);
  std::vector<Eigen::Vector3d> directions;
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x || y || z) directions.push_back(Eigen::Vector3d(x, y, z).normalized());
      }
    }
  }
  for (int sample = 0; sample < 2; ++sample) {
    Eigen::VectorXd q = d.MidRange();
    for (int i = 0; i < q.size(); ++i) {
      const double u = static_cast<double>(rng() >> 11) / 9007199254740992.0;  // [0, 1)
      q[i] = d.lower[i] + u * (d.upper[i] - d.lower[i]);
    }
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      const std::string link = std::string("ft_") + HandName(h);
      const std::vector<CollisionShape>* shapes = d.CollisionShapes(link);
      ASSERT_NE(shapes, nullptr) << link;
      ASSERT_EQ(shapes->size(), WristParts().size()) << link;
      const Eigen::Isometry3d X_PL =
          kin.PalmPose(h, q).inverse() * collision.LinkPoses(q)[collision.LinkIndex(link)];
      for (std::size_t k = 0; k < shapes->size(); ++k) {
        const Eigen::Isometry3d X_PS = X_PL * (*shapes)[k].X_LS;
        EXPECT_EQ((*shapes)[k].shape.index(), WristParts()[k].shape.index()) << link << " " << k;
        for (const Eigen::Vector3d& u : directions) {
          EXPECT_NEAR(SupportAlong((*shapes)[k].shape, X_PS, u),
                      SupportAlong(WristParts()[k].shape, WristParts()[k].X_PS, u), 1e-9)
              << link << " part " << WristParts()[k].name << " along " << u.transpose();
        }
      }
    }
  }
}

}  // namespace
}  // namespace supportbench
