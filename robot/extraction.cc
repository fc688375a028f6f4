#include "robot/extraction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/contacts.h"
#include "robot/manipulation_geometry.h"
#include "robot/push_direction.h"
#include "robot/raise_direction.h"

namespace supportbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
// How deep T may press into what it touches before a sweep counts it as a hit (as the Plan
// stage's sweeps: resting contact is not a collision, penetration is), and the sweep's step.
constexpr double kTouchInset_m = 0.001;
constexpr double kSweepStep_m = 0.005;
// A lift's slide: along the table (horizontal) first, then rising by these angles (degrees),
// which lifts a T that rests tilted on its support off it as it leaves S.
const double kSlideRises_deg[] = {0.0, 20.0, 40.0};
// Below this horizontal distance between S's and T's centres "away from S" has no direction.
constexpr double kNoAway_m = 0.005;

bool Contains(const std::vector<int>& v, int j) {
  return std::find(v.begin(), v.end(), j) != v.end();
}

// What T's sweeps are checked against: every object but T and those riding on it, at zero
// margin when within approach_clearance_m of T at rest (what T touches or nearly does), at
// that margin otherwise.
struct SweepObstacles {
  std::vector<int> index;
  std::vector<double> margin_m;
};
SweepObstacles Obstacles(const Scene& scene, int target, const std::vector<int>& rides_on_T,
                         double clearance_m) {
  SweepObstacles out;
  const Object& T = scene.objects[target];
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == target || Contains(rides_on_T, j)) continue;
    const Object& o = scene.objects[j];
    const bool near = WithinDistance(T.shape, T.X_WB(), o.shape, o.X_WB(), clearance_m);
    out.index.push_back(j);
    out.margin_m.push_back(near ? 0.0 : clearance_m);
  }
  return out;
}

// The first obstacle that T (shrunk by kTouchInset_m) meets at pose X_WT, or -1.
int HitAt(const Scene& scene, const Shape& swept, const Eigen::Isometry3d& X_WT,
          const SweepObstacles& obstacles) {
  const double r_T = ShapeBoundingRadius(swept);
  for (std::size_t i = 0; i < obstacles.index.size(); ++i) {
    const Object& o = scene.objects[obstacles.index[i]];
    const double m = obstacles.margin_m[i];
    if ((o.position_WB - X_WT.translation()).norm() > r_T + ShapeBoundingRadius(o.shape) + m) {
      continue;
    }
    if (WithinDistance(swept, X_WT, o.shape, o.X_WB(), m)) return obstacles.index[i];
  }
  return -1;
}

// The first movable obstacle that T (shrunk by kTouchInset_m) at pose X_WT bears on, or -1:
// lowered by twice the inset, T meets it (what T rests on there, or lies on). A slide that
// keeps T on such an object drags it along by friction (the hand carries T sideways, not off
// it), as the table, static, is not.
int BearsOn(const Scene& scene, const Shape& swept, const Eigen::Isometry3d& X_WT,
            const SweepObstacles& obstacles) {
  Eigen::Isometry3d X = X_WT;
  X.translation().z() -= 2 * kTouchInset_m;
  const double r_T = ShapeBoundingRadius(swept);
  for (int j : obstacles.index) {
    const Object& o = scene.objects[j];
    if (o.is_static) continue;
    if ((o.position_WB - X.translation()).norm() > r_T + ShapeBoundingRadius(o.shape)) continue;
    if (WithinDistance(swept, X, o.shape, o.X_WB(), 0.0)) return j;
  }
  return -1;
}

// The first obstacle T meets moved from X_WT along motion_W (every kSweepStep_m, the start
// excluded), or -1.
int SweepHit(const Scene& scene, const Shape& swept, const Eigen::Isometry3d& X_WT,
             const Eigen::Vector3d& motion_W, const SweepObstacles& obstacles) {
  const int n = std::max(1, static_cast<int>(std::ceil(motion_W.norm() / kSweepStep_m)));
  for (int k = 1; k <= n; ++k) {
    Eigen::Isometry3d X = X_WT;
    X.translation() += motion_W * (static_cast<double>(k) / n);
    if (const int j = HitAt(scene, swept, X, obstacles); j >= 0) return j;
  }
  return -1;
}

