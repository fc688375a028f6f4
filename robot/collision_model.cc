#include "robot/collision_model.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/check.h"
#include "core/random.h"

namespace supportbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Geometry = std::shared_ptr<const fcl::CollisionGeometryd>;

// One URDF link in the forward pass: its parent (index into the tree, -1 for the root) and the
// joint from the parent. X_WL = X_WP * X_PJ * motion(q(q_index)) about/along `axis_J`.
struct TreeLink {
  std::string name;
  int parent = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  enum class Joint { kFixed, kRevolute, kPrismatic } joint = Joint::kFixed;
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();
  int q_index = -1;
  int rigid_root = 0;  // the tree link this one is welded to through fixed joints only
};

// A collision primitive of a collision link, with its bounding sphere (centre X_LS's origin).
struct Primitive {
  int link = -1;
  Geometry geometry;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
  double radius_m = 0;
};

// A scene object as an obstacle: FCL geometry, pose and the half extents of its bounding box
// in its own frame (the prefilter's lower bound on distance).
struct Obstacle {
  Geometry geometry;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_OW = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_O = Eigen::Vector3d::Zero();
  bool is_static = false;
};

Geometry MakeGeometry(const Shape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) {
    return std::make_shared<fcl::Boxd>(b->size.x(), b->size.y(), b->size.z());
  }
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    return std::make_shared<fcl::Cylinderd>(c->radius, c->height);
  }
  return std::make_shared<fcl::Sphered>(std::get<Sphere>(shape).radius);
}

Eigen::Vector3d HalfExtents(const Shape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return 0.5 * b->size;
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    return Eigen::Vector3d(c->radius, c->radius, 0.5 * c->height);
  }
  return Eigen::Vector3d::Constant(std::get<Sphere>(shape).radius);
}

bool PositiveShape(const Shape& shape) {
  const Eigen::Vector3d h = HalfExtents(shape);
  return h.minCoeff() > 0 && h.allFinite();
}

// Lower bound on the distance between a sphere (centre p_W, radius r) and an obstacle: the
// distance from the centre to the obstacle's bounding box, less r.
double SphereObstacleBound(const Eigen::Vector3d& p_W, double r, const Obstacle& o) {
  const Eigen::Vector3d p_O = o.X_OW * p_W;
  return (p_O.cwiseAbs() - o.half_extents_O).cwiseMax(0.0).norm() - r;
}

// FCL on one pair. Without a margin and no distance wanted: `collide` alone. Otherwise the
// unsigned GJK distance alone, which reads -1 for overlapping shapes (no EPA: stack.md
// pitfall 11 is never reached): touching or overlapping is a hit at distance 0.
struct PairTest {
  bool hit = false;
  double distance_m = kInf;
};

PairTest TestPair(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& X_WA,
                  const fcl::CollisionGeometryd* b, const Eigen::Isometry3d& X_WB, double margin_m,
                  bool want_distance, double tolerance_m) {
  if (margin_m <= 0 && !want_distance) {
    const fcl::CollisionRequestd request(1, /*enable_contact=*/false);
    fcl::CollisionResultd result;
    fcl::collide(a, X_WA, b, X_WB, request, result);
    return result.isCollision() ? PairTest{true, 0.0} : PairTest{};
  }
  const fcl::DistanceRequestd distance_request(false, false, 0.0, 0.0, tolerance_m,
                                               fcl::GST_LIBCCD);
  fcl::DistanceResultd distance;
  fcl::distance(a, X_WA, b, X_WB, distance_request, distance);
  const double d = std::max(0.0, distance.min_distance);
  return {d <= 0 || d < margin_m, d};
}

// The running state of one Check: the first hit and, when asked, the closest pair.
struct Scan {
  bool want_distance = false;
  double tolerance_m = 1e-9;
  CollisionResult result;

  // Tests a pair whose distance is at least lower_bound_m; true when the search may stop.
  bool Test(double lower_bound_m, double margin_m, const fcl::CollisionGeometryd* a,
            const Eigen::Isometry3d& X_WA, const fcl::CollisionGeometryd* b,
            const Eigen::Isometry3d& X_WB, const CollisionPair& pair) {
    const bool may_be_closest = want_distance && lower_bound_m < result.min_distance_m;
    if (lower_bound_m >= margin_m && !may_be_closest) return false;
    const PairTest t = TestPair(a, X_WA, b, X_WB, margin_m, may_be_closest, tolerance_m);
    if (may_be_closest && t.distance_m < result.min_distance_m) {
      result.min_distance_m = t.distance_m;
      result.closest = pair;
    }
    if (t.hit && result.free) {
      result.free = false;
      result.hit = pair;
    }
    return t.hit && !want_distance;
  }
};

}  // namespace

