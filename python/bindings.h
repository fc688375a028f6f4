// Shared pieces of the Python bindings (`supportbench._core`, `supportbench._sim`): the value
// types handed to Python and the conversions every binding file uses.
//
// Errors: scenes/ throws InputError (bad input, the message names file, field and value) and
// std::invalid_argument (bad options); both become ValueError (InputError as the subclass
// supportbench.InputError) with the same message the command line prints after "error: ".
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenes/scene_io.h"

namespace supportbench::python {

namespace py = pybind11;

// A scene and where it came from: the file path, "<dict>" or "<json>", the prefix of every
// error message about it (as the command line names the file).
struct PyScene {
  Scene scene;
  std::string source;
};

// A graph as Python sees it: the graph document (nodes, edges, kind, strategy or gt mode),
// the ids of the static objects of the scene it came from (check_action never moves them),
// and the details file text (extraction or ground-truth details; empty if none).
struct PyGraph {
  GraphDocument doc;
  std::vector<std::string> static_ids;
  std::string details_json;
};

// JSON text to Python objects with the standard library's json.loads.
py::object JsonLoads(const std::string& text);

// Raises a Python exception of `type` (PyExc_TypeError, ...) with this message.
[[noreturn]] void Raise(PyObject* type, const std::string& message);
// The name of a value's Python type ("int", "dict").
std::string TypeName(const py::handle& value);
// The path of a str or os.PathLike argument; TypeError naming `what` otherwise.
std::string PathArgument(const py::object& path, const char* what);
// FileNotFoundError ("cannot open P: No such file or directory") if nothing is at `path`.
void RequireExists(const std::string& path);
// The file's text; FileNotFoundError if it does not exist ("cannot open P: No such file or
// directory", as the command line says), InputError if it cannot be read.
std::string ReadExistingFile(const std::string& path);

// Python data (dict, list, tuple, str, bool, numbers, None, numpy arrays and scalars) as JSON
// text. ValueError "<source>: <path>: ..." for NaN, infinity, too large integers or nesting
// past 64 levels; TypeError naming the path for other types.
std::string PythonToJsonText(const py::handle& data, const std::string& source);

// The ids of the static objects of a scene, in scene order.
std::vector<std::string> StaticIds(const Scene& scene);

// Registers Scene (scene_bindings.cc), Graph, extract, check_action and score
// (graph_bindings.cc), and the image and cloud readers (image_bindings.cc).
void BindScene(py::module_& m);
void BindGraph(py::module_& m);
void BindImages(py::module_& m);

}  // namespace supportbench::python
