#pragma once
// Internal: the SUNDIALS objects of one CVODES integration (docs/specification.md §1: CVODES for §11–§12), released in
//   reverse
// order, and the small glue between N_Vector and Eigen.
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "landsim/core/state.hpp"

namespace landsim::optim::detail {

inline void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODES: ") + what + " failed with flag " + std::to_string(flag));
}

// The SUNDIALS objects of one evaluation, released in reverse order.
struct Cvodes {
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  std::vector<N_Vector> vectors;
  std::vector<SUNNonlinearSolver> solvers;

  Cvodes() { check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create"); }
  ~Cvodes() {
    if (mem != nullptr) CVodeFree(&mem);
    for (auto* s : solvers) SUNNonlinSolFree(s);
    for (auto* v : vectors) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  Cvodes(const Cvodes&) = delete;
  Cvodes& operator=(const Cvodes&) = delete;

  N_Vector vector(Eigen::Index n) {
    N_Vector v = N_VNew_Serial(static_cast<sunindextype>(n), ctx);
    if (v == nullptr) throw std::runtime_error("CVODES: N_VNew_Serial failed");
    N_VConst(0.0, v);
    vectors.push_back(v);
    return v;
  }
  // Fixed-point (functional) iteration with the Adams method: the airframe is not stiff on these time scales.
  SUNNonlinearSolver fixed_point(N_Vector y) {
    SUNNonlinearSolver s = SUNNonlinSol_FixedPoint(y, 0, ctx);
    if (s == nullptr) throw std::runtime_error("CVODES: SUNNonlinSol_FixedPoint failed");
    solvers.push_back(s);
    return s;
  }
};

inline Eigen::Map<Eigen::VectorXd> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}

inline State state_of(N_Vector y) { return Eigen::Map<const State>(N_VGetArrayPointer(y)); }

}  // namespace landsim::optim::detail
