// supportbench._cli: the command line's subcommands run in this process, so that Python gets
// the same code and the same output as `supportbench SUBCOMMAND ...` (the commands and layers
// of supportbench-full, tools/supportbench/full.h). Imported on the first pipeline call
// (python/supportbench/pipeline.py): it links Bullet, KDL, OSMesa and PCL.
//
// Errors keep the command line's messages: a usage error is ValueError, bad input InputError
// (FileNotFoundError when the message says a file does not exist), std::invalid_argument
// ValueError, anything else RuntimeError.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "python/bindings.h"
#include "scenes/scene_io.h"
#include "tools/supportbench/full.h"

namespace py = pybind11;

namespace supportbench::python {
namespace {

// std::cout and std::cerr written into strings while this lives; the streams' own buffers
// come back when it is destroyed, also when the command throws.
class CapturedStreams {
 public:
  CapturedStreams()
      : out_(std::cout.rdbuf(out_text_.rdbuf())), err_(std::cerr.rdbuf(err_text_.rdbuf())) {}
  ~CapturedStreams() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }
  CapturedStreams(const CapturedStreams&) = delete;
  CapturedStreams& operator=(const CapturedStreams&) = delete;
  std::string out() const { return out_text_.str(); }
  std::string err() const { return err_text_.str(); }

 private:
  std::ostringstream out_text_, err_text_;
  std::streambuf* out_;
  std::streambuf* err_;
};

// One run at a time: std::cout and std::cerr are the process's.
std::mutex& RunMutex() {
  static std::mutex mutex;
  return mutex;
}

// The Python progress callback and the first exception it raised (later calls are skipped;
// the exception is raised when the command has finished). Touched with the GIL held only.
struct ProgressState {
  py::object callback;
  py::object error;
};

// "cannot open P: No such file or directory": the readers' message for a missing file
// (scenes/file_io.cc), which Python users catch as FileNotFoundError.
bool IsMissingFile(const std::string& message) {
  const std::string head = "cannot open ", tail = ": No such file or directory";
  return message.rfind(head, 0) == 0 && message.size() > head.size() + tail.size() &&
         message.compare(message.size() - tail.size(), tail.size(), tail) == 0;
}

// Runs `supportbench ARGS...` in-process with the GIL released: (exit code, stdout, stderr).
// progress(label, done, total) is called, with the GIL, where the command line has a bar.
py::tuple Run(const std::vector<std::string>& args, const py::object& progress) {
  cli::HeavyLayers layers = cli::FullLayers();
  ProgressState state;
  if (!progress.is_none()) {
    if (!PyCallable_Check(progress.ptr())) {
      throw py::type_error(
          "progress must be callable, got " +
          py::str(py::type::handle_of(progress).attr("__name__")).cast<std::string>());
    }
    state.callback = progress;
    layers.progress = [&state](const std::string& label, long done, long total) {
      py::gil_scoped_acquire gil;
      if (state.error) return;
      try {
        state.callback(label, done, total);
      } catch (py::error_already_set& e) {
        state.error = e.value();
      }
    };
  }
  int code = 0;
  std::string out, err;
  // Bad input raised here, with the GIL back: the translators of other modules (_sim's) would
  // not tell a missing file from other bad input.
  try {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(RunMutex());
    CapturedStreams capture;
    code = cli::RunInProcess(args, cli::Commands(cli::FullSetups()), layers);
    out = capture.out();
    err = capture.err();
  } catch (const cli::UsageError& e) {
    Raise(PyExc_ValueError, e.what());
  } catch (const InputError& e) {
    if (IsMissingFile(e.what())) Raise(PyExc_FileNotFoundError, e.what());
    throw;
  }
  if (state.error) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(state.error.ptr())), state.error.ptr());
    throw py::error_already_set();
  }
  return py::make_tuple(code, out, err);
}

}  // namespace
}  // namespace supportbench::python

PYBIND11_MODULE(_cli, m) {
  using namespace supportbench::python;
  m.doc() = "supportbench's command line, run in this process (tools/supportbench).";
  const py::module_ core = py::module_::import("supportbench._core");
  // Kept for the life of the process (the translator may run at any later call).
  static py::handle input_error = py::object(core.attr("InputError")).release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const supportbench::cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const supportbench::InputError& e) {
      PyErr_SetString(IsMissingFile(e.what()) ? PyExc_FileNotFoundError : input_error.ptr(),
                      e.what());
    }
  });
  m.def("run", &Run, py::arg("args"), py::arg("progress") = py::none(),
        "Runs `supportbench ARGS...` in this process (GIL released): (exit code, stdout, "
        "stderr). Raises ValueError / InputError / FileNotFoundError with the command "
        "line's message for bad input.");
}
