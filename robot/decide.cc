#include "robot/decide.h"

#include <stdexcept>

#include "core/check.h"

namespace supportbench {
namespace {

// "; "-joined reasons.
std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

// Why one hand: the mode, or the check's verdict and reasons.
std::string OneHandWhy(const ActionCheck& check, ManipulationMode mode) {
  const std::string verdict = ActionVerdictName(check.verdict);
  if (mode == ManipulationMode::kNaive)
    return "mode naive: one hand (action check: " + verdict + ")";
  return "action check: " + verdict + ": " +
         (check.reasons.empty() ? std::string("preconditions hold on certain edges")
                                : Join(check.reasons)) +
         "; one hand";
}

// Why Algorithm 1, securing d.secured: the mode or the check, and what is left unsecured.
std::string Algorithm1Why(const Scene& scene, const Decision& d, ManipulationMode mode) {
  std::string why = mode == ManipulationMode::kSafe
                        ? "mode safe: Algorithm 1 forced, securing " + scene.objects[d.secured].id
                        : "action check: unsafe: " + Join(d.check.reasons) +
                              "; Algorithm 1 secures " + scene.objects[d.secured].id;
  if (!d.not_secured.empty()) {
    std::string others;
    for (int o : d.not_secured) others += (others.empty() ? "" : ", ") + scene.objects[o].id;
    why += " (also at risk, not secured: " + others + ")";
  }
  return why;
}

}  // namespace

void CheckSceneIndex(const Scene& scene, int index, const char* what) {
  const int n = static_cast<int>(scene.objects.size());
  ThrowUnless(index >= 0 && index < n, std::string("Manipulate: ") + what + " index",
              "within a scene of " + std::to_string(n) + " objects", index);
}

ActionCheck CheckTask(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task) {
  return CheckAction(graph, task.action, task.target, task.from, scene.StaticMask());
}

Decision Decide(const Scene& scene, const SupportGraph& graph, const ManipulationTask& task,
                ManipulationMode mode) {
  Decision d;
  d.check = CheckTask(scene, graph, task);
  if (mode == ManipulationMode::kAuto && d.check.verdict == ActionVerdict::kRefused) {
    d.kind = Decision::Kind::kRefused;
    d.why = "action check: refused: " + Join(d.check.reasons);
    return d;
  }
  const bool safe = mode == ManipulationMode::kSafe ||
                    (mode == ManipulationMode::kAuto && d.check.verdict == ActionVerdict::kUnsafe &&
                     !d.check.objects_to_secure.empty());
  if (!safe) {
    d.why = OneHandWhy(d.check, mode);
    return d;
  }
  if (task.secure < 0 && d.check.objects_to_secure.empty()) {
    throw std::invalid_argument(
        "Manipulate: mode safe, but the action check names no object to secure for target " +
        scene.objects[task.target].id + " and none was given");
  }
  d.kind = Decision::Kind::kAlgorithm1;
  d.secured = task.secure >= 0 ? task.secure : d.check.objects_to_secure.front();
  CheckSceneIndex(scene, d.secured, "secured object");
  for (int o : d.check.objects_to_secure) {
    if (o != d.secured) d.not_secured.push_back(o);
  }
  d.why = Algorithm1Why(scene, d, mode);
  if (scene.objects[d.secured].is_static) {
    d.feasible = false;
    d.why += "; infeasible: secured object " + scene.objects[d.secured].id + " is static";
  }
  return d;
}

}  // namespace supportbench
