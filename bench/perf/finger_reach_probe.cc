// A model probe for issue #25's "this hand" group: would a hand with a finger, or a
// parallel-jaw gripper, find a pose clear of the heap where the flat hand box finds none?
//
// For every task of a scored set whose one-hand run (SET/scenes/*/robot_runs.json, written by
// `supportbench table`) is unreachable because no grasp or push contact of the flat hand box
// (robot/manipulation_geometry.h: 14 x 9 x 3 cm) is clear of the heap although T's way is
// clear somewhere (tools/unreachable_split.py's "this hand"), it re-creates the plan's push
// directions and raise, and tests hand geometries as robot/motion_plan.cc's Clear() tests the
// hand box: every box of the hand keeps approach_clearance_m (5 mm) from every object but T at
// the contact pose, along the approach from the prepose and along the action (what rides on T
// skipped), every 5 mm:
//   (a) the plan's own candidates with the flat hand box: blocked everywhere, as the run says
//       (the probe's own check; exit 1 when it finds a clear one);
//   (b) pushes: a finger poke, a finger box (2 x 2 x 7 cm) whose tip is at the plan's push
//       contact points, pointing along the push direction or 45 or 90 degrees down, the palm
//       box behind / above it in line with the finger, at two palm rolls and three places of
//       the finger on the palm's edge; approached from behind (the plan's) or from above;
//   (c) lifts: a parallel-jaw grasp, two finger boxes (2 x 2 x 6 cm) at T's two opposite sides
//       (a box's horizontal face pairs, eight yaws on round sides), the grip through T's centre
//       or half its extent to either side, the palm box above T's top where the fingers hang
//       from it, approached from above and raised as the plan raises T;
//   (d) pushes: a slide, the flat hand box palm down on T's top at the plan's top-grasp poses
//       (LiftCandidates' top styles, every finger yaw and offset), pressed kSlidePress_m into T,
//       approached from lift_prepose_m above and dragged with T along the push direction over
//       push_distance_m (what rides on T skipped along the drag, as the plan skips it).
// Where a geometry finds no clear pose, the part that blocks: "palm" when some pose has its
// fingers clear and only the palm blocked, else "finger" when some pose has only the fingers
// blocked, else "both", or "no contact point" when the plan's contact rules leave no pose; and
// per task the best pose's clearance where it stands (whole hand, fingers alone, whole mm);
// the tasks clear per pose kind, and per place of the finger on the palm's end.
// Nothing here changes a plan: it reads the sets and prints Markdown on stdout.
//
//   bench_finger_reach_probe SET_DIR [SET_DIR ...] [--finger-length-m L] [--jaw-length-m L]
//       [--finger-width-m W] [--jaw-gap-m G] [--gripper-palm-width-m W] [--tasks] [--check-all]
//       [--finger-cost]
//
// --tasks adds one line per task; --check-all also checks, for every one-hand run of the set,
// that the probe's box check keeps exactly the candidates the plan keeps (ActingCandidates);
// --finger-cost counts, over every one-hand run where the flat hand has a clear candidate, the
// runs that keep one when the hand carries a rigid finger on its end (what a fixed finger
// costs the grasps and pushes the flat hand reaches today).
// Exit 2 for bad input (naming the flag or file, the field and the value), 1 when a check of
// the probe fails.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "bench/scoring_io.h"
#include "core/contacts.h"
#include "robot/manipulation_geometry.h"
#include "robot/motion_plan.h"
#include "robot/push_direction.h"
#include "robot/raise_direction.h"
#include "scenes/scene_io.h"

namespace supportbench {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace manipulation;  // NOLINT: the shared palm and extent helpers

constexpr double kPi = 3.14159265358979323846;

// The alternative hands' sizes (m) and the jaws' opening beyond T (per side).
struct HandSizes {
  double finger_length_m = 0.07;
  double finger_width_m = 0.02;
  double jaw_length_m = 0.06;
  double jaw_gap_m = 0.002;  // ManipulationOptions::grasp_clearance_m, as a side grasp
  double gripper_palm_width_m = 2 * kHandHalfWidth_m;
};

// ---------------------------------------------------------------------------------------------
// Hands as boxes, and the plan's clearance check on them.

// Which part of a hand a box is (bits of a mask: 0 = nothing blocked).
constexpr int kFinger = 1, kPalm = 2;

// One box of a hand, placed in W at the contact pose.
struct HandBox {
  int part = kPalm;
  Shape box;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

// A hand at its contact pose: its boxes, and the translations of its prepose and of the
// action's end from there (the hand keeps its orientation, as the plan's lines do).
struct HandPose {
  std::string name;
  std::string kind;  // its family in the report ("finger 45 deg down, roll 0, from above")
  std::vector<HandBox> boxes;
  Eigen::Vector3d pre_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_W = Eigen::Vector3d::Zero();
  bool plan_approach = true;   // approached as the plan approaches (pushes: from behind)
  double finger_offset_m = 0;  // a finger poke's finger across the palm's end (FingerHand)
};

// A box of size s_m with its axes the columns of R_W (a rotation) at centre c_W.
HandBox MakeBox(int part, const Eigen::Vector3d& s_m, const Eigen::Matrix3d& R_W,
                const Eigen::Vector3d& c_W) {
  HandBox b;
  b.part = part;
  b.box = Box{s_m};
  b.X_WB.linear() = R_W;
  b.X_WB.translation() = c_W;
  return b;
}

// The support of a placed box along a world direction n_W: max over its points of x.n.
double Support(const HandBox& b, const Eigen::Vector3d& n_W) {
  return b.X_WB.translation().dot(n_W) + ShapeSupport(b.box, b.X_WB.linear().transpose() * n_W);
}

// The mask of the parts of `boxes`, shifted by s_W, that come closer than margin_m to an object
// of `scene` other than T (`target`) and `skip` (as motion_plan.cc HandObstacle: every
// object, static ones included, at the one margin).
int BlockedParts(const Scene& scene, int target, const std::vector<HandBox>& boxes,
                 const Eigen::Vector3d& s_W, double margin_m, const std::vector<int>& skip) {
  int mask = 0;
  for (const HandBox& b : boxes) {
    if (mask & b.part) continue;
    Eigen::Isometry3d X = b.X_WB;
    X.translation() += s_W;
    const double r_box = ShapeBoundingRadius(b.box);
    for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
      if (j == target || std::find(skip.begin(), skip.end(), j) != skip.end()) continue;
      const Object& o = scene.objects[j];
      if ((o.position_WB - X.translation()).norm() >
          r_box + ShapeBoundingRadius(o.shape) + margin_m) {
        continue;
      }
      if (WithinDistance(b.box, X, o.shape, o.X_WB(), margin_m)) {
        mask |= b.part;
        break;
      }
    }
  }
  return mask;
}

// The plan's checks of one hand pose (motion_plan.cc Clear): the parts blocked anywhere at the
// pose, on the approach from the prepose and along the action (`rides_on_T` skipped there),
// each line every 5 mm with both ends; and whether the pose itself is clear.
struct Verdict {
  int parts = 0;
  bool pose_clear = false;
};
Verdict CheckHand(const Scene& scene, int target, const HandPose& h, double margin_m,
                  const std::vector<int>& rides_on_T) {
  Verdict v;
  v.parts = BlockedParts(scene, target, h.boxes, Eigen::Vector3d::Zero(), margin_m, {});
  v.pose_clear = v.parts == 0;
  auto line = [&](const Eigen::Vector3d& to, const std::vector<int>& skip) {
    const int n = std::max(1, static_cast<int>(std::ceil(to.norm() / 0.005)));
    for (int k = 1; k <= n && v.parts != (kFinger | kPalm); ++k) {
      v.parts |=
          BlockedParts(scene, target, h.boxes, to * (static_cast<double>(k) / n), margin_m, skip);
    }
  };
  line(h.pre_W, {});
  line(h.end_W, rides_on_T);
  return v;
}

// How close the boxes of `parts` of a hand at its pose come to the heap (T excepted), in whole
// millimetres: the largest of 0, 1, ... mm up to margin_m that they all keep (-1: they overlap
// an object). For a pose that is blocked: how far the threshold is from clearing it.
int PoseClearance_mm(const Scene& scene, int target, const HandPose& h, int parts,
                     double margin_m) {
  std::vector<HandBox> boxes;
  for (const HandBox& b : h.boxes) {
    if (b.part & parts) boxes.push_back(b);
  }
  int mm = -1;
  for (int m = 0; m <= std::lround(margin_m * 1000); ++m) {
    if (BlockedParts(scene, target, boxes, Eigen::Vector3d::Zero(), m / 1000.0, {}) != 0) break;
    mm = m;
  }
  return mm;
}

// The flat hand box of a plan candidate (HandBoxPose at its palm pose) as a HandPose; with a
// fixed finger (`finger_offset_m` given), also a finger box beyond the hand's end along the
// fingers (+x_P), `finger_offset_m` across it (y_P) and flush with the palm face (z_P = 0), as
// a rigid index finger would sit on the flat hand (the finger of FingerHand).
HandPose FlatHand(const ActingCandidate& c, std::optional<double> finger_offset_m = std::nullopt,
                  const HandSizes& s = {}) {
  HandPose h;
  h.name = c.name;
  HandBox b;
  b.box = Box{Eigen::Vector3d(2 * kHandHalfLength_m, 2 * kHandHalfWidth_m, kHandThickness_m)};
  b.X_WB = HandBoxPose(c.p_T);
  h.boxes = {b};
  if (finger_offset_m) {
    HandBox f;
    f.part = kFinger;
    f.box = Box{Eigen::Vector3d(s.finger_length_m, s.finger_width_m, s.finger_width_m)};
    f.X_WB = c.p_T * Eigen::Translation3d(kHandHalfLength_m + s.finger_length_m / 2,
                                          *finger_offset_m, -s.finger_width_m / 2);
    h.boxes.push_back(f);
  }
  h.pre_W = c.p_pre.translation() - c.p_T.translation();
  h.end_W = c.p_end.translation() - c.p_T.translation();
  return h;
}

// ---------------------------------------------------------------------------------------------
// The plan's candidates and raise, re-created.

// Objects within near_m of T at rest, T excepted (motion_plan.cc NearT).
std::vector<int> NearT(const Scene& scene, int target, double near_m) {
  std::vector<int> out;
  const Object& T = scene.objects[target];
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    const Object& o = scene.objects[j];
    if (j != target && WithinDistance(T.shape, T.X_WB(), o.shape, o.X_WB(), near_m)) {
      out.push_back(j);
    }
  }
  return out;
}

