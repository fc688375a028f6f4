#include "robot/motion_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <utility>

#include "core/contacts.h"
#include "core/ud.h"
#include "robot/arm_reach.h"
#include "robot/decide.h"
#include "robot/extraction.h"
#include "robot/manipulation_geometry.h"
#include "robot/motion_planner.h"
#include "robot/push_direction.h"
#include "robot/raise_direction.h"

namespace supportbench {
namespace {

using namespace manipulation;  // NOLINT: the shared palm and extent helpers

constexpr double kPi = 3.14159265358979323846;
// The words that mark a plan failure caused by the scene reaching into the robot at its ready
// pose (ReadyBlocked; tools/unreachable_split.py counts these apart).
constexpr const char* kHeapInRobot = "the heap reaches into the robot's body";
// Appended to a `no IK` failure where no key pose's IK reached its targets, collisions aside
// (tools/unreachable_split.py counts these apart).
constexpr const char* kOutOfReachNote =
    " (no IK start reached any candidate's key pose, collisions aside: out of reach)";
// Finger yaws of top grasps (0 first: fingers along +x_W).
const double kTopYaws[] = {0.0, 0.5, -0.5, 1.0, -1.0, kPi / 2, -kPi / 2};
// Clearance tiers used to rank candidates (m): the largest the hand at p_T keeps.
const double kClearanceTiers[] = {0.04, 0.02, 0.01};
// Search caps per hand assignment: acting candidates taken to IK, securing poses per acting
// candidate (in SecurePoses' order) and those RankByReach adds (the securing arm reaches them
// by itself), and OMPL calls.
constexpr int kMaxActingTried = 10;
constexpr int kMaxSecureTried = 4;
constexpr int kMaxSecureAdded = 4;
constexpr int kMaxTransitPlans = 6;
// Securing poses whose reach by the securing arm alone is tested (RankByReach), and the IK
// restarts of each start of that test.
constexpr int kMaxPostureChecks = 24;
constexpr int kPostureRestarts = 3;
// IK restarts of the two-palm key pose from the securing arm's posture (FreeIk).
constexpr int kPostureIkRestarts = 5;

// CPU time of the calling thread (s), for the planning cost whatever else loads the machine.
double ThreadCpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A value with two decimals, for candidate names.
std::string Fixed2(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", v);
  return text;
}

// The bounding-sphere test before an exact distance query: false if object o certainly stays
// farther than margin_m from a shape of bounding radius r_m centred at c_W.
bool SpheresWithin(const Object& o, const Eigen::Vector3d& c_W, double r_m, double margin_m) {
  return (o.position_WB - c_W).norm() <= r_m + ShapeBoundingRadius(o.shape) + margin_m;
}

// The hand box (palm frame: HandBoxPose).
const Shape& HandShape() {
  static const Shape hand =
      Box{Eigen::Vector3d(2 * kHandHalfLength_m, 2 * kHandHalfWidth_m, kHandThickness_m)};
  return hand;
}

// The first object (scene order, `skip` and `also_skip` excepted) that the hand at palm pose
// X_WP comes closer to than margin_m, or -1.
int HandObstacle(const Scene& scene, const Eigen::Isometry3d& X_WP, int skip, double margin_m,
                 const std::vector<int>& also_skip = {}) {
  const Shape& kHand = HandShape();
  const Eigen::Isometry3d X_WH = HandBoxPose(X_WP);
  const double r_hand = ShapeBoundingRadius(kHand);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == skip || std::find(also_skip.begin(), also_skip.end(), j) != also_skip.end()) continue;
    const Object& o = scene.objects[j];
    if (!SpheresWithin(o, X_WH.translation(), r_hand, margin_m)) continue;
    if (WithinDistance(kHand, X_WH, o.shape, o.X_WB(), margin_m)) return j;
  }
  return -1;
}

// The first object (scene order, `skip` and `also_skip` excepted) that a wrist part rigid with
// the palm (WristParts, part by part) at palm pose X_WP comes closer to than margin_m, or -1;
// *part (optional) gets that part.
int WristObstacle(const Scene& scene, const Eigen::Isometry3d& X_WP, int skip, double margin_m,
                  const std::vector<int>& also_skip = {}, const WristPart** part = nullptr) {
  for (const WristPart& w : WristParts()) {
    const Eigen::Isometry3d X_WS = X_WP * w.X_PS;
    const double r = ShapeBoundingRadius(w.shape);
    for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
      if (j == skip || std::find(also_skip.begin(), also_skip.end(), j) != also_skip.end()) {
        continue;
      }
      const Object& o = scene.objects[j];
      if (!SpheresWithin(o, X_WS.translation(), r, margin_m)) continue;
      if (!WithinDistance(w.shape, X_WS, o.shape, o.X_WB(), margin_m)) continue;
      if (part) *part = &w;
      return j;
    }
  }
  return -1;
}

// Whether the hand (and, with_wrist, the wrist parts rigid with the palm) keeps margin_m from
// every object but T and `also_skip` on the straight palm line from a to b (orientation X's,
// every 5 mm, b first).
bool HandLineClear(const Scene& scene, int target, const Eigen::Isometry3d& X,
                   const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin_m,
                   const std::vector<int>& also_skip = {}, bool with_wrist = false) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
  for (int k = n; k >= 0; --k) {
    Eigen::Isometry3d X_k = X;
    X_k.translation() = a + (b - a) * (static_cast<double>(k) / n);
    if (HandObstacle(scene, X_k, target, margin_m, also_skip) >= 0) return false;
    if (with_wrist && WristObstacle(scene, X_k, target, margin_m, also_skip) >= 0) return false;
  }
  return true;
}

// The candidate, if its hand box and the wrist parts rigid with the palm (WristParts: they
// are where the hand puts them in every arm posture) keep `margin_m` from every object but T
// at p_T and along the approach from p_pre, and from every object but T and what rides on it
// (`rides_on_T`, carried or pushed along) along the action to p_end, as the plan's checks
// will demand; its clearance is the largest tier the hand box at p_T keeps.
std::optional<ActingCandidate> Clear(const Scene& scene, int target, ActingCandidate c,
                                     double margin_m, const std::vector<int>& rides_on_T) {
  if (!HandLineClear(scene, target, c.p_T, c.p_pre.translation(), c.p_T.translation(), margin_m, {},
                     true) ||
      !HandLineClear(scene, target, c.p_T, c.p_T.translation(), c.p_end.translation(), margin_m,
                     rides_on_T, true)) {
    return std::nullopt;
  }
  c.clearance_m = margin_m;
  for (double tier : kClearanceTiers) {
    if (tier > margin_m && HandObstacle(scene, c.p_T, target, tier) < 0) {
      c.clearance_m = tier;
      break;
    }
  }
  return c;
}

// Where a candidate's hand meets the heap, as Clear checks it: the first check that fails (the
// hand at the target pose, then the approach from the prepose, then the action, each walked
// from the target pose outward every 5 mm), the object the hand comes within margin_m of there
// and the hand's signed distance to it (m; negative: overlapping). obstacle -1: clear.
struct HandBlock {
  std::string where;  // "at the pose", "on the approach", "along the action"; "(sensor)" after
                      // it when a wrist part, not the hand box, meets the object
  int obstacle = -1;
  double distance_m = 0;
};
HandBlock BlockOf(const Scene& scene, int target, const ActingCandidate& c, double margin_m,
                  const std::vector<int>& rides_on_T) {
  HandBlock b;
  auto first = [&](const Eigen::Vector3d& to, const std::vector<int>& skip, const char* where) {
    const Eigen::Vector3d from = c.p_T.translation();
    const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / 0.005)));
    for (int k = 0; k <= n; ++k) {
      Eigen::Isometry3d X = c.p_T;
      X.translation() = from + (to - from) * (static_cast<double>(k) / n);
      const WristPart* part = nullptr;
      int j = HandObstacle(scene, X, target, margin_m, skip);
      if (j < 0) j = WristObstacle(scene, X, target, margin_m, skip, &part);
      if (j < 0) continue;
      const Object& o = scene.objects[j];
      b.where = part ? std::string(where) + " (" + part->name + ")" : std::string(where);
      b.obstacle = j;
      b.distance_m =
          part ? ComputeSeparation(part->shape, X * part->X_PS, o.shape, o.X_WB()).distance_m
               : ComputeSeparation(HandShape(), HandBoxPose(X), o.shape, o.X_WB()).distance_m;
      return true;
    }
    return false;
  };
  if (first(c.p_T.translation(), {}, "at the pose")) return b;
  if (first(c.p_pre.translation(), {}, "on the approach")) return b;
  first(c.p_end.translation(), rides_on_T, "along the action");
  return b;
}

// The least blocked of `candidates` (none clear), for a refused task's message: the one whose
// hand keeps the largest distance to what it meets (BlockOf), as "<prefix><name> <where>,
// 12.3 mm into brick03 (5 mm needed)"; *distance_m (optional) gets that distance (unchanged
// when every candidate is clear or there is none).
std::string LeastBlocked(const Scene& scene, int target,
                         const std::vector<ActingCandidate>& candidates, double margin_m,
                         const std::vector<int>& rides_on_T, const std::string& prefix,
                         double* distance_m) {
  HandBlock best;
  const ActingCandidate* at = nullptr;
  for (const ActingCandidate& c : candidates) {
    const HandBlock b = BlockOf(scene, target, c, margin_m, rides_on_T);
    if (b.obstacle < 0) continue;
    if (!at || b.distance_m > best.distance_m) {
      best = b;
      at = &c;
    }
  }
  if (!at) return "";
  if (distance_m) *distance_m = best.distance_m;
  char mm[64];
  std::snprintf(mm, sizeof(mm), "%.1f mm %s ", std::abs(best.distance_m) * 1000,
                best.distance_m < 0 ? "into" : "from");
  char need[32];
  std::snprintf(need, sizeof(need), " (%.0f mm needed)", margin_m * 1000);
  return prefix + at->name + " " + best.where + ", " + mm + scene.objects[best.obstacle].id + need;
}

// A candidate from its target pose: lift -> prepose above (top grasp) or out along the palm
// normal (side grasp), raised along raise_W (unit, upward) until it is lift_height_m higher;
// push -> behind along d, pushed along d.
ActingCandidate MakeLift(std::string name, const Eigen::Isometry3d& p_T, double prepose_m,
                         const Eigen::Vector3d& raise_W, const ManipulationOptions& options) {
  ActingCandidate c;
  c.name = std::move(name);
  c.p_T = p_T;
  c.p_pre = p_T;
  // Back out along the palm normal (a top grasp's normal points down: the prepose is above).
  c.p_pre.translation() -= prepose_m * p_T.linear().col(2);
  c.p_end = p_T;
  c.p_end.translation() += options.lift_height_m / raise_W.z() * raise_W;
  return c;
}

