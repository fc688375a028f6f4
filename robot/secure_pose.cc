#include "robot/secure_pose.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "core/check.h"
#include "core/contacts.h"
#include "robot/manipulation_geometry.h"
#include "robot/safe_manipulation.h"

namespace supportbench {
namespace {

using namespace manipulation;  // NOLINT: the shared palm and extent helpers
using Vec2 = Eigen::Vector2d;
using Polygon = Polygon2;
constexpr double kPi = 3.14159265358979323846;

// The object's vertical projection onto the table plane (core/ud.h; gravity is -z_W here).
Polygon Footprint(const Object& o) { return ProjectToGround(o, Eigen::Vector3d(0, 0, -1), 48); }

// Corners and edge samples of the hand's footprint (palm up or palm down, fingers along f).
Polygon HandFootprint(const Vec2& c, const Vec2& f) {
  const Vec2 s(-f.y(), f.x());
  Polygon out;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      out.push_back(c + f * (kHandHalfLength_m * i / 2.0) + s * (kHandHalfWidth_m * j / 2.0));
    }
  }
  return out;
}

// Whether the hand (palm up, fingers f, palm at height z) centred at c stays clear of every
// object but S by clearance_m; z_top raises the checked band (vertical descents).
bool HandClearUnder(const Scene& scene, int secured, const Vec2& c, const Vec2& f, double z,
                    double z_top, const SecurePoseConfig& cfg) {
  const Polygon hand_foot = HandFootprint(c, f);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == secured) continue;
    const Object& o = scene.objects[j];
    if (MaxZ(o) + cfg.clearance_m < z - kHandThickness_m || MinZ(o) - cfg.clearance_m > z_top) {
      continue;
    }
    const Polygon foot = Footprint(o);
    for (const Vec2& p : hand_foot) {
      if (Inside(foot, p, cfg.clearance_m)) return false;
    }
  }
  return true;
}

// Grid centroids over S's footprint: of the whole, of the part the supporters cover, and the
// number of grid points in each.
struct Coverage {
  Vec2 sum_all = Vec2::Zero(), sum_cov = Vec2::Zero();
  int n_all = 0, n_cov = 0;
};

Coverage CoverageOf(const SupportOfS& a, double grid_step_m) {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vec2& p : a.foot_S) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  Coverage out;
  for (double x = x0 + grid_step_m / 2; x < x1; x += grid_step_m) {
    for (double y = y0 + grid_step_m / 2; y < y1; y += grid_step_m) {
      const Vec2 p(x, y);
      if (!Inside(a.foot_S, p)) continue;
      out.sum_all += p, ++out.n_all;
      bool covered = false;
      for (const Polygon& f : a.supporters) covered = covered || Inside(f, p);
      if (covered) out.sum_cov += p, ++out.n_cov;
    }
  }
  return out;
}

// The palm centre under S's overhang for fingers along f: as far out along u (s_star from the
// covered centroid) as the hand fits inside S's footprint (whose farthest point along u is
// s_far), but clear of the supporters' edge; the lateral offset of S's centroid from the
// covered centroid is kept.
struct PalmUnderS {
  Vec2 p = Vec2::Zero();
  double s_star = 0, s_far = 0;
};

PalmUnderS PalmUnder(const SupportOfS& a, const Vec2& f, const SecurePoseConfig& cfg) {
  const Vec2& u = a.u;
  // The hand's half extent along u.
  const double h_u = std::abs(f.dot(u)) * kHandHalfLength_m +
                     std::abs(f.x() * u.y() - f.y() * u.x()) * kHandHalfWidth_m;
  PalmUnderS out;
  double s_edge = -1e9;
  out.s_far = -1e9;
  for (const Vec2& p : a.foot_S) out.s_far = std::max(out.s_far, (p - a.c_cov).dot(u));
  for (const Polygon& f_sup : a.supporters) {
    for (const Vec2& p : f_sup) {
      if (Inside(a.foot_S, p, cfg.edge_margin_m)) s_edge = std::max(s_edge, (p - a.c_cov).dot(u));
    }
  }
  if (s_edge < -1e8) s_edge = 0;
  out.s_star = std::max(out.s_far - h_u - cfg.edge_margin_m, s_edge + h_u + cfg.edge_margin_m);
  const Vec2 lateral = (a.c_S - a.c_cov) - (a.c_S - a.c_cov).dot(u) * u;
  out.p = a.c_cov + lateral + out.s_star * u;
  return out;
}

