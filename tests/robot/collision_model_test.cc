// The FCL whole-body checker on armar.urdf: link poses against KDL, every primitive against a
// cube placed at a known gap, the self pairs it checks, a folded arm, crossing arms, the ready
// pose over the table, allowed contacts and a carried object. Expectations are analytic: the
// gaps are built from the URDF dimensions, not read back from the checker.
#include "robot/collision_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "core/random.h"
#include "sim/pile.h"
#include "tests/robot/robot_postures.h"

namespace supportbench {
namespace {

using testing::RandomQ;

const Kinematics& Kdl() {
  static const Kinematics k(LoadRobotDescription(DefaultRobotUrdfPath()), DefaultRobotBasePose());
  return k;
}

const RobotCollisionModel& Model() {
  static const RobotCollisionModel m(Kdl());
  return m;
}

Eigen::VectorXd Zero() { return Eigen::VectorXd::Zero(Kdl().num_joints()); }

int Joint(const std::string& name) { return Kdl().description().JointIndex(name); }

Object StaticBox(const std::string& id, const Eigen::Vector3d& size, const Eigen::Vector3d& p) {
  Object o;
  o.id = id;
  o.shape = Box{size};
  o.position_WB = p;
  o.is_static = true;
  return o;
}

Object Cube(const std::string& id, double side, const Eigen::Isometry3d& X_WO) {
  Object o;
  o.id = id;
  o.shape = Box{Eigen::Vector3d::Constant(side)};
  o.position_WB = X_WO.translation();
  o.orientation_WB = Eigen::Quaterniond(X_WO.linear());
  o.mass_kg = 0.1;
  return o;
}

// The 1 m table of the manipulation scenes: top face at z = 0, centred at the origin.
Object Table() {
  return StaticBox("table", Eigen::Vector3d(1, 1, 0.04), Eigen::Vector3d(0, 0, -0.02));
}

// Extent of a primitive along its frame's +x axis (box half size, cylinder or sphere radius).
double ExtentX(const Shape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return 0.5 * b->size.x();
  if (const auto* c = std::get_if<Cylinder>(&shape)) return c->radius;
  return std::get<Sphere>(shape).radius;
}

// Both palms down at the ready pose of ManipulationOptions (0.25 m forward, 0.30 m to the side,
// 0.30 m high, fingers +x), solved as PlanReady does.
Eigen::VectorXd ReadyQ() {
  std::optional<Eigen::Isometry3d> X[2];
  for (int h = 0; h < 2; ++h) {
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = -Eigen::Vector3d::UnitZ();
    X_WP.linear().col(0) = x;
    X_WP.linear().col(1) = z.cross(x);
    X_WP.linear().col(2) = z;
    X_WP.translation() = DefaultRobotBasePose() * Eigen::Vector3d(0.25, h == 0 ? 0.30 : -0.30, 0);
    X_WP.translation().z() = 0.30;
    X[h] = X_WP;
  }
  const IkResult ik = Kdl().SolveBimanual(X[0], X[1], Kdl().description().MidRange());
  EXPECT_TRUE(ik.success) << ik.message;
  return ik.q;
}

TEST(CollisionModel, LinkPosesMatchKdl) {
  const RobotCollisionModel& m = Model();
  std::mt19937_64 rng(3);
  double worst = 0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = RandomQ(Kdl().description(), rng);
    const std::vector<Eigen::Isometry3d> X = m.LinkPoses(q);
    ASSERT_EQ(static_cast<int>(X.size()), m.num_links());
    for (int l = 0; l < m.num_links(); ++l) {
      worst = std::max(
          worst, (X[l].matrix() - Kdl().LinkPose(m.LinkName(l), q).matrix()).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// Adjacent links (one joint apart, shapeless links skipped) and the welded hand/sensor are
// not checked; every other pair is: 15 links, 105 pairs, 14 joints between shaped links.
TEST(CollisionModel, ChecksEveryNonAdjacentPair) {
  const RobotCollisionModel& m = Model();
  ASSERT_EQ(m.num_links(), 15);
  const auto checked = [&](const char* a, const char* b) {
    EXPECT_GE(m.LinkIndex(a), 0) << a;
    EXPECT_GE(m.LinkIndex(b), 0) << b;
    return m.SelfPairChecked(m.LinkIndex(a), m.LinkIndex(b));
  };
  EXPECT_FALSE(checked("base_link", "hip_link"));
  EXPECT_FALSE(checked("torso_link", "left_shoulder_link1"));
  EXPECT_FALSE(checked("left_shoulder_link1", "left_upper_arm"));  // through shoulder_link2
  EXPECT_FALSE(checked("left_upper_arm", "left_forearm"));
  EXPECT_FALSE(checked("ft_left", "left_wrist_link1"));  // through wrist_link2 and 3
  EXPECT_FALSE(checked("ft_left", "left_hand"));
  EXPECT_TRUE(checked("torso_link", "left_upper_arm"));
  EXPECT_TRUE(checked("left_upper_arm", "left_wrist_link1"));
  EXPECT_TRUE(checked("left_wrist_link1", "left_hand"));
  EXPECT_TRUE(checked("base_link", "torso_link"));
  EXPECT_TRUE(checked("left_hand", "right_hand"));
  EXPECT_TRUE(checked("left_forearm", "right_forearm"));
  EXPECT_EQ(m.num_self_pairs(), 105 - 14);
  EXPECT_EQ(m.LinkName(m.HandLink(Hand::kLeft)), "left_hand");
  EXPECT_EQ(m.LinkName(m.HandLink(Hand::kRight)), "right_hand");
  EXPECT_EQ(m.LinkIndex("palm_left"), -1);
}

// q = 0 and the ready pose: nothing touches the table or another link, even with 5 mm margins.
TEST(CollisionModel, ZeroAndReadyPosesAreFree) {
  RobotCollisionModel m(Kdl());
  Scene scene;
  scene.objects.push_back(Table());
  m.SetObstacles(scene);
  CollisionQuery query;
  query.self_margin_m = 0.005;
  query.hand_static_margin_m = 0.005;
  query.compute_distance = true;
  for (const Eigen::VectorXd& q : {Zero(), ReadyQ()}) {
    const CollisionResult r = m.Check(q, query);
    EXPECT_TRUE(r.free) << m.Describe(r.hit, &scene);
    EXPECT_GT(r.min_distance_m, 0.005) << m.Describe(r.closest, &scene);
    std::printf("closest pair %s at %.4f m\n", m.Describe(r.closest, &scene).c_str(),
                r.min_distance_m);
  }
  // q = 0, robot alone: the closest checked pair is the torso (half width 0.16 m) and an upper
  // arm (inner edge 0.22 - 0.04 m): 2 cm; the hands pass the pedestal at 2.5 cm. (The shoulder
  // spheres, 1 cm from the torso, are adjacent to it and not checked.)
  query.check_obstacles = false;
  const CollisionResult alone = m.Check(Zero(), query);
  EXPECT_NEAR(alone.min_distance_m, 0.02, 1e-6) << m.Describe(alone.closest);
  EXPECT_EQ(m.LinkName(alone.closest.link), "torso_link");
}

// Every primitive of every moving link at two configurations (elbows bent, so that the elbow
// sphere is not hidden inside the two arm cylinders), against a 2 cm cube beside it at gap g
// (boxes and cylinders on their +x side, spheres and shapes set back toward -x on their -x
// side, away from the bent forearm and the hand): penetrating (g = -2 mm) hits that link, g = 3 mm
// is free at margin 0 and hit at 5 mm, and the measured distance is g.
TEST(CollisionModel, EachPrimitiveTouchesOrMissesACube) {
  const RobotDescription& d = Kdl().description();
  RobotCollisionModel m(Kdl());
  Eigen::VectorXd bent = Zero();
  bent(Joint("left_elbow")) = bent(Joint("right_elbow")) = -1.0;
  Eigen::VectorXd turned = bent;
  turned(Joint("hip_yaw")) = 0.4;
  turned(Joint("hip_pitch")) = 0.2;
  turned(Joint("left_shoulder_pitch")) = turned(Joint("right_shoulder_pitch")) = -0.3;
  int tested = 0;
  for (const Eigen::VectorXd& q : {bent, turned}) {
    for (const LinkCollision& link : d.collisions) {
      if (link.link == "base_link") continue;  // welded to the world: not checked, see below
      const int l = m.LinkIndex(link.link);
      for (const CollisionShape& s : link.shapes) {
        const Eigen::Isometry3d X_WS = Kdl().LinkPose(link.link, q) * s.X_LS;
        for (const double gap : {-0.002, 0.003}) {
          const double side = 0.02;
          // The free side: -x for spheres and for shapes set back toward -x in their link
          // (the sensor box behind the hand), +x otherwise.
          const double sign =
              std::holds_alternative<Sphere>(s.shape) || s.X_LS.translation().x() < 0 ? -1.0 : 1.0;
          const Eigen::Isometry3d X_WO =
              X_WS * Eigen::Translation3d(sign * (ExtentX(s.shape) + gap + 0.5 * side), 0, 0);
          Scene scene;
          scene.objects.push_back(Cube("cube", side, X_WO));
          m.SetObstacles(scene);
          CollisionQuery query;
          query.check_self = false;
          query.margin_m = 0;
          query.compute_distance = true;
          const CollisionResult r = m.Check(q, query);
          EXPECT_EQ(r.free, gap > 0) << link.link;
          EXPECT_EQ(r.closest.link, l) << link.link << " closest " << m.Describe(r.closest);
          EXPECT_EQ(r.closest.obstacle, 0);
          EXPECT_NEAR(r.min_distance_m, std::max(gap, 0.0), 1e-6) << link.link;
          if (gap > 0) {
            query.margin_m = 0.005;
            query.compute_distance = false;
            const CollisionResult near = m.Check(q, query);
            EXPECT_FALSE(near.free) << link.link;
            EXPECT_EQ(near.hit.link, l) << link.link;
          } else {
            EXPECT_EQ(r.hit.link, l) << link.link;
          }
          ++tested;
        }
      }
    }
  }
  EXPECT_EQ(tested, 2 * 2 * 19);  // 20 primitives, the pedestal's left out
}

// The pedestal is welded to the world: a table reaching under it (large heap tables) is no
// collision, while the arms hanging at q = 0 (down to 0.355 m below the table top) are.
TEST(CollisionModel, ThePedestalIsNotCheckedAgainstTheScene) {
  RobotCollisionModel m(Kdl());
  Scene scene;
  scene.objects.push_back(
      StaticBox("table", Eigen::Vector3d(2, 2, 0.04), Eigen::Vector3d(0, 0, -0.02)));
  m.SetObstacles(scene);
  EXPECT_TRUE(m.IsFree(ReadyQ())) << m.Describe(m.Check(ReadyQ()).hit, &scene);
  EXPECT_FALSE(m.IsFree(Zero()));
}

// A hand 2 mm above a static slab is free by default (only penetration counts for the hands
// and static objects); with hand_static_margin_m 5 mm, or the slab dynamic, it is not.
TEST(CollisionModel, HandsMayComeCloseToStaticObjects) {
  RobotCollisionModel m(Kdl());
  // q = 0: the left hand box hangs below the wrist, its bottom at 0.43 - 0.6 - 0.045 - 0.14 m.
  const Eigen::Vector3d p_bottom_W =
      DefaultRobotBasePose() * Eigen::Vector3d(0, 0.22, 0.43 - 0.6 - 0.045 - 0.14);
  Scene scene;
  scene.objects.push_back(StaticBox("slab", Eigen::Vector3d(0.06, 0.06, 0.02),
                                    p_bottom_W - Eigen::Vector3d(0, 0, 0.002 + 0.01)));
  m.SetObstacles(scene);
  CollisionQuery query;
  EXPECT_TRUE(m.Check(Zero(), query).free);
  query.hand_static_margin_m = 0.005;
  const CollisionResult r = m.Check(Zero(), query);
  EXPECT_FALSE(r.free);
  EXPECT_EQ(r.hit.link, m.HandLink(Hand::kLeft));
  scene.objects[0].is_static = false;
  m.SetObstacles(scene);
  EXPECT_FALSE(m.Check(Zero(), CollisionQuery{}).free);  // margin_m 5 mm for dynamic objects
}

// The left forearm folded up (elbow -2.4) and turned inwards (shoulder yaw -pi/2) puts the
// wrist centre at (0, 0.22 - 0.3 sin 2.4, 0.13 - 0.3 cos 2.4) = (0, 0.0175, 0.351) in the base
// frame: inside the torso's waist box (|x| < 0.09, |y| < 0.09, 0.09 < z < 0.37). Turned
// outwards, or straight forward, the same fold is free.
TEST(CollisionModel, AFoldedArmHitsTheTorso) {
  const RobotCollisionModel& m = Model();
  Eigen::VectorXd q = Zero();
  q(Joint("left_elbow")) = -2.4;
  q(Joint("left_shoulder_yaw")) = -M_PI / 2;
  const Eigen::Vector3d p_BW =
      DefaultRobotBasePose().inverse() * Kdl().LinkPose("left_wrist_link2", q).translation();
  ASSERT_TRUE(p_BW.isApprox(
      Eigen::Vector3d(0, 0.22 - 0.3 * std::sin(2.4), 0.13 - 0.3 * std::cos(2.4)), 1e-9))
      << p_BW.transpose();
  CollisionQuery query;
  query.compute_distance = true;
  const CollisionResult r = m.Check(q, query);
  EXPECT_FALSE(r.free);
  const std::string hit = m.Describe(r.hit);
  EXPECT_NE(hit.find("torso_link"), std::string::npos) << hit;
  EXPECT_NE(hit.find("left"), std::string::npos) << hit;
  EXPECT_EQ(r.min_distance_m, 0.0);
  q(Joint("left_shoulder_yaw")) = M_PI / 2;
  EXPECT_TRUE(m.IsFree(q)) << m.Describe(m.Check(q).hit);
  q(Joint("left_shoulder_yaw")) = 0;  // folded straight forward
  EXPECT_TRUE(m.IsFree(q)) << m.Describe(m.Check(q).hit);
}

// Both upper arms raised forward (shoulder pitch -pi/2) and the forearms bent horizontally
// towards the midline (elbow -pi/2 about a vertical axis): each forearm spans 0.3 m from its
// elbow at y = +-0.22, so they overlap over |y| < 0.08 at the same height. With the right arm
// hanging instead, the arms are 0.3 m apart.
TEST(CollisionModel, CrossingArmsCollide) {
  const RobotCollisionModel& m = Model();
  Eigen::VectorXd q = Zero();
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    q(Joint(s + "_shoulder_pitch")) = -M_PI / 2;
    q(Joint(s + "_elbow")) = -M_PI / 2;
    // The shoulder yaw that turns this elbow's bend towards the midline.
    const double sign = s == "left" ? 1.0 : -1.0;
    double best = 1e9;
    for (const double yaw : {-M_PI / 2, M_PI / 2}) {
      Eigen::VectorXd t = q;
      t(Joint(s + "_shoulder_yaw")) = yaw;
      const double y = Kdl().LinkPose(s + "_wrist_link2", t).translation().y();
      if (sign * y < best) {
        best = sign * y;
        q(Joint(s + "_shoulder_yaw")) = yaw;
      }
    }
    const Eigen::Vector3d p_W = Kdl().LinkPose(s + "_wrist_link2", q).translation();
    const Eigen::Vector3d expected =
        DefaultRobotBasePose() * Eigen::Vector3d(0.3, sign * (0.22 - 0.3), 0.43);
    ASSERT_TRUE(p_W.isApprox(expected, 1e-9)) << s << ": " << p_W.transpose();
  }
  const CollisionResult r = m.Check(q);
  ASSERT_FALSE(r.free);
  const std::string a = m.LinkName(r.hit.link), b = m.LinkName(r.hit.other_link);
  const auto left = [](const std::string& name) { return name.find("left") != std::string::npos; };
  EXPECT_NE(left(a), left(b)) << a << " vs " << b;  // one link of each arm
  for (const char* j : {"right_shoulder_pitch", "right_elbow", "right_shoulder_yaw"})
    q(Joint(j)) = 0;
  EXPECT_TRUE(m.IsFree(q)) << m.Describe(m.Check(q).hit);
}

// A cube touching the left hand: an allowed contact for the left hand (with that cube or with
// every obstacle) frees it; one for the right hand does not; ignoring the cube frees it.
TEST(CollisionModel, AllowedContactsAreRespected) {
  RobotCollisionModel m(Kdl());
  const int left = m.HandLink(Hand::kLeft), right = m.HandLink(Hand::kRight);
  const Eigen::Isometry3d X_WH = Kdl().LinkPose("left_hand", Zero());
  Scene scene;
  scene.objects.push_back(Table());
  scene.objects.push_back(
      Cube("target", 0.04, X_WH * Eigen::Translation3d(0.015 + 0.02, 0, -0.07)));
  m.SetObstacles(scene);
  CollisionQuery query;
  CollisionResult r = m.Check(Zero(), query);
  ASSERT_FALSE(r.free);
  EXPECT_EQ(m.Describe(r.hit, &scene), "left_hand vs target");
  query.allowed = {{right, 1}};
  EXPECT_FALSE(m.Check(Zero(), query).free);
  query.allowed = {{left, 0}};
  EXPECT_FALSE(m.Check(Zero(), query).free);
  query.allowed = {{left, 1}};
  EXPECT_TRUE(m.Check(Zero(), query).free);
  query.allowed = {{left, -1}};
  EXPECT_TRUE(m.Check(Zero(), query).free);
  query.allowed.clear();
  query.ignored_obstacles = {1};
  EXPECT_TRUE(m.Check(Zero(), query).free);
}

// A 5 cm cube held against the left palm at q = 0 (the palm is the hand box's +x face): it is
// its own scene object (ignored once attached), hits a box placed 2 mm into it although the
// hand is 5 cm from that box, and a 0.3 m rod carried across the body hits the pedestal.
TEST(CollisionModel, AnAttachedObjectMovesWithItsLink) {
  RobotCollisionModel m(Kdl());
  const int left = m.HandLink(Hand::kLeft);
  AttachedObject held;
  held.link = left;
  held.shape = Box{Eigen::Vector3d::Constant(0.05)};
  held.X_LO = Eigen::Translation3d(0.015 + 0.025, 0, -0.07) * Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d X_WO = Kdl().LinkPose("left_hand", Zero()) * held.X_LO;
  Scene scene;
  scene.objects.push_back(Cube("held", 0.05, X_WO));
  scene.objects.push_back(
      Cube("ahead", 0.02, X_WO * Eigen::Translation3d(0.025 + 0.01 - 0.002, 0, 0)));
  m.SetObstacles(scene);
  CollisionQuery query;
  query.ignored_obstacles = {1};
  EXPECT_FALSE(m.Check(Zero(), query).free);  // the hand touches "held" in the scene
  query.attached = held;
  query.attached->scene_index = 0;
  EXPECT_TRUE(m.Check(Zero(), query).free);
  query.ignored_obstacles.clear();
  CollisionResult r = m.Check(Zero(), query);
  ASSERT_FALSE(r.free);
  EXPECT_TRUE(r.hit.attached);
  EXPECT_EQ(m.Describe(r.hit, &scene), "object carried by left_hand vs ahead");
  query.attached->allowed_obstacles = {1};
  EXPECT_TRUE(m.Check(Zero(), query).free);
  // A near obstacle is checked at zero margin: 2 mm into "held" is a hit, 3 mm away is free
  // although it is inside the query's 5 mm margin.
  query.attached->allowed_obstacles.clear();
  query.attached->near_obstacles = {1};
  EXPECT_FALSE(m.Check(Zero(), query).free);
  scene.objects[1] = Cube("ahead", 0.02, X_WO * Eigen::Translation3d(0.025 + 0.01 + 0.003, 0, 0));
  m.SetObstacles(scene);
  EXPECT_TRUE(m.Check(Zero(), query).free);
  query.attached->near_obstacles.clear();
  EXPECT_FALSE(m.Check(Zero(), query).free);  // not near: the 5 mm margin applies

  // The rod: 0.3 m along -y from the palm, at the hand's height 0.285 m below the pedestal top.
  AttachedObject rod;
  rod.link = left;
  rod.shape = Box{Eigen::Vector3d(0.02, 0.3, 0.02)};
  rod.X_LO = Eigen::Translation3d(0.025, -0.15, -0.07) * Eigen::Isometry3d::Identity();
  CollisionQuery carry;
  carry.check_obstacles = false;
  carry.attached = rod;
  r = m.Check(Zero(), carry);
  ASSERT_FALSE(r.free);
  EXPECT_EQ(m.Describe(r.hit), "object carried by left_hand vs base_link");
}

// Concurrent checks on one instance agree with sequential ones.
TEST(CollisionModel, ConcurrentChecksAgree) {
  RobotCollisionModel m(Kdl());
  Scene scene;
  scene.objects.push_back(Table());
  m.SetObstacles(scene);
  std::mt19937_64 rng(9);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < 400; ++i) qs.push_back(RandomQ(Kdl().description(), rng));
  std::vector<int> expected(qs.size()), got(qs.size());
  for (size_t i = 0; i < qs.size(); ++i) expected[i] = m.IsFree(qs[i]);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (size_t i = t; i < qs.size(); i += 2) got[i] = m.IsFree(qs[i]);
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(got, expected);
  const int free = static_cast<int>(std::count(expected.begin(), expected.end(), 1));
  EXPECT_GT(free, 0);
  EXPECT_LT(free, static_cast<int>(qs.size()));
  std::printf("uniform random q over the table: %d / %zu free\n", free, qs.size());
}

// Seeded cross-check of the two FCL paths on random configurations among random boxes,
// cylinders and spheres over the table: `collide` (margin 0) and the GJK distance
// (compute_distance) agree on every sample, free exactly when the smallest distance is
// positive; with a margin m, free exactly when it is at least m.
TEST(CollisionModel, CollideAndDistanceAgree) {
  RobotCollisionModel m(Kdl());
  std::mt19937_64 rng(21);
  Scene scene;
  scene.objects.push_back(Table());
  for (int i = 0; i < 20; ++i) {
    Object o;
    o.id = "o" + std::to_string(i);
    const int kind = UniformInt(rng, 0, 2);
    if (kind == 0) {
      o.shape = Box{Eigen::Vector3d(UniformIn(rng, 0.02, 0.12), UniformIn(rng, 0.02, 0.12),
                                    UniformIn(rng, 0.02, 0.12))};
    } else if (kind == 1) {
      o.shape = Cylinder{UniformIn(rng, 0.01, 0.05), UniformIn(rng, 0.02, 0.15)};
    } else {
      o.shape = Sphere{UniformIn(rng, 0.01, 0.05)};
    }
    o.position_WB = Eigen::Vector3d(UniformIn(rng, -0.4, 0.2), UniformIn(rng, -0.4, 0.4),
                                    UniformIn(rng, 0.02, 0.15));
    o.orientation_WB = RandomRotation(rng);
    o.mass_kg = 0.1;
    scene.objects.push_back(o);
  }
  m.SetObstacles(scene);
  int free = 0, samples = 0;
  for (int s = 0; s < 2000; ++s) {
    const Eigen::VectorXd q = RandomQ(Kdl().description(), rng);
    CollisionQuery exact;
    exact.margin_m = exact.static_margin_m = 0;
    const CollisionResult collide = m.Check(q, exact);
    exact.compute_distance = true;
    const CollisionResult distance = m.Check(q, exact);
    ASSERT_EQ(collide.free, distance.free) << "sample " << s;
    ASSERT_EQ(distance.free, distance.min_distance_m > 0) << "sample " << s;
    CollisionQuery margin;
    margin.compute_distance = true;
    margin.margin_m = margin.static_margin_m = margin.hand_static_margin_m = margin.self_margin_m =
        0.01;
    const CollisionResult near = m.Check(q, margin);
    ASSERT_EQ(near.free, near.min_distance_m >= 0.01) << "sample " << s;
    ASSERT_EQ(near.min_distance_m, distance.min_distance_m) << "sample " << s;
    free += collide.free;
    ++samples;
  }
  EXPECT_GT(free, samples / 20);  // both outcomes well represented
  EXPECT_LT(free, samples * 19 / 20);
  std::printf("random clutter: %d / %d configurations free\n", free, samples);
}

TEST(CollisionModel, RejectsBadInput) {
  const RobotCollisionModel& m = Model();
  const auto message = [&](const Eigen::VectorXd& q, const CollisionQuery& query) {
    try {
      m.Check(q, query);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(Eigen::VectorXd::Zero(3), {}).find("q size must be"), std::string::npos);
  CollisionQuery query;
  query.margin_m = -0.001;
  EXPECT_NE(message(Zero(), query).find("CollisionQuery: margin_m must be >= 0"),
            std::string::npos);
  query = {};
  query.allowed = {{99, -1}};
  EXPECT_NE(message(Zero(), query).find("allowed link"), std::string::npos);
  query = {};
  query.ignored_obstacles = {0};  // no obstacles set
  EXPECT_NE(message(Zero(), query).find("ignored obstacle"), std::string::npos);
  CollisionModelOptions options;
  options.always_touching_samples = -1;
  EXPECT_THROW(RobotCollisionModel(Kdl(), options), std::invalid_argument);
}

}  // namespace
}  // namespace supportbench
