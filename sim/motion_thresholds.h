// When a simulated object counts as moved: the one definition shared by the ground truth
// (sim/groundtruth.h, sim/settle.h) and the robot's outcome (robot/assess.h). Each caller keeps
// its own settings (GroundTruthOptions move_mm / move_deg, ManipulationOptions moved_m /
// moved_deg; both 10 mm and 5 degrees by default) and its own way of measuring the motion;
// the decision is this one function.
//
// "At rest" is not shared: the ground truth calls an object quiet when every pose sampled over
// a window stays within quiet_move_mm / quiet_deg of the latest one (QuietWindow), the robot's
// observation ends when the mean speed over a window is below rest_speed_mps / rest_deg_per_s.
// The two answer different questions (has a removal settled; may the observation stop) and
// keep their own tests.
#pragma once

namespace supportbench {

struct MotionThresholds {
  double move_m = 0.01;   // moved: the origin went farther than this from its reference pose
  double move_deg = 5.0;  // ... or the body turned more than this

  // Whether a body that went displacement_m (m) and turned rotation_deg (degrees) from its
  // reference pose has moved. Strict: exactly at a threshold it has not.
  bool Moved(double displacement_m, double rotation_deg) const {
    return displacement_m > move_m || rotation_deg > move_deg;
  }
};

}  // namespace supportbench