// Lift candidates: top grasps (centre at every yaw, then offsets within T's footprint at the
// axis yaws) and side grasps on faces whose normal is within 20 degrees of horizontal, all
// raised along raise_W (named by `raise_name` when it is not straight up).
std::vector<ActingCandidate> LiftCandidates(const Scene& scene, int target,
                                            const Eigen::Vector3d& raise_W,
                                            const std::string& raise_name,
                                            const ManipulationOptions& options) {
  const Object& T = scene.objects[target];
  std::vector<ActingCandidate> out;
  const double z_top = MaxZ(T) + options.grasp_clearance_m;
  const Polygon2 foot = ProjectToGround(T, Eigen::Vector3d(0, 0, -1), 48);
  auto top = [&](const Eigen::Vector2d& offset, double yaw, const std::string& name) {
    const Eigen::Vector3d p(T.position_WB.x() + offset.x(), T.position_WB.y() + offset.y(), z_top);
    out.push_back(MakeLift(name + raise_name, PalmFrame(p, -Eigen::Vector3d::UnitZ(), Yaw(yaw)),
                           options.lift_prepose_m, raise_W, options));
  };
  for (double yaw : kTopYaws) top(Eigen::Vector2d::Zero(), yaw, "top yaw " + Fixed2(yaw));
  // Offsets: a quarter of T's extent along +-x_W and +-y_W, kept where the palm centre stays
  // over T's footprint.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& d : axes) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d dir = sign * d;
      const double reach = 0.5 * Extent(T, dir);
      const Eigen::Vector2d offset(reach * dir.x(), reach * dir.y());
      const Eigen::Vector2d centre(T.position_WB.x() + offset.x(), T.position_WB.y() + offset.y());
      if (reach < 0.01 || !Inside(foot, centre)) continue;
      for (double yaw : {0.0, kPi / 2}) {
        top(offset, yaw,
            "top offset " + Str(Eigen::Vector3d(offset.x(), offset.y(), 0)) + " yaw " +
                Fixed2(yaw));
      }
    }
  }
  // Side grasps: palm facing -n against the side of T facing n, at T's centre height (the
  // hand's lower edge kept push_floor_m above T's lowest point).
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d n = Yaw(k * kPi / 4);
    const double z = std::max(T.position_WB.z(), MinZ(T) + kHandHalfWidth_m + options.push_floor_m);
    const Eigen::Vector3d p = Eigen::Vector3d(T.position_WB.x(), T.position_WB.y(), z) +
                              (Extent(T, n) + options.grasp_clearance_m) * n;
    out.push_back(MakeLift("side " + Fixed2(k * 45.0) + " deg" + raise_name,
                           PalmFrame(p, -n, Fingers(-n, 0.0)), options.lift_prepose_m, raise_W,
                           options));
  }
  return out;
}

// How far inside the hand's end T's top centre stays on an overhanging top grasp (m).
constexpr double kOverhangInset_m = 0.02;

// Top grasps with the hand overhanging T, for a small T among taller neighbours where no grasp
// centred on T is clear: the fingers at eight yaws 45 degrees apart, the palm centre moved
// back toward the wrist until T's top centre lies kOverhangInset_m inside the fingertips' end
// (the fingers rest on T's top; the palm, the wrist and the forearm stand over the free side,
// not over the neighbour). Raised as LiftCandidates'.
std::vector<ActingCandidate> LiftOverhangCandidates(const Scene& scene, int target,
                                                    const Eigen::Vector3d& raise_W,
                                                    const std::string& raise_name,
                                                    const ManipulationOptions& options) {
  const Object& T = scene.objects[target];
  std::vector<ActingCandidate> out;
  const double shift = kHandHalfLength_m - kOverhangInset_m;
  for (int k = 0; k < 8; ++k) {
    const double yaw = k * kPi / 4;
    Eigen::Vector3d p = T.position_WB - shift * Yaw(yaw);
    p.z() = MaxZ(T) + options.grasp_clearance_m;
    out.push_back(MakeLift("top overhang yaw " + Fixed2(yaw) + raise_name,
                           PalmFrame(p, -Eigen::Vector3d::UnitZ(), Yaw(yaw)),
                           options.lift_prepose_m, raise_W, options));
  }
  return out;
}

// The hand styles of a push, each a palm orientation about the push direction d: the palm
// flat against T's rear face (normal d) with the fingers across d to either side or hanging
// down, the fingertips first (fingers along d) with the palm down or facing either side (the
// hand rolled about d), or the hand's edge first (fingers down, the palm facing either side:
// its 3 cm edge against T, 9 cm of hand behind it along d, for a gap behind T too narrow for
// the palm across and too short for the fingers along). Which one an arm reaches depends on
// where the push goes: a push toward the robot is reached with the fingers down or across
// toward the acting arm, not with the palm down and the fingers pointing back at the body; a
// wrist below the palm (fingers up) is never taken, it would sit under the table at push
// heights.
struct PushStyle {
  enum Kind { kAcross, kDown, kFingertips, kEdge } kind;
  const char* name;
  double angle_rad;  // kAcross: finger yaw about d (Fingers(d, .)); kFingertips: the palm's
                     // roll about d from palm down; kEdge: the palm normal's yaw from d
};
const PushStyle kPushStyles[] = {
    {PushStyle::kAcross, "push palm", 0.0},
    {PushStyle::kDown, "push palm down", 0.0},
    {PushStyle::kAcross, "push palm flipped", kPi},
    {PushStyle::kFingertips, "push fingertips", 0.0},
    {PushStyle::kFingertips, "push fingertips roll +90", kPi / 2},
    {PushStyle::kFingertips, "push fingertips roll -90", -kPi / 2},
    {PushStyle::kEdge, "push edge palm left", kPi / 2},
    {PushStyle::kEdge, "push edge palm right", -kPi / 2},
};

// The palm pose of push style `st` whose hand meets T's rear face at p (on the face, at the
// contact height), and the half height of its hand box (world z). The hand box (behind the
// palm face, HandBoxPose) is centred on the line along d through p across d, its leading face
// at p; fingertips palm down, it stands a hand thickness higher (see below).
std::pair<Eigen::Isometry3d, double> PushPalm(const PushStyle& st, const Eigen::Vector3d& d,
                                              const Eigen::Vector3d& p) {
  if (st.kind == PushStyle::kFingertips) {
    // Palm normal -z_W rolled about d; the fingertips at p. Rolled, the hand box is centred on
    // the line along d through p (its palm face half the thickness from p along the normal).
    // Palm down, the palm face is half the thickness above p, the box 3 cm above the height
    // rule's: lower, the hand stands where a counterweight S falling off the pushed T lands
    // (vp_counterweight: S came to rest on the hand, not on the table).
    const Eigen::Vector3d n = Eigen::AngleAxisd(st.angle_rad, d) * -Eigen::Vector3d::UnitZ();
    Eigen::Isometry3d X = PalmFrame(p, n, d);
    const Eigen::Vector3d n_across(n.x(), n.y(), 0);
    X.translation() +=
        kHandThickness_m / 2 * (n_across + std::abs(n.z()) * Eigen::Vector3d::UnitZ()) -
        kHandHalfLength_m * d;
    const double half_h = std::abs(n.z()) * kHandThickness_m / 2 +
                          std::sqrt(std::max(0.0, 1 - n.z() * n.z())) * kHandHalfWidth_m;
    return {X, half_h};
  }
  if (st.kind == PushStyle::kEdge) {
    // Palm normal horizontal across d, fingers down: the hand's width lies along d, its
    // leading edge at p; the palm face half the thickness from p along the normal.
    const Eigen::Vector3d n = Eigen::AngleAxisd(st.angle_rad, Eigen::Vector3d::UnitZ()) * d;
    Eigen::Isometry3d X = PalmFrame(p, n, -Eigen::Vector3d::UnitZ());
    X.translation() += kHandThickness_m / 2 * n - kHandHalfWidth_m * d;
    return {X, kHandHalfLength_m};
  }
  const bool down = st.kind == PushStyle::kDown;
  const Eigen::Vector3d fingers =
      down ? Eigen::Vector3d(-Eigen::Vector3d::UnitZ()) : Fingers(d, st.angle_rad);
  const double half_h = down ? kHandHalfLength_m : kHandHalfWidth_m;
  return {PalmFrame(p, d, fingers), half_h};
}

// Push candidates along d: every PushStyle, at the default height and 1-3 cm higher, at the
// face's centre and a quarter of T's width to either side (styles innermost, so that the
// first candidates tried cover every orientation).
std::vector<ActingCandidate> PushCandidates(const Scene& scene, const ManipulationTask& task,
                                            const ManipulationOptions& options) {
  const Object& T = scene.objects[task.target];
  const Eigen::Vector3d d = HorizontalDirection(task.direction_W);
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(d);
  const double z_com = (T.X_WB() * T.p_BoBcm_B).z();
  const double rear = Extent(T, -d) + options.push_clearance_m;
  std::vector<ActingCandidate> out;
  auto add = [&](const std::string& name, const Eigen::Isometry3d& p_T, int family) {
    ActingCandidate c;
    c.name = name;
    c.family = family;
    c.p_T = p_T;
    c.p_pre = p_T;
    c.p_pre.translation() -= options.push_prepose_m * d;
    c.p_end = p_T;
    c.p_end.translation() += (options.push_distance_m + options.push_clearance_m) * d;
    out.push_back(c);
  };
  for (double lateral : {0.0, 0.5, -0.5}) {
    const double w = lateral * Extent(T, lateral >= 0 ? side : Eigen::Vector3d(-side));
    for (double raise : {0.0, 0.01, 0.02, 0.03}) {
      for (int family = 0; family < static_cast<int>(std::size(kPushStyles)); ++family) {
        const PushStyle& st = kPushStyles[family];
        // The height: the hand's lower edge push_floor_m above T's bottom, the palm centre
        // push_below_com_m below T's centre of mass, whichever is higher, plus the raise.
        Eigen::Vector3d p = T.position_WB - rear * d + w * side;
        const double half_h = PushPalm(st, d, p).second;
        p.z() =
            std::max(MinZ(T) + half_h + options.push_floor_m, z_com - options.push_below_com_m) +
            raise;
        if (p.z() - half_h > MaxZ(T) - 0.005) continue;  // the hand would pass over T
        // The hand must cover the line along d through T's centre, else it only turns T
        // (a hand on its edge, 3 cm across, pushing a brick 3 cm off its centre did).
        const Eigen::Matrix3d R = PushPalm(st, d, p).first.linear();
        const double half_across = std::abs(R.col(0).dot(side)) * kHandHalfLength_m +
                                   std::abs(R.col(1).dot(side)) * kHandHalfWidth_m +
                                   std::abs(R.col(2).dot(side)) * kHandThickness_m / 2;
        if (std::abs(w) > half_across) continue;
        add(std::string(st.name) + " h+" + Fixed2(raise) + " lateral " + Fixed2(w),
            PushPalm(st, d, p).first, family);
      }
    }
  }
  return out;
}

// How deep T may press into what it touches before the push sweep counts it as a hit:
// resting contact is not a collision, penetration is.
constexpr double kTouchInset_m = 0.001;
// Objects this close to T at rest touch it: a lifted T may break those contacts.
constexpr double kTouching_m = 0.003;

// The collision queries of one plan: free motion (transits, the securing palm's way in), the
// acting hand's approach (it may touch T) and the action (T carried, or pushed with what rides
// on it).
struct Queries {
  CollisionQuery free, approach, action;
};

// The links of hand H that may touch what its palm holds: the hand, then its wrist sensor
// (ft_SIDE) and wrist links 1 and 3, those the collision model has. At a grasp the palm is
// grasp_clearance_m from the object and the sensor only a few mm behind the palm plane.
std::vector<int> HoldingLinks(const RobotCollisionModel& collision, Hand H) {
  std::vector<int> links = {collision.HandLink(H)};
  const std::string side = HandName(H);
  for (const std::string& link : {"ft_" + side, side + "_wrist_link1", side + "_wrist_link3"}) {
    if (const int l = collision.LinkIndex(link); l >= 0) links.push_back(l);
  }
  return links;
}

Queries MakeQueries(const RobotCollisionModel& collision, const ManipulationTask& task, Hand H_T,
                    const std::vector<int>& rides_on_T, const ManipulationOptions& options) {
  Queries q;
  q.free.margin_m = options.approach_clearance_m;
  q.free.static_margin_m = options.approach_clearance_m;
  q.free.hand_static_margin_m = 0.0;
  q.approach = q.free;
  // The acting hand and its wrist may touch T (HoldingLinks).
  for (const int l : HoldingLinks(collision, H_T)) q.approach.allowed.push_back({l, task.target});
  q.action = q.approach;
  q.action.ignored_obstacles = rides_on_T;
  return q;
}