void CollisionModelOptions::Validate() const {
  ThrowUnless(always_touching_samples >= 0, "CollisionModelOptions: always_touching_samples",
              ">= 0", always_touching_samples);
  ThrowUnless(distance_tolerance_m > 0 && distance_tolerance_m < 1e-3,
              "CollisionModelOptions: distance_tolerance_m", "in (0, 1e-3)", distance_tolerance_m);
}

struct RobotCollisionModel::Impl {
  CollisionModelOptions options;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  int num_joints = 0;
  std::vector<TreeLink> tree;           // parents before children; tree[0] is the root
  std::vector<std::string> link_names;  // collision links
  std::vector<int> link_tree;           // tree index of each collision link
  std::vector<char> link_moves;         // pose depends on q (not welded to the root)
  std::vector<char> link_is_hand;
  int hand_link[2] = {-1, -1};
  std::vector<Primitive> prims;
  std::vector<char> self_checked;  // num_links x num_links
  std::vector<std::pair<int, int>> self_prim_pairs;
  std::vector<Obstacle> obstacles;

  int num_links() const { return static_cast<int>(link_names.size()); }
  bool SelfChecked(int a, int b) const { return self_checked[a * num_links() + b] != 0; }

  void BuildTree(const RobotDescription& d);
  void BuildLinks(const RobotDescription& d);
  void BuildSelfPairs(const RobotDescription& d);
  void Forward(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>* X_WL) const;
  void PrimitivePoses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>* X_WL,
                      std::vector<Eigen::Isometry3d>* X_WS) const;
  bool PrimPairTouches(int a, int b, const std::vector<Eigen::Isometry3d>& X_WS) const;
  void CheckQuery(const Eigen::VectorXd& q, const CollisionQuery& query) const;
  bool ScanObstacles(const std::vector<Eigen::Isometry3d>& X_WS, const CollisionQuery& query,
                     const std::vector<char>& skip, Scan* scan) const;
  bool ScanSelf(const std::vector<Eigen::Isometry3d>& X_WS, const CollisionQuery& query,
                Scan* scan) const;
  bool ScanAttached(const std::vector<Eigen::Isometry3d>& X_WL,
                    const std::vector<Eigen::Isometry3d>& X_WS, const CollisionQuery& query,
                    const std::vector<char>& skip, Scan* scan) const;
};

// The URDF tree in depth-first order (children by joint name), each joint resolved to its
// q index, and each link's rigid root (the nearest ancestor reached through a movable joint).
void RobotCollisionModel::Impl::BuildTree(const RobotDescription& d) {
  const urdf::ModelInterface& model = *d.urdf;
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack = {{model.getRoot(), -1}};
  while (!stack.empty()) {
    const auto [link, parent] = stack.back();
    stack.pop_back();
    TreeLink t;
    t.name = link->name;
    t.parent = parent;
    const int self = static_cast<int>(tree.size());
    t.rigid_root = self;
    if (const urdf::JointConstSharedPtr& j = link->parent_joint; j && parent >= 0) {
      t.X_PJ = ToIsometry(j->parent_to_joint_origin_transform);
      t.axis_J = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      t.q_index = d.JointIndex(j->name);
      if (t.q_index >= 0) {
        t.joint = j->type == urdf::Joint::PRISMATIC ? TreeLink::Joint::kPrismatic
                                                    : TreeLink::Joint::kRevolute;
      } else {
        t.rigid_root = tree[parent].rigid_root;
      }
    }
    tree.push_back(t);
    std::vector<urdf::JointSharedPtr> joints = link->child_joints;
    std::sort(joints.begin(), joints.end(),
              [](const auto& a, const auto& b) { return a->name > b->name; });  // popped a..z
    for (const auto& joint : joints) stack.push_back({model.getLink(joint->child_link_name), self});
  }
}

