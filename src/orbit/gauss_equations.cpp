#include "srpgnc/orbit/gauss_equations.hpp"

#include <cmath>

namespace srpgnc::orbit {

namespace {

//! B^SCH and the trigonometric values it shares with dcm_SCH_X.
Status fillSch(const OrbitalElements& el, double mu, Mat53& B, double& ct, double& st, double& ci,
               double& sinI) noexcept {
  B.setZero();
  const double p = el.p > 0.0 ? el.p : semiLatusRectum(el.a, el.e);
  sinI = std::sin(el.i);
  ci = std::cos(el.i);
  if (!std::isfinite(p) || !std::isfinite(el.e) || !std::isfinite(el.f) || !std::isfinite(el.omega) || !(p > 0.0) ||
      !(el.e >= kCircularEccentricity) || !(el.e < 1.0) || !(std::abs(sinI) >= kEquatorialSinInclination) ||
      !(mu > 0.0)) {
    return Status::kSingularElements;
  }
  const double e = el.e;
  const double a = p / (1.0 - e * e);
  const double cf = std::cos(el.f), sf = std::sin(el.f);
  const double theta = el.omega + el.f;
  ct = std::cos(theta);
  st = std::sin(theta);
  const double h = std::sqrt(mu * p);
  const double r = p / (1.0 + e * cf);

  B(kA, 0) = 2.0 * a * a * e * sf / h;
  B(kA, 1) = 2.0 * a * a * p / (h * r);
  B(kE, 0) = p * sf / h;
  B(kE, 1) = ((p + r) * cf + r * e) / h;
  B(kI, 2) = r * ct / h;
  B(kOmega, 0) = -p * cf / (h * e);
  B(kOmega, 1) = (p + r) * sf / (h * e);
  B(kOmega, 2) = -r * st * ci / (h * sinI);
  B(kRaan, 2) = r * st / (h * sinI);
  return Status::kOk;
}

}  // namespace

Status gaussMatrixSch(const OrbitalElements& el, double mu, Mat53& B_SCH) noexcept {
  double ct = 0.0, st = 0.0, ci = 0.0, si = 0.0;
  return fillSch(el, mu, B_SCH, ct, st, ci, si);
}

Status gaussMatrixAch(const OrbitalElements& el, double mu, Mat53& B_ACH) noexcept {
  Mat53 B_SCH;
  double ct = 0.0, st = 0.0, ci = 0.0, si = 0.0;
  const Status status = fillSch(el, mu, B_SCH, ct, st, ci, si);
  if (status != Status::kOk) {
    B_ACH.setZero();
    return status;
  }
  B_ACH = B_SCH * dcmSchFromAngles(ct, st, ci, si, std::cos(el.raan), std::sin(el.raan));
  return status;
}

}  // namespace srpgnc::orbit
