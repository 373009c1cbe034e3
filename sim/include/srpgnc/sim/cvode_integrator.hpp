#pragma once
//! RAII driver of CVODE (SUNDIALS 6.4) for a 6-state orbit, after SUNDIALS' own examples: owners
//! for the context, vectors, solvers and memory; every call checked by name; per-component
//! absolute tolerances; root functions; stop times; statistics.
#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "srpgnc/core/enum_table.hpp"

namespace srpgnc::sim {

//! A CVODE failure, named after the SUNDIALS call and its return flag. Mapped to exit code 3.
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

using State6 = std::array<double, 6>;

struct IntegratorOptions {
  enum class Method { kAdams, kBdf };
  Method method = Method::kAdams;  //!< Adams-Moulton + fixed point (default), or BDF + Newton/dense
  double rtol = 1e-10;             //!< [-] relative tolerance
  double atolPosition = 1e-7;      //!< [m] absolute tolerance of the position components
  double atolVelocity = 1e-12;     //!< [m/s] absolute tolerance of the velocity components
  long maxSteps = 100000;          //!< maximum internal steps per call to CVode
  //! [-] largest step growth factor in the first steps after a (re)start. CVODE's default, 10,
  //! overshoots after each control-update restart (in S2 every fourth step failed its error
  //! test); 3 removes those failures and 21 % of the right-hand-side evaluations.
  double etaMaxEarly = 3.0;
};

struct IntegratorStats {
  long steps = 0, rhsEvals = 0, errTestFails = 0, nonlinIters = 0, nonlinConvFails = 0, reinits = 0, rootEvals = 0;

  //! Accumulate the counters of another (re)start.
  IntegratorStats& operator+=(const IntegratorStats& o) noexcept {
    steps += o.steps;
    rhsEvals += o.rhsEvals;
    errTestFails += o.errTestFails;
    nonlinIters += o.nonlinIters;
    nonlinConvFails += o.nonlinConvFails;
    reinits += o.reinits;
    rootEvals += o.rootEvals;
    return *this;
  }
};

//! Stable names of the integration methods (YAML values and summary.json).
inline constexpr std::array<EnumName<IntegratorOptions::Method>, 2> kIntegratorMethodNames{{
    {IntegratorOptions::Method::kAdams, "adams"}, {IntegratorOptions::Method::kBdf, "bdf"}}};

class CvodeIntegrator {
 public:
  //! f(t, y, ydot) returns 0 on success, > 0 for a recoverable and < 0 for an unrecoverable failure.
  using Rhs = std::function<int(double, const State6&, State6&)>;
  //! g(t, y, gout) fills nRoots values whose sign changes are events.
  using Roots = std::function<void(double, const State6&, double*)>;

  CvodeIntegrator(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  //! (Re)start at (t0, y0): the first call initialises, later calls re-initialise (the history
  //! is dropped, as after a discontinuity of the right-hand side).
  void reset(double t0, const State6& y0);

  enum class Outcome { kReached, kRoot };
  //! Integrate to tout (never beyond tstop); returns the time reached and fills y. kRoot when a
  //! root function changed sign first; rootsFound() tells which.
  Outcome advance(double tout, double tstop, double& t, State6& y);
  [[nodiscard]] const std::array<int, 8>& rootsFound() const { return rootsFound_; }

  [[nodiscard]] IntegratorStats stats() const;

 private:
  [[nodiscard]] IntegratorStats currentStats() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::array<int, 8> rootsFound_{};
};

}  // namespace srpgnc::sim