// Collision links and their primitives, in RobotDescription::collisions order.
void RobotCollisionModel::Impl::BuildLinks(const RobotDescription& d) {
  for (const LinkCollision& c : d.collisions) {
    const int l = static_cast<int>(link_names.size());
    const auto it =
        std::find_if(tree.begin(), tree.end(), [&](const TreeLink& t) { return t.name == c.link; });
    SUPPORTBENCH_ASSERT(it != tree.end());
    const int t = static_cast<int>(it - tree.begin());
    link_names.push_back(c.link);
    link_tree.push_back(t);
    link_moves.push_back(tree[t].rigid_root != 0);
    link_is_hand.push_back(0);
    for (const CollisionShape& s : c.shapes) {
      prims.push_back({l, MakeGeometry(s.shape), s.X_LS, ShapeBoundingRadius(s.shape)});
    }
  }
  // The hand: the collision link hanging from each sensor frame.
  for (int h = 0; h < 2; ++h) {
    for (int l = 0; l < num_links(); ++l) {
      const int parent = tree[link_tree[l]].parent;
      if (parent >= 0 && tree[parent].name == d.sensor_link[h]) hand_link[h] = l;
    }
    if (hand_link[h] >= 0) link_is_hand[hand_link[h]] = 1;
  }
}

void RobotCollisionModel::Impl::Forward(const Eigen::VectorXd& q,
                                        std::vector<Eigen::Isometry3d>* X_WL) const {
  X_WL->resize(tree.size());
  (*X_WL)[0] = X_WB;
  for (size_t k = 1; k < tree.size(); ++k) {
    const TreeLink& t = tree[k];
    Eigen::Isometry3d X = (*X_WL)[t.parent] * t.X_PJ;
    if (t.joint == TreeLink::Joint::kRevolute) {
      X.linear() = X.linear() * Eigen::AngleAxisd(q(t.q_index), t.axis_J).toRotationMatrix();
    } else if (t.joint == TreeLink::Joint::kPrismatic) {
      X.translation() += X.linear() * (q(t.q_index) * t.axis_J);
    }
    (*X_WL)[k] = X;
  }
}

void RobotCollisionModel::Impl::PrimitivePoses(const Eigen::VectorXd& q,
                                               std::vector<Eigen::Isometry3d>* X_WL,
                                               std::vector<Eigen::Isometry3d>* X_WS) const {
  Forward(q, X_WL);
  X_WS->resize(prims.size());
  for (size_t p = 0; p < prims.size(); ++p) {
    (*X_WS)[p] = (*X_WL)[link_tree[prims[p].link]] * prims[p].X_LS;
  }
}

bool RobotCollisionModel::Impl::PrimPairTouches(int a, int b,
                                                const std::vector<Eigen::Isometry3d>& X_WS) const {
  const double bound = (X_WS[a].translation() - X_WS[b].translation()).norm() - prims[a].radius_m -
                       prims[b].radius_m;
  if (bound > 0) return false;
  return TestPair(prims[a].geometry.get(), X_WS[a], prims[b].geometry.get(), X_WS[b], 0.0, false,
                  options.distance_tolerance_m)
      .hit;
}

// The self pairs to check: every pair of collision links except those welded together, those
// joined by one joint (links without primitives skipped over), and those touching in every
// one of options.always_touching_samples seeded random configurations.
void RobotCollisionModel::Impl::BuildSelfPairs(const RobotDescription& d) {
  const int n = num_links();
  self_checked.assign(n * n, 1);
  std::vector<int> tree_to_link(tree.size(), -1);
  for (int l = 0; l < n; ++l) tree_to_link[link_tree[l]] = l;
  const auto exclude = [&](int a, int b) { self_checked[a * n + b] = self_checked[b * n + a] = 0; };
  for (int a = 0; a < n; ++a) {
    exclude(a, a);
    int t = tree[link_tree[a]].parent;
    while (t >= 0 && tree_to_link[t] < 0) t = tree[t].parent;
    if (t >= 0) exclude(a, tree_to_link[t]);
    for (int b = 0; b < n; ++b) {
      if (tree[link_tree[a]].rigid_root == tree[link_tree[b]].rigid_root) exclude(a, b);
    }
  }
  // Always touching: a pair stays a candidate while it touches in every sample so far.
  std::vector<char> always(n * n, options.always_touching_samples > 0 ? 1 : 0);
  std::mt19937_64 rng(options.seed);
  std::vector<Eigen::Isometry3d> X_WL, X_WS;
  for (int s = 0; s < options.always_touching_samples; ++s) {
    Eigen::VectorXd q(num_joints);
    for (int j = 0; j < num_joints; ++j) {
      q(j) = UniformIn(rng, d.lower(j), d.upper(j));
    }
    PrimitivePoses(q, &X_WL, &X_WS);
    std::vector<char> touched(n * n, 0);
    for (size_t pa = 0; pa < prims.size(); ++pa) {
      for (size_t pb = pa + 1; pb < prims.size(); ++pb) {
        const int a = prims[pa].link, b = prims[pb].link;
        if (a == b || !SelfChecked(a, b) || !always[a * n + b] || touched[a * n + b]) continue;
        if (PrimPairTouches(static_cast<int>(pa), static_cast<int>(pb), X_WS)) {
          touched[a * n + b] = touched[b * n + a] = 1;
        }
      }
    }
    for (int k = 0; k < n * n; ++k) always[k] = always[k] && touched[k];
    if (std::none_of(always.begin(), always.end(), [](char c) { return c != 0; })) break;
  }
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (always[a * n + b]) exclude(a, b);
    }
  }
  for (size_t pa = 0; pa < prims.size(); ++pa) {
    for (size_t pb = pa + 1; pb < prims.size(); ++pb) {
      if (SelfChecked(prims[pa].link, prims[pb].link)) {
        self_prim_pairs.push_back({static_cast<int>(pa), static_cast<int>(pb)});
      }
    }
  }
}

