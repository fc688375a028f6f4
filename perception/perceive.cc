// The perception pipeline: depth images and cameras to a scene of fitted primitives.
#include "perception/perceive.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "core/check.h"
#include "core/enum_names.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

// A registered, downsampled point: world position, the camera that saw it, its label.
struct CloudPoint {
  Eigen::Vector3d p_W;
  int view = 0;
  std::uint32_t label = 0;
};

// Least-squares intersection of the cameras' optical axes: where the rig looks. False with
// one view or parallel axes.
bool AxesIntersection(const std::vector<RecordedCamera>& cameras, Eigen::Vector3d* c_W) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& cam : cameras) {
    const Eigen::Vector3d d = cam.view.X_WC.linear().col(2).normalized();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += P;
    b += P * cam.view.X_WC.translation();
  }
  if (cameras.size() < 2 || std::abs(A.determinant()) <= 1e-6) return false;
  *c_W = A.ldlt().solve(b);
  return true;
}

// Registration, crop and voxel-grid downsampling without a full-resolution cloud of doubles
// (allocation and page faults dominated this stage at 1 M points). Every view's valid pixels
// are back-projected to the world frame (as floats, like cloud.pcd); those within the
// workspace around c_W are keyed by their voxel; each occupied voxel gives one point at the
// mean of its points, with the first point's camera and (with labels) the most frequent
// label (ties: the smaller). Voxels are ordered by key, points within a voxel by (view,
// pixel): nothing depends on hashing. With centre_on_points, c_W is first set to the
// points' centroid (one view: no rig axes to intersect).
// Pitfall: the points are stored (BackProjectView) before they are summed. With the
// back-projection inlined into the summing loop, GCC 12 at -O3 (its SLP vectoriser) dropped
// the double -> float -> double round trip and the voxel means came out unrounded.
std::vector<CloudPoint> RegisterAndDownsample(const RenderedViews& views, bool with_labels,
                                              const PerceptionOptions& options,
                                              bool centre_on_points, Eigen::Vector3d* c_W,
                                              int* num_registered) {
  std::vector<std::vector<LabeledPoint>> view_points;
  std::size_t total = 0;
  for (std::size_t k = 0; k < views.cameras.size(); ++k) {
    view_points.push_back(BackProjectView(views.cameras[k], views.depth_mm[k],
                                          with_labels ? &views.label[k] : nullptr));
    total += view_points.back().size();
  }
  *num_registered = static_cast<int>(total);
  if (centre_on_points) {
    c_W->setZero();
    for (const auto& points : view_points) {
      for (const auto& p : points) *c_W += p.p_W.cast<double>();
    }
    if (total > 0) *c_W /= static_cast<double>(total);
  }

  // Crop, and key the kept points by voxel. 21 bits per axis (2^21 voxels of 3 mm = 6 km):
  // ample for a cropped workspace.
  const double voxel_m = options.voxel_m;
  const auto key_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3i k = (p / voxel_m).array().floor().cast<int>();
    const auto field = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffff; };
    return (field(k.x()) << 42) | (field(k.y()) << 21) | field(k.z());
  };
  struct KeyedPoint {
    std::uint64_t key;
    std::uint64_t seq;  // view << 32 | index in view: the registration order
    bool operator<(const KeyedPoint& o) const { return key != o.key ? key < o.key : seq < o.seq; }
  };
  std::vector<KeyedPoint> keyed;
  keyed.reserve(total);
  for (std::size_t k = 0; k < view_points.size(); ++k) {
    for (std::size_t i = 0; i < view_points[k].size(); ++i) {
      const Eigen::Vector3d p_W = view_points[k][i].p_W.cast<double>();
      const Eigen::Vector3d d = p_W - *c_W;
      if (std::hypot(d.x(), d.y()) <= options.workspace_radius_m &&
          std::abs(d.z()) <= options.workspace_height_m) {
        keyed.push_back({key_of(p_W), (std::uint64_t(k) << 32) | i});
      }
    }
  }
  std::sort(keyed.begin(), keyed.end());

  // One point per run of equal keys.
  std::vector<CloudPoint> out;
  std::vector<std::uint32_t> labels;
  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin;
    while (end < keyed.size() && keyed[end].key == keyed[begin].key) ++end;
    CloudPoint c;
    c.p_W.setZero();
    c.view = static_cast<int>(keyed[begin].seq >> 32);
    labels.clear();
    for (std::size_t k = begin; k < end; ++k) {
      const LabeledPoint& p = view_points[keyed[k].seq >> 32][keyed[k].seq & 0xffffffffu];
      c.p_W += p.p_W.cast<double>();
      labels.push_back(p.label);
    }
    c.p_W /= static_cast<double>(end - begin);
    std::sort(labels.begin(), labels.end());
    std::size_t best_count = 0;
    for (std::size_t k = 0; k < labels.size();) {
      std::size_t m = k;
      while (m < labels.size() && labels[m] == labels[k]) ++m;
      if (m - k > best_count) {
        best_count = m - k;
        c.label = labels[k];
      }
      k = m;
    }
    out.push_back(c);
    begin = end;
  }
  return out;
}