// Objects within near_m of T at rest (T's own index excluded), in scene order.
std::vector<int> NearT(const Scene& scene, int target, double near_m) {
  std::vector<int> out;
  const Object& T = scene.objects[target];
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == target) continue;
    const Object& o = scene.objects[j];
    if (!SpheresWithin(o, T.position_WB, ShapeBoundingRadius(T.shape), near_m)) continue;
    if (WithinDistance(T.shape, T.X_WB(), o.shape, o.X_WB(), near_m)) out.push_back(j);
  }
  return out;
}

// A lift's raise: its unit direction (upward), the suffix it adds to candidate names (empty
// straight up) and, when no direction is clear, the first object straight up hits.
struct Raise {
  Eigen::Vector3d u_W = Eigen::Vector3d::UnitZ();
  std::string name;
  int obstacle = -1;
};

// The first object (scene order) that T hits raised along u_W until its centre is
// lift_height_m higher, or -1: as the plan checks the carried T (CarriedTarget), T shrunk by
// kTouchInset_m (resting contact is not a collision, penetration is) every 5 mm against every
// object that does not ride on T, at zero margin for objects within approach_clearance_m of T
// at rest (what it touches or nearly does) and at approach_clearance_m for the others.
int RaiseObstacle(const Scene& scene, int target, const Eigen::Vector3d& u_W,
                  const std::vector<int>& rides_on_T, const ManipulationOptions& options) {
  const Object& T = scene.objects[target];
  const Shape carried = ShrunkBy(T.shape, kTouchInset_m);
  const double length = options.lift_height_m / u_W.z();
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.005)));
  const double r_T = ShapeBoundingRadius(T.shape);
  const std::vector<int> near = NearT(scene, target, options.approach_clearance_m);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == target || std::find(rides_on_T.begin(), rides_on_T.end(), j) != rides_on_T.end()) {
      continue;
    }
    const Object& o = scene.objects[j];
    const bool is_near = std::find(near.begin(), near.end(), j) != near.end();
    const double margin = is_near ? 0.0 : options.approach_clearance_m;
    if (!SpheresWithin(o, T.position_WB, r_T, length + margin)) continue;
    for (int k = 1; k <= n; ++k) {
      Eigen::Isometry3d X = T.X_WB();
      X.translation() += u_W * (length * k / n);
      if (WithinDistance(carried, X, o.shape, o.X_WB(), margin)) return j;
    }
  }
  return -1;
}

// The raise of a lift: straight up when T's sweep is clear (RaiseObstacle), else the first
// clear tilted direction (RaiseDirections), else straight up with its obstacle: a target whose
// way straight up is blocked by a neighbour that does not ride on it leaves at an angle.
Raise LiftRaise(const Scene& scene, int target, const std::vector<int>& rides_on_T,
                const ManipulationOptions& options) {
  const std::vector<RaiseDirection> raises = RaiseDirections();
  Raise straight;
  straight.obstacle = RaiseObstacle(scene, target, straight.u_W, rides_on_T, options);
  if (straight.obstacle < 0) return straight;
  for (std::size_t i = 1; i < raises.size(); ++i) {
    if (RaiseObstacle(scene, target, raises[i].u_W, rides_on_T, options) >= 0) continue;
    Raise r;
    r.u_W = raises[i].u_W;
    r.name = ", " + raises[i].name;
    return r;
  }
  return straight;
}

// The longer of the two palms' paths along joint waypoints (forward kinematics at each).
double PalmPathLength(const Kinematics& kin, const std::vector<Eigen::VectorXd>& q) {
  double out = 0;
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    double length = 0;
    for (std::size_t i = 1; i < q.size(); ++i) {
      length +=
          (kin.PalmPose(h, q[i]).translation() - kin.PalmPose(h, q[i - 1]).translation()).norm();
    }
    out = std::max(out, length);
  }
  return out;
}

// A straight Cartesian line of both palms (positions interpolated, rotations slerped) from
// `from` to `to`, starting at q_from, IK at every waypoint seeded by the previous one, and
// every waypoint checked with `query`. Empty with *why set when a waypoint has no IK solution
// or collides.
std::optional<Segment> CheckedLine(const Kinematics& kin, const RobotCollisionModel& collision,
                                   const Scene& scene, const Eigen::Isometry3d from[2],
                                   const Eigen::Isometry3d to[2], const Eigen::VectorXd& q_from,
                                   const CollisionQuery& query, const ManipulationOptions& options,
                                   const std::string& what, double palm_speed_mps,
                                   std::string* why) {
  Segment seg;
  seg.what = what;
  seg.palm_speed_mps = palm_speed_mps;
  for (int h = 0; h < 2; ++h) {
    seg.palm_path_m =
        std::max(seg.palm_path_m, (to[h].translation() - from[h].translation()).norm() +
                                      0.05 * RotationError(from[h], to[h]));
  }
  const int n =
      std::max(1, static_cast<int>(std::ceil(seg.palm_path_m / options.waypoint_spacing_m)));
  IkOptions waypoint_ik = options.ik;
  waypoint_ik.max_restarts = std::min(options.ik.max_restarts, options.waypoint_ik_restarts);
  seg.q.push_back(q_from);
  for (int k = 1; k <= n; ++k) {
    const double a = static_cast<double>(k) / n;
    Eigen::Isometry3d X[2];
    for (int h = 0; h < 2; ++h) {
      X[h] = Eigen::Isometry3d::Identity();
      X[h].translation() = (1 - a) * from[h].translation() + a * to[h].translation();
      X[h].linear() = Eigen::Quaterniond(from[h].linear())
                          .slerp(a, Eigen::Quaterniond(to[h].linear()))
                          .toRotationMatrix();
    }
    const IkResult ik = kin.SolveBimanual(X[0], X[1], seg.q.back(), waypoint_ik);
    if (!ik.success) {
      *why = what + ": no IK solution at waypoint " + std::to_string(k) + "/" + std::to_string(n) +
             " (left palm " + Str(X[0].translation()) + ", right palm " + Str(X[1].translation()) +
             ")";
      return std::nullopt;
    }
    // The joint motion between waypoints is checked too, at the planner's step.
    const CollisionResult c = collision.Check(ik.q, query);
    if (!c.free) {
      *why = what + ": " + collision.Describe(c.hit, &scene) + " at waypoint " + std::to_string(k) +
             "/" + std::to_string(n);
      return std::nullopt;
    }
    seg.q.push_back(ik.q);
  }
  return seg;
}

// An OMPL transit q_a -> q_b, every configuration free under `query`.
std::optional<Segment> Transit(const Kinematics& kin, const RobotCollisionModel& collision,
                               const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                               const CollisionQuery& query, const ManipulationOptions& options,
                               const std::string& what, PlanStageResult* stage, std::string* why) {
  ++stage->transits_planned;
  const RobotDescription& d = kin.description();
  PlannerOptions planner = options.planner;
  planner.seed = options.planner.seed + static_cast<std::uint64_t>(stage->transits_planned);
  const PlanResult r = PlanJointPath(
      q_a, q_b, d.lower, d.upper,
      [&](const Eigen::VectorXd& q) { return collision.Check(q, query).free; }, planner);
  if (!r.solved) {
    *why = what + ": " + r.why;
    return std::nullopt;
  }
  Segment seg;
  seg.what = what;
  seg.q = r.path;
  seg.palm_path_m = PalmPathLength(kin, seg.q);
  seg.palm_speed_mps = options.palm_speed_mps;
  return seg;
}

// The ready pose above the pile: both palms down, fingers forward; empty when unreachable.
bool PlanReady(const Kinematics& kin, const ManipulationOptions& options, MotionPlan* plan,
               std::string* why) {
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    const double side = h == Hand::kLeft ? 1.0 : -1.0;
    const Eigen::Vector3d p_B(options.ready_forward_m, side * options.ready_side_m, 0);
    Eigen::Vector3d p_W = options.X_WB * p_B;
    p_W.z() = options.ready_height_m;
    plan->X_ready[static_cast<int>(h)] =
        PalmFrame(p_W, -Eigen::Vector3d::UnitZ(), options.X_WB.linear() * Eigen::Vector3d::UnitX());
  }
  const IkResult ready = kin.SolveBimanual(plan->X_ready[0], plan->X_ready[1],
                                           kin.description().MidRange(), options.ik);
  if (!ready.success) {
    *why = "ready pose unreachable: " + ready.message;
    return false;
  }
  plan->q_ready = ready.q;
  return true;
}

// Where the robot at its ready pose q_ready (every transit's start) is in collision with the
// scene under the transits' query: "the robot at its ready pose: hip_link vs sphere17 (the heap
// reaches into the robot's body)", or empty. Such an object lies where the robot stands (a
// link that no joint moves out of its way, such as the hip): no motion can start.
std::string ReadyBlocked(const RobotCollisionModel& collision, const Scene& scene,
                         const Eigen::VectorXd& q_ready, const ManipulationOptions& options) {
  CollisionQuery free;
  free.margin_m = options.approach_clearance_m;
  free.static_margin_m = options.approach_clearance_m;
  free.hand_static_margin_m = 0.0;
  const CollisionResult c = collision.Check(q_ready, free);
  if (c.free) return "";
  return "the robot at its ready pose: " + collision.Describe(c.hit, &scene) + " (" +
         std::string(kHeapInRobot) + ")";
}

}  // namespace

// Whether the securing hand at pose p keeps margin_m from every object of `scene` but S
// (index S there): at its standoff pose, at its grasp pose and on the closing between them,
// and along the straight way in from its approach point `a` (every 5 mm), as Clear() demands
// of the acting hand.
bool SecurePoseClear(const Scene& scene, int S, const SecurePose& p, const Eigen::Vector3d& a,
                     double margin_m) {
  // The grasp pose and the closing from the standoff to it (up to 7.5 cm onto a leaning S).
  const Eigen::Vector3d g = p.X_WP_grasp.translation(), b = p.X_WP.translation();
  const int m = std::max(1, static_cast<int>(std::ceil((g - b).norm() / 0.005)));
  for (int k = m; k > 0; --k) {
    Eigen::Isometry3d X = p.X_WP_grasp;
    X.translation() = b + (g - b) * (static_cast<double>(k) / m);
    if (HandObstacle(scene, X, S, margin_m) >= 0) return false;
  }
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
  for (int k = n; k >= 0; --k) {
    Eigen::Isometry3d X = p.X_WP;
    X.translation() = a + (b - a) * (static_cast<double>(k) / n);
    if (HandObstacle(scene, X, S, margin_m) >= 0) return false;
  }
  return true;
}