// Whether T raised along u_W until lift_height_m higher hits an object that does not ride on
// it, as motion_plan.cc RaiseObstacle sweeps it: T shrunk by 1 mm, every 5 mm, at zero margin
// against objects within approach_clearance_m of T at rest and at that margin against others.
bool RaiseBlocked(const Scene& scene, int target, const Eigen::Vector3d& u_W,
                  const std::vector<int>& rides_on_T, const ManipulationOptions& options) {
  const Object& T = scene.objects[target];
  const Shape carried = ShrunkBy(T.shape, 0.001);
  const double length = options.lift_height_m / u_W.z();
  const int n = std::max(1, static_cast<int>(std::ceil(length / 0.005)));
  const std::vector<int> near = NearT(scene, target, options.approach_clearance_m);
  for (int j = 0; j < static_cast<int>(scene.objects.size()); ++j) {
    if (j == target || std::count(rides_on_T.begin(), rides_on_T.end(), j)) continue;
    const Object& o = scene.objects[j];
    const double margin =
        std::count(near.begin(), near.end(), j) ? 0.0 : options.approach_clearance_m;
    // The bounding-sphere test first (only an object this near can meet the sweep).
    if ((o.position_WB - T.position_WB).norm() >
        ShapeBoundingRadius(T.shape) + ShapeBoundingRadius(o.shape) + length + margin) {
      continue;
    }
    for (int k = 1; k <= n; ++k) {
      Eigen::Isometry3d X = T.X_WB();
      X.translation() += u_W * (length * k / n);
      if (WithinDistance(carried, X, o.shape, o.X_WB(), margin)) return true;
    }
  }
  return false;
}

// The plan's raise of a lift (motion_plan.cc LiftRaise): straight up when clear, else the
// first clear tilt (RaiseDirections' order), else straight up. `suffix` is what the plan adds
// to its candidates' names (", raised 30 deg toward az45"; empty straight up).
struct PlanRaise {
  Eigen::Vector3d u_W = Eigen::Vector3d::UnitZ();
  std::string suffix;
};
PlanRaise RaiseOf(const Scene& scene, int target, const std::vector<int>& rides_on_T,
                  const ManipulationOptions& options) {
  const std::vector<RaiseDirection> raises = RaiseDirections();
  for (std::size_t i = 0; i < raises.size(); ++i) {
    if (RaiseBlocked(scene, target, raises[i].u_W, rides_on_T, options)) continue;
    return {raises[i].u_W, i == 0 ? "" : ", " + raises[i].name};
  }
  return {};
}

