// The kind of a hazard: how the object S that falls when T is lifted or pushed
// depended on T, classified from the geometry of S and T in one scene (no simulation, no
// graph). The rule, in this order:
//   stacked      S rests on T: S's lowest point lies no lower than supporter_band_m below
//                T's top, and S's centre of mass lies over T's footprint;
//   leaning      S is tilted: a box whose most upward face, or a cylinder whose axis, is more
//                than lean_deg from level (from vertical or horizontal for a cylinder), i.e.
//                S leans with one end on something and rests against T;
//   overhanging  S is level and its centre of mass lies outside the support polygon of its
//                supporters other than T (the convex hull of S's footprint overlapping the
//                footprints of the objects whose top lies within supporter_band_m of S's
//                bottom, the table included): without T, S tips over an edge;
//   other        none of these (e.g. a level S over its supporters that T holds by friction).
// Thresholds are SecurePoseConfig's (robot/secure_pose.h), the ones the securing pose uses.
//
// Frames: W world (table top z = 0, gravity -z_W).
#pragma once

#include <array>

#include "core/geometry.h"

namespace supportbench {

struct SecurePoseConfig;  // robot/secure_pose.h

enum class HazardKind { kStacked, kLeaning, kOverhanging, kOther };
inline constexpr int kHazardKindCount = 4;
// "stacked", "leaning", "overhanging", "other" (HazardKind order), for tables and JSON keys.
inline constexpr std::array<const char*, kHazardKindCount> kHazardKindNames = {
    "stacked", "leaning", "overhanging", "other"};
inline const char* HazardKindName(HazardKind kind) {
  return kHazardKindNames[static_cast<int>(kind)];
}

// S's tilt from level in degrees: for a box the angle of its most upward face from
// horizontal, for a cylinder the smaller of its axis's angles from vertical and from
// horizontal, 0 for a sphere.
double TiltFromLevel_deg(const Object& S);

// The rule above for S = scene.objects[secured] and T = scene.objects[target], with the
// thresholds of `config` (the second form: SecurePoseConfig's defaults).
// @pre secured and target are distinct indices of scene.objects.
HazardKind ClassifyHazard(const Scene& scene, int secured, int target,
                          const SecurePoseConfig& config);
HazardKind ClassifyHazard(const Scene& scene, int secured, int target);

}  // namespace supportbench