namespace {

// Securing poses of S for hand H_S (SecurePoseCandidates at the candidate finger yaws: the
// rule's grasp, then the other grasps of S), chosen in `seen`, the scene the decision source
// sees (none when S or T is missing there), with S's and T's indices in the true scene.
// Only approaches whose hand keeps approach_clearance_m from everything but S in `seen` are
// kept, or where none does, the standoff pose itself (reached by the transit); poses with
// neither are left out: the IK and collision checks then never spend attempts on a palm
// inside the table or a neighbour. When no pose of those is clear, the edge-on braces
// (EdgeOnCandidates) by the same rule: they change nothing where a palm-face pose is clear.
std::vector<SecurePose> SecurePoses(const SeenScene& decision, int S, int target, Hand H_S,
                                    const ManipulationOptions& options) {
  std::vector<SecurePose> out;
  const Scene& seen = decision.scene;
  const int S_seen = decision.match.SeenOf(S);
  const int T_seen = decision.match.SeenOf(target);
  if (S_seen < 0 || T_seen < 0 || S_seen == T_seen) return out;
  const std::vector<double> yaws(std::begin(kTopYaws), std::end(kTopYaws));
  // The clear ones of `poses`, with their clear approaches, in order, into `out`.
  auto keep_clear = [&](std::vector<SecurePose> poses) {
    for (SecurePose& p : poses) {
      std::vector<Eigen::Vector3d> clear;
      for (const Eigen::Vector3d& a : p.approaches_W) {
        if (SecurePoseClear(seen, S_seen, p, a, options.approach_clearance_m)) clear.push_back(a);
      }
      // Without one, the standoff itself: the transit reaches it in joint space and only the
      // grasp is a Cartesian line.
      const Eigen::Vector3d standoff = p.X_WP.translation();
      if (clear.empty() &&
          SecurePoseClear(seen, S_seen, p, standoff, options.approach_clearance_m)) {
        clear.push_back(standoff);
      }
      if (clear.empty()) continue;
      p.approaches_W = std::move(clear);
      p.secured = S;
      out.push_back(std::move(p));
    }
  };
  keep_clear(SecurePoseCandidates(seen, S_seen, T_seen, H_S, yaws, options));
  if (out.empty()) keep_clear(EdgeOnCandidates(seen, S_seen, T_seen, yaws, options));
  return out;
}

// The elbows-out start of FreeIk: q_seed with each shoulder rolled kElbowsOut_rad outward
// (left +x roll, right -x roll: the upper arms off the chest), clamped into the limits.
constexpr double kElbowsOut_rad = 0.6;
Eigen::VectorXd ElbowsOut(const RobotDescription& d, Eigen::VectorXd q) {
  for (const auto& [name, sign] :
       {std::make_pair("left_shoulder_roll", 1.0), std::make_pair("right_shoulder_roll", -1.0)}) {
    if (const int i = d.JointIndex(name); i >= 0) q[i] += sign * kElbowsOut_rad;
  }
  return d.Clamp(q);
}

// Postures searched near an IK solution that reaches the targets but collides
// (NearbyFreePosture): samples per solution, the solutions searched, and the perturbation of
// the first sample (rad per joint; sample k perturbs by (1 + k / 4) times it).
constexpr int kPostureSamples = 12;
constexpr int kPostureSeeds = 2;
constexpr double kPostureStep_rad = 0.3;

// A collision-free IK solution near q_hit, a solution of the palm targets X that collides:
// seeded perturbations of every joint (uniform, growing from kPostureStep_rad), each projected
// back onto the targets by IK from there without restarts. The projection keeps the palms and
// moves what they leave free (the elbows' swivel, the hip, a free palm): a walk over the arms'
// self-motion, where random restarts would mostly land in another solution family or nowhere.
std::optional<Eigen::VectorXd> NearbyFreePosture(
    const Kinematics& kin, const RobotCollisionModel& collision,
    const std::optional<Eigen::Isometry3d> X[2], const Eigen::VectorXd& q_hit,
    const CollisionQuery& query, const ManipulationOptions& options, std::mt19937_64* gen) {
  const RobotDescription& d = kin.description();
  IkOptions ik = options.ik;
  ik.max_restarts = 0;
  for (int k = 0; k < kPostureSamples; ++k) {
    const double step = kPostureStep_rad * (1.0 + k / 4.0);
    Eigen::VectorXd q0 = q_hit;
    for (Eigen::Index i = 0; i < q0.size(); ++i) {
      const double u = static_cast<double>((*gen)() >> 11) * 0x1.0p-53;
      q0[i] += step * (2 * u - 1);
    }
    const IkResult r = kin.SolveBimanual(X[0], X[1], d.Clamp(q0), ik);
    if (r.success && collision.Check(r.q, query).free) return r.q;
  }
  return std::nullopt;
}

// IK for both palm targets whose solution is also collision-free under `query`. When `reach`
// is given, a target it proves out of reach (ArmReach) fails at once, without an IK call. Then
// from q_seed first, with the elbows out (ElbowsOut(q_seed)), from `posture` when given (an
// arm posture known to reach, e.g. the securing arm's own solution at its grasp), then from
// seeded random starts within the limits (the IK itself does not know about collisions, so
// another start is another arm posture: elbow out instead of into the torso, which is where
// most low, near-body palm poses of the securing arm collide). Tries at most kFreeIkStarts
// starts (one more with a posture); with `search_postures`, the first kPostureSeeds solutions
// that reach but collide are then searched for a free posture nearby (NearbyFreePosture). The
// result says the last reason when none is free.
constexpr int kFreeIkStarts = 7;
struct FreeIkResult {
  bool ok = false;
  bool reached = false;  // some start reached the targets (collisions aside)
  Eigen::VectorXd q;
  std::string why;
};
FreeIkResult FreeIk(const Kinematics& kin, const RobotCollisionModel& collision, const Scene& scene,
                    const std::optional<Eigen::Isometry3d> X[2], const Eigen::VectorXd& q_seed,
                    const CollisionQuery& query, const ManipulationOptions& options,
                    const Eigen::VectorXd* posture = nullptr, const ArmReach* reach = nullptr,
                    bool search_postures = false) {
  const RobotDescription& d = kin.description();
  FreeIkResult out;
  for (Hand h : {Hand::kLeft, Hand::kRight}) {
    const std::optional<Eigen::Isometry3d>& X_h = X[static_cast<int>(h)];
    if (!reach || !X_h || reach->MayReach(h, *X_h)) continue;
    {
      char mm[32];
      std::snprintf(mm, sizeof(mm), "%.0f mm", 1000 * reach->Excess(h, *X_h));
      out.why = std::string("out of reach: the ") + HandName(h) + " wrist would be " + mm +
                " beyond the arm's length from any shoulder position";
      return out;
    }
  }
  std::mt19937_64 gen(options.ik.seed ^ 0x5851f42d4c957f2dull);
  // Starts in order: the seed, elbows out, the posture (if any), then random ones, each with
  // its IK restart seed (the random starts keep theirs whether a posture is given or not).
  std::vector<std::pair<Eigen::VectorXd, std::uint64_t>> starts = {{q_seed, 0},
                                                                   {ElbowsOut(d, q_seed), 1}};
  if (posture) starts.emplace_back(d.Clamp(*posture), kFreeIkStarts);
  for (int k = 2; k < kFreeIkStarts; ++k) {
    Eigen::VectorXd q0 = q_seed;
    for (Eigen::Index i = 0; i < q0.size(); ++i) {
      const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;
      q0[i] = d.lower[i] + u * (d.upper[i] - d.lower[i]);
    }
    starts.emplace_back(std::move(q0), k);
  }
  std::vector<Eigen::VectorXd> hit;  // solutions that reach but collide
  for (std::size_t start = 0; start < starts.size(); ++start) {
    const Eigen::VectorXd& q0 = starts[start].first;
    IkOptions ik = options.ik;
    ik.seed = options.ik.seed + starts[start].second;
    // The seed gets every restart, the posture kPostureIkRestarts (odd restarts redraw only
    // the arm still off its target), the other starts two.
    if (start > 0) {
      ik.max_restarts =
          std::min(ik.max_restarts, starts[start].second == kFreeIkStarts ? kPostureIkRestarts : 2);
    }
    const IkResult r = kin.SolveBimanual(X[0], X[1], q0, ik);
    if (!r.success) {
      if (!out.reached) out.why = r.message;
      // A proof holds for every start (the targets are the same): the rest would fail too.
      if (r.proven_unreachable) break;
      continue;
    }
    out.reached = true;
    const CollisionResult c = collision.Check(r.q, query);
    if (c.free) {
      out.ok = true;
      out.q = r.q;
      return out;
    }
    if (static_cast<int>(hit.size()) < kPostureSeeds) hit.push_back(r.q);
    out.why = "in collision: " + collision.Describe(c.hit, &scene);
  }
  if (!search_postures) return out;
  std::mt19937_64 walk(options.ik.seed ^ 0x2545f4914f6cdd1dull);
  for (const Eigen::VectorXd& q_hit : hit) {
    if (auto q = NearbyFreePosture(kin, collision, X, q_hit, query, options, &walk)) {
      out.ok = true;
      out.q = std::move(*q);
      return out;
    }
  }
  if (!hit.empty()) {
    out.why += " (and " + std::to_string(kPostureSamples * hit.size()) + " postures nearby)";
  }
  return out;
}

// One attempt's inputs: the hands, the acting candidate, the securing pose and its approach
// point (or none), the other palm's target when it does not secure (none: free), and the
// securing arm's posture when known.
struct Attempt {
  Hand H_T, H_S;
  const ActingCandidate* acting = nullptr;
  const SecurePose* secure = nullptr;
  Eigen::Vector3d approach_W = Eigen::Vector3d::Zero();
  std::optional<Eigen::Isometry3d> idle_target;
  // The securing arm's own posture at its grasp (SecuringPosture), a start of the key IK.
  const Eigen::VectorXd* posture = nullptr;
  // The plan's kinematic reach test (FreeIk skips what it proves out of reach); null: none.
  const ArmReach* reach = nullptr;
};

// Records a failed attempt, and raises the failure to `stage` if no attempt got further,
// keeping the reason of the furthest stage reached.
void Note(PlanFailure stage, const std::string& why, PlanStageResult* r) {
  r->attempts.push_back(std::string(PlanFailureName(stage)) + ": " + why);
  if (static_cast<int>(stage) >= static_cast<int>(r->failure)) {
    r->failure = stage;
    r->why = why;
  }
}

// Transits from the ready pose to q_low (palms at cur): above the pile first (palms at
// transit height over their low poses, when that pose has a collision-free IK solution), then
// down; or straight from the ready pose. Appends the segments to plan; false with *why set
// when OMPL finds no plan.
bool PlanTransits(const Kinematics& kin, const RobotCollisionModel& collision, const Scene& scene,
                  const Eigen::VectorXd& q_low, const Eigen::Isometry3d cur[2],
                  const CollisionQuery& free, const ManipulationOptions& options, MotionPlan* plan,
                  PlanStageResult* stage, std::string* why) {
  std::optional<Eigen::Isometry3d> X_high[2] = {cur[0], cur[1]};
  for (int h = 0; h < 2; ++h) {
    X_high[h]->translation().z() = std::max(cur[h].translation().z(), options.ready_height_m);
  }
  const FreeIkResult ik_high = FreeIk(kin, collision, scene, X_high, q_low, free, options);
  if (ik_high.ok) {
    auto s = Transit(kin, collision, plan->q_ready, ik_high.q, free, options,
                     "MoveBody (above the pile)", stage, why);
    if (!s) return false;
    plan->segments.push_back(std::move(*s));
    plan->first_segment_above_pile = true;
  }
  auto down = Transit(kin, collision, ik_high.ok ? ik_high.q : plan->q_ready, q_low, free, options,
                      "MoveBody (down to the preposes)", stage, why);
  if (!down) return false;
  plan->segments.push_back(std::move(*down));
  return true;
}

// The query of the securing grasp: once the securing palm grasps S, it and its wrist may
// touch S, in that motion and in the approach and action that follow (added to `queries`).
CollisionQuery AllowSecuredContact(const RobotCollisionModel& collision, const Attempt& at,
                                   Queries* queries) {
  CollisionQuery grasp = queries->free;
  if (!at.secure) return grasp;
  for (const int l : HoldingLinks(collision, at.H_S)) {
    for (CollisionQuery* q : {&grasp, &queries->approach, &queries->action}) {
      q->allowed.push_back({l, at.secure->secured});
    }
  }
  return grasp;
}

// The key pose's palm targets: the acting palm at its prepose, the other at the securing
// approach point (or its idle target, or free).
void KeyPalmPoses(const Attempt& at, std::optional<Eigen::Isometry3d> X_low[2]) {
  X_low[static_cast<int>(at.H_T)] = at.acting->p_pre;
  if (at.secure) {
    Eigen::Isometry3d a = at.secure->X_WP;
    a.translation() = at.approach_W;
    X_low[static_cast<int>(at.H_S)] = a;
  } else {
    X_low[static_cast<int>(at.H_S)] = at.idle_target;
  }
}

// T as carried by the acting hand at configuration q (a lift's raise), as LiftRaise chose its
// way: T shrunk by kTouchInset_m (resting contact is not a collision, penetration is), at zero
// margin against the objects within the clearance margin of T at rest (touching_T among them:
// a raise that slides along a neighbour passes, one that ploughs into it does not), at the
// query's margins against the others. Objects that ride on T are the query's ignored ones.
AttachedObject CarriedTarget(const RobotCollisionModel& collision, const Scene& scene,
                             const ManipulationTask& task, Hand acting, const Eigen::VectorXd& q,
                             const std::vector<int>& touching_T,
                             const ManipulationOptions& options) {
  const int link = collision.HandLink(acting);
  AttachedObject carried;
  carried.link = link;
  carried.shape = ShrunkBy(scene.objects[task.target].shape, kTouchInset_m);
  carried.X_LO = collision.LinkPoses(q)[link].inverse() * scene.objects[task.target].X_WB();
  carried.scene_index = task.target;
  carried.near_obstacles = NearT(scene, task.target, options.approach_clearance_m);
  for (int j : touching_T) {
    if (std::find(carried.near_obstacles.begin(), carried.near_obstacles.end(), j) ==
        carried.near_obstacles.end())
      carried.near_obstacles.push_back(j);
  }
  return carried;
}

// The securing palm's way in from the key pose (palms at cur, joints *q) to its standoff
// pose to[iS] (the acting palm stays): a straight Cartesian line when every waypoint has a
// collision-free IK solution; else planned in joint space, an IK solution at the standoff
// (FreeIk from *q) and an OMPL transit to it, so that an upper arm that cannot follow the
// straight line (it swings into the torso or the table) takes another posture. Appends the
// segment to *out and moves *q and cur; false with *why set (the line's reason and the
// fallback's).
bool SecuringPalmIn(const Kinematics& kin, const RobotCollisionModel& collision, const Scene& scene,
                    const Eigen::Isometry3d to[2], const CollisionQuery& free,
                    const ManipulationOptions& options, Eigen::VectorXd* q,
                    Eigen::Isometry3d cur[2], std::vector<Segment>* out, PlanStageResult* stage,
                    std::string* why) {
  const std::string what = "MoveBody (securing palm in)";
  std::optional<Segment> s = CheckedLine(kin, collision, scene, cur, to, *q, free, options, what,
                                         options.palm_speed_mps, why);
  // The joint-space way in spends an OMPL call: only while the task's budget of them lasts.
  if (!s && stage->transits_planned < kMaxTransitPlans) {
    const std::string line_why = *why;
    const std::optional<Eigen::Isometry3d> X[2] = {to[0], to[1]};
    const FreeIkResult ik = FreeIk(kin, collision, scene, X, *q, free, options);
    if (!ik.ok) {
      *why =
          line_why + "; in joint space: no collision-free IK solution at the standoff: " + ik.why;
      return false;
    }
    s = Transit(kin, collision, *q, ik.q, free, options, what + " in joint space", stage, why);
    if (!s) {
      *why = line_why + "; " + *why;
      return false;
    }
  }
  if (!s) return false;
  *q = s->q.back();
  cur[0] = to[0];
  cur[1] = to[1];
  out->push_back(std::move(*s));
  return true;
}

}  // namespace