// The approach points of a palm under S at p_palm (height z_palm, fingers f): per direction
// (from the robot, beyond the overhang, from the securing hand's side), the end of a clear
// slide out along it until the hand clears S's footprint, if the descent there is clear too.
std::vector<Eigen::Vector3d> ApproachesUnder(const Scene& scene, int secured, const SupportOfS& a,
                                             const Vec2& p_palm, double z_palm, const Vec2& f,
                                             Hand hand, const ManipulationOptions& options) {
  const SecurePoseConfig& cfg = options.secure;
  const Eigen::Vector3d back_W = -(options.X_WB.linear() * Eigen::Vector3d::UnitX());
  const Eigen::Vector3d side_W =
      options.X_WB.linear() * Eigen::Vector3d::UnitY() * (hand == Hand::kLeft ? 1.0 : -1.0);
  std::vector<Eigen::Vector3d> out;
  for (const Vec2& v : {Vec2(back_W.x(), back_W.y()).normalized(), a.u,
                        Vec2(side_W.x(), side_W.y()).normalized()}) {
    bool ok = true;
    double t = 0;
    for (; t < cfg.approach_max_m && ok; t += cfg.approach_step_m) {
      const Vec2 c = p_palm + t * v;
      ok = HandClearUnder(scene, secured, c, f, z_palm, z_palm, cfg);
      bool outside = true;
      for (const Vec2& p : HandFootprint(c, f)) {
        outside = outside && !Inside(a.foot_S, p, cfg.approach_outside_m);
      }
      if (outside) break;
    }
    const Vec2 end = p_palm + t * v;
    if (ok && t < cfg.approach_max_m &&
        HandClearUnder(scene, secured, end, f, z_palm, options.ready_height_m, cfg)) {
      out.emplace_back(end.x(), end.y(), z_palm);
    }
  }
  return out;
}

// Whether the hand box at palm pose X_WP comes within margin_m of S.
bool HandWithin(const Object& S, const Eigen::Isometry3d& X_WP, double margin_m) {
  static const Shape hand =
      Box{Eigen::Vector3d(2 * kHandHalfLength_m, 2 * kHandHalfWidth_m, kHandThickness_m)};
  return WithinDistance(hand, HandBoxPose(X_WP), S.shape, S.X_WB(), margin_m);
}

// The first travel along the closing direction n (2 mm steps up to t_max, then bisected to
// 0.1 mm) at which the hand box comes within margin_m of S; t_max + 1 when it never does.
double FirstWithin(const Object& S, const Eigen::Isometry3d& X_WP, const Eigen::Vector3d& n,
                   double t_max, double margin_m) {
  auto within = [&](double t) {
    Eigen::Isometry3d X = X_WP;
    X.translation() += t * n;
    return HandWithin(S, X, margin_m);
  };
  for (double hi = 0; hi <= t_max + 1e-12; hi += 0.002) {
    if (!within(hi)) continue;
    double lo = std::max(0.0, hi - 0.002);
    while (hi - lo > 1e-4) {
      const double mid = 0.5 * (lo + hi);
      (within(mid) ? hi : lo) = mid;
    }
    return lo;
  }
  return t_max + 1;
}

