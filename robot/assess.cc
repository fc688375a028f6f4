#include "robot/assess.h"

#include <set>
#include <string>

#include "core/actions.h"

namespace supportbench {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

ObjectOutcome MeasureMotion(const Object& obj, const Eigen::Isometry3d& X_WB_end,
                            const Eigen::Vector3d& g_hat, const MotionThresholds& thresholds) {
  ObjectOutcome o;
  o.displacement_m = (X_WB_end.translation() - obj.position_WB).norm();
  o.rotation_deg =
      Eigen::AngleAxisd(obj.orientation_WB.toRotationMatrix().transpose() * X_WB_end.linear())
          .angle() *
      180.0 / kPi;
  o.moved = thresholds.Moved(o.displacement_m, o.rotation_deg);
  o.drop_m = (X_WB_end.translation() - obj.position_WB).dot(g_hat);
  // Fell: the same thresholds on the drop along gravity in place of the displacement.
  o.fell = thresholds.Moved(o.drop_m, o.rotation_deg);
  return o;
}

Assessment AssessOutcome(const Run& run, const Scene& scene, const ManipulationTask& task, int S,
                         Hand H_T, std::optional<Hand> H_S, bool executed,
                         const ManipulationOptions& options) {
  Assessment out;
  out.objects.resize(scene.objects.size());
  const std::vector<std::set<std::string>> touches = run.Touches(scene);
  const Eigen::Vector3d g_hat = scene.gravity_W.normalized();
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const Object& obj = scene.objects[i];
    if (!run.sim().body(i)) continue;
    ObjectOutcome& o = out.objects[i];
    o = MeasureMotion(obj, run.sim().X_WB(i), g_hat, options.motion_thresholds());
    unsigned expected = 0;
    if (i == task.target) expected |= Run::HandBit(H_T);
    if (H_S && i == S) expected |= Run::HandBit(*H_S);
    o.robot_contact = (run.robot_contacts()[i] & ~expected) != 0 && !obj.is_static;
    std::set<std::string> t = touches[i];
    if (run.welded() == i) t.insert(HandNodeName(H_T));
    o.touches.assign(t.begin(), t.end());
  }
  if (executed) {
    const Eigen::Vector3d delta =
        run.sim().X_WB(task.target).translation() - scene.objects[task.target].position_WB;
    out.action_succeeded = task.action == ActionType::kLift
                               ? delta.z() >= options.success_fraction * options.lift_height_m
                               : delta.dot(HorizontalDirection(task.direction_W)) >=
                                     options.success_fraction * options.push_distance_m;
  }
  out.simulated_s = run.sim().time_s();
  return out;
}

GraphUpdate UpdateGraphs(const SupportGraph& estimate, const ManipulationTask& task, int S,
                         Hand H_T, Hand H_S, bool executed, bool fall_detected) {
  GraphUpdate out{estimate, estimate, estimate};
  if (executed && S >= 0) {
    if (fall_detected) {
      const int h = out.graph_new.AddNode(HandNodeName(H_S));
      out.graph_new.AddEdge(h, S, EdgeKind::kCertain);
    } else {
      out.graph_corrected.RemoveEdge(task.target, S);
    }
  }
  out.graph_after_action =
      executed ? ApplyEffects(out.graph_new, task.action, task.target, task.from, HandNodeName(H_T))
               : out.graph_new;
  return out;
}

}  // namespace supportbench