// Whether the securing hand at its grasp pose keeps margin_m from the acting hand along its
// approach (prepose to target pose, every 5 mm) and from the acting hand and T along the
// action (T moved with the palm, every 5 mm): else the two hands, or the carried or pushed T
// and the securing hand, would meet, whatever the arms do.
bool HandsApart(const Object& T, const ActingCandidate& c, const SecurePose& p, double margin_m) {
  const Eigen::Isometry3d X_WH_S = HandBoxPose(p.X_WP_grasp);
  auto apart = [&](const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, bool with_T) {
    const Eigen::Vector3d d = to.translation() - from.translation();
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.005)));
    for (int k = 0; k <= n; ++k) {
      Eigen::Isometry3d X = from;
      X.translation() += d * (static_cast<double>(k) / n);
      if (WithinDistance(HandShape(), HandBoxPose(X), HandShape(), X_WH_S, margin_m)) return false;
      if (!with_T) continue;
      // T moves with the palm from where it is at p_T.
      Eigen::Isometry3d X_WT = T.X_WB();
      X_WT.translation() += X.translation() - c.p_T.translation();
      if (WithinDistance(T.shape, X_WT, HandShape(), X_WH_S, margin_m)) return false;
    }
    return true;
  };
  if (!apart(c.p_pre, c.p_T, false)) return false;
  // The action, leg by leg: through the via poses (an extraction's slide) to p_end.
  Eigen::Isometry3d from = c.p_T;
  for (std::size_t k = 0; k <= c.p_via.size(); ++k) {
    const Eigen::Isometry3d& to = k < c.p_via.size() ? c.p_via[k] : c.p_end;
    if (!apart(from, to, true)) return false;
    from = to;
  }
  return true;
}

namespace {

// The securing arm's own posture at securing pose p: a collision-free IK solution of its palm
// alone at the grasp pose, from the ready pose and with the elbows out, checked against the
// robot itself and the static obstacles (the table) only, the heap's movable objects left to
// the plan; the other arm's joints at the ready pose. None when the arm cannot get there by
// itself. A cheap test (two starts, few restarts) that ranks the securing poses.
std::optional<Eigen::VectorXd> SecuringPosture(const Kinematics& kin,
                                               const RobotCollisionModel& collision,
                                               const Scene& scene, Hand H_S, const SecurePose& p,
                                               const Eigen::VectorXd& q_ready,
                                               const ManipulationOptions& options) {
  const RobotDescription& d = kin.description();
  std::optional<Eigen::Isometry3d> X[2];
  X[static_cast<int>(H_S)] = p.X_WP_grasp;
  CollisionQuery robot_and_table;
  robot_and_table.margin_m = options.approach_clearance_m;
  robot_and_table.static_margin_m = options.approach_clearance_m;
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (!scene.objects[j].is_static) robot_and_table.ignored_obstacles.push_back(j);
  }
  const std::string other =
      std::string(HandName(H_S == Hand::kLeft ? Hand::kRight : Hand::kLeft)) + "_";
  IkOptions ik = options.ik;
  ik.max_restarts = std::min(ik.max_restarts, kPostureRestarts);
  for (const Eigen::VectorXd& q0 : {q_ready, ElbowsOut(d, q_ready)}) {
    const IkResult r = kin.SolveBimanual(X[0], X[1], q0, ik);
    if (!r.success) continue;
    Eigen::VectorXd q = r.q;
    for (int i = 0; i < d.num_joints(); ++i) {
      if (d.joint_names[i].rfind(other, 0) == 0) q[i] = q_ready[i];
    }
    if (collision.Check(q, robot_and_table).free) return q;
  }
  return std::nullopt;
}

// The securing poses an acting candidate is tried with, in order, with their postures: the
// first kMaxSecureTried poses in SecurePoses' order (the rule's pose first, as before), then up
// to kMaxSecureAdded more, the first of the others (of the first kMaxPostureChecks) that the
// securing arm reaches by itself (SecuringPosture). The reach test is cheap and may miss a
// pose that the two-palm IK reaches, so it adds poses and never drops one of the first.
struct RankedSecurePose {
  const SecurePose* pose;
  std::optional<Eigen::VectorXd> posture;
};
std::vector<RankedSecurePose> RankByReach(const Kinematics& kin,
                                          const RobotCollisionModel& collision, const Scene& scene,
                                          Hand H_S, const std::vector<SecurePose>& poses,
                                          const Eigen::VectorXd& q_ready,
                                          const ManipulationOptions& options) {
  std::vector<RankedSecurePose> out;
  int added = 0;
  const int checks = std::min(static_cast<int>(poses.size()), kMaxPostureChecks);
  for (int k = 0; k < checks && added < kMaxSecureAdded; ++k) {
    std::optional<Eigen::VectorXd> posture =
        SecuringPosture(kin, collision, scene, H_S, poses[k], q_ready, options);
    if (k < kMaxSecureTried) {
      out.push_back({&poses[k], std::move(posture)});
    } else if (posture) {
      out.push_back({&poses[k], std::move(posture)});
      ++added;
    }
  }
  return out;
}

// The action from a contact posture, as one segment so that Execute runs it as one motion:
// the acting palm at p_T where cur and q_T have it (the other palm stays at cur), under the
// action query with a lift's T carried by the acting hand as it holds T at q_T
// (CarriedTarget), checked Cartesian lines of the acting palm through the candidate's via
// poses (an extraction's slide) to its p_end. The one-hand lines, the lines planned from the
// contact and the secured lines planned from the contact all end with it. Empty with *why set
// when a leg fails.
std::optional<Segment> ActionSegment(const Kinematics& kin, const RobotCollisionModel& collision,
                                     const Scene& scene, const ManipulationTask& task,
                                     const Attempt& at, const Queries& queries,
                                     const std::vector<int>& touching_T,
                                     const Eigen::Isometry3d cur[2], const Eigen::VectorXd& q_T,
                                     const ManipulationOptions& options, std::string* why) {
  const ActingCandidate& c = *at.acting;
  const int iT = static_cast<int>(at.H_T);
  CollisionQuery query = queries.action;
  if (task.action == ActionType::kLift) {
    query.attached = CarriedTarget(collision, scene, task, at.H_T, q_T, touching_T, options);
  }
  Segment act;
  act.what = task.action == ActionType::kLift ? "ExecuteAction (raise)" : "ExecuteAction (push)";
  act.palm_speed_mps = options.action_palm_speed_mps;
  act.q.push_back(q_T);
  Eigen::Isometry3d from[2] = {cur[0], cur[1]};
  for (std::size_t k = 0; k <= c.p_via.size(); ++k) {
    Eigen::Isometry3d to[2] = {from[0], from[1]};
    to[iT] = k < c.p_via.size() ? c.p_via[k] : c.p_end;
    auto leg = CheckedLine(kin, collision, scene, from, to, act.q.back(), query, options, act.what,
                           options.action_palm_speed_mps, why);
    if (!leg) return std::nullopt;
    act.q.insert(act.q.end(), leg->q.begin() + 1, leg->q.end());
    act.palm_path_m += leg->palm_path_m;
    from[0] = to[0];
    from[1] = to[1];
  }
  return act;
}

// The acting palm's Cartesian lines from configuration q (palms at cur): the approach to p_T,
// then the raise (T carried) or the push through any via poses (ActionSegment). Appends them to
// *out; false with *why set.
bool ActingLines(const Kinematics& kin, const RobotCollisionModel& collision, const Scene& scene,
                 const ManipulationTask& task, const Attempt& at, const Queries& queries,
                 const std::vector<int>& touching_T, const ManipulationOptions& options,
                 Eigen::VectorXd q, Eigen::Isometry3d cur[2], std::vector<Segment>* out,
                 std::string* why) {
  const int iT = static_cast<int>(at.H_T);
  Eigen::Isometry3d to[2] = {cur[0], cur[1]};
  to[iT] = at.acting->p_T;
  auto s = CheckedLine(kin, collision, scene, cur, to, q, queries.approach, options,
                       "ExecuteAction (approach)", options.approach_palm_speed_mps, why);
  if (!s) return false;
  q = s->q.back();
  cur[iT] = to[iT];
  out->push_back(std::move(*s));
  auto act =
      ActionSegment(kin, collision, scene, task, at, queries, touching_T, cur, q, options, why);
  if (!act) return false;
  cur[iT] = at.acting->p_end;
  out->push_back(std::move(*act));
  return true;
}

