#pragma once
//! The closed-form optimal SRP attitude (paper Eq. 9, corrected as docs/design.md §3): minimise
//! J = -chi . g(alpha, beta) over alpha in [0, alpha_max], beta in [0, 2 pi).
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/srp/optical_srp.hpp"

namespace srpgnc::control {

struct AttitudeCommand {
  double alpha = 0.0;  //!< [rad] pitch angle, in [0, alpha_max]
  double beta = 0.0;   //!< [rad] clock angle, in (-pi, pi]
  //! [unit of chi] J / g0 = -chi . ghat at the command (the control part of dV/dt per unit g0).
  double jPerG0 = 0.0;
  double cosAlpha = 1.0, sinAlpha = 0.0;  //!< [-] of alpha, from the law's own terms
  double cosBeta = 1.0, sinBeta = 0.0;    //!< [-] of beta, from the law's own terms
};

class SrpAttitudeLaw {
 public:
  //! alphaMax in (0, pi/2] [rad]; the coefficients of a configured OpticalSrp.
  [[nodiscard]] ParamStatus configure(const srp::OpticalCoefficients& coefficients, double alphaMax) noexcept;

  //! Optimal attitude for chi in ACH axes.
  //! - beta* = atan2(-chi_y, -chi_z) (exact; beta = 0 when chi_y = chi_z = 0, where J does not
  //!   depend on beta).
  //! - alpha*: the stationary point of Eq. 9 (Newton iterations from Eq. 9's alpha0; Eq. 9 is the
  //!   first of them) when it lies in [0, alpha_max], compared with both ends of the interval;
  //!   the smallest J wins. chi = 0 gives alpha = 0 (Sun-facing).
  //! Returns kNoControlAuthority when even the best admissible J is >= 0 (SRP cannot decrease
  //! V; the command is then the least harmful one), kNonFinite for a non-finite chi (command 0).
  [[nodiscard]] Status solve(const Vec3& chi_ACH, AttitudeCommand& out) const noexcept;

  //! J / g0 = -chi . ghat(alpha, beta) for any attitude (for tests and diagnostics).
  [[nodiscard]] double costPerG0(const Vec3& chi_ACH, double alpha, double beta) const noexcept;

  [[nodiscard]] double alphaMax() const noexcept { return alphaMax_; }

 private:
  srp::OpticalCoefficients c_{};
  double alphaMax_ = 15.0 * kDegToRad;
  double cosAlphaMax_ = 0.0;
  double sinAlphaMax_ = 0.0;
};

}  // namespace srpgnc::control
