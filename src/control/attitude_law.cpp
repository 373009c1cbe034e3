#include "srpgnc/control/attitude_law.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/core/math.hpp"

namespace srpgnc::control {

namespace {
//! Newton iterations on F(alpha) = 0 from Eq. 9's alpha0 (the paper stops after the first).
constexpr int kNewtonIterations = 6;
//! [rad] a step below this ends the iteration: Newton's error after a step is of the order of
//! the step squared (quadratic convergence), below 1e-15 rad here.
constexpr double kNewtonLastStep = 1e-8;
}  // namespace

ParamStatus SrpAttitudeLaw::configure(const srp::OpticalCoefficients& coefficients, double alphaMax) noexcept {
  if (!std::isfinite(alphaMax) || !std::isfinite(coefficients.c1) || !std::isfinite(coefficients.c2) ||
      !std::isfinite(coefficients.c3)) {
    return {Status::kNonFinite, "alpha_max", "must be finite"};
  }
  if (!(alphaMax > 0.0) || alphaMax > 0.5 * kPi + 1e-15) {
    return {Status::kInvalidParameter, "alpha_max", "must be in (0, 90] deg"};
  }
  c_ = coefficients;
  alphaMax_ = alphaMax > 0.5 * kPi ? 0.5 * kPi : alphaMax;
  cosAlphaMax_ = std::cos(alphaMax_);
  sinAlphaMax_ = std::sin(alphaMax_);
  return {};
}

double SrpAttitudeLaw::costPerG0(const Vec3& chi, double alpha, double beta) const noexcept {
  const srp::SrpForceParts f = srp::srpForceParts(c_, std::cos(alpha), std::sin(alpha));  // Eq. 3
  return -(chi.x() * f.axial - f.lateral * (chi.y() * std::sin(beta) + chi.z() * std::cos(beta)));
}

Status SrpAttitudeLaw::solve(const Vec3& chi, AttitudeCommand& out) const noexcept {
  out = AttitudeCommand{};
  if (!chi.allFinite()) return Status::kNonFinite;
  const double rho = std::sqrt(chi.y() * chi.y() + chi.z() * chi.z());
  const double scale = std::max(rho, std::abs(chi.x()));
  if (scale == 0.0) return Status::kOk;  // V is stationary under any attitude: stay Sun-facing

  // Eq. 9: beta* = atan2(-chi_y, -chi_z).
  out.beta = rho > 0.0 ? std::atan2(-chi.y(), -chi.z()) : 0.0;
  if (rho > 0.0) {
    out.cosBeta = -chi.z() / rho;
    out.sinBeta = -chi.y() / rho;
  }

  // With beta = beta*, -J/g0 = rho h(alpha) where h = cos a [k A + L], k = chi_x / rho.
  // Work with H(alpha) = h * rho / scale to stay finite for rho -> 0.
  const double kx = chi.x() / scale;  // in [-1, 1]
  const double kl = rho / scale;      // in [0, 1]
  const auto gain = [&](double ca, double sa) {
    const srp::SrpForceParts f = srp::srpForceParts(c_, ca, sa);  // Eq. 3
    return kx * f.axial + kl * f.lateral;
  };

  double bestAlpha = 0.0, bestCos = 1.0, bestSin = 0.0;
  double bestGain = gain(1.0, 0.0);
  const double gainAtMax = gain(cosAlphaMax_, sinAlphaMax_);
  if (gainAtMax > bestGain) {
    bestAlpha = alphaMax_;
    bestCos = cosAlphaMax_;
    bestSin = sinAlphaMax_;
    bestGain = gainAtMax;
  }

  if (kl > 0.0) {
    // Stationary point of h: F(alpha) = dh/dalpha = 0, Eq. 9's F and F_alpha (scaled by kl).
    const double k = kx / kl;
    // Newton on alpha with (cos alpha, sin alpha) carried along: from alpha0 = atan(x) they are
    // (1, x) / sqrt(1 + x^2), and each step turns them by -step (sin and cos of the step by
    // their series when it is below kSinCosSeriesMax).
    const double x0 = 0.25 * (-3.0 * k + std::sqrt(8.0 + 9.0 * k * k));  // tan alpha0 (Eq. 9)
    double alpha = std::atan(x0);
    const double norm0 = 1.0 / std::sqrt(1.0 + x0 * x0);
    double ca = norm0, sa = x0 * norm0;
    bool valid = std::isfinite(alpha);
    for (int it = 0; it < kNewtonIterations && valid; ++it) {
      const double f = -k * (3.0 * c_.c1 * ca * ca + 2.0 * c_.c2 * ca + c_.c3) * sa +
                       c_.c1 * ca * (1.0 - 3.0 * sa * sa) + c_.c2 * (ca * ca - sa * sa);
      const double fa =
          -k * (3.0 * c_.c1 * (ca * ca * ca - 2.0 * ca * sa * sa) + 2.0 * c_.c2 * (ca * ca - sa * sa) + c_.c3 * ca) +
          c_.c1 * sa * (2.0 - 9.0 * ca * ca) - 4.0 * c_.c2 * sa * ca;
      if (fa == 0.0) {
        valid = false;
        break;
      }
      const double step = f / fa;
      alpha -= step;
      valid = std::isfinite(alpha) && alpha > -0.5 * kPi && alpha < kPi;
      if (!valid) break;
      if (std::abs(step) <= kSinCosSeriesMax) {
        double sd = 0.0, cd = 1.0;
        sinCosSeries(step, sd, cd);
        const double c = ca * cd + sa * sd, s = sa * cd - ca * sd;  // alpha - step
        ca = c;
        sa = s;
      } else {
        ca = std::cos(alpha);
        sa = std::sin(alpha);
      }
      if (std::abs(step) < kNewtonLastStep) break;
    }
    if (valid && alpha > 0.0 && alpha < alphaMax_) {
      const double g = gain(ca, sa);
      if (g > bestGain) {
        bestAlpha = alpha;
        bestCos = ca;
        bestSin = sa;
        bestGain = g;
      }
    }
  }
  out.alpha = bestAlpha;
  out.cosAlpha = bestCos;
  out.sinAlpha = bestSin;
  out.jPerG0 = -bestGain * scale;
  // At alpha = pi/2 there is no force (J = 0): that is "no authority" too.
  return out.jPerG0 < 0.0 ? Status::kOk : Status::kNoControlAuthority;
}

}  // namespace srpgnc::control
