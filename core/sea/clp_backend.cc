// Loading Clp's shared library and resolving the C interface's functions (clp_backend.h).
#include "core/sea/clp_backend.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace supportbench::sea_internal {

namespace {

constexpr const char* kClpLibrary = "libClp.so.1";

ClpApi LoadClp() {
  void* library = ::dlopen(kClpLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* error = ::dlerror();
    throw std::runtime_error(std::string("static equilibrium analysis: cannot load COIN-OR Clp (") +
                             kClpLibrary + "): " + (error ? error : "unknown error") +
                             " (Debian: coinor-libclp1)");
  }
  // Never closed: the functions stay valid for the process.
  ClpApi api;
  const auto resolve = [library](auto* function, const char* name) {
    void* symbol = ::dlsym(library, name);
    if (symbol == nullptr) {
      throw std::runtime_error(std::string("static equilibrium analysis: ") + kClpLibrary +
                               " has no function " + name);
    }
    *function = reinterpret_cast<std::remove_pointer_t<decltype(function)>>(symbol);
  };
  resolve(&api.new_model, "Clp_newModel");
  resolve(&api.delete_model, "Clp_deleteModel");
  resolve(&api.load_problem, "Clp_loadProblem");
  resolve(&api.set_log_level, "Clp_setLogLevel");
  resolve(&api.set_maximum_iterations, "Clp_setMaximumIterations");
  resolve(&api.scaling, "Clp_scaling");
  resolve(&api.dual, "Clp_dual");
  resolve(&api.primal, "Clp_primal");
  resolve(&api.status, "Clp_status");
  resolve(&api.secondary_status, "Clp_secondaryStatus");
  resolve(&api.primal_column_solution, "Clp_primalColumnSolution");
  resolve(&api.chg_column_upper, "Clp_chgColumnUpper");
  resolve(&api.status_array, "Clp_statusArray");
  resolve(&api.num_cols, "Clp_getNumCols");
  resolve(&api.num_rows, "Clp_getNumRows");
  resolve(&api.iterations, "Clp_numberIterations");
  resolve(&api.copyin_status, "Clp_copyinStatus");
  return api;
}

}  // namespace

// Loaded once per process, on first use (thread-safe; a failed load throws and is retried by
// the next call).
const ClpApi& Clp() {
  static const ClpApi api = LoadClp();
  return api;
}

}  // namespace supportbench::sea_internal
