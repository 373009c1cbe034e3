#include "srpgnc/sim/sundials_integrator.hpp"

#include "srpgnc/sim/dormand_prince.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <vector>

#include "sundials_support.hpp"

namespace srpgnc::sim {

namespace {

//! The table itself when it is genuinely first-same-as-last or its last node is not c = 1;
//! otherwise the table with one stage appended, c = 1 and a row equal to b (the new solution,
//! b and d zero for it): a genuine FSAL table of the same method, at the same cost per step.
//! Why: ARKODE 6.4's ERKStep takes f at the end of a step from the last stage of every table
//! whose last node is c = 1, FSAL or not (fixed in SUNDIALS 6.5): RK4, Verner 6(5) and
//! Fehlberg 7(8) then lose their order (RK4 to about 1.6; integrator_test's order test).
//! Takes ownership of `table`.
ARKodeButcherTable genuinelyFsal(ARKodeButcherTable table) {
  const int s = table->stages;
  bool fsal = true;
  for (int j = 0; j < s; ++j) fsal = fsal && table->A[s - 1][j] == table->b[j];
  if (table->c[s - 1] != 1.0 || fsal) return table;
  std::vector<detail::Real> c(static_cast<std::size_t>(s + 1), 0.0),
      a(static_cast<std::size_t>((s + 1) * (s + 1)), 0.0), b(static_cast<std::size_t>(s + 1), 0.0),
      d(static_cast<std::size_t>(s + 1), 0.0);
  for (int i = 0; i < s; ++i) {
    c[static_cast<std::size_t>(i)] = table->c[i];
    b[static_cast<std::size_t>(i)] = table->b[i];
    if (table->d != nullptr) d[static_cast<std::size_t>(i)] = table->d[i];
    for (int j = 0; j < s; ++j) a[static_cast<std::size_t>(i * (s + 1) + j)] = table->A[i][j];
    a[static_cast<std::size_t>(s * (s + 1) + i)] = table->b[i];
  }
  c[static_cast<std::size_t>(s)] = 1.0;
  ARKodeButcherTable padded =
      detail::checkPtr(ARKodeButcherTable_Create(s + 1, table->q, table->p, c.data(), a.data(), b.data(),
                                                 table->d != nullptr ? d.data() : nullptr),
                       "ARKodeButcherTable_Create");
  ARKodeButcherTable_Free(table);
  return padded;
}

//! The classical RK4 tableau (no embedding: fixed steps only).
ARKodeButcherTable classicalRk4() {
  detail::Real c[4] = {0.0, 0.5, 0.5, 1.0};
  detail::Real a[16] = {0.0, 0.0, 0.0, 0.0,  //
                        0.5, 0.0, 0.0, 0.0,  //
                        0.0, 0.5, 0.0, 0.0,  //
                        0.0, 0.0, 1.0, 0.0};
  detail::Real b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  return detail::checkPtr(ARKodeButcherTable_Create(4, 4, 0, c, a, b, nullptr), "ARKodeButcherTable_Create");
}
}  // namespace

//! One solver, CVODE or ERKStep: the calls that differ between the families are the members
//! below, each a branch on `cvode`; the flow around them (SundialsIntegrator) is shared.
struct SundialsIntegrator::Impl {
  detail::Problem problem;
  detail::Vectors v;
  IntegratorOptions options;
  bool cvode = false;
  void* mem = nullptr;
  SUNNonlinearSolver nls = nullptr;  // CVODE Adams
  SUNMatrix matrix = nullptr;        // CVODE BDF
  SUNLinearSolver ls = nullptr;      // CVODE BDF
  long reinits = 0;
  IntegratorStats total;  //!< counters of the runs before the last CVodeReInit (which zeroes them)