// The first clear raise of T from X_WT (RaiseDirections' order, as LiftRaise tries them), with
// its name; none when every raise meets an obstacle (*straight_up_hit: what the raise straight
// up meets).
std::optional<std::pair<Eigen::Vector3d, std::string>> ClearRaise(
    const Scene& scene, const Shape& swept, const Eigen::Isometry3d& X_WT,
    const SweepObstacles& obstacles, double lift_height_m, int* straight_up_hit) {
  for (const RaiseDirection& r : RaiseDirections()) {
    const Eigen::Vector3d& u = r.u_W;
    const int hit = SweepHit(scene, swept, X_WT, lift_height_m / u.z() * u, obstacles);
    if (hit < 0) return std::make_pair(u, r.name);
    if (u.z() == 1.0) *straight_up_hit = hit;
  }
  return std::nullopt;
}

// The 16 push directions, most away from S first (by their component along the horizontal
// way from S's centre to T's; PushDirectionsFrom(0)'s order on ties and when S sits on T's
// centre), with that component (0 for all when there is no such way).
std::vector<std::pair<PushDirection, double>> AwayFromS(const Object& T, const Object& S) {
  Eigen::Vector3d away = T.position_WB - S.position_WB;
  away.z() = 0;
  const bool has_way = away.norm() >= kNoAway_m;
  if (has_way) away.normalize();
  std::vector<std::pair<PushDirection, double>> out;
  for (const PushDirection& d : PushDirectionsFrom(0)) {
    out.push_back({d, has_way ? d.d_W.dot(away) : 0.0});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second + 1e-9; });
  return out;
}

std::string Metres3(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", v);
  return text;
}

// The upward normal of a box T's faces when T lies tilted (its body axis nearest to +z, more
// than 0.5 degrees off it); none for other shapes and level boxes.
std::optional<Eigen::Vector3d> TiltedFaceNormal(const Object& T) {
  if (!std::holds_alternative<Box>(T.shape)) return std::nullopt;
  const Eigen::Matrix3d R = T.X_WB().linear();
  Eigen::Vector3d n = R.col(0);
  for (int i = 1; i < 3; ++i) {
    if (std::abs(R.col(i).z()) > std::abs(n.z())) n = R.col(i);
  }
  if (n.z() < 0) n = -n;
  if (n.z() > std::cos(0.5 * kPi / 180)) return std::nullopt;
  return n;
}

// One slide of T along unit u_W (5 mm steps up to kMaxSlide_m) to the first pose whose raise
// is clear: its displacement and raise (none when a step meets an obstacle or no raise clears),
// what stopped its first step, what the last raise tried met, and the first movable object T
// bears on at a step of the slide (BearsOn; -1: none), which the slide would drag.
struct SlideEnd {
  Eigen::Vector3d slide_W;    // T's displacement along the slide
  Eigen::Vector3d raise_u_W;  // the clear raise's direction there
  std::string raise_name;     // how that raise is named (ClearRaise)
};
struct Slide {
  std::optional<SlideEnd> found;
  double length_m = 0;
  int stopped_at_once = -1, raise_hit = -1, drags = -1;
};
Slide SlideOut(const Scene& scene, const Shape& swept, const Eigen::Isometry3d& X_WT,
               const Eigen::Vector3d& u_W, const SweepObstacles& obstacles,
               const ManipulationOptions& options) {
  Slide out;
  const int steps = static_cast<int>(std::round(kMaxSlide_m / kSweepStep_m));
  for (int k = 1; k <= steps; ++k) {
    Eigen::Isometry3d X = X_WT;
    X.translation() += u_W * (k * kSweepStep_m);
    if (const int j = HitAt(scene, swept, X, obstacles); j >= 0) {
      if (k == 1) out.stopped_at_once = j;
      return out;
    }
    if (out.drags < 0) out.drags = BearsOn(scene, swept, X, obstacles);
    const auto raise =
        ClearRaise(scene, swept, X, obstacles, options.lift_height_m, &out.raise_hit);
    if (!raise) continue;
    out.found = SlideEnd{u_W * (k * kSweepStep_m), raise->first, raise->second};
    out.length_m = k * kSweepStep_m;
    out.raise_hit = -1;
    return out;
  }
  return out;
}

