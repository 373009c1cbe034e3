#pragma once
//! The one SUNDIALS driver of the closed loop, after SUNDIALS' own examples: RAII owners for the
//! context, vectors, solvers and memory; every call checked by name; per-component absolute
//! tolerances; root functions; stop times; statistics accumulated over re-initialisations. It
//! drives CVODE (Adams with the fixed-point solver, BDF with Newton and a dense solver) or
//! ARKODE's ERKStep (the embedded pairs with error control, or classical RK4 at a fixed step),
//! the two families differing only in the calls of Impl (sim/src/sundials_integrator.cpp).
#include <memory>

#include "srpgnc/sim/integrator.hpp"

namespace srpgnc::sim {

class SundialsIntegrator final : public Integrator {
 public:
  //! Any method of IntegratorOptions; kRk4 needs fixedStep > 0. At most 8 root functions.
  SundialsIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots);
  ~SundialsIntegrator() override;
  SundialsIntegrator(const SundialsIntegrator&) = delete;
  SundialsIntegrator& operator=(const SundialsIntegrator&) = delete;

  //! The first call creates the solver; later calls re-initialise it (CVodeReInit, which drops
  //! the history, or ERKStepReset, which starts from the step the controller would try next).
  void reset(double t0, const State6& y0) override;
  Outcome advance(double tout, double tstop, double& t, State6& y) override;
  [[nodiscard]] IntegratorStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srpgnc::sim