// Every k-th point so that at most max_points remain.
SegmentPoints Subsample(const std::vector<Eigen::Vector3d>& p_W,
                        const std::vector<Eigen::Vector3d>& n_W, const std::vector<int>& indices,
                        int max_points) {
  SegmentPoints out;
  const std::size_t stride =
      std::max<std::size_t>(1, (indices.size() + max_points - 1) / max_points);
  for (std::size_t k = 0; k < indices.size(); k += stride) {
    out.p_W.push_back(p_W[indices[k]]);
    out.n_W.push_back(n_W[indices[k]]);
  }
  return out;
}

// Pairs (a < b) of segments adjacent on a 1 cm grid: some point of each in one cell, or in
// neighbouring cells.
std::set<std::pair<int, int>> AdjacentSegments(const std::vector<Eigen::Vector3d>& p_W,
                                               const std::vector<std::vector<int>>& segments) {
  const double cell_m = 0.01;
  std::map<std::tuple<int, int, int>, std::vector<int>> cells;  // occupied cell -> segments
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    for (int i : segments[s]) {
      const Eigen::Vector3i k = (p_W[i] / cell_m).array().floor().cast<int>();
      auto& owners = cells[{k.x(), k.y(), k.z()}];
      if (owners.empty() || owners.back() != s) owners.push_back(s);
    }
  }
  std::set<std::pair<int, int>> adjacent;
  for (const auto& [key, owners] : cells) {
    const auto [x, y, z] = key;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find({x + dx, y + dy, z + dz});
          if (it == cells.end()) continue;
          for (int a : owners) {
            for (int b : it->second) {
              if (a != b) adjacent.insert({std::min(a, b), std::max(a, b)});
            }
          }
        }
      }
    }
  }
  return adjacent;
}

// Merge candidates: adjacent pairs with a fragment (fewer than merge_max_fragment_points, or
// an inlier fraction under merge_min_inlier_fraction) whose larger side has at least
// min_lccp_segment_points, smallest fragment first (stable).
std::vector<std::pair<int, int>> MergeCandidates(const std::set<std::pair<int, int>>& adjacent,
                                                 const std::vector<std::vector<int>>& segments,
                                                 const std::vector<double>& fraction,
                                                 const PerceptionOptions& options) {
  const auto is_fragment = [&](int s) {
    return static_cast<int>(segments[s].size()) < options.merge_max_fragment_points ||
           fraction[s] < options.merge_min_inlier_fraction;
  };
  std::vector<std::pair<int, int>> candidates;
  for (const auto& [a, b] : adjacent) {
    // The larger side must be a segment worth keeping: fragments do not merge among
    // themselves (that is what keeps this step cheap on hundreds of LCCP crumbs).
    const int larger = static_cast<int>(std::max(segments[a].size(), segments[b].size()));
    if ((is_fragment(a) || is_fragment(b)) && larger >= options.min_lccp_segment_points) {
      candidates.push_back({a, b});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& l, const auto& r) {
    return std::min(segments[l.first].size(), segments[l.second].size()) <
           std::min(segments[r.first].size(), segments[r.second].size());
  });
  return candidates;
}