// A lift's extractions: in T's face plane when T lies tilted, then at each rise (kSlideRises_deg,
// horizontal first) and in each direction (AwayFromS order) the shortest clear slide after which
// a raise is clear (SlideOut), at most `max` of them; slides during which T bears on a movable
// object (which the slide would drag along) come after those that leave it.
std::vector<Extraction> LiftExtractions(const Scene& scene, const ManipulationTask& task, int S,
                                        const SweepObstacles& obstacles,
                                        const ManipulationOptions& options, int max,
                                        std::string* why) {
  std::vector<Extraction> out, dragging;
  const Object& T = scene.objects[task.target];
  const Shape swept = ShrunkBy(T.shape, kTouchInset_m);
  // Why directions failed: what stopped the slide at once, and what the last raise met.
  std::map<std::string, int> stopped, raise_met;
  // The slide modes in order: along the plane of a tilted box T's faces (what it rests on,
  // when it lies tilted on a support), then horizontal, then rising.
  const std::optional<Eigen::Vector3d> n_T = TiltedFaceNormal(T);
  std::vector<std::pair<double, std::string>> modes;  // rise (deg; NaN: in T's plane), name
  if (n_T) {
    const double tilt = std::acos(std::min(1.0, n_T->z())) * 180 / kPi;
    modes.push_back({std::nan(""), " along T's faces (tilted " +
                                       std::to_string(static_cast<int>(std::round(tilt))) +
                                       " deg)"});
  }
  for (double rise_deg : kSlideRises_deg) {
    modes.push_back(
        {rise_deg, rise_deg > 0 ? " rising " + std::to_string(static_cast<int>(rise_deg)) + " deg"
                                : std::string()});
  }
  for (const auto& [rise_deg, mode_name] : modes) {
    const double rise = rise_deg * kPi / 180;
    for (const auto& [d, away] : AwayFromS(T, scene.objects[S])) {
      if (static_cast<int>(out.size()) >= max) break;
      const Eigen::Vector3d u =
          std::isnan(rise_deg)
              ? Eigen::Vector3d((d.d_W - d.d_W.dot(*n_T) * *n_T).normalized())
              : Eigen::Vector3d(std::cos(rise) * d.d_W + std::sin(rise) * Eigen::Vector3d::UnitZ());
      const Slide slide = SlideOut(scene, swept, T.X_WB(), u, obstacles, options);
      if (slide.stopped_at_once >= 0) ++stopped[scene.objects[slide.stopped_at_once].id];
      if (slide.raise_hit >= 0) ++raise_met[scene.objects[slide.raise_hit].id];
      if (!slide.found) continue;
      Extraction e;
      e.action = ActionType::kLift;
      e.slide_W = slide.found->slide_W;
      e.raise_u_W = slide.found->raise_u_W;
      e.name = "slid " + Metres3(slide.length_m) + " m toward " + d.name + mode_name +
               (slide.drags >= 0 ? ", bearing on " + scene.objects[slide.drags].id : "") +
               ", then " + slide.found->raise_name + " (T out from under the held " +
               scene.objects[S].id + ")";
      (slide.drags >= 0 ? dragging : out).push_back(std::move(e));
    }
  }
  for (Extraction& e : dragging) out.push_back(std::move(e));
  if (static_cast<int>(out.size()) > max) out.resize(max);
  if (out.empty() && why) {
    auto list = [](const std::map<std::string, int>& m) {
      std::string text;
      for (const auto& [id, n] : m)
        text += (text.empty() ? "" : ", ") + id + " " + std::to_string(n);
      return text.empty() ? std::string("none") : text;
    };
    *why = "no slide of " + T.id +
           " clears its raise (directions stopped at once by: " + list(stopped) +
           "; raised after the longest slide, straight up meets: " + list(raise_met) + ")";
  }
  return out;
}

