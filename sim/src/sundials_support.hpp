#pragma once
// Private to srpgnc::sim: the SUNDIALS 6.4 interface of the driver (sundials_integrator.cpp):
// the real type, the context and vector owners, the flag check that names the call and frees
// the flag name, and the C callbacks that forward to the std::function right-hand side and root
// functions. SUNDIALS 7 changes what the driver uses in these places only (docs/runner.md):
// `Real` (realtype -> sunrealtype), SUNContext_Create's first argument (SUN_COMM_NULL), the
// error handler (CVodeSetErrHandlerFn / ERKStepSetErrHandlerFn removed: SUNContext_PushErrHandler
// with a new signature), and the ERKStep calls, deprecated for the ARKode* ones in 7.1.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "srpgnc/sim/integrator.hpp"

namespace srpgnc::sim::detail {

using Real = realtype;  //!< SUNDIALS 7: sunrealtype

//! Throw NumericalError for a negative flag; flagName is CVodeGetReturnFlagName or
//! ERKStepGetReturnFlagName, whose malloc'd string is freed here.
inline void check(int flag, const char* call, char* (*flagName)(long int), const std::string& detail = "") {
  if (flag >= 0) return;
  char* name = flagName(flag);
  const std::string text = name != nullptr ? name : "unknown flag";
  std::free(name);
  throw NumericalError(std::string(call) + " failed: " + text + (detail.empty() ? "" : " (" + detail + ")"));
}

template <typename T>
T* checkPtr(T* p, const char* call) {
  if (p == nullptr) throw NumericalError(std::string(call) + " returned NULL");
  return p;
}

//! The problem as the C callbacks see it (user data of both solvers).
struct Problem {
  Integrator::Rhs rhs;
  Integrator::Roots roots;
  int nRoots = 0;
  std::string lastError;

  static int rhsCallback(Real t, N_Vector yv, N_Vector ydot, void* user) {
    auto* self = static_cast<Problem*>(user);
    State6 in, out;
    const Real* yd = N_VGetArrayPointer(yv);
    for (std::size_t k = 0; k < 6; ++k) in[k] = yd[k];
    const int status = self->rhs(t, in, out);
    Real* od = N_VGetArrayPointer(ydot);
    for (std::size_t k = 0; k < 6; ++k) {
      if (!std::isfinite(out[k])) return -1;  // a NaN derivative is unrecoverable
      od[k] = out[k];
    }
    return status;
  }

  static int rootCallback(Real t, N_Vector yv, Real* gout, void* user) {
    auto* self = static_cast<Problem*>(user);
    State6 in;
    const Real* yd = N_VGetArrayPointer(yv);
    for (std::size_t k = 0; k < 6; ++k) in[k] = yd[k];
    self->roots(t, in, gout);
    return 0;
  }

  static void errorHandler(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Problem*>(user);
    self->lastError = std::string(module) + "::" + function + ": " + msg;
  }
};

//! The SUNDIALS context and the state and tolerance vectors.
struct Vectors {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;

  Vectors(const IntegratorOptions& options, char* (*flagName)(long int)) {
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create", flagName);
    y = checkPtr(N_VNew_Serial(6, ctx), "N_VNew_Serial");
    // Fused vector operations (one pass for a linear combination of stage vectors instead of
    // a chain of pairwise sums): the solvers' vectors are cloned from y and inherit them.
    check(N_VEnableFusedOps_Serial(y, SUNTRUE), "N_VEnableFusedOps_Serial", flagName);
    atol = checkPtr(N_VNew_Serial(6, ctx), "N_VNew_Serial");
    Real* a = N_VGetArrayPointer(atol);
    for (int k = 0; k < 3; ++k) {
      a[k] = options.atolPosition;
      a[k + 3] = options.atolVelocity;
    }
  }
  ~Vectors() {
    if (atol != nullptr) N_VDestroy(atol);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
  Vectors(const Vectors&) = delete;
  Vectors& operator=(const Vectors&) = delete;

  void set(const State6& v) {
    Real* d = N_VGetArrayPointer(y);
    for (std::size_t k = 0; k < 6; ++k) d[k] = v[k];
  }
  void get(State6& v) const {
    const Real* d = N_VGetArrayPointer(y);
    for (std::size_t k = 0; k < 6; ++k) v[k] = d[k];
  }
};

}  // namespace srpgnc::sim::detail
