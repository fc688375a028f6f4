// supportbench._sim: ground truth by removal (Bullet), imported on the first groundtruth()
// call, so that `import supportbench` does not load Bullet and TBB (the renderer that
// supportbench::sim links is left out: nothing here references it).
#include <pybind11/pybind11.h>

#include <algorithm>
#include <string>

#include "python/bindings.h"
#include "sim/groundtruth.h"

namespace py = pybind11;

namespace supportbench::python {
namespace {

// The command line's checks and defaults (`supportbench groundtruth`), then the removals
// with the GIL released. A scene that is not at rest raises InputError naming what moved.
PyGraph GroundTruthGraph(const PyScene& s, const std::string& mode_name, double t_gt_s,
                         double move_mm, double move_deg, int threads) {
  const GtMode mode = ParseGtMode(mode_name);
  GroundTruthOptions options;
  options.t_gt_s = t_gt_s;
  options.move_mm = move_mm;
  options.move_deg = move_deg;
  options.threads = threads;
  options.force_window_s = std::min(options.force_window_s, options.t_gt_s);
  options.Validate();
  GroundTruth gt;
  {
    py::gil_scoped_release release;
    gt = ComputeGroundTruth(s.scene, options);
  }
  if (!gt.at_rest()) throw InputError(NotAtRestMessage(s.scene, gt, options, s.source));
  PyGraph g;
  g.doc.graph = gt.Graph(mode);
  g.doc.kind = "ground_truth";
  g.doc.gt_mode = GtModeName(mode);
  g.static_ids = StaticIds(s.scene);
  g.details_json = GroundTruthDetailsJson(gt, options);
  return g;
}

}  // namespace
}  // namespace supportbench::python

PYBIND11_MODULE(_sim, m) {
  using namespace supportbench::python;
  m.doc() = "supportbench ground truth by removal (Bullet).";
  // Scene and Graph are registered by _core; InputError maps to _core's exception type.
  const py::module_ core = py::module_::import("supportbench._core");
  // Kept for the life of the process (the translator may run at any later call).
  static py::handle input_error = py::object(core.attr("InputError")).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const supportbench::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });
  const supportbench::GroundTruthOptions defaults;
  m.def("groundtruth", &GroundTruthGraph, py::arg("scene"), py::arg("mode") = "direct",
        py::arg("t_gt") = defaults.t_gt_s, py::arg("move_mm") = defaults.move_mm,
        py::arg("move_deg") = defaults.move_deg, py::arg("threads") = defaults.threads,
        "Ground truth by removal: SUPP(X, Y) iff removing X moves Y (direct, reduced or "
        "closure).");
}
