#include "srpgnc/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sundials_support.hpp"

namespace srpgnc::sim {

namespace {
void check(int flag, const char* call, const std::string& detail = "") {
  detail::check(flag, call, &CVodeGetReturnFlagName, detail);
}
}  // namespace

struct CvodeIntegrator::Impl {
  detail::Problem problem;
  detail::Vectors v;
  SUNNonlinearSolver nls = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  bool initialised = false;
  long reinits = 0;
  IntegratorStats total;  //!< counters accumulated over the re-initialisations
  IntegratorOptions options;

  explicit Impl(const IntegratorOptions& o) : v(o, &CVodeGetReturnFlagName), options(o) {}
  ~Impl() {
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (matrix != nullptr) SUNMatDestroy(matrix);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

CvodeIntegrator::CvodeIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots)
    : impl_(std::make_unique<Impl>(options)) {
  if (nRoots < 0 || nRoots > 8) throw std::invalid_argument("CvodeIntegrator: at most 8 root functions");
  using M = IntegratorOptions::Method;
  if (options.method != M::kCvodeAdams && options.method != M::kCvodeBdf) {
    throw std::invalid_argument("CvodeIntegrator: method must be cvode_adams or cvode_bdf");
  }
  impl_->problem.rhs = std::move(rhs);
  impl_->problem.roots = std::move(roots);
  impl_->problem.nRoots = nRoots;
  const bool adams = options.method == M::kCvodeAdams;
  impl_->mem = detail::checkPtr(CVodeCreate(adams ? CV_ADAMS : CV_BDF, impl_->v.ctx), "CVodeCreate");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::reset(double t0, const State6& y0) {
  Impl& m = *impl_;
  m.v.set(y0);
  if (m.initialised) {
    // CVodeReInit zeroes the counters: keep what they counted so far.
    m.total += currentStats();
    check(CVodeReInit(m.mem, t0, m.v.y), "CVodeReInit");
    ++m.reinits;
    return;
  }
  check(CVodeInit(m.mem, &detail::Problem::rhsCallback, t0, m.v.y), "CVodeInit");
  check(CVodeSetUserData(m.mem, &m.problem), "CVodeSetUserData");
  check(CVodeSetErrHandlerFn(m.mem, &detail::Problem::errorHandler, &m.problem), "CVodeSetErrHandlerFn");
  check(CVodeSVtolerances(m.mem, m.options.rtol, m.v.atol), "CVodeSVtolerances");
  check(CVodeSetMaxNumSteps(m.mem, m.options.maxSteps), "CVodeSetMaxNumSteps");
  check(CVodeSetEtaMaxEarlyStep(m.mem, m.options.etaMaxEarly), "CVodeSetEtaMaxEarlyStep");
  if (m.options.method == IntegratorOptions::Method::kCvodeAdams) {
    m.nls = detail::checkPtr(SUNNonlinSol_FixedPoint(m.v.y, 0, m.v.ctx), "SUNNonlinSol_FixedPoint");
    check(CVodeSetNonlinearSolver(m.mem, m.nls), "CVodeSetNonlinearSolver");
  } else {
    m.matrix = detail::checkPtr(SUNDenseMatrix(6, 6, m.v.ctx), "SUNDenseMatrix");
    m.ls = detail::checkPtr(SUNLinSol_Dense(m.v.y, m.matrix, m.v.ctx), "SUNLinSol_Dense");
    check(CVodeSetLinearSolver(m.mem, m.ls, m.matrix), "CVodeSetLinearSolver");
  }
  if (m.problem.nRoots > 0) check(CVodeRootInit(m.mem, m.problem.nRoots, &detail::Problem::rootCallback), "CVodeRootInit");
  m.initialised = true;
}

Integrator::Outcome CvodeIntegrator::advance(double tout, double tstop, double& t, State6& y) {
  Impl& m = *impl_;
  check(CVodeSetStopTime(m.mem, tstop), "CVodeSetStopTime");
  realtype tret = 0.0;
  m.problem.lastError.clear();
  const int flag = CVode(m.mem, tout, m.v.y, &tret, CV_NORMAL);
  check(flag, "CVode", m.problem.lastError);
  t = tret;
  m.v.get(y);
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
  if (impl_->problem.nRoots > 0) check(CVodeGetNumGEvals(impl_->mem, &s.rootEvals), "CVodeGetNumGEvals");
  return s;
}

}  // namespace srpgnc::sim