RobotCollisionModel::RobotCollisionModel(const Kinematics& kinematics,
                                         const CollisionModelOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.Validate();
  const RobotDescription& d = kinematics.description();
  Impl& m = *impl_;
  m.options = options;
  m.X_WB = kinematics.X_WB();
  m.num_joints = d.num_joints();
  m.BuildTree(d);
  m.BuildLinks(d);
  m.BuildSelfPairs(d);
}

RobotCollisionModel::~RobotCollisionModel() = default;
RobotCollisionModel::RobotCollisionModel(RobotCollisionModel&&) noexcept = default;
RobotCollisionModel& RobotCollisionModel::operator=(RobotCollisionModel&&) noexcept = default;

void RobotCollisionModel::SetObstacles(const Scene& scene) {
  std::vector<Obstacle> obstacles;
  for (const Object& o : scene.objects) {
    ThrowUnless(PositiveShape(o.shape), "RobotCollisionModel: obstacle '" + o.id + "' extents",
                "positive and finite", HalfExtents(o.shape).minCoeff());
    const Eigen::Isometry3d X_WO = o.X_WB();
    obstacles.push_back(
        {MakeGeometry(o.shape), X_WO, X_WO.inverse(), HalfExtents(o.shape), o.is_static});
  }
  impl_->obstacles = std::move(obstacles);
}

int RobotCollisionModel::num_obstacles() const { return static_cast<int>(impl_->obstacles.size()); }

// Input checks of Check; throws std::invalid_argument naming the field and value.
void RobotCollisionModel::Impl::CheckQuery(const Eigen::VectorXd& q,
                                           const CollisionQuery& query) const {
  ThrowUnless(q.size() == num_joints, "RobotCollisionModel::Check: q size",
              "the robot's joint count " + std::to_string(num_joints), q.size());
  ThrowUnless(q.allFinite(), "RobotCollisionModel::Check: q", "finite", q.norm());
  for (const auto& [value, name] :
       {std::pair{query.margin_m, "margin_m"}, std::pair{query.static_margin_m, "static_margin_m"},
        std::pair{query.hand_static_margin_m, "hand_static_margin_m"},
        std::pair{query.self_margin_m, "self_margin_m"}}) {
    ThrowUnless(value >= 0 && std::isfinite(value), std::string("CollisionQuery: ") + name,
                ">= 0 and finite", value);
  }
  const int n_obstacles = static_cast<int>(obstacles.size());
  for (const AllowedContact& a : query.allowed) {
    ThrowUnless(a.link >= 0 && a.link < num_links(), "CollisionQuery: allowed link",
                "a collision link index", a.link);
    ThrowUnless(a.obstacle >= -1 && a.obstacle < n_obstacles, "CollisionQuery: allowed obstacle",
                "-1 or an obstacle index", a.obstacle);
  }
  for (const int o : query.ignored_obstacles) {
    ThrowUnless(o >= 0 && o < n_obstacles, "CollisionQuery: ignored obstacle", "an obstacle index",
                o);
  }
  if (const auto& a = query.attached) {
    ThrowUnless(a->link >= 0 && a->link < num_links(), "CollisionQuery: attached link",
                "a collision link index", a->link);
    ThrowUnless(PositiveShape(a->shape), "CollisionQuery: attached shape extents",
                "positive and finite", HalfExtents(a->shape).minCoeff());
    ThrowUnless(a->scene_index >= -1 && a->scene_index < n_obstacles,
                "CollisionQuery: attached scene_index", "-1 or an obstacle index", a->scene_index);
    for (const int o : a->allowed_obstacles) {
      ThrowUnless(o >= 0 && o < n_obstacles, "CollisionQuery: attached allowed obstacle",
                  "an obstacle index", o);
    }
    for (const int o : a->near_obstacles) {
      ThrowUnless(o >= 0 && o < n_obstacles, "CollisionQuery: attached near obstacle",
                  "an obstacle index", o);
    }
  }
}

