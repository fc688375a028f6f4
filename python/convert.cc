// Helpers shared by both extension modules: errors, argument types, files, JSON to Python.
#include <filesystem>
#include <string>
#include <vector>

#include "python/bindings.h"

namespace supportbench::python {

void Raise(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

std::string TypeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

std::string PathArgument(const py::object& path, const char* what) {
  if (!py::isinstance<py::str>(path) && !py::hasattr(path, "__fspath__")) {
    Raise(PyExc_TypeError,
          std::string(what) + ": path must be a str or os.PathLike, got " + TypeName(path));
  }
  const py::object p = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(p)) {
    Raise(PyExc_TypeError, std::string(what) + ": path must be text, got " + TypeName(p));
  }
  // The C library would stop at a NUL: 'ok.json\0x' must not open ok.json.
  const std::string text = p.cast<std::string>();
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    Raise(PyExc_ValueError, std::string(what) + ": path contains a NUL byte at position " +
                                std::to_string(nul) + ": " +
                                py::repr(p).cast<std::string>().substr(0, 200));
  }
  return text;
}

void RequireExists(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    Raise(PyExc_FileNotFoundError, "cannot open " + path + ": No such file or directory");
  }
}

std::string ReadExistingFile(const std::string& path) {
  RequireExists(path);
  return ReadTextFile(path);
}

py::object JsonLoads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

std::vector<std::string> StaticIds(const Scene& scene) {
  std::vector<std::string> out;
  for (const Object& o : scene.objects) {
    if (o.is_static) out.push_back(o.id);
  }
  return out;
}

}  // namespace supportbench::python
