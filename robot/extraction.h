// T out from under a held S (Algorithm 1): when the held-S rule refuses the task's own motion
// (robot/safe_manipulation.cc Plan: a secured S does not ride on T, so T's raise or push may
// not move into it), an extraction that takes T away from S instead:
// - lift: T, held by the acting palm, slides horizontally along what it rests on (else rising
//   20 or 40 degrees, off a support it rests on tilted), away from S, until its raise
//   (straight up, else tilted) is clear; then it rises lift_height_m. Slides during which T
//   bears on a movable object (T, lowered 2 mm, meets it: what T rests or lies on), which the
//   hand would drag along by friction, come after those that leave it (the static table is
//   slid on freely).
// - push: T is pushed along another of the 16 push directions, those away from S first.
// The STRIPS effect is the task's (lift: T leaves the pile; push: T off what it rests on).
// Every sweep checks T, shrunk by 1 mm, against every object that does not ride on T, the
// held S included, as the Plan stage's sweeps do: zero margin against objects within
// approach_clearance_m of T at rest, that margin against the others. The rule is never
// relaxed: an extraction never moves T into S.
//
// Frames: W world (z up). Units SI.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "robot/motion_plan.h"
#include "robot/safe_manipulation.h"

namespace supportbench {

// How T leaves S: a lift's slide and raise, or a push's direction.
struct Extraction {
  ActionType action = ActionType::kLift;
  // Lift: T's horizontal displacement before the raise (m) and the raise's unit direction.
  Eigen::Vector3d slide_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d raise_u_W = Eigen::Vector3d::UnitZ();
  // Push: the horizontal unit direction T is pushed along instead of the task's.
  Eigen::Vector3d push_W = Eigen::Vector3d::UnitX();
  // Recorded in the run and in the acting candidate's name: "slid 0.040 m toward az135, then
  // raised straight up (T out from under the held board09)", "pushed toward -y instead of +x
  // (T away from the held board09)".
  std::string name;
};

// Whether the held-S rule is what refuses the task: T's motion (the task's push, or every raise
// LiftRaise tries) meets an object with S held (`rides_on_T` without S) and is clear when S
// rides on T as the graph says. False for S < 0.
bool HeldSRefuses(const Scene& scene, const ManipulationTask& task, int S,
                  const std::vector<int>& rides_on_T, const ManipulationOptions& options);

// The extractions of T from under the held S (index in `scene`), best first, at most `max`:
// none when every slide and raise (lift) or every other push direction (push) meets an object
// that does not ride on T (`rides_on_T`, S not among them) or, for a push, has no palm contact
// clear of the heap (ActingPathClear). Directions are PushDirectionsFrom(0)'s 16, ordered by
// their component along the horizontal way from S's centre to T's, largest first (a push
// takes only those with no component toward S); a lift slides up to kMaxSlide_m in 5 mm
// steps, horizontal slides before rising ones, the shortest clear slide in each direction. With
// none, *why (if given) says what stopped them. FindExtraction: the first.
inline constexpr double kMaxSlide_m = 0.12;
std::vector<Extraction> FindExtractions(const Scene& scene, const ManipulationTask& task, int S,
                                        const std::vector<int>& rides_on_T,
                                        const ManipulationOptions& options, int max,
                                        std::string* why = nullptr);
std::optional<Extraction> FindExtraction(const Scene& scene, const ManipulationTask& task, int S,
                                         const std::vector<int>& rides_on_T,
                                         const ManipulationOptions& options);

// The palm poses an extraction's action passes through between p_T and its end, as offsets
// from p_T (world frame, m): a lift's slide end (one; FollowExtraction), none for a push (its
// stroke is straight).
std::vector<Eigen::Vector3d> ExtractionVia_W(const Extraction& e);

// Lift candidates made to follow a lift extraction: each candidate's action goes from p_T
// through p_T moved by the slide (its only via pose) to there raised lift_height_m along the
// raise direction; the extraction's name is appended to the candidate's (after any raise
// suffix of its own, which the slide replaces, is removed).
std::vector<ActingCandidate> FollowExtraction(std::vector<ActingCandidate> candidates,
                                              const Extraction& e,
                                              const ManipulationOptions& options);

}  // namespace supportbench