// The state of the greedy merge pass: segments as merged so far (emptied when merged away),
// their fit inlier fractions, a union-find forest, and the fits of unions keyed by the state
// of their two segments (version: merges into a segment so far).
class FragmentMerger {
 public:
  FragmentMerger(const std::vector<Eigen::Vector3d>& p_W, const std::vector<Eigen::Vector3d>& n_W,
                 const std::vector<std::vector<int>>& segments, const PerceptionOptions& options)
      : p_W_(p_W),
        n_W_(n_W),
        options_(options),
        merged_(segments),
        fraction_(segments.size(), 0),
        root_(segments.size()),
        version_(segments.size(), 0) {
    for (std::size_t s = 0; s < root_.size(); ++s) root_[s] = static_cast<int>(s);
    // Fit quality of each segment (0 for too few points or a failed fit).
    tbb::parallel_for(0, static_cast<int>(merged_.size()), [&](int s) {
      if (static_cast<int>(merged_[s].size()) < options_.merge_min_fit_points) return;
      const PrimitiveFit fit = FitBestPrimitive(
          Subsample(p_W_, n_W_, merged_[s], options_.merge_fit_points), options_.fit);
      fraction_[s] = fit.ok ? fit.inlier_fraction : 0;
    });
  }

  const std::vector<double>& fraction() const { return fraction_; }

  // The greedy pass over candidates in order: a pair merges when the union's fit explains it
  // at least merge_min_inlier_fraction and within merge_tolerance of the parts' weighted mean
  // fraction; the larger segment stays the root. Returns the non-empty segments (call once:
  // they are moved out).
  std::vector<std::vector<int>> Run(const std::vector<std::pair<int, int>>& candidates) {
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const int a = Find(candidates[c].first), b = Find(candidates[c].second);
      if (a == b) continue;
      if (!fit_cache_.count(StateOf(a, b))) FitBatchFrom(candidates, c);
      const PrimitiveFit& fit = fit_cache_.at(StateOf(a, b));
      const double na = static_cast<double>(merged_[a].size()),
                   nb = static_cast<double>(merged_[b].size());
      const double parts = (na * fraction_[a] + nb * fraction_[b]) / (na + nb);
      if (!fit.ok || fit.inlier_fraction < options_.merge_min_inlier_fraction ||
          fit.inlier_fraction < parts - options_.merge_tolerance) {
        continue;
      }
      const int keep = na >= nb ? a : b, gone = keep == a ? b : a;
      merged_[keep] = UnionOf(a, b);
      merged_[gone].clear();
      fraction_[keep] = fit.inlier_fraction;
      root_[gone] = keep;
      ++version_[keep];
    }
    std::vector<std::vector<int>> out;
    for (auto& m : merged_) {
      if (!m.empty()) out.push_back(std::move(m));
    }
    return out;
  }

 private:
  using StateKey = std::tuple<int, int, int, int>;

  int Find(int s) {
    while (root_[s] != s) s = root_[s] = root_[root_[s]];
    return s;
  }
  StateKey StateOf(int a, int b) const { return StateKey{a, version_[a], b, version_[b]}; }
  std::vector<int> UnionOf(int a, int b) const {
    std::vector<int> both = merged_[a];
    both.insert(both.end(), merged_[b].begin(), merged_[b].end());
    return both;
  }

  // Fits the union of candidate c's roots together with the next candidates' missing fits
  // (on the segments as they stand), in parallel: two per thread, none extra on one thread.
  // A speculative fit is used only if its segments are unchanged when its turn comes, so the
  // outcome is that of the plain sequential pass.
  void FitBatchFrom(const std::vector<std::pair<int, int>>& candidates, std::size_t c) {
    const int concurrency = tbb::this_task_arena::max_concurrency();
    const std::size_t batch_size = concurrency <= 1 ? 1 : 2 * static_cast<std::size_t>(concurrency);
    std::vector<std::pair<int, int>> batch = {
        {Find(candidates[c].first), Find(candidates[c].second)}};
    for (std::size_t d = c + 1; d < candidates.size() && batch.size() < batch_size; ++d) {
      const int a2 = Find(candidates[d].first), b2 = Find(candidates[d].second);
      if (a2 != b2 && !fit_cache_.count(StateOf(a2, b2)) &&
          std::find(batch.begin(), batch.end(), std::make_pair(a2, b2)) == batch.end()) {
        batch.push_back({a2, b2});
      }
    }
    std::vector<PrimitiveFit> fits(batch.size());
    tbb::parallel_for(std::size_t{0}, batch.size(), [&](std::size_t k) {
      fits[k] = FitBestPrimitive(Subsample(p_W_, n_W_, UnionOf(batch[k].first, batch[k].second),
                                           options_.merge_fit_points),
                                 options_.fit);
    });
    for (std::size_t k = 0; k < batch.size(); ++k) {
      fit_cache_[StateOf(batch[k].first, batch[k].second)] = std::move(fits[k]);
    }
  }

  const std::vector<Eigen::Vector3d>& p_W_;
  const std::vector<Eigen::Vector3d>& n_W_;
  const PerceptionOptions& options_;
  std::vector<std::vector<int>> merged_;
  std::vector<double> fraction_;
  std::vector<int> root_, version_;
  std::map<StateKey, PrimitiveFit> fit_cache_;
};

