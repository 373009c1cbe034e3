#pragma once
//! Dormand-Prince 5(4) written here, without SUNDIALS (IntegratorOptions::Method::kDp54): the
//! pair of Dormand & Prince (1980), first same as last, local extrapolation (the 5th-order
//! solution is kept), the error of the embedded 4th-order solution in the weighted RMS norm of
//! the tolerances, step control h' = h min(10, max(0.2, 0.9 err^(-1/5))) (no growth after a
//! rejected try), the starting step of Hairer, Norsett & Wanner (1993, II.4), root functions
//! located by the Illinois method on each step's cubic Hermite interpolant. Fixed size, no
//! allocation after construction; docs/runner.md compares it with ARKODE's erk_dp54.
#include "srpgnc/sim/integrator.hpp"

namespace srpgnc::sim {

//! The table of Dormand & Prince (1980): nodes, stage weights (the last row is the 5th-order
//! solution's weights, first same as last) and the error weights b - b* (b* the embedded
//! 4th-order solution's).
namespace dormand_prince {
inline constexpr double kC[7] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
inline constexpr double kA[7][6] = {{},
                                    {1.0 / 5.0},
                                    {3.0 / 40.0, 9.0 / 40.0},
                                    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
                                    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
                                    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
                                    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
inline constexpr double kE[7] = {71.0 / 57600.0,      0.0,          -71.0 / 16695.0, 71.0 / 1920.0,
                                 -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};
}  // namespace dormand_prince

class DormandPrince final : public Integrator {
 public:
  //! options: rtol, the two absolute tolerances, maxSteps, and fixedStep > 0 for fixed steps
  //! without error control. At most 8 root functions.
  DormandPrince(const IntegratorOptions& options, Rhs rhs, int nRoots, Roots roots);

  //! (Re)start at (t0, y0): the derivative there is evaluated afresh (the right-hand side may
  //! have jumped); the next step tried is the one the step control proposed last.
  void reset(double t0, const State6& y0) override;
  //! Steps to min(tout, tstop) exactly (the last step shortened to end there); kRoot at the
  //! first sign change of a root function, the state there from the step's interpolant, and
  //! the integration continues from that root.
  Outcome advance(double tout, double tstop, double& t, State6& y) override;
  [[nodiscard]] IntegratorStats stats() const override { return stats_; }

 private:
  //! One try of a step of size h from (t_, y_, f_) to tNew (t_ + h, or the stop time exactly):
  //! the new state, its derivative and the weighted RMS norm of the error estimate; false when
  //! the right-hand side failed recoverably (the try is repeated with a smaller step).
  bool tryStep(double h, double tNew, State6& yNew, State6& fNew, double& errNorm);
  [[nodiscard]] double weightedRms(const State6& v, const State6& yScale) const noexcept;
  [[nodiscard]] double startingStep(double tEnd);
  //! f(t, y) counted; NumericalError for a failure it cannot recover from (status < 0 or a
  //! value not finite); the status otherwise (> 0: recoverable).
  int callRhs(double t, const State6& y, State6& f);
  //! f(t, y) where no smaller step can retry: any failure is a NumericalError.
  void evaluate(double t, const State6& y, State6& f);
  //! The earliest root in (t_, t1] of the functions that change sign between g_ and g1, on the
  //! interpolant from (y_, f_) to (y1, f1); fills rootsFound_, the root's time and state and
  //! the functions there.
  void locateRoot(double t1, const State6& y1, const State6& f1, const std::array<double, 8>& g1, double& tRoot,
                  State6& yRoot, std::array<double, 8>& gRoot);

  IntegratorOptions options_;
  Rhs rhs_;
  Roots roots_;
  int nRoots_ = 0;
  bool started_ = false;
  double t_ = 0.0;
  State6 y_{}, f_{};
  bool haveF_ = false;         //!< f_ is the derivative at (t_, y_)
  double hNext_ = 0.0;         //!< [s] the step control's next step; 0 before the first
  std::array<double, 8> g_{};  //!< root functions at (t_, y_)
  IntegratorStats stats_{};
};

}  // namespace srpgnc::sim
