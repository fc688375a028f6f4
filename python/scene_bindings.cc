// supportbench.Scene: a validated scene from a dict, JSON text or a file, and back.
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "python/bindings.h"

namespace supportbench::python {
namespace {

using nlohmann::json;

// Python containers nested deeper than this are refused (a scene needs 4 levels), so that a
// self-referencing or absurdly deep structure never exhausts the C++ stack.
constexpr int kMaxDepth = 64;

// "<source>: <path>: <what>", the path as objects[1].position[0].
[[noreturn]] void FailAt(PyObject* type, const std::string& source, const std::string& path,
                         const std::string& what) {
  Raise(type, source + ": " + (path.empty() ? "" : path + ": ") + what);
}

// A Python number as JSON: ints stay exact when they fit 64 bits, floats must be finite.
json NumberToJson(const py::handle& value, const std::string& source, const std::string& path) {
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) {
    const py::int_ i = py::reinterpret_borrow<py::object>(value).attr("__index__")();
    int overflow = 0;
    const long long s = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow == 0) return json(s);
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(i.ptr());
      if (!PyErr_Occurred()) return json(u);
      PyErr_Clear();
    }
    const double d = PyLong_AsDouble(i.ptr());
    if (PyErr_Occurred()) {
      PyErr_Clear();
      FailAt(PyExc_ValueError, source, path, "integer too large for a number");
    }
    return json(d);
  }
  const double d = py::reinterpret_borrow<py::object>(value).attr("__float__")().cast<double>();
  if (!std::isfinite(d)) {
    FailAt(PyExc_ValueError, source, path,
           "must be finite, got " + py::repr(value).cast<std::string>() +
               " (JSON has no NaN or infinity)");
  }
  return json(d);
}

// Python data (dict, list, tuple, str, bool, numbers, None, numpy arrays and scalars) as
// JSON. Raises TypeError naming the path for anything else.
json ToJson(const py::handle& value, const std::string& source, const std::string& path,
            int depth) {
  if (depth > kMaxDepth) {
    FailAt(PyExc_ValueError, source, path,
           "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  if (value.is_none()) return json(nullptr);
  if (py::isinstance<py::bool_>(value)) return json(value.cast<bool>());
  if (py::isinstance<py::str>(value)) return json(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    json out = json::object();
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(key)) {
        FailAt(PyExc_TypeError, source, path,
               "keys must be strings, got " + py::repr(key).cast<std::string>());
      }
      const std::string k = key.cast<std::string>();
      out[k] = ToJson(item, source, path.empty() ? k : path + "." + k, depth + 1);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    json out = json::array();
    std::size_t i = 0;
    for (const py::handle item : value) {
      out.push_back(ToJson(item, source, path + "[" + std::to_string(i++) + "]", depth + 1));
    }
    return out;
  }
  // numpy: arrays through tolist(), scalars through __index__ / __float__ / item().
  if (py::hasattr(value, "tolist") && py::hasattr(value, "shape")) {
    return ToJson(value.attr("tolist")(), source, path, depth);
  }
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__index__") ||
      py::hasattr(value, "__float__")) {
    return NumberToJson(value, source, path);
  }
  FailAt(PyExc_TypeError, source, path, "cannot hold a value of type " + TypeName(value));
}

PyScene SceneFromDict(const py::object& data) {
  if (!py::isinstance<py::dict>(data)) {
    Raise(PyExc_TypeError, "Scene.from_dict: expected a dict, got " + TypeName(data));
  }
  const std::string source = "<dict>";
  return {ParseScene(PythonToJsonText(data, source), source), source};
}

PyScene SceneFromJson(const py::object& text) {
  if (!py::isinstance<py::str>(text) && !py::isinstance<py::bytes>(text)) {
    Raise(PyExc_TypeError, "Scene.from_json: expected str or bytes, got " + TypeName(text));
  }
  const std::string source = "<json>";
  return {ParseScene(text.cast<std::string>(), source), source};
}

PyScene SceneFromFile(const py::object& path) {
  const std::string p = PathArgument(path, "Scene.from_file");
  return {ParseScene(ReadExistingFile(p), p), p};
}

