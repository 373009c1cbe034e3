#pragma once
//! RAII driver of ARKODE's ERKStep (SUNDIALS 6.4) for a 6-state orbit: the same owners, checks,
//! tolerances, roots, stop times and statistics as the CVODE driver.
#include <memory>

#include "srpgnc/sim/integrator.hpp"

namespace srpgnc::sim {

//! ARKODE's explicit Runge-Kutta stepper (ERKStep) with an embedded pair and error control, or
//! the classical RK4 table at a fixed step. One-step methods need no history: after a reset the
//! first step tries the last accepted step size instead of a new start-up estimate.
class ErkIntegrator final : public Integrator {
 public:
  //! options.method must be kErkDp54, kErkVerner65, kErkFehlberg78 or kRk4.
  ErkIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots);
  ~ErkIntegrator() override;
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  void reset(double t0, const State6& y0) override;
  Outcome advance(double tout, double tstop, double& t, State6& y) override;
  [[nodiscard]] IntegratorStats stats() const override;

 private:
  [[nodiscard]] IntegratorStats currentStats() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srpgnc::sim
