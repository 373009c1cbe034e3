#include "srpgnc/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>

namespace srpgnc::sim {

namespace {
void check(int flag, const char* call, const std::string& detail = "") {
  if (flag < 0) {
    // CVodeGetReturnFlagName returns a malloc'd string that the caller frees.
    char* name = CVodeGetReturnFlagName(flag);
    const std::string flagName = name != nullptr ? name : "unknown flag";
    std::free(name);
    throw NumericalError(std::string(call) + " failed: " + flagName + (detail.empty() ? "" : " (" + detail + ")"));
  }
}
template <typename T>
T* checkPtr(T* p, const char* call) {
  if (p == nullptr) throw NumericalError(std::string(call) + " returned NULL");
  return p;
}
}  // namespace

struct CvodeIntegrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNNonlinearSolver nls = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  Rhs rhs;
  Roots roots;
  int nRoots = 0;
  bool initialised = false;
  long reinits = 0;
  IntegratorStats total;  //!< counters accumulated over the re-initialisations
  std::string lastError;
  IntegratorOptions options;

  ~Impl() {
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (atol != nullptr) N_VDestroy(atol);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  static int rhsCallback(realtype t, N_Vector yv, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    State6 in, out;
    const realtype* yd = N_VGetArrayPointer(yv);
    for (std::size_t k = 0; k < 6; ++k) in[k] = yd[k];
    const int status = self->rhs(t, in, out);
    realtype* od = N_VGetArrayPointer(ydot);
    for (std::size_t k = 0; k < 6; ++k) {
      if (!std::isfinite(out[k])) return -1;  // a NaN derivative is unrecoverable
      od[k] = out[k];
    }
    return status;
  }

  static int rootCallback(realtype t, N_Vector yv, realtype* gout, void* user) {
    auto* self = static_cast<Impl*>(user);
    State6 in;
    const realtype* yd = N_VGetArrayPointer(yv);
    for (std::size_t k = 0; k < 6; ++k) in[k] = yd[k];
    self->roots(t, in, gout);
    return 0;
  }

  static void errorHandler(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->lastError = std::string(module) + "::" + function + ": " + msg;
  }
};

CvodeIntegrator::CvodeIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots)
    : impl_(std::make_unique<Impl>()) {
  if (nRoots < 0 || nRoots > 8) throw std::invalid_argument("CvodeIntegrator: at most 8 root functions");
  impl_->rhs = std::move(rhs);
  impl_->roots = std::move(roots);
  impl_->nRoots = nRoots;
  impl_->options = options;
  check(SUNContext_Create(nullptr, &impl_->ctx), "SUNContext_Create");
  impl_->y = checkPtr(N_VNew_Serial(6, impl_->ctx), "N_VNew_Serial");
  impl_->atol = checkPtr(N_VNew_Serial(6, impl_->ctx), "N_VNew_Serial");
  realtype* a = N_VGetArrayPointer(impl_->atol);
  for (int k = 0; k < 3; ++k) {
    a[k] = options.atolPosition;
    a[k + 3] = options.atolVelocity;
  }
  const bool adams = options.method == IntegratorOptions::Method::kAdams;
  impl_->mem = checkPtr(CVodeCreate(adams ? CV_ADAMS : CV_BDF, impl_->ctx), "CVodeCreate");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const State6& y0) {
  Impl& m = *impl_;
  realtype* yd = N_VGetArrayPointer(m.y);
  for (std::size_t k = 0; k < 6; ++k) yd[k] = y0[k];
  if (m.initialised) {
    // CVodeReInit zeroes the counters: keep what they counted so far.
    m.total += currentStats();
    check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
    ++m.reinits;
    return;
  }
  check(CVodeInit(m.mem, &Impl::rhsCallback, t0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(m.mem, &Impl::errorHandler, &m), "CVodeSetErrHandlerFn");
  check(CVodeSVtolerances(m.mem, m.options.rtol, m.atol), "CVodeSVtolerances");
  check(CVodeSetMaxNumSteps(m.mem, m.options.maxSteps), "CVodeSetMaxNumSteps");
  check(CVodeSetEtaMaxEarlyStep(m.mem, m.options.etaMaxEarly), "CVodeSetEtaMaxEarlyStep");
  if (m.options.method == IntegratorOptions::Method::kAdams) {
    m.nls = checkPtr(SUNNonlinSol_FixedPoint(m.y, 0, m.ctx), "SUNNonlinSol_FixedPoint");
    check(CVodeSetNonlinearSolver(m.mem, m.nls), "CVodeSetNonlinearSolver");
  } else {
    m.matrix = checkPtr(SUNDenseMatrix(6, 6, m.ctx), "SUNDenseMatrix");
    m.ls = checkPtr(SUNLinSol_Dense(m.y, m.matrix, m.ctx), "SUNLinSol_Dense");
    check(CVodeSetLinearSolver(m.mem, m.ls, m.matrix), "CVodeSetLinearSolver");
  }
  if (m.nRoots > 0) check(CVodeRootInit(m.mem, m.nRoots, &Impl::rootCallback), "CVodeRootInit");
  m.initialised = true;
}

CvodeIntegrator::Outcome CvodeIntegrator::advance(double tout, double tstop, double& t, State6& y) {
  Impl& m = *impl_;
  check(CVodeSetStopTime(m.mem, tstop), "CVodeSetStopTime");
  realtype tret = 0.0;
  m.lastError.clear();
  const int flag = CVode(m.mem, tout, m.y, &tret, CV_NORMAL);
  check(flag, "CVode", m.lastError);
  t = tret;
  const realtype* yd = N_VGetArrayPointer(m.y);
  for (std::size_t k = 0; k < 6; ++k) y[k] = yd[k];
  if (flag == CV_ROOT_RETURN) {
    rootsFound_.fill(0);
    check(CVodeGetRootInfo(m.mem, rootsFound_.data()), "CVodeGetRootInfo");
    return Outcome::kRoot;
  }
  return Outcome::kReached;
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s = currentStats();
  s += impl_->total;
  s.reinits = impl_->reinits;
  return s;
}

IntegratorStats CvodeIntegrator::currentStats() const {
  IntegratorStats s;
  if (!impl_->initialised) return s;
  check(CVodeGetNumSteps(impl_->mem, &s.steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(impl_->mem, &s.rhsEvals), "CVodeGetNumRhsEvals");
  check(CVodeGetNumErrTestFails(impl_->mem, &s.errTestFails), "CVodeGetNumErrTestFails");
  check(CVodeGetNumNonlinSolvIters(impl_->mem, &s.nonlinIters), "CVodeGetNumNonlinSolvIters");
  check(CVodeGetNumNonlinSolvConvFails(impl_->mem, &s.nonlinConvFails), "CVodeGetNumNonlinSolvConvFails");
  if (impl_->nRoots > 0) check(CVodeGetNumGEvals(impl_->mem, &s.rootEvals), "CVodeGetNumGEvals");
  return s;
}

}  // namespace srpgnc::sim