// A posture at the contact and the approach line from there: collision-free IK (postures
// searched, from q_seed and `posture`) with the acting palm at its contact p_T and the other
// palm at X_other (none: free), and the acting palm's checked line from the contact back to
// its prepose p_pre, the other palm still (contact first; the caller reverses it). `reached`
// false with *why "at the contact: ..." when the IK fails; `approach` empty with the line's
// *why when the line fails.
struct ContactPosture {
  bool reached = false;
  Eigen::VectorXd q;          // the posture at the contact
  Eigen::Isometry3d at_T[2];  // both palms there
  std::optional<Segment> approach;
};
ContactPosture AtTheContact(const Kinematics& kin, const RobotCollisionModel& collision,
                            const Scene& scene, const Attempt& at,
                            const std::optional<Eigen::Isometry3d>& X_other,
                            const Eigen::VectorXd& q_seed, const Queries& queries,
                            const ManipulationOptions& options, const Eigen::VectorXd* posture,
                            std::string* why) {
  const int iT = static_cast<int>(at.H_T);
  std::optional<Eigen::Isometry3d> X_T[2];
  X_T[iT] = at.acting->p_T;
  X_T[static_cast<int>(at.H_S)] = X_other;
  const FreeIkResult ik = FreeIk(kin, collision, scene, X_T, q_seed, queries.approach, options,
                                 posture, at.reach, true);
  ContactPosture out;
  if (!ik.ok) {
    *why = "at the contact: " + ik.why;
    return out;
  }
  out.reached = true;
  out.q = ik.q;
  out.at_T[0] = kin.PalmPose(Hand::kLeft, ik.q);
  out.at_T[1] = kin.PalmPose(Hand::kRight, ik.q);
  Eigen::Isometry3d at_pre[2] = {out.at_T[0], out.at_T[1]};
  at_pre[iT] = at.acting->p_pre;
  out.approach =
      CheckedLine(kin, collision, scene, out.at_T, at_pre, ik.q, queries.approach, options,
                  "ExecuteAction (approach)", options.approach_palm_speed_mps, why);
  return out;
}

// The acting palm's lines planned from the contact: a collision-free posture with the palm at
// p_T (FreeIk under the approach query, the other palm at its idle target or free, postures
// searched), the approach walked backward from it to the prepose and reversed, then the action
// from the contact posture. For an arm whose posture from the prepose's IK runs its wrist or
// forearm into a neighbour on the way down: here the posture at the contact decides, and the
// prepose is reached in whatever posture the line back leads to. *q_key gets the key pose (the
// reversed line's start, checked under the free query); false with *why set, *reached_T
// telling whether a free contact posture was found.
bool ContactFirstLines(const Kinematics& kin, const RobotCollisionModel& collision,
                       const Scene& scene, const ManipulationTask& task, const Attempt& at,
                       const Eigen::VectorXd& q_seed, const Queries& queries,
                       const std::vector<int>& touching_T, const ManipulationOptions& options,
                       Eigen::VectorXd* q_key, std::vector<Segment>* out, bool* reached_T,
                       std::string* why) {
  ContactPosture c = AtTheContact(kin, collision, scene, at, at.idle_target, q_seed, queries,
                                  options, nullptr, why);
  *reached_T = c.reached;
  if (!c.reached) return false;
  std::optional<Segment>& approach = c.approach;
  if (!approach) {
    *why = "backward from the contact: " + *why;
    return false;
  }
  std::reverse(approach->q.begin(), approach->q.end());
  if (const CollisionResult c = collision.Check(approach->q.front(), queries.free); !c.free) {
    *why =
        "backward from the contact: the prepose posture meets " + collision.Describe(c.hit, &scene);
    return false;
  }
  auto act = ActionSegment(kin, collision, scene, task, at, queries, touching_T, c.at_T, c.q,
                           options, why);
  if (!act) {
    *why = "from the contact: " + *why;
    return false;
  }
  *q_key = approach->q.front();
  out->push_back(std::move(*approach));
  out->push_back(std::move(*act));
  return true;
}

// A one-hand attempt's key pose and acting lines (no securing palm): the key pose's
// collision-free IK from q_seed (postures searched) and the acting lines from there; where
// the key pose is reached but every posture found collides, or its lines fail, the lines
// planned from the contact (ContactFirstLines). The failure's stage
// is no IK when neither found a free posture (at the prepose or the contact), else no plan;
// *why names both reasons. *reached (optional) is set when the key pose's IK reached its
// targets, collisions aside.
PlanFailure OneHandLines(const Kinematics& kin, const RobotCollisionModel& collision,
                         const Scene& scene, const ManipulationTask& task, const Attempt& at,
                         const Eigen::VectorXd& q_seed, const Queries& queries,
                         const std::vector<int>& touching_T, const ManipulationOptions& options,
                         Eigen::VectorXd* q_key, std::vector<Segment>* out, std::string* why,
                         bool* reached = nullptr) {
  std::optional<Eigen::Isometry3d> X_low[2];
  KeyPalmPoses(at, X_low);
  const FreeIkResult ik =
      FreeIk(kin, collision, scene, X_low, q_seed, queries.free, options, nullptr, at.reach, true);
  if (reached && ik.reached) *reached = true;
  std::string first;
  if (ik.ok) {
    Eigen::Isometry3d cur[2] = {kin.PalmPose(Hand::kLeft, ik.q), kin.PalmPose(Hand::kRight, ik.q)};
    if (ActingLines(kin, collision, scene, task, at, queries, touching_T, options, ik.q, cur, out,
                    &first)) {
      *q_key = ik.q;
      return PlanFailure::kNone;
    }
    out->clear();
  } else {
    first = "no collision-free IK solution with the " + std::string(HandName(at.H_T)) +
            " palm at " + at.acting->name + ": " + ik.why;
  }
  // A prepose no start reached (out of reach, or the IK's starts missed it) is not tried from
  // the contact: the line back would have to reach it too.
  if (!ik.reached) {
    *why = first;
    return PlanFailure::kNoIk;
  }
  bool reached_T = false;
  std::string second;
  if (ContactFirstLines(kin, collision, scene, task, at, q_seed, queries, touching_T, options,
                        q_key, out, &reached_T, &second)) {
    return PlanFailure::kNone;
  }
  out->clear();
  *why = first + "; planned from the contact: " + second;
  return ik.ok || reached_T ? PlanFailure::kNoPlan : PlanFailure::kNoIk;
}

// Algorithm 1's lines planned from the contact, for an attempt whose plan from the key pose
// failed (its posture collides, or the securing palm's way in, the closing onto S, the acting
// approach or the action fails from it): a collision-free posture with the acting palm at p_T
// and the securing palm at its grasp (FreeIk under the approach query, in which the acting hand
// may touch T and the securing hand S; postures searched), then, walked backward from it as
// checked Cartesian lines and reversed: the acting approach (prepose -> p_T, the securing palm
// holding), the securing grasp (standoff -> grasp) and the securing palm's way in (approach
// point -> standoff). The key pose is where the lines back arrive (checked free), the transits
// lead there, and the action starts from the contact posture. As ContactFirstLines for one
// hand: the posture at the contact decides, where the key pose's posture led an arm into the
// heap, the torso or the table on the way. Empty with *why set.
std::optional<MotionPlan> SecuredFromContact(
    const Kinematics& kin, const RobotCollisionModel& collision, const Scene& scene,
    const ManipulationTask& task, const Attempt& at, const MotionPlan& ready,
    const Queries& queries, const CollisionQuery& grasp, const std::vector<int>& touching_T,
    const ManipulationOptions& options, PlanStageResult* stage, std::string* why) {
  const int iT = static_cast<int>(at.H_T), iS = static_cast<int>(at.H_S);
  // Backward: acting palm p_T -> prepose, then securing palm grasp -> standoff -> approach point.
  ContactPosture c = AtTheContact(kin, collision, scene, at, at.secure->X_WP_grasp, ready.q_ready,
                                  queries, options, at.posture, why);
  std::optional<Segment>& approach = c.approach;
  if (!approach) return std::nullopt;
  Eigen::Isometry3d cur[2] = {c.at_T[0], c.at_T[1]};
  cur[iT] = at.acting->p_pre;
  Eigen::Isometry3d to[2] = {cur[0], cur[1]};
  to[iS] = at.secure->X_WP;
  std::optional<Segment> closing =
      CheckedLine(kin, collision, scene, cur, to, approach->q.back(), grasp, options,
                  "MoveBody (securing grasp)", options.approach_palm_speed_mps, why);
  if (!closing) return std::nullopt;
  cur[iS] = to[iS];
  to[iS].translation() = at.approach_W;
  std::optional<Segment> palm_in =
      CheckedLine(kin, collision, scene, cur, to, closing->q.back(), queries.free, options,
                  "MoveBody (securing palm in)", options.palm_speed_mps, why);
  if (!palm_in) return std::nullopt;
  // The ends the lines back start from are checked under the queries of the forward motion:
  // the acting prepose with the securing palm closed (the closing's), the standoff (free).
  for (const auto& [q, query] :
       {std::pair<const Eigen::VectorXd*, const CollisionQuery*>{&approach->q.back(), &grasp},
        {&closing->q.back(), &queries.free}}) {
    if (const CollisionResult c = collision.Check(*q, *query); !c.free) {
      *why = "backward from the contact: " + collision.Describe(c.hit, &scene);
      return std::nullopt;
    }
  }
  auto act = ActionSegment(kin, collision, scene, task, at, queries, touching_T, c.at_T, c.q,
                           options, why);
  if (!act) {
    *why = "from the contact: " + *why;
    return std::nullopt;
  }
  for (Segment* s : {&*approach, &*closing, &*palm_in}) std::reverse(s->q.begin(), s->q.end());
  MotionPlan plan = ready;
  plan.acting = at.H_T;
  plan.acting_candidate = at.acting->name;
  plan.secure_how = at.secure->how;
  plan.X_WP_secure = at.secure->X_WP_grasp;
  plan.planned_from_contact = true;
  const Eigen::VectorXd& q_low = palm_in->q.front();
  Eigen::Isometry3d low[2] = {kin.PalmPose(Hand::kLeft, q_low), kin.PalmPose(Hand::kRight, q_low)};
  if (!PlanTransits(kin, collision, scene, q_low, low, queries.free, options, &plan, stage, why)) {
    return std::nullopt;
  }
  plan.segments.push_back(std::move(*palm_in));
  plan.segments.push_back(std::move(*closing));
  plan.move_body = static_cast<int>(plan.segments.size());
  plan.segments.push_back(std::move(*approach));
  plan.segments.push_back(std::move(*act));
  return plan;
}

// The plan of an Algorithm 1 attempt from its key pose q_low: the transits there, the
// securing palm's way in (SecuringPalmIn) and its closing onto S (a checked line under the
// grasp query), then the acting approach and action (ActingLines). Empty with *why set.
std::optional<MotionPlan> FromKeyPose(const Kinematics& kin, const RobotCollisionModel& collision,
                                      const Scene& scene, const ManipulationTask& task,
                                      const Attempt& at, const MotionPlan& ready,
                                      const Queries& queries, const CollisionQuery& grasp,
                                      const std::vector<int>& touching_T,
                                      const ManipulationOptions& options,
                                      const Eigen::VectorXd& q_low, PlanStageResult* stage,
                                      std::string* why) {
  const int iS = static_cast<int>(at.H_S);
  MotionPlan plan = ready;
  plan.acting = at.H_T;
  plan.acting_candidate = at.acting->name;
  plan.secure_how = at.secure->how;
  plan.X_WP_secure = at.secure->X_WP_grasp;
  Eigen::Isometry3d cur[2] = {kin.PalmPose(Hand::kLeft, q_low), kin.PalmPose(Hand::kRight, q_low)};
  if (!PlanTransits(kin, collision, scene, q_low, cur, queries.free, options, &plan, stage, why)) {
    return std::nullopt;
  }
  Eigen::VectorXd q = q_low;
  Eigen::Isometry3d to[2] = {cur[0], cur[1]};
  to[iS] = at.secure->X_WP;
  if (!SecuringPalmIn(kin, collision, scene, to, queries.free, options, &q, cur, &plan.segments,
                      stage, why)) {
    return std::nullopt;
  }
  to[iS] = at.secure->X_WP_grasp;
  auto s = CheckedLine(kin, collision, scene, cur, to, q, grasp, options,
                       "MoveBody (securing grasp)", options.approach_palm_speed_mps, why);
  if (!s) return std::nullopt;
  q = s->q.back();
  cur[iS] = to[iS];
  plan.segments.push_back(std::move(*s));
  std::vector<Segment> acting;
  if (!ActingLines(kin, collision, scene, task, at, queries, touching_T, options, q, cur, &acting,
                   why)) {
    return std::nullopt;
  }
  plan.move_body = static_cast<int>(plan.segments.size());
  for (Segment& a : acting) plan.segments.push_back(std::move(a));
  return plan;
}

