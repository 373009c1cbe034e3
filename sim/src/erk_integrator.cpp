#include "srpgnc/sim/erk_integrator.hpp"

#include <arkode/arkode_erkstep.h>

#include <vector>

#include "srpgnc/sim/cvode_integrator.hpp"
#include "sundials_support.hpp"

namespace srpgnc::sim {

namespace {
void check(int flag, const char* call, const std::string& detail = "") {
  detail::check(flag, call, &ERKStepGetReturnFlagName, detail);
}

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
  std::vector<realtype> c(static_cast<std::size_t>(s + 1), 0.0), a(static_cast<std::size_t>((s + 1) * (s + 1)), 0.0),
      b(static_cast<std::size_t>(s + 1), 0.0), d(static_cast<std::size_t>(s + 1), 0.0);
  for (int i = 0; i < s; ++i) {
    c[static_cast<std::size_t>(i)] = table->c[i];
    b[static_cast<std::size_t>(i)] = table->b[i];
    if (table->d != nullptr) d[static_cast<std::size_t>(i)] = table->d[i];
    for (int j = 0; j < s; ++j) a[static_cast<std::size_t>(i * (s + 1) + j)] = table->A[i][j];
    a[static_cast<std::size_t>(s * (s + 1) + i)] = table->b[i];
  }
  c[static_cast<std::size_t>(s)] = 1.0;
  ARKodeButcherTable padded = detail::checkPtr(
      ARKodeButcherTable_Create(s + 1, table->q, table->p, c.data(), a.data(), b.data(), table->d != nullptr ? d.data() : nullptr),
      "ARKodeButcherTable_Create");
  ARKodeButcherTable_Free(table);
  return padded;
}

//! The classical RK4 tableau (no embedding: fixed steps only).
ARKodeButcherTable classicalRk4() {
  realtype c[4] = {0.0, 0.5, 0.5, 1.0};
  realtype a[16] = {0.0, 0.0, 0.0, 0.0,  //
                    0.5, 0.0, 0.0, 0.0,  //
                    0.0, 0.5, 0.0, 0.0,  //
                    0.0, 0.0, 1.0, 0.0};
  realtype b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  return detail::checkPtr(ARKodeButcherTable_Create(4, 4, 0, c, a, b, nullptr), "ARKodeButcherTable_Create");
}
}  // namespace

struct ErkIntegrator::Impl {
  detail::Problem problem;
  detail::Vectors v;
  void* mem = nullptr;
  long reinits = 0;
  IntegratorStats total;  //!< counters accumulated over the re-initialisations
  IntegratorOptions options;

  explicit Impl(const IntegratorOptions& o) : v(o, &ERKStepGetReturnFlagName), options(o) {}
  ~Impl() {
    if (mem != nullptr) ERKStepFree(&mem);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void configure() {
    using M = IntegratorOptions::Method;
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
    if (problem.nRoots > 0) check(ERKStepRootInit(mem, problem.nRoots, &detail::Problem::rootCallback), "ERKStepRootInit");
  }
};

ErkIntegrator::ErkIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots)
    : impl_(std::make_unique<Impl>(options)) {
  if (nRoots < 0 || nRoots > 8) throw std::invalid_argument("ErkIntegrator: at most 8 root functions");
  using M = IntegratorOptions::Method;
  if (options.method != M::kErkDp54 && options.method != M::kErkVerner65 && options.method != M::kErkFehlberg78 &&
      options.method != M::kRk4) {
    throw std::invalid_argument("ErkIntegrator: method must be erk_dp54, erk_verner65, erk_fehlberg78 or rk4");
  }
  if (options.method == M::kRk4 && !(options.fixedStep > 0.0)) throw std::invalid_argument("ErkIntegrator: rk4 needs fixedStep > 0");
  impl_->problem.rhs = std::move(rhs);
  impl_->problem.roots = std::move(roots);
  impl_->problem.nRoots = nRoots;
}

ErkIntegrator::~ErkIntegrator() = default;

void ErkIntegrator::reset(double t0, const State6& y0) {
  Impl& m = *impl_;
  m.v.set(y0);
  if (m.mem == nullptr) {
    m.mem = detail::checkPtr(ERKStepCreate(&detail::Problem::rhsCallback, t0, m.v.y, m.v.ctx), "ERKStepCreate");
    m.configure();
    return;
  }
  // ERKStepReset keeps the counters and the method; start from the step the controller would
  // have tried next (a one-step method needs no start-up ramp).
  realtype hNext = 0.0;
  check(ERKStepGetCurrentStep(m.mem, &hNext), "ERKStepGetCurrentStep");
  check(ERKStepReset(m.mem, t0, m.v.y), "ERKStepReset");
  if (!(m.options.fixedStep > 0.0) && hNext > 0.0) {
    check(ERKStepSetInitStep(m.mem, hNext), "ERKStepSetInitStep");
  }
  ++m.reinits;
}

Integrator::Outcome ErkIntegrator::advance(double tout, double tstop, double& t, State6& y) {
  Impl& m = *impl_;
  check(ERKStepSetStopTime(m.mem, tstop), "ERKStepSetStopTime");
  realtype tret = 0.0;
  m.problem.lastError.clear();
  const int flag = ERKStepEvolve(m.mem, tout, m.v.y, &tret, ARK_NORMAL);
  check(flag, "ERKStepEvolve", m.problem.lastError);
  t = tret;
  m.v.get(y);
  if (flag == ARK_ROOT_RETURN) {
    rootsFound_.fill(0);
    check(ERKStepGetRootInfo(m.mem, rootsFound_.data()), "ERKStepGetRootInfo");
    return Outcome::kRoot;
  }
  return Outcome::kReached;
}

IntegratorStats ErkIntegrator::stats() const {
  IntegratorStats s = currentStats();
  s += impl_->total;
  s.reinits = impl_->reinits;
  return s;
}

IntegratorStats ErkIntegrator::currentStats() const {
  IntegratorStats s;
  if (impl_->mem == nullptr) return s;
  check(ERKStepGetNumSteps(impl_->mem, &s.steps), "ERKStepGetNumSteps");
  check(ERKStepGetNumRhsEvals(impl_->mem, &s.rhsEvals), "ERKStepGetNumRhsEvals");
  check(ERKStepGetNumErrTestFails(impl_->mem, &s.errTestFails), "ERKStepGetNumErrTestFails");
  if (impl_->problem.nRoots > 0) check(ERKStepGetNumGEvals(impl_->mem, &s.rootEvals), "ERKStepGetNumGEvals");
  return s;
}

std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options, Integrator::Rhs rhs, int nRoots,
                                           Integrator::Roots roots) {
  using M = IntegratorOptions::Method;
  if (options.method == M::kCvodeAdams || options.method == M::kCvodeBdf) {
    return std::make_unique<CvodeIntegrator>(options, std::move(rhs), nRoots, std::move(roots));
  }
  return std::make_unique<ErkIntegrator>(options, std::move(rhs), nRoots, std::move(roots));
}

}  // namespace srpgnc::sim