// Every candidate the plan generates for `task` before its clearance filter, from the plan's
// own generators: ActingCandidates on a scene holding T alone keeps them all (nothing to
// block them; PushCandidates and LiftCandidates read T alone). A lift's raise there is
// straight up: its end is moved to `raise`, the plan's raise in the true scene. The plan's
// fallback for a lift with none clear, the hand overhanging T (LiftOverhangCandidates), goes
// to *overhang (lifts only): eight finger yaws, the palm moved back until T's top centre is
// 2 cm inside the hand's end.
std::vector<ActingCandidate> PlanCandidates(const Scene& scene, const ManipulationTask& task,
                                            const PlanRaise& raise,
                                            const ManipulationOptions& options,
                                            std::vector<ActingCandidate>* overhang) {
  const Object& T = scene.objects[task.target];
  Scene alone;
  alone.objects = {T};
  ManipulationTask t = task;
  t.target = 0;
  t.from = -1;
  std::vector<ActingCandidate> out = ActingCandidates(alone, t, options, {});
  if (task.action == ActionType::kPush) return out;
  const Eigen::Vector3d rise = options.lift_height_m / raise.u_W.z() * raise.u_W;
  for (ActingCandidate& c : out) {
    c.name += raise.suffix;
    c.p_end = c.p_T;
    c.p_end.translation() += rise;
  }
  for (int k = 0; k < 8; ++k) {
    const double yaw = k * kPi / 4;
    Eigen::Vector3d p = T.position_WB - (kHandHalfLength_m - 0.02) * Yaw(yaw);
    p.z() = MaxZ(T) + options.grasp_clearance_m;
    ActingCandidate c;
    char name[48];
    std::snprintf(name, sizeof(name), "top overhang yaw %.2f", yaw);
    c.name = name + raise.suffix;
    c.p_T = PalmFrame(p, -Eigen::Vector3d::UnitZ(), Yaw(yaw));
    c.p_pre = c.p_T;
    c.p_pre.translation().z() += options.lift_prepose_m;
    c.p_end = c.p_T;
    c.p_end.translation() += rise;
    overhang->push_back(c);
  }
  return out;
}

// How many of the plan's candidates the probe's box check keeps: the main set, or where none
// is clear and the task is a lift, the overhanging grasps (as ActingCandidates keeps them).
// With `finger_offset_m`, the flat hand carries a fixed finger (FlatHand), and a candidate
// whose finger overlaps T (a fingertips-first push: the finger would be inside T) is not kept.
int ClearFlat(const Scene& scene, const ManipulationTask& task, const PlanRaise& raise,
              const std::vector<int>& rides_on_T, const ManipulationOptions& options,
              std::optional<double> finger_offset_m = std::nullopt, const HandSizes& sizes = {}) {
  const Object& T = scene.objects[task.target];
  std::vector<ActingCandidate> overhang;
  const auto count = [&](const std::vector<ActingCandidate>& cs) {
    int n = 0;
    for (const ActingCandidate& c : cs) {
      const HandPose h = FlatHand(c, finger_offset_m, sizes);
      if (finger_offset_m &&
          WithinDistance(h.boxes.back().box, h.boxes.back().X_WB, T.shape, T.X_WB(), 0.0)) {
        continue;
      }
      n += CheckHand(scene, task.target, h, options.approach_clearance_m, rides_on_T).parts == 0;
    }
    return n;
  };
  const int main = count(PlanCandidates(scene, task, raise, options, &overhang));
  return main > 0 ? main : count(overhang);
}

// ---------------------------------------------------------------------------------------------
// (b) The finger poke.

// A finger hand with the fingertip's centre at t_W: the finger box along u_W (unit), its
// sides along y_W (unit, across u) and n = u x y; the palm box (the flat hand's) behind the
// finger's base in line with it, its length along u and its width along y, the finger
// `offset_m` along y from the middle of the palm's end and flush with the palm's face on the
// side of n away from `back_W` (the palm set back toward back_W by the half difference of the
// palm's and the finger's thickness; toward +n when n is across back_W), as an index finger
// continues the palm's surface.
std::vector<HandBox> FingerHand(const Eigen::Vector3d& t_W, const Eigen::Vector3d& u_W,
                                const Eigen::Vector3d& y_W, double offset_m,
                                const Eigen::Vector3d& back_W, const HandSizes& s) {
  Eigen::Matrix3d R;
  R.col(0) = u_W;
  R.col(1) = y_W;
  R.col(2) = u_W.cross(y_W);
  const double L = s.finger_length_m;
  const double toward = R.col(2).dot(back_W) < -1e-9 ? -1.0 : 1.0;
  const double flush = std::max(0.0, (kHandThickness_m - s.finger_width_m) / 2);
  return {
      MakeBox(kFinger, Eigen::Vector3d(L, s.finger_width_m, s.finger_width_m), R,
              t_W - L / 2 * u_W),
      MakeBox(kPalm, Eigen::Vector3d(2 * kHandHalfLength_m, 2 * kHandHalfWidth_m, kHandThickness_m),
              R, t_W - (L + kHandHalfLength_m) * u_W - offset_m * y_W + toward * flush * R.col(2))};
}

// The lowest world z of a hand's boxes of `parts`.
double LowestZ(const std::vector<HandBox>& boxes, int parts) {
  double z = std::numeric_limits<double>::infinity();
  for (const HandBox& b : boxes) {
    if (b.part & parts) z = std::min(z, -Support(b, -Eigen::Vector3d::UnitZ()));
  }
  return z;
}

