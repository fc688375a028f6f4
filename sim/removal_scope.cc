#include "sim/removal_scope.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace supportbench {

double ReachOf_m(double height_m, double friction, bool rounds, double radius_m, double g_mps2,
                 double t_gt_s, double contact_margin_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!(height_m < kInf) || !(friction > 0)) return kInf;
  const double h_m = std::max(0.0, height_m);
  // Centre-of-mass travel: 2 H in the air, H / mu sliding to a stop; rolling for the run.
  double travel_m = 2 * h_m + h_m / friction;
  if (rounds) travel_m = std::max(travel_m, std::sqrt(2 * g_mps2 * h_m) * t_gt_s);
  return travel_m + 2 * radius_m + contact_margin_m;
}

RemovalScope::RemovalScope(const Scene& scene, const std::vector<Contact>& contacts, double t_gt_s,
                           double contact_margin_m)
    : t_gt_s_(t_gt_s), contact_margin_m_(contact_margin_m) {
  const int n = static_cast<int>(scene.objects.size());
  g_mps2_ = scene.gravity_W.norm();
  const Eigen::Vector3d up_W = -scene.gravity_W.normalized();
  lowest_static_top_m_ = std::numeric_limits<double>::infinity();
  friction_min_ = std::numeric_limits<double>::infinity();

  // Per object: world AABB (support function along the world axes), top along up_W,
  // bounding radius about the centre of mass.
  static_.resize(n);
  round_.resize(n);
  aabbs_.resize(n);
  top_m_.resize(n);
  radius_m_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Object& o = scene.objects[i];
    const Eigen::Matrix3d R_BW = o.orientation_WB.toRotationMatrix().transpose();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e_B = R_BW.col(k);
      aabbs_[i].hi[k] = o.position_WB[k] + ShapeSupport(o.shape, e_B);
      aabbs_[i].lo[k] = o.position_WB[k] - ShapeSupport(o.shape, -e_B);
    }
    top_m_[i] = up_W.dot(o.position_WB) + ShapeSupport(o.shape, R_BW * up_W);
    static_[i] = o.is_static;
    round_[i] = !std::holds_alternative<Box>(o.shape);
    radius_m_[i] = ShapeBoundingRadius(o.shape) + (o.is_static ? 0.0 : o.p_BoBcm_B.norm());
    friction_min_ = std::min(friction_min_, o.friction);
    if (o.is_static) lowest_static_top_m_ = std::min(lowest_static_top_m_, top_m_[i]);
  }
  if (!std::isfinite(lowest_static_top_m_)) {
    lowest_static_top_m_ = -std::numeric_limits<double>::infinity();
  }

  // Contact neighbours, and the dynamic contact groups (union of dynamic-dynamic pairs).
  touch_.assign(n, {});
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  auto find = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const Contact& c : contacts) {
    touch_[c.a].push_back(c.b);
    touch_[c.b].push_back(c.a);
    if (!static_[c.a] && !static_[c.b]) parent[find(c.a)] = find(c.b);
  }
  group_.assign(n, -1);
  std::vector<int> group_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    if (static_[i]) continue;
    int& g = group_of_root[find(i)];
    if (g < 0) {
      g = static_cast<int>(groups_.size());
      groups_.emplace_back();
    }
    group_[i] = g;
    groups_[g].push_back(i);
  }

  // Sweep index along x for the reach queries.
  for (int i = 0; i < n; ++i) {
    if (static_[i]) continue;
    by_lo_x_.push_back(i);
    widest_x_m_ = std::max(widest_x_m_, aabbs_[i].hi.x() - aabbs_[i].lo.x());
  }
  std::sort(by_lo_x_.begin(), by_lo_x_.end(),
            [this](int a, int b) { return aabbs_[a].lo.x() < aabbs_[b].lo.x(); });
  for (int i : by_lo_x_) lo_x_.push_back(aabbs_[i].lo.x());
}