// Over-segmentation repair: a fragment (small, or badly fitted) merges into an adjacent
// segment when one primitive explains the union about as well as the parts. Adjacency:
// points of both within one cell of a 1 cm grid. One greedy pass, smallest fragments first.
std::vector<std::vector<int>> MergeFragments(const std::vector<Eigen::Vector3d>& p_W,
                                             const std::vector<Eigen::Vector3d>& n_W,
                                             const std::vector<std::vector<int>>& segments,
                                             const PerceptionOptions& options) {
  if (segments.size() < 2) return segments;
  const std::set<std::pair<int, int>> adjacent = AdjacentSegments(p_W, segments);
  FragmentMerger merger(p_W, n_W, segments, options);
  return merger.Run(MergeCandidates(adjacent, segments, merger.fraction(), options));
}

}  // namespace

// The names of SegmentationMethod, one table both ways (core/enum_names.h).
constexpr EnumNames<SegmentationMethod, 2> kSegmentationMethodNames{
    "segmentation method",
    {{{SegmentationMethod::kPcl, "pcl"}, {SegmentationMethod::kOracle, "oracle"}}}};

SegmentationMethod ParseSegmentationMethod(const std::string& name) {
  return kSegmentationMethodNames.Parse(name);
}

const char* SegmentationMethodName(SegmentationMethod method) {
  return kSegmentationMethodNames.Name(method);
}

void PerceptionOptions::Validate() const {
  const auto positive = [](double value, const char* field) {
    ThrowUnless(value > 0 && std::isfinite(value), field, "finite and > 0", value);
  };
  positive(voxel_m, "PerceptionOptions.voxel_m");
  positive(workspace_radius_m, "PerceptionOptions.workspace_radius_m");
  positive(workspace_height_m, "PerceptionOptions.workspace_height_m");
  positive(normal_radius_m, "PerceptionOptions.normal_radius_m");
  positive(table_threshold_m, "PerceptionOptions.table_threshold_m");
  positive(table_max_tilt_deg, "PerceptionOptions.table_max_tilt_deg");
  positive(table_clearance_m, "PerceptionOptions.table_clearance_m");
  positive(max_object_height_m, "PerceptionOptions.max_object_height_m");
  positive(table_thickness_m, "PerceptionOptions.table_thickness_m");
  positive(default_table_extent_m, "PerceptionOptions.default_table_extent_m");
  positive(cluster_tolerance_m, "PerceptionOptions.cluster_tolerance_m");
  positive(density_kg_m3, "PerceptionOptions.density_kg_m3");
  positive(fit.distance_threshold_m, "PerceptionOptions.fit.distance_threshold_m");
  positive(fit.score_threshold_m, "PerceptionOptions.fit.score_threshold_m");
  ThrowUnless(max_fit_points >= 100, "PerceptionOptions.max_fit_points", ">= 100", max_fit_points);
  ThrowUnless(threads >= 0, "PerceptionOptions.threads", ">= 0 (0: all cores)", threads);
  ThrowUnless(min_segment_points >= 10, "PerceptionOptions.min_segment_points", ">= 10",
              min_segment_points);
}

namespace {

// Wall and process CPU time per pipeline stage, appended to a result's stage lists.
class StageClock {
 public:
  StageClock(std::chrono::steady_clock::time_point start, PerceptionResult* result)
      : lap_(start), cpu_lap_(std::clock()), result_(result) {}

  // Records the time since the previous Stage (or the start) under `name`.
  void Stage(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t cpu_now = std::clock();
    result_->stage_seconds.emplace_back(name, std::chrono::duration<double>(now - lap_).count());
    result_->stage_cpu_seconds.emplace_back(name, double(cpu_now - cpu_lap_) / CLOCKS_PER_SEC);
    lap_ = now;
    cpu_lap_ = cpu_now;
  }

