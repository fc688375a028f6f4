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

// Over-segmentation repair: a fragment (small, or badly fitted) merges into an adjacent
// segment when one primitive explains the union about as well as the parts. Adjacency:
// points of both within one cell of a 1 cm grid. One greedy pass, smallest fragments first.
std::vector<std::vector<int>> MergeFragments(const std::vector<Eigen::Vector3d>& p_W,
                                             const std::vector<Eigen::Vector3d>& n_W,
                                             const std::vector<std::vector<int>>& segments,
                                             const PerceptionOptions& options) {
  const int n = static_cast<int>(segments.size());
  if (n < 2) return segments;
  // Occupied 1 cm cells per segment, then adjacent pairs (shared or neighbouring cells).
  const double cell = 0.01;
  std::map<std::tuple<int, int, int>, std::vector<int>> cells;
  for (int s = 0; s < n; ++s) {
    for (int i : segments[s]) {
      const Eigen::Vector3i k = (p_W[i] / cell).array().floor().cast<int>();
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
  // Fit quality of each segment (0 for too few points).
  std::vector<std::vector<int>> merged = segments;
  std::vector<double> fraction(n, 0);
  tbb::parallel_for(0, n, [&](int s) {
    if (static_cast<int>(merged[s].size()) < options.merge_min_fit_points) return;
    const PrimitiveFit fit =
        FitBestPrimitive(Subsample(p_W, n_W, merged[s], options.merge_fit_points), options.fit);
    fraction[s] = fit.ok ? fit.inlier_fraction : 0;
  });
  // Candidates: pairs with a fragment, smallest fragment first.
  std::vector<std::pair<int, int>> candidates;
  for (const auto& [a, b] : adjacent) {
    const bool fragment_a =
        static_cast<int>(segments[a].size()) < options.merge_max_fragment_points ||
        fraction[a] < options.merge_min_inlier_fraction;
    const bool fragment_b =
        static_cast<int>(segments[b].size()) < options.merge_max_fragment_points ||
        fraction[b] < options.merge_min_inlier_fraction;
    // The larger side must be a segment worth keeping: fragments do not merge among
    // themselves (that is what keeps this step cheap on hundreds of LCCP crumbs).
    const int larger = static_cast<int>(std::max(segments[a].size(), segments[b].size()));
    if ((fragment_a || fragment_b) && larger >= options.min_lccp_segment_points) {
      candidates.push_back({a, b});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& l, const auto& r) {
    return std::min(segments[l.first].size(), segments[l.second].size()) <
           std::min(segments[r.first].size(), segments[r.second].size());
  });
  std::vector<int> root(n), version(n, 0);  // version: merges into the segment so far
  for (int s = 0; s < n; ++s) root[s] = s;
  const auto find = [&](int s) {
    while (root[s] != s) s = root[s] = root[root[s]];
    return s;
  };
  // The fit of the union of segments a then b in their current state, keyed by that state:
  // the greedy pass below is sequential, but a missing fit is computed together with the
  // next candidates' (on the segments as they stand), in parallel. A speculative fit is used
  // only if its segments are unchanged when its turn comes, so the outcome is that of the
  // plain sequential pass.
  using StateKey = std::tuple<int, int, int, int>;
  std::map<StateKey, PrimitiveFit> fit_cache;
  const auto state_of = [&](int a, int b) { return StateKey{a, version[a], b, version[b]}; };
  const auto union_of = [&](int a, int b) {
    std::vector<int> both = merged[a];
    both.insert(both.end(), merged[b].begin(), merged[b].end());
    return both;
  };
  // Two speculative fits per thread; none on one thread (it would only waste the time).
  const int concurrency = tbb::this_task_arena::max_concurrency();
  const std::size_t batch_size = concurrency <= 1 ? 1 : 2 * static_cast<std::size_t>(concurrency);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const int a = find(candidates[c].first), b = find(candidates[c].second);
    if (a == b) continue;
    if (!fit_cache.count(state_of(a, b))) {
      std::vector<std::pair<int, int>> batch = {{a, b}};
      for (std::size_t d = c + 1; d < candidates.size() && batch.size() < batch_size; ++d) {
        const int a2 = find(candidates[d].first), b2 = find(candidates[d].second);
        if (a2 != b2 && !fit_cache.count(state_of(a2, b2)) &&
            std::find(batch.begin(), batch.end(), std::make_pair(a2, b2)) == batch.end()) {
          batch.push_back({a2, b2});
        }
      }
      std::vector<PrimitiveFit> fits(batch.size());
      tbb::parallel_for(std::size_t{0}, batch.size(), [&](std::size_t k) {
        fits[k] = FitBestPrimitive(Subsample(p_W, n_W, union_of(batch[k].first, batch[k].second),
                                             options.merge_fit_points),
                                   options.fit);
      });
      for (std::size_t k = 0; k < batch.size(); ++k) {
        fit_cache[state_of(batch[k].first, batch[k].second)] = std::move(fits[k]);
      }
    }
    const PrimitiveFit& fit = fit_cache.at(state_of(a, b));
    const double na = static_cast<double>(merged[a].size()),
                 nb = static_cast<double>(merged[b].size());
    const double parts = (na * fraction[a] + nb * fraction[b]) / (na + nb);
    if (!fit.ok || fit.inlier_fraction < options.merge_min_inlier_fraction ||
        fit.inlier_fraction < parts - options.merge_tolerance) {
      continue;
    }
    // Keep the larger segment as the root.
    const int keep = na >= nb ? a : b, gone = keep == a ? b : a;
    merged[keep] = union_of(a, b);
    merged[gone].clear();
    fraction[keep] = fit.inlier_fraction;
    root[gone] = keep;
    ++version[keep];
  }
  std::vector<std::vector<int>> out;
  for (auto& m : merged) {
    if (!m.empty()) out.push_back(std::move(m));
  }
  return out;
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

PerceptionResult PerceiveInArena(const RenderedViews& views, const PerceptionOptions& options,
                                 const std::string& scene_name) {
  const auto start = std::chrono::steady_clock::now();
  const bool oracle = options.segmentation == SegmentationMethod::kOracle;
  if (views.depth_mm.size() != views.cameras.size() ||
      (oracle && views.label.size() != views.cameras.size())) {
    throw std::invalid_argument(scene_name + ": " + std::to_string(views.cameras.size()) +
                                " cameras but " + std::to_string(views.depth_mm.size()) +
                                " depth and " + std::to_string(views.label.size()) +
                                " label images" + (oracle ? " (oracle needs labels)" : ""));
  }
  PerceptionResult result;
  result.segmentation = options.segmentation;
  auto lap = start;
  std::clock_t cpu_lap = std::clock();
  const auto stage = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t cpu_now = std::clock();
    result.stage_seconds.emplace_back(name, std::chrono::duration<double>(now - lap).count());
    result.stage_cpu_seconds.emplace_back(name, double(cpu_now - cpu_lap) / CLOCKS_PER_SEC);
    lap = now;
    cpu_lap = cpu_now;
  };
  const Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();

  // Where the rig looks (with one view: the centroid of its points), then registration,
  // crop to the workspace around it, and downsampling.
  Eigen::Vector3d c_W = Eigen::Vector3d::Zero();
  const bool rig_axes = AxesIntersection(views.cameras, &c_W);
  const std::vector<CloudPoint> cloud =
      RegisterAndDownsample(views, oracle, options, !rig_axes, &c_W, &result.num_points_registered);
  result.num_points_downsampled = static_cast<int>(cloud.size());
  stage("register_downsample");
  std::vector<Eigen::Vector3d> p_W(cloud.size()), p_WView(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    p_W[i] = cloud[i].p_W;
    p_WView[i] = views.cameras[cloud[i].view].view.X_WC.translation();
  }

  // The table: the largest plane facing up. Without one, a horizontal plane at the 2 %
  // height quantile stands in.
  result.table_plane =
      FitSupportPlane(p_W, up_W, options.table_max_tilt_deg, options.table_threshold_m, 1000, 100);
  PlaneFit& table = result.table_plane;
  stage("table_plane");
  if (!table.found) {
    std::vector<double> z(p_W.size());
    for (std::size_t i = 0; i < p_W.size(); ++i) z[i] = p_W[i].z();
    table.n_W = up_W;
    table.offset_m = Quantile(z, 0.02);
  }
  // In-plane axes of the table (u along world x projected) and the table points' region.
  const Eigen::Vector3d n_W = table.n_W;
  const Eigen::Vector3d u_W = (Eigen::Vector3d::UnitX() - n_W.x() * n_W).normalized();
  const Eigen::Vector3d v_W = n_W.cross(u_W);
  double u_lo = u_W.dot(c_W) - 0.5 * options.default_table_extent_m;
  double u_hi = u_lo + options.default_table_extent_m;
  double v_lo = v_W.dot(c_W) - 0.5 * options.default_table_extent_m;
  double v_hi = v_lo + options.default_table_extent_m;
  if (table.inliers.size() >= 100) {
    std::vector<double> us, vs;
    for (int i : table.inliers) {
      us.push_back(u_W.dot(p_W[i]));
      vs.push_back(v_W.dot(p_W[i]));
    }
    u_lo = Quantile(us, 0.002);
    u_hi = Quantile(us, 0.998);
    v_lo = Quantile(vs, 0.002);
    v_hi = Quantile(vs, 0.998);
  }

  // Points standing above the table region (not the table, nothing beside it).
  std::vector<int> above;
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    const double h = table.Height(p_W[i]);
    const double u = u_W.dot(p_W[i]), v = v_W.dot(p_W[i]);
    if (h > options.table_clearance_m && h <= options.max_object_height_m &&
        u >= u_lo - options.table_margin_m && u <= u_hi + options.table_margin_m &&
        v >= v_lo - options.table_margin_m && v <= v_hi + options.table_margin_m) {
      above.push_back(static_cast<int>(i));
    }
  }
  result.num_points_above_table = static_cast<int>(above.size());
  std::vector<Eigen::Vector3d> q_W(above.size()), m_W(above.size()), q_WView(above.size());
  for (std::size_t i = 0; i < above.size(); ++i) {
    q_W[i] = p_W[above[i]];
    q_WView[i] = p_WView[above[i]];
  }
  m_W = EstimateNormals(q_W, q_WView, options.normal_radius_m);
  stage("normals");

  // Segments: label groups (oracle) or LCCP; each keeps its largest connected component.
  std::vector<std::vector<int>> segments;
  std::vector<int> segment_labels;
  if (oracle) {
    std::map<std::uint32_t, std::vector<int>> by_label;
    for (std::size_t i = 0; i < above.size(); ++i) {
      const std::uint32_t label = cloud[above[i]].label;
      if (label != 0) by_label[label].push_back(static_cast<int>(i));
    }
    for (auto& [label, indices] : by_label) {
      segments.push_back(std::move(indices));
      segment_labels.push_back(static_cast<int>(label));
    }
  } else {
    segments = SegmentLccp(q_W, m_W, options.lccp);
    stage("segmentation");
    if (options.merge_fragments) segments = MergeFragments(q_W, m_W, segments, options);
    stage("merge_fragments");
    segment_labels.assign(segments.size(), -1);
  }
  if (oracle) stage("segmentation");

  // Fit one primitive per segment, segments in parallel (each fit depends on its segment
  // only, so the result is the same for any thread count).
  const int min_points =
      oracle ? options.min_segment_points
             : std::max(options.min_segment_points, options.min_lccp_segment_points);
  result.segments.resize(segments.size());
  tbb::parallel_for(std::size_t{0}, segments.size(), [&](std::size_t s) {
    SegmentReport& report = result.segments[s];
    report.oracle_label = segment_labels[s];
    std::vector<Eigen::Vector3d> seg_p;
    for (int i : segments[s]) seg_p.push_back(q_W[i]);
    // Too small already: no need to look for its components.
    const auto components = static_cast<int>(seg_p.size()) < min_points
                                ? std::vector<std::vector<int>>{}
                                : EuclideanClusters(seg_p, options.cluster_tolerance_m, 1);
    // The largest component, as indices into q_W.
    std::vector<int> kept;
    if (!components.empty()) {
      for (int i : components.front()) kept.push_back(segments[s][i]);
    }
    report.num_points = static_cast<int>(components.empty() ? seg_p.size() : kept.size());
    if (static_cast<int>(kept.size()) < min_points) {
      report.fit.why_not = "segment has " + std::to_string(report.num_points) + " points (< " +
                           std::to_string(min_points) + ")";
      return;
    }
    // RANSAC on at most max_fit_points (every k-th point), scored on the same subset.
    const SegmentPoints points = Subsample(q_W, m_W, kept, options.max_fit_points);
    report.fit = FitBestPrimitive(points, options.fit);
  });
  std::vector<PrimitiveFit> fits;
  std::vector<int> fit_segment;
  for (std::size_t s = 0; s < result.segments.size(); ++s) {
    if (!result.segments[s].fit.ok) continue;
    fits.push_back(result.segments[s].fit);
    fit_segment.push_back(static_cast<int>(s));
  }

  stage("fitting");

  // Hidden bottoms reach down to the table or the object below.
  ExtendHiddenBottoms(SupportPlane{table.n_W, table.offset_m}, options.extension, &fits);

  // The scene: a static table box whose top is the plane, then the fitted objects.
  Scene& scene = result.scene;
  scene.name = scene_name;
  scene.gravity_W = Eigen::Vector3d(0, 0, -9.81);
  Object table_object;
  table_object.id = "table";
  table_object.is_static = true;
  table_object.friction = kDefaultFriction;
  table_object.shape = Box{Eigen::Vector3d(std::max(u_hi - u_lo, 0.01), std::max(v_hi - v_lo, 0.01),
                                           options.table_thickness_m)};
  Eigen::Matrix3d R_WT;
  R_WT << u_W, v_W, n_W;
  table_object.orientation_WB = Eigen::Quaterniond(R_WT).normalized();
  table_object.position_WB = 0.5 * (u_lo + u_hi) * u_W + 0.5 * (v_lo + v_hi) * v_W +
                             (table.offset_m - 0.5 * options.table_thickness_m) * n_W;
  scene.objects.push_back(table_object);
  for (std::size_t f = 0; f < fits.size(); ++f) {
    Object o;
    o.id = "p" + std::to_string(f);
    o.shape = fits[f].shape;
    o.position_WB = fits[f].position_WB;
    o.orientation_WB = fits[f].orientation_WB.normalized();
    o.mass_kg = options.density_kg_m3 * ShapeVolume(o.shape);
    o.friction = kDefaultFriction;
    result.segments[fit_segment[f]].fit = fits[f];
    result.segments[fit_segment[f]].object_index = static_cast<int>(scene.objects.size());
    scene.objects.push_back(o);
  }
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