  Impl(const IntegratorOptions& o, bool isCvode)
      : v(o, isCvode ? &CVodeGetReturnFlagName : &ERKStepGetReturnFlagName), options(o), cvode(isCvode) {}
  ~Impl() {
    if (mem != nullptr) cvode ? CVodeFree(&mem) : ERKStepFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (matrix != nullptr) SUNMatDestroy(matrix);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void check(int flag, const char* call, const std::string& context = "") const {
    detail::check(flag, call, cvode ? &CVodeGetReturnFlagName : &ERKStepGetReturnFlagName, context);
  }

  void create(double t0) {
    if (cvode) {
      const bool adams = options.method == IntegratorOptions::Method::kCvodeAdams;
      mem = detail::checkPtr(CVodeCreate(adams ? CV_ADAMS : CV_BDF, v.ctx), "CVodeCreate");
      check(CVodeInit(mem, &detail::Problem::rhsCallback, t0, v.y), "CVodeInit");
      check(CVodeSetUserData(mem, &problem), "CVodeSetUserData");
      check(CVodeSetErrHandlerFn(mem, &detail::Problem::errorHandler, &problem), "CVodeSetErrHandlerFn");
      check(CVodeSVtolerances(mem, options.rtol, v.atol), "CVodeSVtolerances");
      check(CVodeSetMaxNumSteps(mem, options.maxSteps), "CVodeSetMaxNumSteps");
      check(CVodeSetEtaMaxEarlyStep(mem, options.etaMaxEarly), "CVodeSetEtaMaxEarlyStep");
      if (adams) {
        nls = detail::checkPtr(SUNNonlinSol_FixedPoint(v.y, 0, v.ctx), "SUNNonlinSol_FixedPoint");
        check(CVodeSetNonlinearSolver(mem, nls), "CVodeSetNonlinearSolver");
      } else {
        matrix = detail::checkPtr(SUNDenseMatrix(6, 6, v.ctx), "SUNDenseMatrix");
        ls = detail::checkPtr(SUNLinSol_Dense(v.y, matrix, v.ctx), "SUNLinSol_Dense");
        check(CVodeSetLinearSolver(mem, ls, matrix), "CVodeSetLinearSolver");
      }
      if (problem.nRoots > 0)
        check(CVodeRootInit(mem, problem.nRoots, &detail::Problem::rootCallback), "CVodeRootInit");
      return;
    }
    using M = IntegratorOptions::Method;
    mem = detail::checkPtr(ERKStepCreate(&detail::Problem::rhsCallback, t0, v.y, v.ctx), "ERKStepCreate");
    check(ERKStepSetUserData(mem, &problem), "ERKStepSetUserData");
    check(ERKStepSetErrHandlerFn(mem, &detail::Problem::errorHandler, &problem), "ERKStepSetErrHandlerFn");
    check(ERKStepSetMaxNumSteps(mem, options.maxSteps), "ERKStepSetMaxNumSteps");
    // The Lagrange interpolant needs no f at the end of each step (Hermite's of degree 5 costs
    // one more right-hand-side evaluation per step); the loop reads the solution only at stop
    // times, and the interpolant only locates the roots (events).
    check(ERKStepSetInterpolantType(mem, ARK_INTERP_LAGRANGE), "ERKStepSetInterpolantType");
    ARKodeButcherTable table = nullptr;
    if (options.method == M::kRk4) {
      table = classicalRk4();
    } else {
      const ARKODE_ERKTableID id = options.method == M::kErkDp54       ? ARKODE_DORMAND_PRINCE_7_4_5
                                   : options.method == M::kErkVerner65 ? ARKODE_VERNER_8_5_6
                                                                       : ARKODE_FEHLBERG_13_7_8;
      table = detail::checkPtr(ARKodeButcherTable_LoadERK(id), "ARKodeButcherTable_LoadERK");
    }
    table = genuinelyFsal(table);
    const int flag = ERKStepSetTable(mem, table);
    ARKodeButcherTable_Free(table);  // ERKStep keeps its own copy
    check(flag, "ERKStepSetTable");
    if (options.method != M::kRk4) check(ERKStepSVtolerances(mem, options.rtol, v.atol), "ERKStepSVtolerances");
    if (options.fixedStep > 0.0) check(ERKStepSetFixedStep(mem, options.fixedStep), "ERKStepSetFixedStep");
    if (problem.nRoots > 0)
      check(ERKStepRootInit(mem, problem.nRoots, &detail::Problem::rootCallback), "ERKStepRootInit");
  }

  void restart(double t0) {
    if (cvode) {
      total += counters();  // CVodeReInit zeroes the counters: keep what they counted so far
      check(CVodeReInit(mem, t0, v.y), "CVodeReInit");
      return;
    }
    // ERKStepReset keeps the counters and the method; start from the step the controller would
    // have tried next (a one-step method needs no start-up ramp).
    detail::Real hNext = 0.0;
    check(ERKStepGetCurrentStep(mem, &hNext), "ERKStepGetCurrentStep");
    check(ERKStepReset(mem, t0, v.y), "ERKStepReset");
    if (!(options.fixedStep > 0.0) && hNext > 0.0) check(ERKStepSetInitStep(mem, hNext), "ERKStepSetInitStep");
  }

  //! Integrate to tout, never past tstop; true when a root function changed sign first.
  bool evolve(double tout, double tstop, detail::Real& tret) {
    problem.lastError.clear();
    if (cvode) {
      check(CVodeSetStopTime(mem, tstop), "CVodeSetStopTime");
      const int flag = CVode(mem, tout, v.y, &tret, CV_NORMAL);
      check(flag, "CVode", problem.lastError);
      return flag == CV_ROOT_RETURN;
    }
    check(ERKStepSetStopTime(mem, tstop), "ERKStepSetStopTime");
    const int flag = ERKStepEvolve(mem, tout, v.y, &tret, ARK_NORMAL);
    check(flag, "ERKStepEvolve", problem.lastError);
    return flag == ARK_ROOT_RETURN;
  }

  void rootInfo(int* found) const {
    if (cvode) {
      check(CVodeGetRootInfo(mem, found), "CVodeGetRootInfo");
    } else {
      check(ERKStepGetRootInfo(mem, found), "ERKStepGetRootInfo");
    }
  }

  //! The solver's own counters (since its creation, or since the last CVodeReInit).
  [[nodiscard]] IntegratorStats counters() const {
    IntegratorStats s;
    if (mem == nullptr) return s;
    if (cvode) {
      check(CVodeGetNumSteps(mem, &s.steps), "CVodeGetNumSteps");
      check(CVodeGetNumRhsEvals(mem, &s.rhsEvals), "CVodeGetNumRhsEvals");
      check(CVodeGetNumErrTestFails(mem, &s.errTestFails), "CVodeGetNumErrTestFails");
      check(CVodeGetNumNonlinSolvIters(mem, &s.nonlinIters), "CVodeGetNumNonlinSolvIters");
      check(CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinConvFails), "CVodeGetNumNonlinSolvConvFails");
      if (problem.nRoots > 0) check(CVodeGetNumGEvals(mem, &s.rootEvals), "CVodeGetNumGEvals");
    } else {
      check(ERKStepGetNumSteps(mem, &s.steps), "ERKStepGetNumSteps");
      check(ERKStepGetNumRhsEvals(mem, &s.rhsEvals), "ERKStepGetNumRhsEvals");
      check(ERKStepGetNumErrTestFails(mem, &s.errTestFails), "ERKStepGetNumErrTestFails");
      if (problem.nRoots > 0) check(ERKStepGetNumGEvals(mem, &s.rootEvals), "ERKStepGetNumGEvals");
    }
    return s;
  }
};

SundialsIntegrator::SundialsIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots) {
  using M = IntegratorOptions::Method;
  if (nRoots < 0 || nRoots > 8) throw std::invalid_argument("SundialsIntegrator: at most 8 root functions");
  if (options.method == M::kRk4 && !(options.fixedStep > 0.0))
    throw std::invalid_argument("SundialsIntegrator: rk4 needs fixedStep > 0");
  impl_ = std::make_unique<Impl>(options, options.method == M::kCvodeAdams || options.method == M::kCvodeBdf);
  impl_->problem.rhs = std::move(rhs);
  impl_->problem.roots = std::move(roots);
  impl_->problem.nRoots = nRoots;
}

