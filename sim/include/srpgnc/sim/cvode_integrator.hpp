#pragma once
//! RAII driver of CVODE (SUNDIALS 6.4) for a 6-state orbit, after SUNDIALS' own examples: owners
//! for the context, vectors, solvers and memory; every call checked by name; per-component
//! absolute tolerances; root functions; stop times; statistics.
#include <memory>

#include "srpgnc/sim/integrator.hpp"

namespace srpgnc::sim {

class CvodeIntegrator final : public Integrator {
 public:
  //! options.method must be kCvodeAdams or kCvodeBdf.
  CvodeIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void reset(double t0, const State6& y0) override;
  Outcome advance(double tout, double tstop, double& t, State6& y) override;
  [[nodiscard]] IntegratorStats stats() const override;

 private:
  [[nodiscard]] IntegratorStats currentStats() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srpgnc::sim