 private:
  std::chrono::steady_clock::time_point lap_;
  std::clock_t cpu_lap_;
  PerceptionResult* result_;
};

// Throws std::invalid_argument naming the scene unless every camera has a depth image (and,
// for the oracle, a label image).
void CheckViewCounts(const RenderedViews& views, bool oracle, const std::string& scene_name) {
  if (views.depth_mm.size() != views.cameras.size() ||
      (oracle && views.label.size() != views.cameras.size())) {
    throw std::invalid_argument(scene_name + ": " + std::to_string(views.cameras.size()) +
                                " cameras but " + std::to_string(views.depth_mm.size()) +
                                " depth and " + std::to_string(views.label.size()) +
                                " label images" + (oracle ? " (oracle needs labels)" : ""));
  }
}

// The table's in-plane axes (u_W along world x projected, v_W = n_W x u_W) and the region of
// its points in those axes, in metres.
struct TableRegion {
  Eigen::Vector3d n_W, u_W, v_W;
  double u_lo_m = 0, u_hi_m = 0, v_lo_m = 0, v_hi_m = 0;
};

// Completes *table: without a found plane, a horizontal one at the points' 2 % height
// quantile stands in. Then the region: the 0.2-99.8 % quantiles of the inliers in (u, v)
// with >= 100 inliers, else a square of default_table_extent_m centred below c_W.
TableRegion TableRegionOf(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& up_W,
                          const Eigen::Vector3d& c_W, const PerceptionOptions& options,
                          PlaneFit* table) {
  if (!table->found) {
    std::vector<double> z(p_W.size());
    for (std::size_t i = 0; i < p_W.size(); ++i) z[i] = p_W[i].z();
    table->n_W = up_W;
    table->offset_m = Quantile(z, 0.02);
  }
  TableRegion r;
  r.n_W = table->n_W;
  r.u_W = (Eigen::Vector3d::UnitX() - r.n_W.x() * r.n_W).normalized();
  r.v_W = r.n_W.cross(r.u_W);
  r.u_lo_m = r.u_W.dot(c_W) - 0.5 * options.default_table_extent_m;
  r.u_hi_m = r.u_lo_m + options.default_table_extent_m;
  r.v_lo_m = r.v_W.dot(c_W) - 0.5 * options.default_table_extent_m;
  r.v_hi_m = r.v_lo_m + options.default_table_extent_m;
  if (table->inliers.size() >= 100) {
    std::vector<double> us, vs;
    for (int i : table->inliers) {
      us.push_back(r.u_W.dot(p_W[i]));
      vs.push_back(r.v_W.dot(p_W[i]));
    }
    r.u_lo_m = Quantile(us, 0.002);
    r.u_hi_m = Quantile(us, 0.998);
    r.v_lo_m = Quantile(vs, 0.002);
    r.v_hi_m = Quantile(vs, 0.998);
  }
  return r;
}

// Indices of the points standing above the table region (higher than table_clearance_m, at
// most max_object_height_m, within table_margin_m of the region): not the table, nothing
// beside it.
std::vector<int> PointsAboveTable(const std::vector<Eigen::Vector3d>& p_W, const PlaneFit& table,
                                  const TableRegion& region, const PerceptionOptions& options) {
  std::vector<int> above;
  const double margin_m = options.table_margin_m;
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    const double h = table.Height(p_W[i]);
    const double u = region.u_W.dot(p_W[i]), v = region.v_W.dot(p_W[i]);
    if (h > options.table_clearance_m && h <= options.max_object_height_m &&
        u >= region.u_lo_m - margin_m && u <= region.u_hi_m + margin_m &&
        v >= region.v_lo_m - margin_m && v <= region.v_hi_m + margin_m) {
      above.push_back(static_cast<int>(i));
    }
  }
  return above;
}

// Oracle segments: the points of `above` (indices into cloud) grouped by non-zero label, in
// label order, as indices into `above`; *labels gets each segment's label.
std::vector<std::vector<int>> OracleSegments(const std::vector<CloudPoint>& cloud,
                                             const std::vector<int>& above,
                                             std::vector<int>* labels) {
  std::map<std::uint32_t, std::vector<int>> by_label;
  for (std::size_t i = 0; i < above.size(); ++i) {
    const std::uint32_t label = cloud[above[i]].label;
    if (label != 0) by_label[label].push_back(static_cast<int>(i));
  }
  std::vector<std::vector<int>> segments;
  for (auto& [label, indices] : by_label) {
    segments.push_back(std::move(indices));
    labels->push_back(static_cast<int>(label));
  }
  return segments;
}