// The pose with its grasp: the palm closed along its normal (towards S) by secure_gap_m -
// grasp_gap_m, as for a face it stands square to, but no farther than where the hand box
// first comes within grasp_gap_m of S (the hand meets S there) and at least until it lies
// within kGraspReach_m of S, wherever on the palm it meets S: a leaning S's surface may lie
// farther in than its extent at the palm's height, and the grip holds S where the hand meets
// it, up to 1 cm off (robot/execute.h Run::Grasp). The search goes up to secure_gap_m +
// kCloseBeyond_m of travel; a hand that meets nothing on the way closes by the plain travel.
constexpr double kGraspReach_m = 0.005;
constexpr double kCloseBeyond_m = 0.05;
// How far from S a closed hand still holds it (robot/execute.cc kGripRelease_m: the grip
// releases a grip point farther than this off S's surface).
constexpr double kGripReach_m = 0.01;
SecurePose GraspOf(SecurePose p, const Object& S, int secured, const ManipulationOptions& options,
                   const Eigen::Vector3d& n) {
  p.secured = secured;
  const double t_max = options.secure_gap_m + kCloseBeyond_m;
  double t = options.secure_gap_m - options.grasp_gap_m;
  const double t_meet = FirstWithin(S, p.X_WP, n, t_max, options.grasp_gap_m);
  if (t_meet <= t_max) {
    // At least to within reach; past the meeting point (beyond the search's 0.1 mm) never.
    t = std::max(t, std::min(FirstWithin(S, p.X_WP, n, t_max, kGraspReach_m), t_meet));
    if (t > t_meet + 1e-4) t = t_meet;
  }
  p.X_WP_grasp = p.X_WP;
  p.X_WP_grasp.translation() += t * n;
  return p;
}

// The edge-on brace at one place beside S: the Beside pose `beside` (palm facing S on the tip
// side u) turned 90 degrees about its fingers, so that the hand's side face, 3 cm thick and
// 14 cm long, lies where the palm face was, secure_gap_m off S, and the hand reaches back its
// 9 cm width along u; the palm faces down where the fingers are not vertical. Its lowest point
// at least beside_floor_m above the table; one approach beside_approach_m farther out along u.
SecurePose EdgeOn(const Object& S, const SecurePose& beside, const Eigen::Vector2d& u,
                  const ManipulationOptions& options) {
  const Eigen::Vector3d u3(u.x(), u.y(), 0);
  const Eigen::Vector3d f = beside.X_WP.linear().col(0);
  // The hand's width axis y_P along u or against it, whichever turns the palm down.
  Eigen::Vector3d y = u3;
  if (f.cross(y).z() > 1e-9) y = -u3;
  const Eigen::Vector3d z = f.cross(y);
  // The side face toward S where the palm face was (at S's centre height): the box centre
  // half a width out from it.
  Eigen::Vector3d c = beside.X_WP.translation() + kHandHalfWidth_m * u3;
  const double half_height_m = std::abs(f.z()) * kHandHalfLength_m +
                               std::abs(y.z()) * kHandHalfWidth_m +
                               std::abs(z.z()) * kHandThickness_m / 2;
  c.z() = std::max(S.position_WB.z(), half_height_m + options.secure.beside_floor_m);
  SecurePose out;
  out.X_WP.linear().col(0) = f;
  out.X_WP.linear().col(1) = y;
  out.X_WP.linear().col(2) = z;
  out.X_WP.translation() = c + z * (kHandThickness_m / 2);
  out.approaches_W = {out.X_WP.translation() + options.secure.beside_approach_m * u3};
  out.how = beside.how == "beside" ? "edge-on" : "edge-on, off centre";
  return out;
}

}  // namespace

SecurePose WithGrasp(SecurePose pose, const Object& S, int secured,
                     const ManipulationOptions& options) {
  const Eigen::Vector3d n = pose.X_WP.linear().col(2);
  return GraspOf(std::move(pose), S, secured, options, n);
}

std::vector<SecurePose> EdgeOnCandidates(const Scene& scene, int secured, int target,
                                         const std::vector<double>& yaws_rad,
                                         const ManipulationOptions& options) {
  const SupportOfS a = AnalyseSupport(scene, secured, target, options.secure);
  const Object& S = scene.objects[secured];
  const Eigen::Vector3d toward_S(-a.u.x(), -a.u.y(), 0);
  std::vector<SecurePose> out;
  // A brace whose closed hand does not come within kGraspReach_m of S (the side face passes
  // S's end, or S's side lies deeper than the closing reaches) braces nothing: left out.
  auto add = [&](const SecurePose& beside) {
    SecurePose p = GraspOf(EdgeOn(S, beside, a.u, options), S, secured, options, toward_S);
    if (HandWithin(S, p.X_WP_grasp, kGraspReach_m + 1e-4)) out.push_back(std::move(p));
  };
  // Centred first, at every yaw; then off centre along S's side, at every yaw.
  for (double yaw : yaws_rad) add(Beside(S, a.u, yaw, options));
  for (double yaw : yaws_rad) {
    for (const SecurePose& b : BesideOffsets(S, a.u, yaw, options)) add(b);
  }
  return out;
}