// An Algorithm 1 attempt (a securing palm): the key pose's collision-free IK from the ready
// pose (the acting palm at its prepose, the securing palm at its approach point), the transits
// there, the securing palm's way in and its closing onto S, then the acting approach and
// action. Where the key pose is reached but its posture collides or something after it fails,
// the lines are planned from the contact (SecuredFromContact; an attempt that plans from the
// key pose plans as before). Empty on failure, noted at the stage of the plan from the key
// pose (`no IK` when no posture there is free, else `no plan`), with both reasons.
std::optional<MotionPlan> SecuredAttempt(
    const Kinematics& kin, const RobotCollisionModel& collision, const Scene& scene,
    const ManipulationTask& task, const Attempt& at, const MotionPlan& ready,
    const Queries& queries, const CollisionQuery& grasp, const std::vector<int>& touching_T,
    const ManipulationOptions& options, PlanStageResult* stage) {
  std::optional<Eigen::Isometry3d> X_low[2];
  KeyPalmPoses(at, X_low);
  const FreeIkResult ik_low = FreeIk(kin, collision, scene, X_low, ready.q_ready, queries.free,
                                     options, at.posture, at.reach);
  stage->key_pose_reached = stage->key_pose_reached || ik_low.reached;
  PlanFailure failure = PlanFailure::kNoIk;
  std::string why;
  if (!ik_low.ok) {
    why = "no collision-free IK solution with the " + std::string(HandName(at.H_T)) + " palm at " +
          at.acting->name + ": " + ik_low.why;
  } else {
    failure = PlanFailure::kNoPlan;
    if (auto plan = FromKeyPose(kin, collision, scene, task, at, ready, queries, grasp, touching_T,
                                options, ik_low.q, stage, &why)) {
      return plan;
    }
  }
  // A key pose no start reached is not tried from the contact: the lines back end there too.
  if (ik_low.reached && stage->transits_planned < kMaxTransitPlans) {
    std::string second;
    if (auto plan = SecuredFromContact(kin, collision, scene, task, at, ready, queries, grasp,
                                       touching_T, options, stage, &second)) {
      return plan;
    }
    why += "; planned from the contact: " + second;
  }
  Note(failure, why, stage);
  return std::nullopt;
}

// Plans one attempt in full: key poses (IK, whole-body free), transits (OMPL), the securing
// palm's way in, the approach and the action (Cartesian, checked); with a securing palm,
// SecuredAttempt. Without one the approach and the action start where the transits end
// whatever the transits are, so they are checked first: an attempt whose acting lines fail
// spends no OMPL call (the task's budget of them, kMaxTransitPlans, is left to the candidates
// after it). Empty on failure, noted.
std::optional<MotionPlan> TryAttempt(const Kinematics& kin, const RobotCollisionModel& collision,
                                     const Scene& scene, const ManipulationTask& task,
                                     const Attempt& at, const MotionPlan& ready,
                                     const std::vector<int>& rides_on_T,
                                     const std::vector<int>& touching_T,
                                     const ManipulationOptions& options, PlanStageResult* stage) {
  Queries queries = MakeQueries(collision, task, at.H_T, rides_on_T, options);
  const CollisionQuery grasp = AllowSecuredContact(collision, at, &queries);
  if (at.secure) {
    return SecuredAttempt(kin, collision, scene, task, at, ready, queries, grasp, touching_T,
                          options, stage);
  }
  // Key pose: the acting palm at its prepose, the other at its idle target (or free); the
  // acting lines are planned with it (OneHandLines).
  std::string why;
  Eigen::VectorXd q_low;
  std::vector<Segment> acting;
  const PlanFailure f =
      OneHandLines(kin, collision, scene, task, at, ready.q_ready, queries, touching_T, options,
                   &q_low, &acting, &why, &stage->key_pose_reached);
  if (f != PlanFailure::kNone) {
    Note(f, why, stage);
    return std::nullopt;
  }
  MotionPlan plan = ready;
  plan.acting = at.H_T;
  plan.acting_candidate = at.acting->name;
  Eigen::Isometry3d cur[2] = {kin.PalmPose(Hand::kLeft, q_low), kin.PalmPose(Hand::kRight, q_low)};
  if (!PlanTransits(kin, collision, scene, q_low, cur, queries.free, options, &plan, stage, &why)) {
    Note(PlanFailure::kNoPlan, why, stage);
    return std::nullopt;
  }
  plan.move_body = static_cast<int>(plan.segments.size());
  for (Segment& s : acting) plan.segments.push_back(std::move(s));
  return plan;
}

// The attempts of one hand assignment, in order: acting candidates (best first) times
// securing poses and their approaches, or times the idle palm's targets (free, then ready).
std::optional<MotionPlan> PlanForHands(const Kinematics& kin, const RobotCollisionModel& collision,
                                       const Scene& scene, const SeenScene& seen,
                                       const ManipulationTask& task, int S, Hand H_T, Hand H_S,
                                       const std::vector<ActingCandidate>& acting,
                                       const MotionPlan& ready, const std::vector<int>& rides_on_T,
                                       const std::vector<int>& touching_T,
                                       const ManipulationOptions& options, const ArmReach& reach,
                                       PlanStageResult* stage) {
  std::vector<SecurePose> secure;
  if (S >= 0) {
    secure = SecurePoses(seen, S, task.target, H_S, options);
    if (secure.empty()) {
      Note(PlanFailure::kNoClearPose,
           "no securing pose of " + scene.objects[S].id + " for the " + HandName(H_S) +
               " hand clear of the heap" +
               (seen.match.SeenOf(S) < 0 || seen.match.SeenOf(task.target) < 0
                    ? " (S or T is not in the decision scene)"
                    : ""),
           stage);
      return std::nullopt;
    }
  }
  const std::vector<RankedSecurePose> ranked =
      RankByReach(kin, collision, scene, H_S, secure, ready.q_ready, options);
  int tried = 0;
  for (const ActingCandidate& c : acting) {
    if (tried++ >= kMaxActingTried || stage->transits_planned >= kMaxTransitPlans) break;
    ++stage->candidates_tried;
    Attempt at{H_T, H_S, &c, nullptr, Eigen::Vector3d::Zero(), std::nullopt};
    at.reach = &reach;
    if (S < 0) {
      for (const std::optional<Eigen::Isometry3d>& idle :
           {std::optional<Eigen::Isometry3d>(),
            std::optional<Eigen::Isometry3d>(ready.X_ready[static_cast<int>(H_S)])}) {
        at.idle_target = idle;
        if (auto plan = TryAttempt(kin, collision, scene, task, at, ready, rides_on_T, touching_T,
                                   options, stage)) {
          return plan;
        }
      }
      continue;
    }
    // Poses whose hand would meet the acting hand or T are not tried; when that leaves none
    // for this acting candidate, that is its (geometric) failure.
    int apart = 0;
    for (const RankedSecurePose& p : ranked) {
      if (!HandsApart(scene.objects[task.target], c, *p.pose, options.approach_clearance_m)) {
        continue;
      }
      ++apart;
      at.secure = p.pose;
      at.posture = p.posture ? &*p.posture : nullptr;
      for (const Eigen::Vector3d& a : p.pose->approaches_W) {
        at.approach_W = a;
        if (auto plan = TryAttempt(kin, collision, scene, task, at, ready, rides_on_T, touching_T,
                                   options, stage)) {
          return plan;
        }
      }
    }
    if (apart == 0) {
      Note(PlanFailure::kNoClearPose,
           "no securing pose of " + scene.objects[S].id + " for the " + HandName(H_S) +
               " hand clear of the " + HandName(H_T) + " hand at " + c.name + " and of the moved " +
               scene.objects[task.target].id,
           stage);
    }
  }
  return std::nullopt;
}

// For a lift with no grasp clear of the heap: "; least blocked grasp: <LeastBlocked>" over
// every grasp ActingCandidates tries (centred and overhanging), or empty.
std::string LiftLeastBlocked(const Scene& scene, int target, const std::vector<int>& rides_on_T,
                             const ManipulationOptions& options) {
  const Raise raise = LiftRaise(scene, target, rides_on_T, options);
  std::vector<ActingCandidate> all = LiftCandidates(scene, target, raise.u_W, raise.name, options);
  for (ActingCandidate& c : LiftOverhangCandidates(scene, target, raise.u_W, raise.name, options)) {
    all.push_back(std::move(c));
  }
  const std::string least =
      LeastBlocked(scene, target, all, options.approach_clearance_m, rides_on_T, "", nullptr);
  return least.empty() ? "" : "; least blocked grasp: " + least;
}

// The push's feasibility by the geometric rule alone in each of the kPushDirectionCount
// directions a task list may pick (robot/push_direction.h), for a refused push's message:
// "; of 16 push directions: T's sweep blocked in A, no push contact clear in B, clear in C".
// A = 16 means no robot pushes T without knocking a neighbour (T's swept volume enters an
// object that does not ride on it whichever way it goes); B counts directions where T could
// go but this hand finds no contact pose clear of the heap.
std::string PushDirectionsTally(const Scene& scene, const ManipulationTask& task,
                                const std::vector<int>& rides_on_T,
                                const ManipulationOptions& options) {
  int blocked = 0, no_contact = 0, clear = 0;
  // Over the directions T could go but no contact is clear: the least blocked contact.
  std::string least;
  double least_m = -std::numeric_limits<double>::infinity();
  for (const PushDirection& d : PushDirectionsFrom(0)) {
    ManipulationTask t = task;
    t.direction_W = d.d_W;
    if (PushSweepObstacle(scene, t, rides_on_T, options) >= 0) {
      ++blocked;
    } else if (ActingCandidates(scene, t, options, rides_on_T).empty()) {
      ++no_contact;
      double m = -std::numeric_limits<double>::infinity();
      const std::string here =
          LeastBlocked(scene, task.target, PushCandidates(scene, t, options),
                       options.approach_clearance_m, rides_on_T, d.name + " ", &m);
      if (!here.empty() && (least.empty() || m > least_m)) {
        least = here;
        least_m = m;
      }
    } else {
      ++clear;
    }
  }
  return "; of " + std::to_string(kPushDirectionCount) + " push directions: T's sweep blocked in " +
         std::to_string(blocked) + ", no push contact clear in " + std::to_string(no_contact) +
         ", clear in " + std::to_string(clear) +
         (least.empty() ? std::string() : "; least blocked contact: " + least);
}

}  // namespace