// A push's extractions: the other directions (AwayFromS order, none toward S) whose push
// sweep is clear with S held and that have a palm contact clear of the heap, at most `max`.
std::vector<Extraction> PushExtractions(const Scene& scene, const ManipulationTask& task, int S,
                                        const std::vector<int>& rides_on_T,
                                        const ManipulationOptions& options, int max,
                                        std::string* why) {
  std::vector<Extraction> out;
  const Object& T = scene.objects[task.target];
  const Eigen::Vector3d d0 = HorizontalDirection(task.direction_W);
  std::map<std::string, int> hits;
  int no_contact = 0, tried = 0;
  for (const auto& [d, away] : AwayFromS(T, scene.objects[S])) {
    if (static_cast<int>(out.size()) >= max) break;
    if (away < -1e-9 || d.d_W.dot(d0) > 1 - 1e-9) continue;
    ++tried;
    ManipulationTask other = task;
    other.direction_W = d.d_W;
    // T's sweep clear of everything that does not ride on it, and a palm contact clear of
    // the heap (none where S covers the face the palm would push).
    if (const int j = PushSweepObstacle(scene, other, rides_on_T, options); j >= 0) {
      ++hits[scene.objects[j].id];
      continue;
    }
    if (!ActingPathClear(scene, other, options, rides_on_T)) {
      ++no_contact;
      continue;
    }
    Extraction e;
    e.action = ActionType::kPush;
    e.push_W = d.d_W;
    const double az = std::atan2(d0.y(), d0.x()) * 180 / kPi;
    e.name = "pushed toward " + d.name + " instead of " + PushDirectionName(az) +
             " (T away from the held " + scene.objects[S].id + ")";
    out.push_back(std::move(e));
  }
  if (out.empty() && why) {
    std::string text;
    for (const auto& [id, n] : hits)
      text += (text.empty() ? "" : ", ") + id + " " + std::to_string(n);
    *why = "no push of " + T.id + " away from " + scene.objects[S].id + " (" +
           std::to_string(tried) + " directions: " + std::to_string(no_contact) +
           " without a clear palm contact; T would hit: " + (text.empty() ? "none" : text) + ")";
  }
  return out;
}

}  // namespace

bool HeldSRefuses(const Scene& scene, const ManipulationTask& task, int S,
                  const std::vector<int>& rides_on_T, const ManipulationOptions& options) {
  if (S < 0 || S == task.target) return false;
  std::vector<int> with_S = rides_on_T;
  if (!Contains(with_S, S)) with_S.push_back(S);
  if (task.action == ActionType::kPush) {
    return PushSweepObstacle(scene, task, rides_on_T, options) >= 0 &&
           PushSweepObstacle(scene, task, with_S, options) < 0;
  }
  return LiftSweepObstacle(scene, task, rides_on_T, options) >= 0 &&
         LiftSweepObstacle(scene, task, with_S, options) < 0;
}

std::vector<Extraction> FindExtractions(const Scene& scene, const ManipulationTask& task, int S,
                                        const std::vector<int>& rides_on_T,
                                        const ManipulationOptions& options, int max,
                                        std::string* why) {
  if (S < 0 || S == task.target || Contains(rides_on_T, S) || max <= 0) return {};
  if (task.action == ActionType::kPush) {
    return PushExtractions(scene, task, S, rides_on_T, options, max, why);
  }
  const SweepObstacles obstacles =
      Obstacles(scene, task.target, rides_on_T, options.approach_clearance_m);
  return LiftExtractions(scene, task, S, obstacles, options, max, why);
}

std::optional<Extraction> FindExtraction(const Scene& scene, const ManipulationTask& task, int S,
                                         const std::vector<int>& rides_on_T,
                                         const ManipulationOptions& options) {
  std::vector<Extraction> all = FindExtractions(scene, task, S, rides_on_T, options, 1);
  if (all.empty()) return std::nullopt;
  return std::move(all.front());
}

std::vector<Eigen::Vector3d> ExtractionVia_W(const Extraction& e) {
  if (e.action == ActionType::kPush) return {};
  return {e.slide_W};
}

std::vector<ActingCandidate> FollowExtraction(std::vector<ActingCandidate> candidates,
                                              const Extraction& e,
                                              const ManipulationOptions& options) {
  const std::vector<Eigen::Vector3d> via_W = ExtractionVia_W(e);
  for (ActingCandidate& c : candidates) {
    if (const std::size_t raise = c.name.find(", raised "); raise != std::string::npos) {
      c.name.erase(raise);
    }
    c.name += ", " + e.name;
    // Through the slide's end (a lift's only via pose), then raised lift_height_m along the
    // raise direction.
    c.p_via.clear();
    for (const Eigen::Vector3d& d_W : via_W) {
      Eigen::Isometry3d via = c.p_T;
      via.translation() += d_W;
      c.p_via.push_back(via);
    }
    c.p_end = c.p_via.empty() ? c.p_T : c.p_via.back();
    c.p_end.translation() += options.lift_height_m / e.raise_u_W.z() * e.raise_u_W;
  }
  return candidates;
}

}  // namespace supportbench