double RemovalScope::Gap_m(const Aabb_W& a, const Aabb_W& b) {
  const Eigen::Vector3d gap_W =
      (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(Eigen::Vector3d::Zero());
  return gap_W.norm();
}

void RemovalScope::AddGroup(int i, std::vector<bool>* in_set, std::vector<int>* members) const {
  for (int j : groups_[group_[i]]) {
    if ((*in_set)[j]) continue;
    (*in_set)[j] = true;
    members->push_back(j);
  }
}

double RemovalScope::ReachOfSet_m(const std::vector<int>& members) const {
  double top_m = -std::numeric_limits<double>::infinity();
  double radius_m = 0;
  bool rounds = false;
  for (int i : members) {
    top_m = std::max(top_m, top_m_[i]);
    radius_m = std::max(radius_m, radius_m_[i]);
    rounds = rounds || round_[i];
  }
  return ReachOf_m(top_m - lowest_static_top_m_, friction_min_, rounds, radius_m, g_mps2_, t_gt_s_,
                   contact_margin_m_);
}

void RemovalScope::NearbyOutside(int i, double reach_m, const std::vector<bool>& in_set,
                                 std::vector<int>* found) const {
  // Candidates: dynamic objects whose AABB starts within [lo.x - reach - widest, hi.x + reach].
  const Aabb_W& a = aabbs_[i];
  const auto begin = std::lower_bound(lo_x_.begin(), lo_x_.end(), a.lo.x() - reach_m - widest_x_m_);
  const auto end = std::upper_bound(begin, lo_x_.end(), a.hi.x() + reach_m);
  for (auto it = begin; it != end; ++it) {
    const int j = by_lo_x_[it - lo_x_.begin()];
    if (!in_set[j] && Gap_m(a, aabbs_[j]) <= reach_m) found->push_back(j);
  }
}

std::vector<int> RemovalScope::Simulated(int removed) const {
  const int n = static_cast<int>(aabbs_.size());
  std::vector<bool> in_set(n, false);
  std::vector<int> members;
  // M(X): the dynamic groups X touches (X's own group when X is dynamic), X left out.
  in_set.at(removed) = true;
  if (!static_[removed]) AddGroup(removed, &in_set, &members);
  for (int j : touch_[removed]) {
    if (!static_[j]) AddGroup(j, &in_set, &members);
  }

  // Grow by the reach of the whole set until nothing is added; every object is checked
  // again when the reach grows, only the new ones otherwise.
  const std::size_t dynamic_left = by_lo_x_.size() - (static_[removed] ? 0 : 1);
  double reach_m = -1;
  std::size_t checked = 0;
  while (members.size() < dynamic_left) {
    const double grown_m = ReachOfSet_m(members);
    if (grown_m > reach_m) checked = 0;
    reach_m = grown_m;
    std::vector<int> found;
    for (std::size_t k = checked; k < members.size(); ++k) {
      NearbyOutside(members[k], reach_m, in_set, &found);
    }
    checked = members.size();
    if (found.empty()) break;
    for (int j : found) AddGroup(j, &in_set, &members);
  }
  std::sort(members.begin(), members.end());
  return members;
}

std::vector<bool> RemovalScope::IncludeMask(int removed) const {
  std::vector<bool> include = static_;
  include.at(removed) = false;
  for (int i : Simulated(removed)) include[i] = true;
  return include;
}

int RemovalScope::ContactSetSize(int removed) const {
  // Distinct groups: X's own and those of its dynamic neighbours.
  std::vector<int> groups;
  if (!static_.at(removed)) groups.push_back(group_[removed]);
  for (int j : touch_[removed]) {
    if (!static_[j]) groups.push_back(group_[j]);
  }
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  int size = 0;
  for (int g : groups) size += static_cast<int>(groups_[g].size());
  return static_[removed] ? size : size - 1;
}

std::vector<int> RemovalScope::Rings(int removed, int rings) const {
  // Breadth first through dynamic objects, one ring per round.
  std::vector<bool> seen(static_.size(), false);
  seen.at(removed) = true;
  std::vector<int> out, frontier{removed};
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
    std::vector<int> next;
    for (int i : frontier) {
      for (int j : touch_[i]) {
        if (static_[j] || seen[j]) continue;
        seen[j] = true;
        next.push_back(j);
      }
    }
    out.insert(out.end(), next.begin(), next.end());
    frontier = std::move(next);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace supportbench