void SecurePoseConfig::Validate() const {
  const std::pair<const char*, double> fields[] = {
      {"supporter_band_m", supporter_band_m},
      {"grid_step_m", grid_step_m},
      {"balanced_m", balanced_m},
      {"edge_margin_m", edge_margin_m},
      {"clearance_m", clearance_m},
      {"approach_step_m", approach_step_m},
      {"approach_max_m", approach_max_m},
      {"approach_outside_m", approach_outside_m},
      {"beside_floor_m", beside_floor_m},
      {"beside_approach_m", beside_approach_m},
      {"lean_deg", lean_deg},
      {"min_uncovered_fraction", min_uncovered_fraction}};
  for (const auto& [name, v] : fields) {
    ThrowUnless(v > 0 && std::isfinite(v), std::string("SecurePoseConfig: ") + name,
                "finite and > 0", v);
  }
}

SupportOfS AnalyseSupport(const Scene& scene, int secured, int target, const SecurePoseConfig& c) {
  const Object& S = scene.objects[secured];
  SupportOfS out;
  out.foot_S = Footprint(S);
  out.z_bottom_S = MinZ(S);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == secured || j == target) continue;
    const double top = MaxZ(scene.objects[j]);
    if (std::abs(top - out.z_bottom_S) < c.supporter_band_m) {
      out.supporters.push_back(Footprint(scene.objects[j]));
    }
  }
  const Coverage cov = CoverageOf(out, c.grid_step_m);
  out.c_S = cov.n_all ? Vec2(cov.sum_all / cov.n_all) : Vec2(S.position_WB.x(), S.position_WB.y());
  const Vec2 p_T(scene.objects[target].position_WB.x(), scene.objects[target].position_WB.y());
  out.uncovered_fraction = cov.n_all ? 1.0 - static_cast<double>(cov.n_cov) / cov.n_all : 0.0;
  Vec2 u = cov.n_cov ? Vec2(out.c_S - cov.sum_cov / cov.n_cov) : Vec2(out.c_S - p_T);
  if (u.norm() < c.balanced_m) u = out.c_S - p_T;
  if (u.norm() < 1e-6) u = Vec2(0, 1);
  out.u = u.normalized();
  out.c_cov = cov.n_cov ? Vec2(cov.sum_cov / cov.n_cov) : out.c_S;
  return out;
}

std::optional<SecurePose> UnderOverhang(const Scene& scene, int secured, const SupportOfS& a,
                                        Hand hand, double finger_yaw_rad,
                                        const ManipulationOptions& options) {
  const SecurePoseConfig& cfg = options.secure;
  // Palm up, fingers at the requested yaw.
  const Eigen::Vector3d f3 = Yaw(finger_yaw_rad);
  const Vec2 f(f3.x(), f3.y());
  const PalmUnderS palm = PalmUnder(a, f, cfg);
  const Vec2& p_palm = palm.p;
  const double z_palm = a.z_bottom_S - options.secure_gap_m;
  const bool room = a.uncovered_fraction > cfg.min_uncovered_fraction &&
                    palm.s_star <= palm.s_far && Inside(a.foot_S, p_palm) &&
                    HandClearUnder(scene, secured, p_palm, f, z_palm, z_palm, cfg);
  if (!room) return std::nullopt;
  SecurePose out;
  out.X_WP =
      PalmFrame(Eigen::Vector3d(p_palm.x(), p_palm.y(), z_palm), Eigen::Vector3d::UnitZ(), f3);
  out.how = "under the overhang";
  out.approaches_W = ApproachesUnder(scene, secured, a, p_palm, z_palm, f, hand, options);
  if (out.approaches_W.empty()) return std::nullopt;
  return out;
}

