// The extraction details file (`supportbench extract --details`): every contact pair with its
// normal, distance, plane point and angle and acting object, and every UD check with its
// support ratio, so users can see why an edge exists.
#pragma once

#include <string>

#include "core/extractor.h"
#include "core/geometry.h"

namespace supportbench {

// {"format": "supportbench.extraction_details", "version": 1, "contacts": [{a, b,
// distance_m, normal_a_to_b_W, p_WPlane, plane_angle_deg, unknown, acting}], "ud_checks":
// [{a, b, support_ratio, added}], "sea": {regions, lp_status, object_slack, samples, removals,
// edges} for the sea strategies}, objects by id, sorted keys, 2-space indent.
std::string ExtractionDetailsJson(const Scene& scene, const Extraction& ex);

}  // namespace supportbench
