// Force traces of the securing hand as files: CSV (t_s, raw_N, filtered_units) and an SVG plot in
// the manner of the paper's Fig. 5 (filtered value over time, the threshold F_max dashed, the
// start of the action marked).
#pragma once

#include <string>
#include <vector>

#include "robot/safe_manipulation.h"

namespace supportbench {

// "t_s,raw_N,filtered_units\n" then one line per sample, shortest round-trip doubles.
std::string ForceTraceCsv(const std::vector<ForceTraceSample>& trace);

// A self-contained SVG (width x height px): the filtered trace as a polyline, axes with ticks,
// the threshold line at F_max_units (labelled in filter units and in newtons, scale_N_per_unit
// newtons per unit) and, when action_start_s >= 0, a marker at the action's start.
std::string ForceTraceSvg(const std::vector<ForceTraceSample>& trace, double F_max_units,
                          double scale_N_per_unit, double action_start_s, const std::string& title,
                          int width = 720, int height = 360);

}  // namespace supportbench
