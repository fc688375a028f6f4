// Perception report JSON.
#include "perception/report.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenes/folder_layout.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

MatchSummary SummarizeMatch(const MatchResult& match) {
  MatchSummary s;
  s.matched = static_cast<int>(match.pairs.size());
  s.true_objects = match.num_true_dynamic;
  s.matched_fraction = match.matched_fraction();
  int with_orientation = 0;
  for (const MatchPair& p : match.pairs) {
    s.mean_centre_mm += p.errors.centre_mm;
    s.mean_extent_mm += p.errors.mean_extent_mm;
    if (p.errors.orientation_deg) {
      s.mean_orientation_deg += *p.errors.orientation_deg;
      ++with_orientation;
    }
  }
  if (s.matched > 0) {
    s.mean_centre_mm /= s.matched;
    s.mean_extent_mm /= s.matched;
  }
  if (with_orientation > 0) s.mean_orientation_deg /= with_orientation;
  return s;
}

namespace {

using json = nlohmann::json;

// The pipeline's timings (seconds, per stage wall and CPU), point counts and table plane.
void AddPipelineJson(const PerceptionResult& result, json* j) {
  (*j)["seconds"] = result.seconds;
  for (const auto& [name, seconds] : result.stage_seconds) (*j)["stage_seconds"][name] = seconds;
  for (const auto& [name, seconds] : result.stage_cpu_seconds) {
    (*j)["stage_cpu_seconds"][name] = seconds;
  }
  (*j)["points"] = {{"registered", result.num_points_registered},
                    {"downsampled", result.num_points_downsampled},
                    {"above_table", result.num_points_above_table}};
  (*j)["table"] = {{"plane_found", result.table_plane.found},
                   {"plane_normal_W", Vec(result.table_plane.n_W)},
                   {"plane_offset_m", result.table_plane.offset_m},
                   {"plane_inliers", result.table_plane.inliers.size()}};
}

// One entry per segment (points, object id or null, oracle label, why dropped). *segment_of
// gets the segment index of each object of `named` (-1: none), *dropped the segments
// without an object.
json SegmentsJson(const PerceptionResult& result, const Scene& named, std::vector<int>* segment_of,
                  int* dropped) {
  segment_of->assign(named.objects.size(), -1);
  *dropped = 0;
  json segments = json::array();
  for (std::size_t s = 0; s < result.segments.size(); ++s) {
    const SegmentReport& seg = result.segments[s];
    if (seg.object_index >= 0) (*segment_of)[seg.object_index] = static_cast<int>(s);
    if (seg.object_index < 0) ++*dropped;
    json sj = {
        {"points", seg.num_points},
        {"object", seg.object_index >= 0 ? json(named.objects[seg.object_index].id) : json()}};
    if (seg.oracle_label >= 0) sj["label"] = seg.oracle_label;
    if (!seg.fit.ok) sj["dropped_because"] = seg.fit.why_not;
    segments.push_back(sj);
  }
  return segments;
}

// Adds the fit quality of perceived object object_index (inliers, rms, its segment, bottom
// extension, visible box faces) to *out; nothing for an object without a segment.
void AddFitJson(const PerceptionResult& result, const std::vector<int>& segment_of,
                int object_index, json* out) {
  const int s = segment_of[object_index];
  if (s < 0) return;
  const PrimitiveFit& fit = result.segments[s].fit;
  (*out)["inlier_fraction"] = fit.inlier_fraction;
  (*out)["rms_mm"] = 1000 * fit.rms_m;
  (*out)["segment"] = s;
  (*out)["segment_points"] = result.segments[s].num_points;
  (*out)["bottom_extension_mm"] = 1000 * fit.bottom_extension_m;
  if (fit.kind == PrimitiveKind::kBox) (*out)["visible_faces"] = fit.visible_faces;
}

// The match table: per matched pair, ids, types, errors and the perceived object's fit.
json MatchesJson(const PerceptionResult& result, const std::vector<int>& segment_of,
                 const Scene& named, const Scene& true_scene, const MatchResult& match) {
  json matches = json::array();
  for (const MatchPair& p : match.pairs) {
    const Object& t = true_scene.objects[p.true_index];
    const Object& q = named.objects[p.perceived_index];
    json mj = {{"true_id", t.id},
               {"perceived_id", q.id},
               {"true_type", ShapeTypeName(t.shape)},
               {"perceived_type", ShapeTypeName(q.shape)},
               {"centre_error_mm", p.errors.centre_mm},
               {"extent_error_mm", Vec(p.errors.extent_mm)},
               {"mean_extent_error_mm", p.errors.mean_extent_mm},
               {"orientation_error_deg",
                p.errors.orientation_deg ? json(*p.errors.orientation_deg) : json()}};
    AddFitJson(result, segment_of, p.perceived_index, &mj);
    matches.push_back(mj);
  }
  return matches;
}

// The dynamic perceived objects without a match (all of them without a match result): id,
// type, position, extents and fit.
json UnmatchedPerceivedJson(const PerceptionResult& result, const std::vector<int>& segment_of,
                            const Scene& named, const MatchResult* match) {
  const auto is_unmatched = [&](int i) {
    if (!match) return true;
    return std::find(match->unmatched_perceived.begin(), match->unmatched_perceived.end(), i) !=
           match->unmatched_perceived.end();
  };
  json unmatched_perceived = json::array();
  for (int i = 0; i < static_cast<int>(named.objects.size()); ++i) {
    const Object& q = named.objects[i];
    if (q.is_static || !is_unmatched(i)) continue;
    json uj = {{"id", q.id},
               {"type", ShapeTypeName(q.shape)},
               {"position", Vec(q.position_WB)},
               {"extents_m", Vec(ShapeExtents(q.shape))}};
    AddFitJson(result, segment_of, i, &uj);
    unmatched_perceived.push_back(uj);
  }
  return unmatched_perceived;
}

// The match's gate, counts and mean errors; with the true scene, the true table's id and
// top height (world z, metres).
void AddMatchSummaryJson(const MatchResult& match, const Scene* true_scene, json* j, json* counts) {
  const MatchSummary s = SummarizeMatch(match);
  (*j)["match_gate_mm"] = 1e3 * match.gate_m;
  (*counts)["true_objects"] = s.true_objects;
  (*counts)["matched"] = s.matched;
  (*counts)["unmatched_true"] = match.unmatched_true.size();
  (*counts)["unmatched_perceived"] = match.unmatched_perceived.size();
  (*j)["summary"] = {{"matched_fraction", s.matched_fraction},
                     {"mean_centre_error_mm", s.mean_centre_mm},
                     {"mean_extent_error_mm", s.mean_extent_mm},
                     {"mean_orientation_error_deg", s.mean_orientation_deg}};
  if (match.table_true_index >= 0 && true_scene) {
    const Object& t = true_scene->objects[match.table_true_index];
    const Eigen::Matrix3d R = t.orientation_WB.normalized().toRotationMatrix();
    const double true_top = t.position_WB.z() + (R.cwiseAbs() * (0.5 * ShapeExtents(t.shape))).z();
    (*j)["table"]["true_id"] = t.id;
    (*j)["table"]["true_top_z_m"] = true_top;
  }
}

}  // namespace