SundialsIntegrator::~SundialsIntegrator() = default;

void SundialsIntegrator::reset(double t0, const State6& y0) {
  Impl& m = *impl_;
  m.v.set(y0);
  if (m.mem == nullptr) {
    m.create(t0);
    return;
  }
  m.restart(t0);
  ++m.reinits;
}

Integrator::Outcome SundialsIntegrator::advance(double tout, double tstop, double& t, State6& y) {
  Impl& m = *impl_;
  detail::Real tret = 0.0;
  const bool root = m.evolve(tout, tstop, tret);
  t = tret;
  m.v.get(y);
  if (!root) return Outcome::kReached;
  rootsFound_.fill(0);
  m.rootInfo(rootsFound_.data());
  return Outcome::kRoot;
}

IntegratorStats SundialsIntegrator::stats() const {
  IntegratorStats s = impl_->counters();
  s += impl_->total;
  s.reinits = impl_->reinits;
  return s;
}

std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options, Integrator::Rhs rhs, int nRoots,
                                           Integrator::Roots roots) {
  if (options.method == IntegratorOptions::Method::kDp54) {
    return std::make_unique<DormandPrince>(options, std::move(rhs), nRoots, std::move(roots));
  }
  return std::make_unique<SundialsIntegrator>(options, std::move(rhs), nRoots, std::move(roots));
}

}  // namespace srpgnc::sim
