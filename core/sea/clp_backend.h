// COIN-OR Clp through its C interface, from the shared library loaded with dlopen when the
// first LP is solved: a process that never solves one (most `supportbench extract` runs) does
// not pay for loading Clp and the LAPACK, BLAS and Fortran libraries it pulls, and
// supportbench::core does not link Clp. Internal to core/sea.
#pragma once

#include <Clp_C_Interface.h>

namespace supportbench::sea_internal {

// The functions of Clp's C interface that the LPs use, from the shared library loaded at the
// first call of Clp() (with RTLD_LOCAL: nothing else sees its symbols). Their types come from
// Clp_C_Interface.h; supportbench::core does not link Clp.
struct ClpApi {
  decltype(&Clp_newModel) new_model;
  decltype(&Clp_deleteModel) delete_model;
  decltype(&Clp_loadProblem) load_problem;
  decltype(&Clp_setLogLevel) set_log_level;
  decltype(&Clp_setMaximumIterations) set_maximum_iterations;
  decltype(&Clp_scaling) scaling;
  decltype(&Clp_dual) dual;
  decltype(&Clp_primal) primal;
  decltype(&Clp_status) status;
  decltype(&Clp_secondaryStatus) secondary_status;
  decltype(&Clp_primalColumnSolution) primal_column_solution;
  decltype(&Clp_chgColumnUpper) chg_column_upper;
  decltype(&Clp_statusArray) status_array;
  decltype(&Clp_getNumCols) num_cols;
  decltype(&Clp_getNumRows) num_rows;
  decltype(&Clp_numberIterations) iterations;
  decltype(&Clp_copyinStatus) copyin_status;
};

// The functions, loaded once per process on first use (thread-safe). A failed load throws
// std::runtime_error naming the library and the Debian package, and the next call tries again.
const ClpApi& Clp();

// One Clp simplex model (ClpSimplex behind the C interface), owned.
class LpModel {
 public:
  LpModel() : clp_(Clp()), model_(clp_.new_model()) {}
  ~LpModel() { clp_.delete_model(model_); }
  LpModel(const LpModel&) = delete;
  LpModel& operator=(const LpModel&) = delete;

  const ClpApi& clp() const { return clp_; }
  Clp_Simplex* get() const { return model_; }

 private:
  const ClpApi& clp_;
  Clp_Simplex* model_;
};

// Clp's status when a solve stopped at the iteration limit.
constexpr int kClpStoppedOnLimit = 3;

}  // namespace supportbench::sea_internal