std::string PerceptionReportJson(const PerceptionResult& result, const Scene& named,
                                 const Scene* true_scene, const MatchResult* match,
                                 const std::string& scene_dir) {
  json j;
  j["format"] = "supportbench.perception_report";
  j["version"] = 2;  // 2: segmentation, match_gate_mm; stages register_downsample, merge_fragments
  j["scene_dir"] = scene_dir;
  j["scene"] = named.name;
  j["segmentation"] = SegmentationMethodName(result.segmentation);
  AddPipelineJson(result, &j);

  // Segments, the match table, unmatched objects on both sides, counts and means.
  std::vector<int> segment_of;  // segment index of each perceived object, for its fit quality
  int dropped = 0;
  j["segments"] = SegmentsJson(result, named, &segment_of, &dropped);
  json matches = json::array(), unmatched_true = json::array();
  if (match && true_scene) {
    matches = MatchesJson(result, segment_of, named, *true_scene, *match);
    for (int i : match->unmatched_true) unmatched_true.push_back(true_scene->objects[i].id);
  }
  j["matches"] = matches;
  j["unmatched_true"] = unmatched_true;
  j["unmatched_perceived"] = UnmatchedPerceivedJson(result, segment_of, named, match);
  int perceived_dynamic = 0;
  for (const Object& o : named.objects) perceived_dynamic += o.is_static ? 0 : 1;
  json counts = {{"perceived_objects", perceived_dynamic},
                 {"segments", result.segments.size()},
                 {"segments_dropped", dropped}};
  if (match) AddMatchSummaryJson(*match, true_scene, &j, &counts);
  j["counts"] = counts;
  return j.dump(2) + "\n";
}

PerceivedFolder PerceiveAndWrite(const std::string& scene_dir, const PerceptionOptions& options,
                                 const MatchOptions& match_options, const std::string& out_path) {
  namespace fs = std::filesystem;
  const std::string scene_out =
      out_path.empty() ? (fs::path(scene_dir) / kPerceivedSceneFile).string() : out_path;
  const std::string report_path =
      (fs::path(scene_out).parent_path() / kPerceptionReportFile).string();

  // Perceive from depth and cameras only; the true scene (if present) is read afterwards,
  // for matching and errors.
  PerceivedFolder out;
  out.result = PerceiveSceneDir(scene_dir, options);
  out.named = out.result.scene;
  const std::string true_path = (fs::path(scene_dir) / kSceneFile).string();
  if (InputExists(true_path)) {
    out.true_scene = ReadSceneFile(true_path);
    out.match = MatchObjects(*out.true_scene, out.result.scene, match_options);
    out.named = ApplyMatchIds(*out.true_scene, out.result.scene, *out.match);
    out.named.name = out.true_scene->name + "_perceived";
  }
  WriteSceneFile(out.named, scene_out);
  WriteFileAtomic(report_path, PerceptionReportJson(out.result, out.named,
                                                    out.true_scene ? &*out.true_scene : nullptr,
                                                    out.match ? &*out.match : nullptr, scene_dir));
  return out;
}

}  // namespace supportbench