// Robot primitives of moving links against the obstacles not skipped; true when done.
bool RobotCollisionModel::Impl::ScanObstacles(const std::vector<Eigen::Isometry3d>& X_WS,
                                              const CollisionQuery& query,
                                              const std::vector<char>& skip, Scan* scan) const {
  for (size_t p = 0; p < prims.size(); ++p) {
    const Primitive& prim = prims[p];
    if (!link_moves[prim.link]) continue;  // welded to the world: the scene's business
    for (size_t o = 0; o < obstacles.size(); ++o) {
      if (skip[o]) continue;
      const Obstacle& ob = obstacles[o];
      const double margin = !ob.is_static             ? query.margin_m
                            : link_is_hand[prim.link] ? query.hand_static_margin_m
                                                      : query.static_margin_m;
      const double bound = SphereObstacleBound(X_WS[p].translation(), prim.radius_m, ob);
      if (bound >= margin && !(scan->want_distance && bound < scan->result.min_distance_m)) {
        continue;
      }
      const bool allowed = std::any_of(query.allowed.begin(), query.allowed.end(), [&](auto& a) {
        return a.link == prim.link && (a.obstacle < 0 || a.obstacle == static_cast<int>(o));
      });
      if (allowed) continue;
      CollisionPair pair;
      pair.link = prim.link;
      pair.obstacle = static_cast<int>(o);
      if (scan->Test(bound, margin, prim.geometry.get(), X_WS[p], ob.geometry.get(), ob.X_WO,
                     pair)) {
        return true;
      }
    }
  }
  return false;
}

// Checked self pairs (arm vs arm, non-adjacent links); true when done.
bool RobotCollisionModel::Impl::ScanSelf(const std::vector<Eigen::Isometry3d>& X_WS,
                                         const CollisionQuery& query, Scan* scan) const {
  for (const auto& [a, b] : self_prim_pairs) {
    const double bound = (X_WS[a].translation() - X_WS[b].translation()).norm() -
                         prims[a].radius_m - prims[b].radius_m;
    CollisionPair pair;
    pair.link = prims[a].link;
    pair.other_link = prims[b].link;
    if (scan->Test(bound, query.self_margin_m, prims[a].geometry.get(), X_WS[a],
                   prims[b].geometry.get(), X_WS[b], pair)) {
      return true;
    }
  }
  return false;
}