// One segment's report: its largest Euclidean component (indices into q_W) gets one
// primitive fitted by RANSAC on at most max_fit_points of its points (every k-th), scored on
// the same subset; segments or components under min_points are dropped with a why_not.
SegmentReport FitSegment(const std::vector<int>& segment, int oracle_label,
                         const std::vector<Eigen::Vector3d>& q_W,
                         const std::vector<Eigen::Vector3d>& m_W, int min_points,
                         const PerceptionOptions& options) {
  SegmentReport report;
  report.oracle_label = oracle_label;
  std::vector<Eigen::Vector3d> seg_p;
  for (int i : segment) seg_p.push_back(q_W[i]);
  // Too small already: no need to look for its components.
  const auto components = static_cast<int>(seg_p.size()) < min_points
                              ? std::vector<std::vector<int>>{}
                              : EuclideanClusters(seg_p, options.cluster_tolerance_m, 1);
  // The largest component, as indices into q_W.
  std::vector<int> kept;
  if (!components.empty()) {
    for (int i : components.front()) kept.push_back(segment[i]);
  }
  report.num_points = static_cast<int>(components.empty() ? seg_p.size() : kept.size());
  if (static_cast<int>(kept.size()) < min_points) {
    report.fit.why_not = "segment has " + std::to_string(report.num_points) + " points (< " +
                         std::to_string(min_points) + ")";
    return report;
  }
  report.fit = FitBestPrimitive(Subsample(q_W, m_W, kept, options.max_fit_points), options.fit);
  return report;
}

// The successful fits of the segment reports, in segment order; *fit_segment gets the
// index of each one's segment.
std::vector<PrimitiveFit> SuccessfulFits(const std::vector<SegmentReport>& segments,
                                         std::vector<int>* fit_segment) {
  std::vector<PrimitiveFit> fits;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (!segments[s].fit.ok) continue;
    fits.push_back(segments[s].fit);
    fit_segment->push_back(static_cast<int>(s));
  }
  return fits;
}

// The perceived scene: a static table box (u x v region, table_thickness_m thick) whose top
// is the table plane, then one object "p<f>" per fit with density_kg_m3. Each fit's segment
// report (fit_segment[f]) gets the final fit and its object's index.
void BuildPerceivedScene(const PlaneFit& table, const TableRegion& region,
                         const std::vector<PrimitiveFit>& fits, const std::vector<int>& fit_segment,
                         const PerceptionOptions& options, const std::string& scene_name,
                         PerceptionResult* result) {
  Scene& scene = result->scene;
  scene.name = scene_name;
  scene.gravity_W = Eigen::Vector3d(0, 0, -9.81);
  Object table_object;
  table_object.id = "table";
  table_object.is_static = true;
  table_object.friction = kDefaultFriction;
  table_object.shape = Box{Eigen::Vector3d(std::max(region.u_hi_m - region.u_lo_m, 0.01),
                                           std::max(region.v_hi_m - region.v_lo_m, 0.01),
                                           options.table_thickness_m)};
  Eigen::Matrix3d R_WT;
  R_WT << region.u_W, region.v_W, region.n_W;
  table_object.orientation_WB = Eigen::Quaterniond(R_WT).normalized();
  table_object.position_WB = 0.5 * (region.u_lo_m + region.u_hi_m) * region.u_W +
                             0.5 * (region.v_lo_m + region.v_hi_m) * region.v_W +
                             (table.offset_m - 0.5 * options.table_thickness_m) * region.n_W;
  scene.objects.push_back(table_object);
  for (std::size_t f = 0; f < fits.size(); ++f) {
    Object o;
    o.id = "p" + std::to_string(f);
    o.shape = fits[f].shape;
    o.position_WB = fits[f].position_WB;
    o.orientation_WB = fits[f].orientation_WB.normalized();
    o.mass_kg = options.density_kg_m3 * ShapeVolume(o.shape);
    o.friction = kDefaultFriction;
    result->segments[fit_segment[f]].fit = fits[f];
    result->segments[fit_segment[f]].object_index = static_cast<int>(scene.objects.size());
    scene.objects.push_back(o);
  }
}

