// supportbench._core: scenes, graphs, the extractor, action checks, scores and the image
// readers. Links supportbench::core and supportbench::scenes only (no Bullet, GL or PCL), so
// `import supportbench` stays light; ground truth lives in supportbench._sim.
#include <pybind11/pybind11.h>

#include "python/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  using namespace supportbench;
  using namespace supportbench::python;
  m.doc() = "supportbench C++ core: scenes, support graphs, extraction (paper §III), actions.";
  // Bad input keeps the command line's message: "<file>: object ...: field ...: ..., got ...".
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  BindScene(m);
  BindGraph(m);
  BindImages(m);
}