// The attached object against the obstacles and the robot's links; true when done.
bool RobotCollisionModel::Impl::ScanAttached(const std::vector<Eigen::Isometry3d>& X_WL,
                                             const std::vector<Eigen::Isometry3d>& X_WS,
                                             const CollisionQuery& query,
                                             const std::vector<char>& skip, Scan* scan) const {
  const AttachedObject& a = *query.attached;
  const Geometry geometry = MakeGeometry(a.shape);
  const Eigen::Isometry3d X_WO = X_WL[link_tree[a.link]] * a.X_LO;
  const double radius = ShapeBoundingRadius(a.shape);
  CollisionPair pair;
  pair.link = a.link;
  pair.attached = true;
  // Per obstacle: 1 allowed (not checked), 2 near (checked at zero margin), 0 neither; an
  // index that names no obstacle matches none.
  std::vector<char> role(obstacles.size(), 0);
  const auto mark = [&role](const std::vector<int>& indices, char value) {
    for (int o : indices) {
      if (o >= 0 && o < static_cast<int>(role.size())) role[o] = value;
    }
  };
  mark(a.near_obstacles, 2);
  mark(a.allowed_obstacles, 1);
  for (size_t o = 0; o < obstacles.size() && query.check_obstacles; ++o) {
    if (skip[o] || role[o] == 1) continue;
    const Obstacle& ob = obstacles[o];
    const double margin = role[o] == 2   ? 0.0
                          : ob.is_static ? query.static_margin_m
                                         : query.margin_m;
    pair.obstacle = static_cast<int>(o);
    if (scan->Test(SphereObstacleBound(X_WO.translation(), radius, ob), margin, geometry.get(),
                   X_WO, ob.geometry.get(), ob.X_WO, pair)) {
      return true;
    }
  }
  pair.obstacle = -1;
  for (size_t p = 0; p < prims.size() && query.check_self; ++p) {
    const int l = prims[p].link;
    if (l == a.link || !SelfChecked(a.link, l)) continue;
    const double bound =
        (X_WO.translation() - X_WS[p].translation()).norm() - radius - prims[p].radius_m;
    pair.other_link = l;
    if (scan->Test(bound, query.self_margin_m, geometry.get(), X_WO, prims[p].geometry.get(),
                   X_WS[p], pair)) {
      return true;
    }
  }
  return false;
}

CollisionResult RobotCollisionModel::Check(const Eigen::VectorXd& q,
                                           const CollisionQuery& query) const {
  const Impl& m = *impl_;
  m.CheckQuery(q, query);
  std::vector<Eigen::Isometry3d> X_WL, X_WS;
  m.PrimitivePoses(q, &X_WL, &X_WS);
  std::vector<char> skip(m.obstacles.size(), 0);
  for (const int o : query.ignored_obstacles) skip[o] = 1;
  if (query.attached && query.attached->scene_index >= 0) skip[query.attached->scene_index] = 1;

  Scan scan;
  scan.want_distance = query.compute_distance;
  scan.tolerance_m = m.options.distance_tolerance_m;
  const bool done = (query.check_obstacles && m.ScanObstacles(X_WS, query, skip, &scan)) ||
                    (query.check_self && m.ScanSelf(X_WS, query, &scan)) ||
                    (query.attached && m.ScanAttached(X_WL, X_WS, query, skip, &scan));
  (void)done;
  return scan.result;
}

int RobotCollisionModel::num_links() const { return impl_->num_links(); }

int RobotCollisionModel::LinkIndex(const std::string& link) const {
  const auto& names = impl_->link_names;
  const auto it = std::find(names.begin(), names.end(), link);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

const std::string& RobotCollisionModel::LinkName(int link) const {
  if (link < 0 || link >= num_links()) {
    throw std::invalid_argument("RobotCollisionModel: no collision link " + std::to_string(link));
  }
  return impl_->link_names[link];
}

int RobotCollisionModel::HandLink(Hand hand) const {
  return impl_->hand_link[static_cast<int>(hand)];
}

bool RobotCollisionModel::SelfPairChecked(int a, int b) const {
  if (a < 0 || b < 0 || a >= num_links() || b >= num_links()) return false;
  return impl_->SelfChecked(a, b);
}

int RobotCollisionModel::num_self_pairs() const {
  int count = 0;
  for (int a = 0; a < num_links(); ++a) {
    for (int b = a + 1; b < num_links(); ++b) count += impl_->SelfChecked(a, b);
  }
  return count;
}

std::vector<Eigen::Isometry3d> RobotCollisionModel::LinkPoses(const Eigen::VectorXd& q) const {
  impl_->CheckQuery(q, CollisionQuery{});
  std::vector<Eigen::Isometry3d> X_WL;
  impl_->Forward(q, &X_WL);
  std::vector<Eigen::Isometry3d> out;
  for (const int t : impl_->link_tree) out.push_back(X_WL[t]);
  return out;
}

std::string RobotCollisionModel::Describe(const CollisionPair& pair, const Scene* scene) const {
  if (pair.link < 0) return "none";
  std::string out = (pair.attached ? "object carried by " : "") + LinkName(pair.link) + " vs ";
  if (pair.obstacle >= 0) {
    const bool named = scene && pair.obstacle < static_cast<int>(scene->objects.size());
    return out +
           (named ? scene->objects[pair.obstacle].id : "obstacle " + std::to_string(pair.obstacle));
  }
  return out + (pair.other_link >= 0 ? LinkName(pair.other_link) : "?");
}

}  // namespace supportbench