// Writes the scene file atomically (validated by reading its own text back first).
void SaveScene(const PyScene& s, const py::object& path) {
  WriteSceneFile(s.scene, PathArgument(path, "Scene.save"));
}

// Object by id; KeyError naming the id.
py::object ObjectDict(const PyScene& s, const std::string& id) {
  const int i = s.scene.IndexOf(id);
  if (i < 0) {
    Raise(PyExc_KeyError, s.source + ": no object with id \"" + id + "\"");
  }
  return JsonLoads(SceneToJson(s.scene))["objects"][py::int_(i)];
}

}  // namespace

std::string PythonToJsonText(const py::handle& data, const std::string& source) {
  return ToJson(data, source, "", 0).dump();
}

void BindScene(py::module_& m) {
  py::class_<PyScene>(m, "Scene",
                      "A validated supportbench scene (scenes/FORMAT.md): boxes, cylinders and "
                      "spheres with poses, SI units. Build one with Scene.from_dict, "
                      "Scene.from_json or Scene.from_file.")
      .def_static("from_dict", &SceneFromDict, py::arg("data"),
                  "A scene from a dict shaped like the scene JSON. Raises ValueError naming the "
                  "object and field of a bad value, TypeError for values JSON cannot hold.")
      .def_static("from_json", &SceneFromJson, py::arg("text"), "A scene from JSON text.")
      .def_static("from_file", &SceneFromFile, py::arg("path"),
                  "A scene from a supportbench.scene JSON file; errors name the file.")
      .def(
          "to_dict", [](const PyScene& s) { return JsonLoads(SceneToJson(s.scene)); },
          "Every field, defaults included, as the scene file holds it.")
      .def(
          "to_json", [](const PyScene& s) { return SceneToJson(s.scene); },
          "Scene JSON text: sorted keys, doubles that parse back exactly.")
      .def("save", &SaveScene, py::arg("path"), "Writes the scene file atomically.")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene.name; })
      .def_property_readonly(
          "source", [](const PyScene& s) { return s.source; },
          "The file it was read from, or <dict> / <json>.")
      .def_property_readonly("seed", [](const PyScene& s) { return s.scene.seed; })
      .def_property_readonly("gravity",
                             [](const PyScene& s) {
                               const Eigen::Vector3d& g = s.scene.gravity_W;
                               return py::make_tuple(g.x(), g.y(), g.z());
                             })
      .def_property_readonly("ids",
                             [](const PyScene& s) {
                               std::vector<std::string> ids;
                               for (const Object& o : s.scene.objects) ids.push_back(o.id);
                               return ids;
                             })
      .def_property_readonly("static_ids", [](const PyScene& s) { return StaticIds(s.scene); })
      // The accessor `dict["objects"]` points into the temporary dict: convert it to an owning
      // py::object before the temporary dies (a lambda returning the accessor itself hands
      // Python freed memory, stack.md pitfall 15).
      .def_property_readonly(
          "objects",
          [](const PyScene& s) -> py::object {
            return JsonLoads(SceneToJson(s.scene))["objects"];
          },
          "The objects as dicts (a copy).")
      .def("__getitem__", &ObjectDict, py::arg("id"), "The object with this id, as a dict.")
      .def("__contains__",
           [](const PyScene& s, const std::string& id) { return s.scene.IndexOf(id) >= 0; })
      .def("__len__", [](const PyScene& s) { return s.scene.objects.size(); })
      .def(
          "__eq__",
          [](const PyScene& a, const PyScene& b) {
            return SceneToJson(a.scene) == SceneToJson(b.scene);
          },
          py::is_operator())
      .def("__repr__",
           [](const PyScene& s) {
             return "<supportbench.Scene \"" + s.scene.name + "\" with " +
                    std::to_string(s.scene.objects.size()) + " objects from " + s.source + ">";
           })
      .def(py::pickle(
          [](const PyScene& s) { return py::make_tuple(SceneToJson(s.scene), s.source); },
          [](const py::tuple& t) {
            if (t.size() != 2) Raise(PyExc_ValueError, "Scene: bad pickle state");
            const std::string source = t[1].cast<std::string>();
            return PyScene{ParseScene(t[0].cast<std::string>(), source), source};
          }));
}

}  // namespace supportbench::python