SecurePose Beside(const Object& S, const Vec2& u, double finger_yaw_rad,
                  const ManipulationOptions& options) {
  const Eigen::Vector3d u3(u.x(), u.y(), 0);
  const double reach = Extent(S, u3) + options.secure_gap_m;
  // The hand's half height with its fingers turned by the yaw about the horizontal normal.
  const double half_height_m = std::abs(std::cos(finger_yaw_rad)) * kHandHalfWidth_m +
                               std::abs(std::sin(finger_yaw_rad)) * kHandHalfLength_m;
  const double z = std::max(S.position_WB.z(), half_height_m + options.secure.beside_floor_m);
  const Eigen::Vector3d p = Eigen::Vector3d(S.position_WB.x(), S.position_WB.y(), z) + reach * u3;
  SecurePose out;
  out.X_WP = PalmFrame(p, -u3, Fingers(-u3, finger_yaw_rad));
  out.approaches_W = {p + options.secure.beside_approach_m * u3};
  out.how = "beside";
  return out;
}

SecurePose TopGrasp(const Object& S, double finger_yaw_rad, const ManipulationOptions& options) {
  // A box's face whose outward normal points most upward; else S's top point, palm level.
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d p_face_W(S.position_WB.x(), S.position_WB.y(), MaxZ(S));
  if (const Box* box = std::get_if<Box>(&S.shape)) {
    const Eigen::Matrix3d R_WB = S.orientation_WB.toRotationMatrix();
    int axis = 0;
    double sign = 1, best_z = -2;
    for (int i = 0; i < 3; ++i) {
      for (double sg : {1.0, -1.0}) {
        if (sg * R_WB(2, i) > best_z) best_z = sg * R_WB(2, i), axis = i, sign = sg;
      }
    }
    n_W = sign * R_WB.col(axis);
    p_face_W = S.position_WB + n_W * (box->size[axis] / 2);
  }
  // Palm down on that face's centre, secure_gap_m off it; the approach out along the normal.
  const Eigen::Vector3d p_W = p_face_W + options.secure_gap_m * n_W;
  SecurePose out;
  out.X_WP = PalmFrame(p_W, -n_W, Yaw(finger_yaw_rad));
  out.approaches_W = {p_W + options.secure.beside_approach_m * n_W};
  out.how = "on top";
  return out;
}

std::optional<SecurePose> OnTop(const Object& S, double finger_yaw_rad,
                                const ManipulationOptions& options) {
  if (!std::holds_alternative<Box>(S.shape)) return std::nullopt;
  SecurePose top = TopGrasp(S, finger_yaw_rad, options);
  const double n_z = -top.X_WP.linear().col(2).z();
  const double tilt_deg = std::acos(std::clamp(n_z, -1.0, 1.0)) * 180.0 / kPi;
  if (tilt_deg <= options.secure.lean_deg) return std::nullopt;
  return top;
}

std::vector<SecurePose> TopGraspOffsets(const Object& S, double finger_yaw_rad,
                                        const ManipulationOptions& options) {
  std::vector<SecurePose> out;
  const Box* box = std::get_if<Box>(&S.shape);
  if (!box) return out;
  const SecurePose centre = TopGrasp(S, finger_yaw_rad, options);
  const Eigen::Vector3d n_W = -centre.X_WP.linear().col(2);
  const Eigen::Matrix3d R_WB = S.orientation_WB.toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    // The face's two in-plane axes (the third is its normal).
    if (std::abs(R_WB.col(i).dot(n_W)) > 0.5) continue;
    for (double sign : {1.0, -1.0}) {
      SecurePose p = centre;
      const Eigen::Vector3d shift = sign * box->size[i] / 4 * R_WB.col(i);
      p.X_WP.translation() += shift;
      for (Eigen::Vector3d& a : p.approaches_W) a += shift;
      p.how = "on top, off centre";
      out.push_back(std::move(p));
    }
  }
  return out;
}