PlanStageResult PlanManipulation(const Kinematics& kin, const RobotCollisionModel& collision,
                                 const Scene& scene, const ManipulationTask& task, int S,
                                 const std::vector<int>& rides_on_T,
                                 const ManipulationOptions& options,
                                 const SeenScene* decision_scene, const Extraction* extraction) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0_s = ThreadCpu_s();
  const SceneCorrespondence itself =
      decision_scene ? SceneCorrespondence{} : IdentityCorrespondence(scene);
  const SeenScene seen = decision_scene ? *decision_scene : SeenScene{scene, itself};
  PlanStageResult out;
  auto done = [&]() -> PlanStageResult {
    out.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.planning_cpu_s = ThreadCpu_s() - cpu0_s;
    return std::move(out);
  };
  MotionPlan ready;
  std::string why;
  if (!PlanReady(kin, options, &ready, &why)) {
    Note(PlanFailure::kNoIk, why, &out);
    return done();
  }
  // A push whose target would sweep into an object that does not ride on it is refused
  // before any arm moves: the robot would knock that object over.
  if (task.action == ActionType::kPush) {
    if (const int j = PushSweepObstacle(scene, task, rides_on_T, options); j >= 0) {
      Note(PlanFailure::kNoClearPose,
           "pushed, " + scene.objects[task.target].id + " would hit " + scene.objects[j].id +
               PushDirectionsTally(scene, task, rides_on_T, options),
           &out);
      out.geometry_only = true;
      return done();
    }
  }
  // A lift whose target would hit an object that does not ride on it in every raise
  // direction (LiftRaise) is refused the same way, unless an extraction slides it out first.
  const bool slide = extraction && task.action == ActionType::kLift;
  if (task.action == ActionType::kLift && !slide) {
    if (const Raise r = LiftRaise(scene, task.target, rides_on_T, options); r.obstacle >= 0) {
      Note(PlanFailure::kNoClearPose,
           "lifted, " + scene.objects[task.target].id + " would hit " +
               scene.objects[r.obstacle].id + " (straight up and at every tilt tried)",
           &out);
      out.geometry_only = true;
      return done();
    }
  }
  const std::vector<ActingCandidate> acting =
      slide ? FollowExtraction(ActingCandidates(scene, task, options, rides_on_T), *extraction,
                               options)
            : ActingCandidates(scene, task, options, rides_on_T);
  if (acting.empty()) {
    Note(PlanFailure::kNoClearPose,
         std::string(task.action == ActionType::kLift ? "no grasp" : "no push contact") + " of " +
             scene.objects[task.target].id + " clear of the heap" +
             (task.action == ActionType::kPush
                  ? PushDirectionsTally(scene, task, rides_on_T, options)
                  : LiftLeastBlocked(scene, task.target, rides_on_T, options)),
         &out);
    out.geometry_only = true;
    return done();
  }
  if (const std::string blocked = ReadyBlocked(collision, scene, ready.q_ready, options);
      !blocked.empty()) {
    Note(PlanFailure::kNoPlan, blocked, &out);
    return done();
  }
  const std::vector<int> touching_T = NearT(scene, task.target, kTouching_m);
  const auto heuristic = ChooseHands(options.X_WB, scene.objects[task.target].position_WB);
  const ArmReach reach(kin);
  for (const auto& [H_T, H_S] : {heuristic, std::make_pair(heuristic.second, heuristic.first)}) {
    if (auto plan = PlanForHands(kin, collision, scene, seen, task, S, H_T, H_S, acting, ready,
                                 rides_on_T, touching_T, options, reach, &out)) {
      out.plan = std::move(plan);
      out.failure = PlanFailure::kNone;
      out.why.clear();
      return done();
    }
  }
  if (out.failure == PlanFailure::kNoIk && !out.key_pose_reached) out.why += kOutOfReachNote;
  return done();
}

namespace {

// ActingReach from the ready pose q_ready (PlanReady's): the plan's one-hand key pose and
// acting lines (OneHandLines, the other palm free), for at most max_candidates candidates per
// arm; *ik_solves counts the candidates tried.
std::string ActingReachFrom(const Kinematics& kin, const RobotCollisionModel& collision,
                            const Scene& scene, const ManipulationTask& task,
                            const std::vector<ActingCandidate>& candidates,
                            const std::vector<int>& rides_on_T, const ManipulationOptions& options,
                            const Eigen::VectorXd& q_ready, const ArmReach& reach,
                            int max_candidates, int* ik_solves) {
  const std::vector<int> touching_T = NearT(scene, task.target, kTouching_m);
  const auto heuristic = ChooseHands(options.X_WB, scene.objects[task.target].position_WB);
  for (const auto& [H_T, H_S] : {heuristic, std::make_pair(heuristic.second, heuristic.first)}) {
    const Queries queries = MakeQueries(collision, task, H_T, rides_on_T, options);
    const int tried = std::min(static_cast<int>(candidates.size()), max_candidates);
    for (int k = 0; k < tried; ++k) {
      Attempt at{H_T, H_S, &candidates[k], nullptr, Eigen::Vector3d::Zero(), std::nullopt};
      at.reach = &reach;
      if (ik_solves) ++*ik_solves;
      Eigen::VectorXd q_key;
      std::vector<Segment> lines;
      std::string why;
      if (OneHandLines(kin, collision, scene, task, at, q_ready, queries, touching_T, options,
                       &q_key, &lines, &why) == PlanFailure::kNone) {
        return std::string(HandName(H_T)) + " hand at " + candidates[k].name;
      }
    }
  }
  return "";
}

}  // namespace

std::string ActingReach(const Kinematics& kin, const RobotCollisionModel& collision,
                        const Scene& scene, const ManipulationTask& task,
                        const std::vector<ActingCandidate>& candidates,
                        const std::vector<int>& rides_on_T, const ManipulationOptions& options,
                        int* ik_solves) {
  CheckSceneIndex(scene, task.target, "target");
  MotionPlan ready;
  std::string why;
  if (!PlanReady(kin, options, &ready, &why)) return "";
  return ActingReachFrom(kin, collision, scene, task, candidates, rides_on_T, options,
                         ready.q_ready, ArmReach(kin), kMaxActingTried, ik_solves);
}

// Candidates per arm a direction's reach check takes (ActingCandidates interleaves the hand
// styles: the best of each style), so that a target out of reach costs 16 directions times
// two arms times this many failed IK starts sets, not the plan's kMaxActingTried.
constexpr int kReachCandidates = static_cast<int>(std::size(kPushStyles));
// Directions whose reach is checked with IK (those the kinematic test leaves some candidate
// of): beyond them the choice falls back to the first clear direction.
constexpr int kMaxReachIkDirections = 4;

namespace {

// Whether the kinematic test (ArmReach) leaves some arm a chance at one of the first
// kReachCandidates candidates: its prepose and its contact both within reach.
bool AnyMayReach(const ArmReach& reach, const std::vector<ActingCandidate>& candidates) {
  const int n = std::min(static_cast<int>(candidates.size()), kReachCandidates);
  for (int k = 0; k < n; ++k) {
    for (Hand h : {Hand::kLeft, Hand::kRight}) {
      if (reach.MayReach(h, candidates[k].p_pre) && reach.MayReach(h, candidates[k].p_T)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

PushDirectionChoice ChoosePushDirection(const Kinematics& kin, const RobotCollisionModel& collision,
                                        const Scene& scene, ManipulationTask task, int first_axis,
                                        const std::vector<int>& rides_on_T,
                                        const ManipulationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckSceneIndex(scene, task.target, "target");
  const std::vector<PushDirection> directions = PushDirectionsFrom(first_axis);
  PushDirectionChoice out;
  out.direction = directions.front();
  MotionPlan ready;
  std::string why;
  // No reach is checked when the ready pose has no IK or is in collision (no plan starts).
  const bool have_ready = PlanReady(kin, options, &ready, &why) &&
                          ReadyBlocked(collision, scene, ready.q_ready, options).empty();
  const ArmReach reach(kin);
  // In the seeded order: the first clear direction an arm reaches, else the first clear one.
  for (const PushDirection& d : directions) {
    task.direction_W = d.d_W;
    if (PushSweepObstacle(scene, task, rides_on_T, options) >= 0) continue;
    const std::vector<ActingCandidate> candidates =
        ActingCandidates(scene, task, options, rides_on_T);
    if (candidates.empty()) continue;
    if (!out.clear) {
      out.direction = d;
      out.clear = true;
    }
    if (!have_ready) break;
    ++out.reach_checked;
    if (!AnyMayReach(reach, candidates)) continue;
    if (out.reach_ik_checked >= kMaxReachIkDirections) break;
    ++out.reach_ik_checked;
    const std::string reached =
        ActingReachFrom(kin, collision, scene, task, candidates, rides_on_T, options, ready.q_ready,
                        reach, kReachCandidates, nullptr);
    if (!reached.empty()) {
      out.direction = d;
      out.reached = true;
      out.reach = reached;
      break;
    }
  }
  out.choice_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<ActingCandidate> ActingCandidates(const Scene& scene, const ManipulationTask& task,
                                              const ManipulationOptions& options,
                                              const std::vector<int>& rides_on_T) {
  std::vector<ActingCandidate> all;
  if (task.action == ActionType::kLift) {
    const Raise raise = LiftRaise(scene, task.target, rides_on_T, options);
    all = LiftCandidates(scene, task.target, raise.u_W, raise.name, options);
  } else {
    all = PushCandidates(scene, task, options);
  }
  std::vector<ActingCandidate> out;
  auto keep_clear = [&](std::vector<ActingCandidate>& candidates) {
    for (ActingCandidate& c : candidates) {
      if (auto clear =
              Clear(scene, task.target, std::move(c), options.approach_clearance_m, rides_on_T)) {
        out.push_back(std::move(*clear));
      }
    }
  };
  keep_clear(all);
  // A lift with no grasp centred on T clear of the heap tries the hand overhanging T.
  if (out.empty() && task.action == ActionType::kLift) {
    const Raise raise = LiftRaise(scene, task.target, rides_on_T, options);
    std::vector<ActingCandidate> overhang =
        LiftOverhangCandidates(scene, task.target, raise.u_W, raise.name, options);
    keep_clear(overhang);
  }
  std::stable_sort(out.begin(), out.end(), [](const ActingCandidate& a, const ActingCandidate& b) {
    return a.clearance_m > b.clearance_m;
  });
  // Families interleaved: a candidate's rank is its place within its family (ties keep the
  // clearance order).
  std::vector<int> seen;
  std::vector<std::pair<int, std::size_t>> rank;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int f = out[i].family;
    if (f >= static_cast<int>(seen.size())) seen.resize(f + 1, 0);
    rank.emplace_back(seen[f]++, i);
  }
  std::stable_sort(rank.begin(), rank.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ActingCandidate> ranked;
  ranked.reserve(out.size());
  for (const auto& r : rank) ranked.push_back(std::move(out[r.second]));
  return ranked;
}

int PushSweepObstacle(const Scene& scene, const ManipulationTask& task,
                      const std::vector<int>& rides_on_T, const ManipulationOptions& options) {
  const Object& T = scene.objects[task.target];
  const Eigen::Vector3d d = HorizontalDirection(task.direction_W);
  const Shape swept = ShrunkBy(T.shape, kTouchInset_m);
  const double length = options.push_distance_m;
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.005)));
  const double r_T = ShapeBoundingRadius(T.shape);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == task.target ||
        std::find(rides_on_T.begin(), rides_on_T.end(), j) != rides_on_T.end()) {
      continue;
    }
    const Object& o = scene.objects[j];
    if (!SpheresWithin(o, T.position_WB, r_T, length)) continue;
    for (int k = 1; k <= n; ++k) {
      Eigen::Isometry3d X = T.X_WB();
      X.translation() += d * (length * k / n);
      if (WithinDistance(swept, X, o.shape, o.X_WB(), 0.0)) return j;
    }
  }
  return -1;
}

int LiftSweepObstacle(const Scene& scene, const ManipulationTask& task,
                      const std::vector<int>& rides_on_T, const ManipulationOptions& options) {
  return LiftRaise(scene, task.target, rides_on_T, options).obstacle;
}

const char* PlanFailureName(PlanFailure f) {
  switch (f) {
    case PlanFailure::kNone:
      return "none";
    case PlanFailure::kNoClearPose:
      return "no clear pose";
    case PlanFailure::kNoIk:
      return "no IK";
    case PlanFailure::kNoPlan:
      return "no plan";
  }
  return "none";
}

}  // namespace supportbench
