#pragma once
//! The integrators of the closed loop behind one interface: Dormand-Prince 5(4) written here
//! (the default), CVODE (Adams, BDF) and ARKODE's explicit Runge-Kutta pairs (ERKStep), and a
//! fixed-step RK4 for studies, each with root functions, stop times, re-initialisation at
//! control ticks and statistics (SUNDIALS 6.4).
#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "srpgnc/core/enum_table.hpp"

namespace srpgnc::sim {

//! A SUNDIALS failure, named after the call and its return flag. Mapped to exit code 3.
class NumericalError : public std::runtime_error {
 public:
  explicit NumericalError(const std::string& message) : std::runtime_error(message) {}
};

using State6 = std::array<double, 6>;

struct IntegratorOptions {
  enum class Method {
    kCvodeAdams,     //!< CVODE Adams-Moulton with the fixed-point solver (variable order 1-12)
    kCvodeBdf,       //!< CVODE BDF with Newton and a dense linear solver
    kErkDp54,        //!< ARKODE ERKStep, Dormand-Prince 5(4), FSAL
    kErkVerner65,    //!< ARKODE ERKStep, Verner 6(5), 8 stages
    kErkFehlberg78,  //!< ARKODE ERKStep, Fehlberg 7(8), 13 stages
    kRk4,            //!< classical 4th-order Runge-Kutta with a fixed step (studies)
    kDp54,           //!< Dormand-Prince 5(4) written in srpgnc (sim/dormand_prince.hpp), no SUNDIALS
  };
  Method method = Method::kDp54;  //!< the work-precision study's method, without SUNDIALS (docs/runner.md)
  double rtol = 1e-10;            //!< [-] relative tolerance (adaptive methods)
  double atolPosition = 1e-7;     //!< [m] absolute tolerance of the position components
  double atolVelocity = 1e-12;    //!< [m/s] absolute tolerance of the velocity components
  double fixedStep = 0.0;         //!< [s] > 0: fixed steps for dp54 and the ERK methods (required by kRk4)
  long maxSteps = 100000;         //!< maximum internal steps per advance()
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
inline constexpr std::array<EnumName<IntegratorOptions::Method>, 7> kIntegratorMethodNames{
    {{IntegratorOptions::Method::kDp54, "dp54"},
     {IntegratorOptions::Method::kCvodeAdams, "cvode_adams"},
     {IntegratorOptions::Method::kCvodeBdf, "cvode_bdf"},
     {IntegratorOptions::Method::kErkDp54, "erk_dp54"},
     {IntegratorOptions::Method::kErkVerner65, "erk_verner65"},
     {IntegratorOptions::Method::kErkFehlberg78, "erk_fehlberg78"},
     {IntegratorOptions::Method::kRk4, "rk4"}}};

//! One integrator of a 6-state first-order system.
class Integrator {
 public:
  //! f(t, y, ydot) returns 0 on success, > 0 for a recoverable and < 0 for an unrecoverable failure.
  using Rhs = std::function<int(double, const State6&, State6&)>;
  //! g(t, y, gout) fills nRoots values whose sign changes are events.
  using Roots = std::function<void(double, const State6&, double*)>;
  enum class Outcome { kReached, kRoot };

  virtual ~Integrator() = default;
  //! (Re)start at (t0, y0): the first call initialises, later calls re-initialise (the history
  //! is dropped, as after a discontinuity of the right-hand side).
  virtual void reset(double t0, const State6& y0) = 0;
  //! Integrate to tout (never beyond tstop); returns the time reached and fills y. kRoot when a
  //! root function changed sign first; rootsFound() tells which. Throws NumericalError.
  virtual Outcome advance(double tout, double tstop, double& t, State6& y) = 0;
  [[nodiscard]] const std::array<int, 8>& rootsFound() const noexcept { return rootsFound_; }
  [[nodiscard]] virtual IntegratorStats stats() const = 0;

 protected:
  Integrator() = default;
  std::array<int, 8> rootsFound_{};
};

//! The integrator of options.method.
[[nodiscard]] std::unique_ptr<Integrator> makeIntegrator(const IntegratorOptions& options, Integrator::Rhs rhs,
                                                         int nRoots, Integrator::Roots roots);

}  // namespace srpgnc::sim