std::vector<SecurePose> BesideOffsets(const Object& S, const Vec2& u, double finger_yaw_rad,
                                      const ManipulationOptions& options) {
  std::vector<SecurePose> out;
  const SecurePose centre = Beside(S, u, finger_yaw_rad, options);
  const Eigen::Vector3d t(-u.y(), u.x(), 0);
  for (double sign : {1.0, -1.0}) {
    // S's extent from its origin that way.
    const double reach = Extent(S, sign * t);
    for (double fraction : {0.25, 0.5}) {
      const double shift = fraction * reach;
      if (shift < 0.01) continue;
      SecurePose p = centre;
      p.X_WP.translation() += sign * shift * t;
      for (Eigen::Vector3d& a : p.approaches_W) a += sign * shift * t;
      p.how = "beside, off centre";
      out.push_back(std::move(p));
    }
  }
  return out;
}

SecurePose CalculateSecurePose(const Scene& scene, int secured, int target, Hand hand,
                               double finger_yaw_rad, const ManipulationOptions& options) {
  const SupportOfS a = AnalyseSupport(scene, secured, target, options.secure);
  SecurePose out;
  if (auto top = OnTop(scene.objects[secured], finger_yaw_rad, options)) {
    out = std::move(*top);
  } else if (auto under = UnderOverhang(scene, secured, a, hand, finger_yaw_rad, options)) {
    out = std::move(*under);
  } else {
    out = Beside(scene.objects[secured], a.u, finger_yaw_rad, options);
  }
  return WithGrasp(std::move(out), scene.objects[secured], secured, options);
}

std::vector<SecurePose> SecurePoseCandidates(const Scene& scene, int secured, int target, Hand hand,
                                             const std::vector<double>& yaws_rad,
                                             const ManipulationOptions& options) {
  const SupportOfS a = AnalyseSupport(scene, secured, target, options.secure);
  const Object& S = scene.objects[secured];
  std::vector<SecurePose> out;
  for (double yaw : yaws_rad) {
    // The rule's pose, then the other grasps that are not it.
    const SecurePose rule = CalculateSecurePose(scene, secured, target, hand, yaw, options);
    std::vector<SecurePose> alternatives;
    alternatives.push_back(TopGrasp(S, yaw, options));
    if (auto under = UnderOverhang(scene, secured, a, hand, yaw, options)) {
      alternatives.push_back(std::move(*under));
    }
    alternatives.push_back(Beside(S, a.u, yaw, options));
    out.push_back(rule);
    for (SecurePose& p : alternatives) {
      if (p.how != rule.how) out.push_back(WithGrasp(std::move(p), S, secured, options));
    }
  }
  // For reach, after all of those: on S's top face off its centre (where T or a neighbour
  // may stand on the centre), then beside S on its other three sides.
  for (double yaw : yaws_rad) {
    for (SecurePose& p : TopGraspOffsets(S, yaw, options)) {
      out.push_back(WithGrasp(std::move(p), S, secured, options));
    }
  }
  const Vec2 u_perp(-a.u.y(), a.u.x());
  for (double yaw : yaws_rad) {
    for (const Vec2& side : {Vec2(-a.u), u_perp, Vec2(-u_perp)}) {
      out.push_back(WithGrasp(Beside(S, side, yaw, options), S, secured, options));
    }
  }
  for (double yaw : yaws_rad) {
    for (const Vec2& side : {a.u, Vec2(-a.u), u_perp, Vec2(-u_perp)}) {
      for (SecurePose& p : BesideOffsets(S, side, yaw, options)) {
        out.push_back(WithGrasp(std::move(p), S, secured, options));
      }
    }
  }
  // A pose whose closed hand stays farther than the grip reaches from S (robot/execute.h
  // Run::Grasp holds nothing beyond kGripReach_m: e.g. a palm beside a thin cylinder, off
  // centre past its end, that meets nothing on its closing) would hold nothing: left out, as
  // EdgeOnCandidates leaves out braces that miss S.
  out.erase(std::remove_if(
                out.begin(), out.end(),
                [&](const SecurePose& p) { return !HandWithin(S, p.X_WP_grasp, kGripReach_m); }),
            out.end());
  return out;
}

}  // namespace supportbench