// The pipeline inside the caller's TBB arena: register and downsample the views, find the
// table, keep the points above it, segment them, fit one primitive per segment, extend
// hidden bottoms, and build the scene. Throws std::invalid_argument on missing images.
PerceptionResult PerceiveInArena(const RenderedViews& views, const PerceptionOptions& options,
                                 const std::string& scene_name) {
  const auto start = std::chrono::steady_clock::now();
  const bool oracle = options.segmentation == SegmentationMethod::kOracle;
  CheckViewCounts(views, oracle, scene_name);
  PerceptionResult result;
  result.segmentation = options.segmentation;
  StageClock clock(start, &result);
  const Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();

  // Where the rig looks (with one view: the centroid of its points), then registration,
  // crop to the workspace around it, and downsampling.
  Eigen::Vector3d c_W = Eigen::Vector3d::Zero();
  const bool rig_axes = AxesIntersection(views.cameras, &c_W);
  const std::vector<CloudPoint> cloud =
      RegisterAndDownsample(views, oracle, options, !rig_axes, &c_W, &result.num_points_registered);
  result.num_points_downsampled = static_cast<int>(cloud.size());
  clock.Stage("register_downsample");
  std::vector<Eigen::Vector3d> p_W(cloud.size()), p_WView(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    p_W[i] = cloud[i].p_W;
    p_WView[i] = views.cameras[cloud[i].view].view.X_WC.translation();
  }

  // The table: the largest plane facing up, and the region of its points.
  result.table_plane =
      FitSupportPlane(p_W, up_W, options.table_max_tilt_deg, options.table_threshold_m, 1000, 100);
  PlaneFit& table = result.table_plane;
  clock.Stage("table_plane");
  const TableRegion region = TableRegionOf(p_W, up_W, c_W, options, &table);

  // Points above the table (q_W) with their cameras and normals (m_W).
  const std::vector<int> above = PointsAboveTable(p_W, table, region, options);
  result.num_points_above_table = static_cast<int>(above.size());
  std::vector<Eigen::Vector3d> q_W(above.size()), q_WView(above.size());
  for (std::size_t i = 0; i < above.size(); ++i) {
    q_W[i] = p_W[above[i]];
    q_WView[i] = p_WView[above[i]];
  }
  const std::vector<Eigen::Vector3d> m_W = EstimateNormals(q_W, q_WView, options.normal_radius_m);
  clock.Stage("normals");

  // Segments: label groups (oracle) or LCCP with fragment merging.
  std::vector<std::vector<int>> segments;
  std::vector<int> segment_labels;
  if (oracle) {
    segments = OracleSegments(cloud, above, &segment_labels);
  } else {
    segments = SegmentLccp(q_W, m_W, options.lccp);
    clock.Stage("segmentation");
    if (options.merge_fragments) segments = MergeFragments(q_W, m_W, segments, options);
    clock.Stage("merge_fragments");
    segment_labels.assign(segments.size(), -1);
  }
  if (oracle) clock.Stage("segmentation");

  // Fit one primitive per segment, segments in parallel (each fit depends on its segment
  // only, so the result is the same for any thread count).
  const int min_points =
      oracle ? options.min_segment_points
             : std::max(options.min_segment_points, options.min_lccp_segment_points);
  result.segments.resize(segments.size());
  tbb::parallel_for(std::size_t{0}, segments.size(), [&](std::size_t s) {
    result.segments[s] = FitSegment(segments[s], segment_labels[s], q_W, m_W, min_points, options);
  });
  std::vector<int> fit_segment;
  std::vector<PrimitiveFit> fits = SuccessfulFits(result.segments, &fit_segment);
  clock.Stage("fitting");

  // Hidden bottoms reach down to the table or the object below; then the scene.
  ExtendHiddenBottoms(SupportPlane{table.n_W, table.offset_m}, options.extension, &fits);
  BuildPerceivedScene(table, region, fits, fit_segment, options, scene_name, &result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

PerceptionResult Perceive(const RenderedViews& views, const PerceptionOptions& options,
                          const std::string& scene_name) {
  options.Validate();
  // Normals, fragment fits and segment fits run on `threads` threads (0: all cores); the
  // result does not depend on the count.
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  return arena.execute([&] { return PerceiveInArena(views, options, scene_name); });
}

PerceptionResult PerceiveSceneDir(const std::string& scene_dir, const PerceptionOptions& options) {
  options.Validate();
  const RenderedViews views =
      ReadRenderedViews(scene_dir, options.segmentation == SegmentationMethod::kOracle);
  std::string name = std::filesystem::path(scene_dir).lexically_normal().filename().string();
  if (name.empty())
    name = std::filesystem::path(scene_dir).lexically_normal().parent_path().filename().string();
  return Perceive(views, options, name);
}

}  // namespace supportbench
