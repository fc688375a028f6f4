// Hungarian assignment, perceived-to-true matching and fit errors.
#include "perception/matching.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace supportbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Kuhn-Munkres with potentials for rows <= cols (all entries finite). Returns row -> col.
std::vector<int> HungarianRowsLeqCols(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(a.cols());
  // 1-based potentials u (rows), v (cols); p[j] = row matched to column j; way = path.
  std::vector<double> u(n + 1, 0), v(m + 1, 0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, kInf);
    std::vector<char> used(m + 1, 0);
    // Grow an alternating tree from row i until a free column is reached.
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    // Flip the augmenting path.
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  }
  return row_to_col;
}

// Sorted full extents.
Eigen::Vector3d Sorted(Eigen::Vector3d e) {
  std::sort(e.data(), e.data() + 3);
  return e;
}

// The 24 proper rotations mapping the coordinate axes to themselves.
std::vector<Eigen::Matrix3d> CubeRotations() {
  std::vector<Eigen::Matrix3d> out;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& perm : perms) {
    for (int s = 0; s < 8; ++s) {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for (int r = 0; r < 3; ++r) m(r, perm[r]) = (s >> r) & 1 ? -1 : 1;
      if (m.determinant() > 0) out.push_back(m);
    }
  }
  return out;
}

double AngleDeg(const Eigen::Matrix3d& R) {
  const double c = std::clamp(0.5 * (R.trace() - 1), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

bool Inside(const Object& o, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d q = o.X_WB().inverse() * p_W;
  if (const auto* box = std::get_if<Box>(&o.shape)) {
    return (q.cwiseAbs() - 0.5 * box->size).maxCoeff() <= 0;
  }
  if (const auto* cyl = std::get_if<Cylinder>(&o.shape)) {
    return std::hypot(q.x(), q.y()) <= cyl->radius && std::abs(q.z()) <= 0.5 * cyl->height;
  }
  return q.norm() <= std::get<Sphere>(o.shape).radius;
}

}  // namespace

std::vector<int> HungarianAssignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  if (rows == 0 || cols == 0) return std::vector<int>(rows, -1);
  // Forbidden (+inf) entries become a cost larger than any full assignment of finite ones.
  double max_finite = 0;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double c = cost(i, j);
      if (std::isnan(c) || c == -kInf) {
        throw std::invalid_argument("HungarianAssignment: entry (" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") is " + std::to_string(c));
      }
      if (c != kInf) max_finite = std::max(max_finite, std::abs(c));
    }
  }
  const double big = (max_finite + 1) * (std::min(rows, cols) + 1);
  Eigen::MatrixXd a = cost.unaryExpr([&](double c) { return c == kInf ? big : c; });
  // Solve with rows <= cols (transpose otherwise), then drop forbidden pairs.
  std::vector<int> row_to_col(rows, -1);
  if (rows <= cols) {
    row_to_col = HungarianRowsLeqCols(a);
  } else {
    const std::vector<int> col_to_row = HungarianRowsLeqCols(a.transpose());
    for (int j = 0; j < cols; ++j) {
      if (col_to_row[j] >= 0) row_to_col[col_to_row[j]] = j;
    }
  }
  for (int i = 0; i < rows; ++i) {
    if (row_to_col[i] >= 0 && cost(i, row_to_col[i]) == kInf) row_to_col[i] = -1;
  }
  return row_to_col;
}

Eigen::Vector3d ShapeExtents(const Shape& shape) {
  if (const auto* box = std::get_if<Box>(&shape)) return box->size;
  if (const auto* cyl = std::get_if<Cylinder>(&shape)) {
    return Eigen::Vector3d(2 * cyl->radius, 2 * cyl->radius, cyl->height);
  }
  return Eigen::Vector3d::Constant(2 * std::get<Sphere>(shape).radius);
}