// Finger pokes of T along d at the plan's push contact points (PushCandidates: a quarter of
// T's width to either side or none, the height rule plus 0-3 cm, push_clearance_m short of
// T's rear face): the finger 0, 45 or 90 degrees below d, the palm's width across d or in the
// vertical plane of d (roll 0 / 90), the finger in the middle of the palm's end or at either
// corner (FingerHand, the palm set back and up). As the plan's: the hand's lowest point
// push_floor_m above T's bottom or the fingertip's centre push_below_com_m below T's centre of
// mass, whichever is higher; the finger covering the line along d through T's centre, and
// reaching below T's top; and the finger leads (no palm beyond it along d), its front at the
// contact point. Each pose twice: approached from behind along d (the plan's way),
// and from above; pushed push_distance_m + push_clearance_m along d.
std::vector<HandPose> FingerPokes(const Object& T, const Eigen::Vector3d& d_W,
                                  const ManipulationOptions& options, const HandSizes& s) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d d = HorizontalDirection(d_W), side = z.cross(d);
  const double rear = Extent(T, -d) + options.push_clearance_m;
  const double z_com = (T.X_WB() * T.p_BoBcm_B).z();
  const double corner = kHandHalfWidth_m - s.finger_width_m / 2;
  std::vector<HandPose> out;
  for (double lateral : {0.0, 0.5, -0.5}) {
    const double w = lateral * Extent(T, lateral >= 0 ? side : Eigen::Vector3d(-side));
    const Eigen::Vector3d p0 = T.position_WB - rear * d + w * side;
    for (int angle_deg : {0, 45, 90}) {
      const double a = angle_deg * kPi / 180;
      const Eigen::Vector3d u = std::cos(a) * d - std::sin(a) * z;
      for (int roll : {0, 90}) {
        const Eigen::Vector3d y = roll == 0 ? side : Eigen::Vector3d(u.cross(side));
        for (double offset : {0.0, corner, -corner}) {
          // At height 0 first: the lowest points and the lead along d fix the placement.
          std::vector<HandBox> hand =
              FingerHand(Eigen::Vector3d(p0.x(), p0.y(), 0), u, y, offset, z - d, s);
          const double lead = Support(hand[0], d);
          if (Support(hand[1], d) > lead + 1e-6) continue;  // the palm would lead
          if (std::abs(w) > Support(hand[0], side) - hand[0].X_WB.translation().dot(side) + 1e-9) {
            continue;  // the finger would not cover T's centre line: it would only turn T
          }
          const double below = -LowestZ(hand, kFinger | kPalm);
          const double finger_below = -LowestZ(hand, kFinger);
          for (double raise : {0.0, 0.01, 0.02, 0.03}) {
            const double h =
                std::max(MinZ(T) + below + options.push_floor_m, z_com - options.push_below_com_m) +
                raise;
            if (h - finger_below > MaxZ(T) - 0.005) continue;  // the finger would pass over T
            const Eigen::Vector3d shift = (p0.dot(d) - lead) * d + h * z;
            HandPose pose;
            for (HandBox& b : hand) {
              HandBox placed = b;
              placed.X_WB.translation() += shift;
              pose.boxes.push_back(placed);
            }
            char name[96];
            std::snprintf(name, sizeof(name),
                          "finger %d deg down roll %d offset %+.3f h+%.2f "
                          "lateral %.2f",
                          angle_deg, roll, offset, raise, w);
            pose.name = name;
            pose.finger_offset_m = offset;
            pose.kind = "finger " + std::to_string(angle_deg) + " deg down, roll " +
                        std::to_string(roll) + ", from behind";
            pose.end_W = (options.push_distance_m + options.push_clearance_m) * d;
            pose.pre_W = -options.push_prepose_m * d;
            out.push_back(pose);
            pose.name += ", from above";
            pose.kind.replace(pose.kind.size() - 6, 6, "above");
            pose.pre_W = options.push_prepose_m * z;
            pose.plan_approach = false;
            out.push_back(pose);
          }
        }
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// (d) The slide.

// How far the palm presses into T's top in a slide (m): the palm face this far below T's top.
constexpr double kSlidePress_m = 0.004;

// The slide poses of a push along d_W: the plan's top grasps of T (every candidate of
// LiftCandidates' top styles, from ActingCandidates on a scene holding T alone, whose name
// starts with "top"), the palm moved down from grasp_clearance_m above T's top to
// kSlidePress_m into it, approached from lift_prepose_m above, dragged push_distance_m along
// d_W.
std::vector<HandPose> SlidePoses(const Object& T, const Eigen::Vector3d& d_W,
                                 const ManipulationOptions& options) {
  Scene alone;
  alone.objects = {T};
  ManipulationTask t;
  t.action = ActionType::kLift;
  t.target = 0;
  t.from = -1;
  std::vector<HandPose> out;
  const Eigen::Vector3d d = HorizontalDirection(d_W);
  for (ActingCandidate c : ActingCandidates(alone, t, options, {})) {
    if (c.name.rfind("top", 0) != 0) continue;
    c.p_T.translation().z() -= options.grasp_clearance_m + kSlidePress_m;
    c.p_pre = c.p_T;
    c.p_pre.translation().z() += options.lift_prepose_m;
    c.p_end = c.p_T;
    c.p_end.translation() += options.push_distance_m * d;
    HandPose h = FlatHand(c);
    h.name = "slide " + c.name;
    h.kind = "slide palm on top";
    out.push_back(std::move(h));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// (c) The parallel-jaw grasp.

// The horizontal closing axes of a parallel-jaw grasp of T: a box's body axes within 20
// degrees of horizontal (its side face pairs); a cylinder lying within 20 degrees of
// horizontal, across its axis and along it (its round side, its end faces); otherwise (a
// sphere, an upright or tilted cylinder, a tilted box) eight yaws 22.5 degrees apart.
std::vector<Eigen::Vector3d> ClosingAxes(const Object& T) {
  const Eigen::Matrix3d R = T.orientation_WB.toRotationMatrix();
  const double horizontal = std::sin(20 * kPi / 180);  // |z| of an axis within 20 deg
  std::vector<Eigen::Vector3d> out;
  auto flat = [](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(v.x(), v.y(), 0).normalized();
  };
  if (std::holds_alternative<Box>(T.shape)) {
    for (int i = 0; i < 3; ++i) {
      if (std::abs(R.col(i).z()) < horizontal) out.push_back(flat(R.col(i)));
    }
  } else if (std::holds_alternative<Cylinder>(T.shape) && std::abs(R.col(2).z()) < horizontal) {
    out.push_back(flat(R.col(2)));
    out.push_back(Eigen::Vector3d::UnitZ().cross(flat(R.col(2))));
  }
  if (out.empty()) {
    for (int k = 0; k < 8; ++k) out.push_back(Yaw(k * kPi / 8));
  }
  return out;
}

// Parallel-jaw grasps of T: per closing axis a, the grip through T's centre or half T's
// extent across a to either side (kept where that point is over T's footprint, as the plan's
// offset top grasps); the two jaws (finger_width_m square, jaw_length_m long, vertical) outside
// T's extent along +-a by jaw_gap_m, their tips push_floor_m above T's bottom or jaw_length_m
// below the palm face, whichever is higher; the palm face grasp_clearance_m above T's top or
// where the jaws hang from it; the palm box (the flat hand's thickness, gripper_palm_width_m
// across a, as long along a as the jaws' span needs, at least the flat hand's length) centred
// over the grip. Approached from lift_prepose_m above, raised along the plan's raise.
std::vector<HandPose> JawGrasps(const Object& T, const PlanRaise& raise,
                                const ManipulationOptions& options, const HandSizes& s) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Polygon2 foot = ProjectToGround(T, Eigen::Vector3d(0, 0, -1), 48);
  const double tip = std::max(MinZ(T) + options.push_floor_m,
                              MaxZ(T) + options.grasp_clearance_m - s.jaw_length_m);
  const double face = tip + s.jaw_length_m;
  std::vector<HandPose> out;
  for (const Eigen::Vector3d& a : ClosingAxes(T)) {
    const Eigen::Vector3d b = z.cross(a);
    Eigen::Matrix3d R;
    R << a, b, z;
    for (double across : {0.0, 0.5, -0.5}) {
      const double reach = std::abs(across) * Extent(T, across >= 0 ? b : Eigen::Vector3d(-b));
      const Eigen::Vector3d g = T.position_WB + (across >= 0 ? reach : -reach) * b;
      if (across != 0 && (reach < 0.01 || !Inside(foot, g.head<2>()))) continue;
      HandPose pose;
      double span = 0;
      for (double sign : {1.0, -1.0}) {
        const double out_m = Extent(T, sign * a) + s.jaw_gap_m + s.finger_width_m / 2;
        span = std::max(span, out_m + s.finger_width_m / 2);
        Eigen::Vector3d c = g + sign * out_m * a;
        c.z() = tip + s.jaw_length_m / 2;
        pose.boxes.push_back(MakeBox(
            kFinger, Eigen::Vector3d(s.finger_width_m, s.finger_width_m, s.jaw_length_m), R, c));
      }
      Eigen::Vector3d c = g;
      c.z() = face + kHandThickness_m / 2;
      pose.boxes.push_back(MakeBox(kPalm,
                                   Eigen::Vector3d(std::max(2 * kHandHalfLength_m, 2 * span),
                                                   s.gripper_palm_width_m, kHandThickness_m),
                                   R, c));
      char name[96];
      std::snprintf(name, sizeof(name), "jaws along az%.1f across %+.3f",
                    std::atan2(a.y(), a.x()) * 180 / kPi, (across >= 0 ? reach : -reach));
      pose.name = name + raise.suffix;
      pose.kind = across == 0 ? "jaws through T's centre" : "jaws off T's centre";
      pose.pre_W = options.lift_prepose_m * z;
      pose.end_W = options.lift_height_m / raise.u_W.z() * raise.u_W;
      out.push_back(pose);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// One set's tasks.

// A geometry's result on one task (over every push direction the task may take).
struct Tally {
  int poses = 0;
  bool pose_clear = false;            // some pose is clear where it stands
  bool plan_clear = false;            // some pose is clear with the plan's approach and the action
  bool any_clear = false;             // ... with either approach
  bool finger_fits = false;           // some pose has its fingers clear and only the palm blocked
  bool palm_fits = false;             // some pose has its palm clear and only the fingers blocked
  std::string first_clear;            // the first clear pose (generation order)
  std::set<std::string> clear_kinds;  // the kinds (HandPose::kind) of the clear poses
  // The largest PoseClearance_mm over the poses: of the whole hand, of its fingers alone (-2:
  // no pose).
  int best_hand_mm = -2, best_finger_mm = -2;
  // Finger pokes clear with the finger in the middle of the palm's end [0] or at a corner [1],
  // with the plan's approach [..][0] or either [..][1].
  bool clear_at[2][2] = {{false, false}, {false, false}};
  void Add(const HandPose& h, const Verdict& v, int hand_mm, int finger_mm) {
    ++poses;
    if (v.parts == 0) {
      const int place = std::abs(h.finger_offset_m) > 1e-9 ? 1 : 0;
      clear_at[place][0] |= h.plan_approach;
      clear_at[place][1] = true;
    }
    best_hand_mm = std::max(best_hand_mm, hand_mm);
    best_finger_mm = std::max(best_finger_mm, finger_mm);
    pose_clear |= v.pose_clear;
    if (v.parts == 0 && first_clear.empty()) first_clear = h.name;
    if (v.parts == 0) clear_kinds.insert(h.kind);
    plan_clear |= v.parts == 0 && h.plan_approach;
    any_clear |= v.parts == 0;
    finger_fits |= v.parts == kPalm;
    palm_fits |= v.parts == kFinger;
  }
  // Where no pose is clear, what blocks: "palm" (some pose has only its palm blocked), else
  // "finger" (some pose only its fingers), else "both"; "no contact" when the plan's contact
  // rules leave no pose at all (T too thin to push at its side below its top and above the
  // push floor).
  const char* Blocks() const {
    return any_clear     ? ""
           : poses == 0  ? "no contact"
           : finger_fits ? "palm"
           : palm_fits   ? "finger"
                         : "both";
  }
};

// One "this hand" task's result.
struct TaskResult {
  std::string scene, key;
  bool push = false;
  int directions = 0;  // push directions whose sweep is clear
  int flat_poses = 0;  // the plan's candidates there
  int flat_clear = 0;  // ... that the probe's box check keeps (must be 0)
  Tally alt;           // (b) for a push, (c) for a lift
  Tally slide;         // (d), pushes only
};

// The group of a one-hand unreachable run as tools/unreachable_split.py sorts it: "any
// robot", "this hand", "executor" or "unknown"; *sweep_clear gets a push's count of
// directions whose sweep is clear (16 minus the run's tally of blocked ones).
std::string Group(const std::string& stage, const std::string& message, int* sweep_clear) {
  if (stage == "no IK" || stage == "no plan") return "executor";
  const std::size_t at = message.find("no clear pose: ");
  const std::string why = at == std::string::npos ? message : message.substr(at + 15);
  if (why.rfind("lifted, ", 0) == 0) return "any robot";
  if (why.rfind("no grasp of ", 0) == 0) return "this hand";
  static const std::regex tally(
      R"(T's sweep blocked in (\d+), no push contact clear in (\d+), clear in (\d+))");
  std::smatch m;
  if (why.rfind("pushed, ", 0) == 0 || why.rfind("no push contact of ", 0) == 0) {
    if (!std::regex_search(why, m, tally)) return "unknown";
    *sweep_clear = kPushDirectionCount - std::stoi(m[1]);
    return *sweep_clear == 0 ? "any robot" : "this hand";
  }
  return "unknown";
}

// The task of a run key "lift:T:FROM" or "push:T:FROM:DIRECTION" in `scene`; InputError
// naming the file and the key when it names no object or no direction.
ManipulationTask TaskOf(const Scene& scene, const std::string& key, const std::string& file) {
  std::vector<std::string> f;
  for (std::size_t a = 0, b; a <= key.size(); a = b + 1) {
    b = std::min(key.find(':', a), key.size());
    f.push_back(key.substr(a, b - a));
  }
  ManipulationTask t;
  if (f.size() < 3 || (f[0] != "lift" && f[0] != "push") || (f[0] == "push") != (f.size() == 4)) {
    throw InputError(file + ": task key '" + key + "' is not lift:T:FROM or push:T:FROM:DIR");
  }
  t.action = f[0] == "push" ? ActionType::kPush : ActionType::kLift;
  t.target = scene.IndexOf(f[1]);
  t.from = scene.IndexOf(f[2]);
  if (t.target < 0 || t.from < 0) {
    throw InputError(file + ": task key '" + key + "' names an object the scene lacks");
  }
  if (t.action == ActionType::kPush) {
    try {
      t.direction_W = ParsePushDirection(f[3]);
    } catch (const std::invalid_argument& e) {
      throw InputError(file + ": task key '" + key + "': " + e.what());
    }
  }
  return t;
}

// What the push carries along (the executor's rides_on_T): every non-static object T
// supports, directly or through others, in the direct ground truth.
std::vector<int> RidesOn(const SceneData& data, int target) {
  std::vector<int> out;
  for (int j : data.gt_direct.Closure().Successors(target)) {
    if (!data.truth.objects[j].is_static) out.push_back(j);
  }
  return out;
}

// The probe's checks and one set's counts.
struct SetResult {
  int candidates = 0;   // one-hand runs
  int unreachable = 0;  // ... unreachable
  std::vector<TaskResult> tasks;
  int flat_poses = 0, flat_clear = 0;  // (a) over every task
  int plan_keeps = 0;                  // tasks where ActingCandidates keeps one today (stale)
  int tally_mismatch = 0;              // pushes whose sweep-clear directions differ from the run's
  int raise_mismatch = 0;  // lifts whose raise differs from the run's least blocked grasp
  int checked = 0, check_mismatch = 0;  // --check-all: one-hand runs compared, and differing
  // --finger-cost, per kind (0 lift, 1 push): one-hand runs where the flat hand has a clear
  // candidate; of those, the ones still with one when the hand carries a fixed finger in the
  // middle of its end, at its +y corner or at its -y corner (FingerCost); and with a finger
  // poke of that finger allowed to stand in (pushes).
  int flat_has[2] = {0, 0};
  int finger_keeps[2][3] = {{0, 0, 0}, {0, 0, 0}};
  int poke_keeps[2][3] = {{0, 0, 0}, {0, 0, 0}};
};

// What a fixed finger costs one one-hand run (--finger-cost): whether the flat hand has a
// clear candidate of the plan, and whether it keeps one with the finger in the middle of the
// hand's end, at its +y corner or at its -y corner (FlatHand); failing that, for a push,
// whether a finger poke (FingerPokes along the task's direction, either approach) with the
// finger at that place stands in (for a corner, the pokes with the finger at either corner:
// they roll the palm by 0 or 90 degrees only, and a corner finger rolled 180 degrees is the
// other corner's).
void FingerCost(const Scene& scene, const ManipulationTask& task, const std::vector<int>& rides,
                const ManipulationOptions& options, const HandSizes& sizes, SetResult* set) {
  const PlanRaise raise = RaiseOf(scene, task.target, rides, options);
  const bool push = task.action == ActionType::kPush;
  if (ClearFlat(scene, task, raise, rides, options) == 0) return;
  ++set->flat_has[push];
  const double corner = kHandHalfWidth_m - sizes.finger_width_m / 2;
  std::vector<HandPose> pokes;
  if (push) pokes = FingerPokes(scene.objects[task.target], task.direction_W, options, sizes);
  const double offsets[3] = {0.0, corner, -corner};
  for (int k = 0; k < 3; ++k) {
    bool keeps = ClearFlat(scene, task, raise, rides, options, offsets[k], sizes) > 0;
    set->finger_keeps[push][k] += keeps;
    for (const HandPose& h : pokes) {
      if (keeps) break;
      if (std::abs(std::abs(h.finger_offset_m) - std::abs(offsets[k])) > 1e-9) continue;
      keeps = CheckHand(scene, task.target, h, options.approach_clearance_m, rides).parts == 0;
    }
    set->poke_keeps[push][k] += keeps;
  }
}

// (a) and (b) of a "this hand" push: over every direction whose sweep is clear, the plan's
// candidates with the flat box and the finger pokes; the plan's own verdict there (no clear
// candidate, ActingCandidates) counted when it disagrees with the run.
void ProbePush(const SceneData& data, ManipulationTask task, const std::vector<int>& rides,
               const ManipulationOptions& options, const HandSizes& sizes, TaskResult* r,
               SetResult* set) {
  const Scene& scene = data.truth;
  bool keeps = false;
  for (const PushDirection& d : PushDirectionsFrom(0)) {
    task.direction_W = d.d_W;
    if (PushSweepObstacle(scene, task, rides, options) >= 0) continue;
    ++r->directions;
    keeps |= !ActingCandidates(scene, task, options, rides).empty();
    std::vector<ActingCandidate> none;
    for (const ActingCandidate& c : PlanCandidates(scene, task, PlanRaise{}, options, &none)) {
      ++r->flat_poses;
      r->flat_clear +=
          CheckHand(scene, task.target, FlatHand(c), options.approach_clearance_m, rides).parts ==
          0;
    }
    for (const HandPose& h : FingerPokes(scene.objects[task.target], d.d_W, options, sizes)) {
      const double margin = options.approach_clearance_m;
      r->alt.Add(h, CheckHand(scene, task.target, h, margin, rides),
                 PoseClearance_mm(scene, task.target, h, kFinger | kPalm, margin),
                 PoseClearance_mm(scene, task.target, h, kFinger, margin));
    }
    for (const HandPose& h : SlidePoses(scene.objects[task.target], d.d_W, options)) {
      const double margin = options.approach_clearance_m;
      r->slide.Add(h, CheckHand(scene, task.target, h, margin, rides),
                   PoseClearance_mm(scene, task.target, h, kPalm, margin), -2);
    }
  }
  set->plan_keeps += keeps;
}

// (a) and (c) of a "this hand" lift at the plan's raise: the plan's candidates (and its
// overhanging fallback) with the flat box, and the parallel-jaw grasps. The raise is checked
// against the run's message (its least blocked grasp's name carries the raise).
void ProbeLift(const SceneData& data, const ManipulationTask& task, const std::vector<int>& rides,
               const std::string& message, const ManipulationOptions& options,
               const HandSizes& sizes, TaskResult* r, SetResult* set) {
  const Scene& scene = data.truth;
  const PlanRaise raise = RaiseOf(scene, task.target, rides, options);
  const std::size_t at = message.find("least blocked grasp: ");
  if (at != std::string::npos) {
    const std::string grasp = message.substr(at);
    const bool same = raise.suffix.empty() ? grasp.find(", raised ") == std::string::npos
                                           : grasp.find(raise.suffix + " ") != std::string::npos;
    set->raise_mismatch += !same;
  }
  set->plan_keeps += !ActingCandidates(scene, task, options, rides).empty();
  std::vector<ActingCandidate> overhang;
  std::vector<ActingCandidate> all = PlanCandidates(scene, task, raise, options, &overhang);
  all.insert(all.end(), overhang.begin(), overhang.end());
  for (const ActingCandidate& c : all) {
    ++r->flat_poses;
    r->flat_clear +=
        CheckHand(scene, task.target, FlatHand(c), options.approach_clearance_m, rides).parts == 0;
  }
  for (const HandPose& h : JawGrasps(scene.objects[task.target], raise, options, sizes)) {
    const double margin = options.approach_clearance_m;
    r->alt.Add(h, CheckHand(scene, task.target, h, margin, rides),
               PoseClearance_mm(scene, task.target, h, kFinger | kPalm, margin),
               PoseClearance_mm(scene, task.target, h, kFinger, margin));
  }
}

// A field of a robot_runs.json object, InputError naming the file and the field if absent or
// not a string.
std::string Field(const Json& j, const char* field, const std::string& file,
                  const std::string& where) {
  if (!j.is_object() || !j.contains(field) || !j[field].is_string()) {
    throw InputError(file + ": " + where + ": field '" + field + "' missing or not a string");
  }
  return j[field].get<std::string>();
}

// The runs of one scene folder: robot_runs.json parsed (InputError naming the file when it is
// not one).
Json ReadRuns(const std::string& file) {
  Json doc;
  try {
    doc = Json::parse(ReadTextFile(file));
  } catch (const Json::exception& e) {
    throw InputError(file + ": not JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || doc.value("format", "") != "supportbench.robot_runs" ||
      !doc.contains("runs") || !doc["runs"].is_object() || !doc.contains("tasks") ||
      !doc["tasks"].is_array()) {
    throw InputError(file +
                     ": field 'format' is not supportbench.robot_runs, or 'runs' / "
                     "'tasks' are missing");
  }
  return doc;
}

// One scene folder: every one-hand run counted, the "this hand" ones probed; with
// `check_all`, every one-hand run's plan candidates compared with the probe's box check.
void ProbeScene(const fs::path& dir, const ManipulationOptions& options, const HandSizes& sizes,
                bool check_all, bool finger_cost, SetResult* set) {
  const std::string file = (dir / "robot_runs.json").string();
  const Json doc = ReadRuns(file);
  const SceneData data = LoadScene(dir.string(), GtMode::kDirect, false);
  for (const Json& t : doc["tasks"]) {
    const std::string key = Field(t, "key", file, "tasks[]");
    if (!doc["runs"].contains(key + "|naive")) continue;  // dropped before its one-hand run
    const Json& run = doc["runs"][key + "|naive"];
    ++set->candidates;
    const ManipulationTask task = TaskOf(data.truth, key, file);
    const std::vector<int> rides = RidesOn(data, task.target);
    if (check_all) {
      const PlanRaise raise = RaiseOf(data.truth, task.target, rides, options);
      const int plan = static_cast<int>(ActingCandidates(data.truth, task, options, rides).size());
      const int probe = ClearFlat(data.truth, task, raise, rides, options);
      ++set->checked;
      if (plan != probe) {
        ++set->check_mismatch;
        std::printf("check: %s %s: the plan keeps %d candidates, the probe's box check %d\n",
                    dir.filename().c_str(), key.c_str(), plan, probe);
      }
    }
    if (finger_cost) FingerCost(data.truth, task, rides, options, sizes, set);
    if (Field(run, "outcome", file, key) != "unreachable") continue;
    ++set->unreachable;
    const std::string message = Field(run, "message", file, key);
    int sweep_clear = 0;
    if (Group(Field(run, "unreachable_stage", file, key), message, &sweep_clear) != "this hand") {
      continue;
    }
    TaskResult r;
    r.scene = dir.filename().string();
    r.key = key;
    r.push = task.action == ActionType::kPush;
    if (r.push) {
      ProbePush(data, task, rides, options, sizes, &r, set);
      set->tally_mismatch += r.directions != sweep_clear;
    } else {
      ProbeLift(data, task, rides, message, options, sizes, &r, set);
    }
    set->flat_poses += r.flat_poses;
    set->flat_clear += r.flat_clear;
    set->tasks.push_back(std::move(r));
  }
}

// The percentage n / of, one decimal.
std::string Percent(int n, int of) {
  char s[32];
  std::snprintf(s, sizeof(s), "%.1f %%", of > 0 ? 100.0 * n / of : 0.0);
  return s;
}

// One table row over the tasks of one kind (push, lift, or both: kind < 0).
void Row(const char* hand, const SetResult& set, int kind,
         Tally TaskResult::*tally = &TaskResult::alt) {
  int n = 0, flat = 0, pose = 0, plan = 0, any = 0;
  std::map<std::string, int> blocks;
  for (const TaskResult& r : set.tasks) {
    if (kind >= 0 && r.push != (kind == 1)) continue;
    ++n;
    const Tally& a = r.*tally;
    flat += r.flat_clear > 0;
    pose += a.pose_clear;
    plan += a.plan_clear;
    any += a.any_clear;
    ++blocks[a.Blocks()];
  }
  std::printf("| %s | %d | %d | %d | %d | %d | %d / %d / %d / %d |\n", hand, n, flat, pose, plan,
              any, blocks["palm"], blocks["finger"], blocks["both"], blocks["no contact"]);
}

// The report's details: the best pose's clearance per task (whole hand, fingers alone), the
// tasks clear per pose kind, and the pushes clear per place of the finger on the palm's end.
void ReportDetails(const SetResult& set) {
  std::printf(
      "\nThe best pose's clearance from the heap where it stands (whole mm, tasks; %.0f mm "
      "needed): the whole hand, and its fingers alone.\n\n| hand | no pose | overlap | 0 "
      "mm | 1 mm | 2 mm | 3 mm | 4 mm | 5 mm |\n|---|---|---|---|---|---|---|---|---|\n",
      1000 * ManipulationOptions().approach_clearance_m);
  for (const auto& [hand, push] :
       {std::make_pair("(b) finger poke", true), std::make_pair("(c) parallel jaws", false)}) {
    for (const bool fingers : {false, true}) {
      std::map<int, int> bins;
      for (const TaskResult& r : set.tasks) {
        if (r.push == push) ++bins[fingers ? r.alt.best_finger_mm : r.alt.best_hand_mm];
      }
      std::printf("| %s, %s |", hand, fingers ? (push ? "finger alone" : "jaws alone") : "hand");
      for (int mm = -2; mm <= 5; ++mm) std::printf(" %d |", bins[mm]);
      std::printf("\n");
    }
  }
  std::map<std::string, int> kinds;
  for (const TaskResult& r : set.tasks) {
    for (const std::string& k : r.alt.clear_kinds) ++kinds[k];
  }
  std::printf("\n| clear pose kind | tasks |\n|---|---|\n");
  for (const auto& [k, n] : kinds) std::printf("| %s | %d |\n", k.c_str(), n);
  int at[2][2] = {{0, 0}, {0, 0}};
  for (const TaskResult& r : set.tasks) {
    for (int place = 0; place < 2; ++place) {
      for (int approach = 0; approach < 2; ++approach) {
        at[place][approach] += r.push && r.alt.clear_at[place][approach];
      }
    }
  }
  std::printf(
      "\nFinger pokes by the finger's place on the palm's end (one hand carries one): in "
      "the middle %d (plan's approach) / %d (either approach) pushes, at a corner %d / %d."
      "\n",
      at[0][0], at[0][1], at[1][0], at[1][1]);
}

// The Markdown report of one set: the checks, the table, the tasks clear per pose kind, and
// what the clear tasks would do to the one-hand unreachable share; with `per_task`, one line
// per task.
void Report(const std::string& set_dir, const SetResult& set, bool per_task) {
  int pushes = 0, plan_clear = 0, any_clear = 0;
  for (const TaskResult& r : set.tasks) {
    pushes += r.push;
    plan_clear += r.alt.plan_clear;
    any_clear += r.alt.any_clear;
  }
  const int lifts = static_cast<int>(set.tasks.size()) - pushes;
  std::printf(
      "## %s: %d one-hand candidates, %d unreachable, %zu \"this hand\" (%d pushes, %d "
      "lifts)\n\n",
      set_dir.c_str(), set.candidates, set.unreachable, set.tasks.size(), pushes, lifts);
  std::printf(
      "Checks: the flat hand box is clear at %d of the plan's %d candidates (must be 0); "
      "the plan today keeps a candidate in %d tasks (a stale cache; must be 0); "
      "sweep-clear push directions differ from the run's tally in %d of %d pushes; the "
      "raise differs from the run's in %d of %d lifts",
      set.flat_clear, set.flat_poses, set.plan_keeps, set.tally_mismatch, pushes,
      set.raise_mismatch, lifts);
  if (set.checked > 0) {
    std::printf(
        "; the probe's box check keeps the plan's candidate count in %d of %d one-hand "
        "runs",
        set.checked - set.check_mismatch, set.checked);
  }
  std::printf(".\n\n");
  std::printf(
      "| hand | tasks | (a) flat box clear | pose clear | clear (plan's approach, "
      "action) | clear (behind or above) | none clear: palm / finger / both block / no "
      "contact point |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  Row("(b) finger poke, pushes", set, 1);
  Row("(c) parallel jaws, lifts", set, 0);
  Row("all", set, -1);
  Row("(d) slide, pushes", set, 1, &TaskResult::slide);
  ReportDetails(set);
  for (const auto& [what, n] : {std::make_pair("the plan's approach", plan_clear),
                                std::make_pair("either approach", any_clear)}) {
    std::printf(
        "\nClear with (b) or (c), %s: %d of %zu tasks (%s of the candidates); if each "
        "were reached, one-hand unreachable would go from %d (%s) to %d (%s).",
        what, n, set.tasks.size(), Percent(n, set.candidates).c_str(), set.unreachable,
        Percent(set.unreachable, set.candidates).c_str(), set.unreachable - n,
        Percent(set.unreachable - n, set.candidates).c_str());
  }
  int slide_pose = 0, slide_clear = 0, slide_only = 0;
  for (const TaskResult& r : set.tasks) {
    slide_pose += r.slide.pose_clear;
    slide_clear += r.slide.any_clear;
    slide_only += r.slide.any_clear && !r.alt.any_clear;
  }
  std::printf(
      "\n\n(d) slide, palm %.0f mm into T's top: clear where it stands in %d of %d pushes, with "
      "its descent from above and the drag along d in %d (%d of them with no (b) pose clear); "
      "if each were reached, one-hand unreachable would go from %d to %d (%s).",
      1000 * kSlidePress_m, slide_pose, pushes, slide_clear, slide_only, set.unreachable,
      set.unreachable - slide_clear,
      Percent(set.unreachable - slide_clear, set.candidates).c_str());
  std::printf("\n\n");
  if (!per_task) return;
  for (const TaskResult& r : set.tasks) {
    const std::string verdict = r.alt.any_clear    ? "clear at " + r.alt.first_clear
                                : r.alt.pose_clear ? "a pose is clear, no way in or out"
                                : r.alt.poses == 0 ? "no contact point"
                                                   : std::string(r.alt.Blocks()) + " blocks";
    std::printf("- %s %s: %d directions, flat %d/%d clear, %d %s poses: %s", r.scene.c_str(),
                r.key.c_str(), r.directions, r.flat_clear, r.flat_poses, r.alt.poses,
                r.push ? "finger" : "jaw", verdict.c_str());
    if (r.push) {
      std::printf("; %d slide poses: %s", r.slide.poses,
                  r.slide.any_clear    ? ("clear at " + r.slide.first_clear).c_str()
                  : r.slide.pose_clear ? "a pose is clear, no way in or along"
                                       : "blocked");
    }
    std::printf("\n");
  }
  std::printf("\n");
}

// --finger-cost's table: what a fixed finger on the flat hand costs the tasks the flat hand
// reaches today (a clear candidate of the plan, with the plan's fallbacks).
void FingerCostReport(const SetResult& set) {
  std::printf(
      "What a fixed finger costs: one-hand runs where the flat hand has a clear "
      "candidate, and how many keep one with a rigid finger on the hand's end (the "
      "plan's candidates; a finger inside T not allowed), and with finger pokes too.\n\n"
      "| kind | flat hand clear | finger in the middle | at the +y corner | at the -y "
      "corner | with pokes: middle | +y corner | -y corner |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (const int push : {0, 1}) {
    std::printf("| %s | %d | %d | %d | %d | %d | %d | %d |\n", push ? "pushes" : "lifts",
                set.flat_has[push], set.finger_keeps[push][0], set.finger_keeps[push][1],
                set.finger_keeps[push][2], set.poke_keeps[push][0], set.poke_keeps[push][1],
                set.poke_keeps[push][2]);
  }
  std::printf("\n");
}

// A flag's value as a length in metres: positive (or, with `zero_ok`, non-negative) and below
// 1 m; exit 2 naming the flag and the value otherwise.
double Length(const char* flag, const char* text, bool zero_ok) {
  if (!text) {
    std::fprintf(stderr, "bench_finger_reach_probe: %s needs a value (a length in metres)\n", flag);
    std::exit(2);
  }
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v) || v < 0 || (v == 0 && !zero_ok) || v >= 1) {
    std::fprintf(stderr, "bench_finger_reach_probe: %s: '%s' is not a length in metres in %s1)\n",
                 flag, text, zero_ok ? "[0, " : "(0, ");
    std::exit(2);
  }
  return v;
}

}  // namespace
}  // namespace supportbench

int main(int argc, char** argv) {
  using namespace supportbench;
  HandSizes sizes;
  bool per_task = false, check_all = false, finger_cost = false;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (flag == "--finger-length-m") {
      sizes.finger_length_m = Length(argv[i], value, false), ++i;
    } else if (flag == "--finger-width-m") {
      sizes.finger_width_m = Length(argv[i], value, false), ++i;
    } else if (flag == "--jaw-length-m") {
      sizes.jaw_length_m = Length(argv[i], value, false), ++i;
    } else if (flag == "--jaw-gap-m") {
      sizes.jaw_gap_m = Length(argv[i], value, true), ++i;
    } else if (flag == "--gripper-palm-width-m") {
      sizes.gripper_palm_width_m = Length(argv[i], value, false), ++i;
    } else if (flag == "--tasks") {
      per_task = true;
    } else if (flag == "--check-all") {
      check_all = true;
    } else if (flag == "--finger-cost") {
      finger_cost = true;
    } else if (flag.rfind("--", 0) == 0) {
      std::fprintf(stderr, "bench_finger_reach_probe: unknown flag '%s'\n", flag.c_str());
      return 2;
    } else {
      sets.push_back(flag);
    }
  }
  if (sets.empty()) {
    std::fprintf(stderr,
                 "usage: bench_finger_reach_probe SET_DIR [SET_DIR ...] [--finger-length-m L] "
                 "[--finger-width-m W] [--jaw-length-m L] [--jaw-gap-m G] "
                 "[--gripper-palm-width-m W] [--tasks] [--check-all] [--finger-cost]\n");
    return 2;
  }
  const ManipulationOptions options;
  bool failed = false;
  for (const std::string& set_dir : sets) {
    SetResult set;
    try {
      std::vector<std::filesystem::path> dirs;
      const std::filesystem::path scenes = std::filesystem::path(set_dir) / "scenes";
      if (std::filesystem::is_directory(scenes)) {
        for (const auto& e : std::filesystem::directory_iterator(scenes)) {
          if (std::filesystem::exists(e.path() / "robot_runs.json")) dirs.push_back(e.path());
        }
      }
      if (dirs.empty()) {
        throw InputError(set_dir +
                         ": no scenes/*/robot_runs.json (run `supportbench table` "
                         "first)");
      }
      std::sort(dirs.begin(), dirs.end());
      for (const auto& d : dirs) ProbeScene(d, options, sizes, check_all, finger_cost, &set);
    } catch (const InputError& e) {
      std::fprintf(stderr, "bench_finger_reach_probe: %s\n", e.what());
      return 2;
    }
    Report(set_dir, set, per_task);
    if (finger_cost) FingerCostReport(set);
    failed |= set.flat_clear > 0 || set.plan_keeps > 0 || set.tally_mismatch > 0 ||
              set.raise_mismatch > 0 || set.check_mismatch > 0;
  }
  if (failed) std::fprintf(stderr, "bench_finger_reach_probe: a check of the probe failed\n");
  return failed ? 1 : 0;
}