FitErrors ComputeFitErrors(const Object& true_object, const Object& perceived) {
  FitErrors e;
  e.centre_mm = 1000 * (perceived.position_WB - true_object.position_WB).norm();
  e.extent_mm =
      1000 *
      (Sorted(ShapeExtents(perceived.shape)) - Sorted(ShapeExtents(true_object.shape))).cwiseAbs();
  e.mean_extent_mm = e.extent_mm.mean();
  e.same_type = true_object.shape.index() == perceived.shape.index();
  if (!e.same_type) return e;
  const Eigen::Matrix3d R_true = true_object.orientation_WB.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_perc = perceived.orientation_WB.normalized().toRotationMatrix();
  if (std::holds_alternative<Box>(perceived.shape)) {
    // Smallest angle over the box's axis-permuting symmetries.
    static const std::vector<Eigen::Matrix3d> symmetries = CubeRotations();
    double best = 180;
    for (const auto& S : symmetries)
      best = std::min(best, AngleDeg(R_true.transpose() * R_perc * S));
    e.orientation_deg = best;
  } else if (std::holds_alternative<Cylinder>(perceived.shape)) {
    // Axis direction up to sign.
    const double c = std::clamp(std::abs(R_true.col(2).dot(R_perc.col(2))), 0.0, 1.0);
    e.orientation_deg = std::acos(c) * 180.0 / M_PI;
  }
  return e;
}

MatchResult MatchObjects(const Scene& true_scene, const Scene& perceived,
                         const MatchOptions& options) {
  MatchResult result;
  result.gate_m = options.gate_m;
  std::vector<int> true_dyn, perc_dyn;
  for (int i = 0; i < static_cast<int>(true_scene.objects.size()); ++i) {
    if (!true_scene.objects[i].is_static) true_dyn.push_back(i);
  }
  for (int i = 0; i < static_cast<int>(perceived.objects.size()); ++i) {
    if (!perceived.objects[i].is_static) perc_dyn.push_back(i);
  }
  result.num_true_dynamic = static_cast<int>(true_dyn.size());
  result.num_perceived_dynamic = static_cast<int>(perc_dyn.size());

  // Centroid distances, gated by distance or mutual containment of the centroids.
  Eigen::MatrixXd cost(perc_dyn.size(), true_dyn.size());
  for (std::size_t r = 0; r < perc_dyn.size(); ++r) {
    const Object& p = perceived.objects[perc_dyn[r]];
    for (std::size_t c = 0; c < true_dyn.size(); ++c) {
      const Object& t = true_scene.objects[true_dyn[c]];
      const double d = (p.position_WB - t.position_WB).norm();
      const bool overlap =
          options.overlap_gate && Inside(t, p.position_WB) && Inside(p, t.position_WB);
      cost(r, c) = (d <= options.gate_m || overlap) ? d : kInf;
    }
  }
  const std::vector<int> assignment = HungarianAssignment(cost);
  std::vector<char> true_taken(true_dyn.size(), 0);
  for (std::size_t r = 0; r < perc_dyn.size(); ++r) {
    if (assignment[r] < 0) {
      result.unmatched_perceived.push_back(perc_dyn[r]);
      continue;
    }
    true_taken[assignment[r]] = 1;
    MatchPair pair;
    pair.true_index = true_dyn[assignment[r]];
    pair.perceived_index = perc_dyn[r];
    pair.errors = ComputeFitErrors(true_scene.objects[pair.true_index],
                                   perceived.objects[pair.perceived_index]);
    result.pairs.push_back(pair);
  }
  for (std::size_t c = 0; c < true_dyn.size(); ++c) {
    if (!true_taken[c]) result.unmatched_true.push_back(true_dyn[c]);
  }

  // The table: the largest true static object by volume.
  double best_volume = -1;
  for (int i = 0; i < static_cast<int>(true_scene.objects.size()); ++i) {
    const Object& o = true_scene.objects[i];
    if (o.is_static && ShapeVolume(o.shape) > best_volume) {
      best_volume = ShapeVolume(o.shape);
      result.table_true_index = i;
    }
  }
  return result;
}

Scene ApplyMatchIds(const Scene& true_scene, const Scene& perceived, const MatchResult& match) {
  Scene out = perceived;
  for (const MatchPair& pair : match.pairs) {
    out.objects[pair.perceived_index].id = true_scene.objects[pair.true_index].id;
  }
  int k = 0;
  for (int i : match.unmatched_perceived) out.objects[i].id = "unmatched_" + std::to_string(k++);
  if (match.table_true_index >= 0) {
    for (Object& o : out.objects) {
      if (o.is_static) {
        o.id = true_scene.objects[match.table_true_index].id;
        break;
      }
    }
  }
  // A true id could collide with an unmatched or table name only if the true scene used one.
  return out;
}

}  // namespace supportbench
