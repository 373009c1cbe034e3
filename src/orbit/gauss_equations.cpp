#include "srpgnc/orbit/gauss_equations.hpp"

#include <cmath>

namespace srpgnc::orbit {

namespace {

//! B^SCH from the elements and their angles' cosines and sines.
Status fillSch(const OrbitalElements& el, const ElementTrig& trig, double mu, Mat53& B) noexcept {
  B.setZero();
  const double p = el.p > 0.0 ? el.p : semiLatusRectum(el.a, el.e);
  const double sinI = trig.sinI, ci = trig.cosI;
  if (!std::isfinite(p) || !std::isfinite(el.e) || !std::isfinite(el.f) || !std::isfinite(el.omega) || !(p > 0.0) ||
      !(el.e >= kCircularEccentricity) || !(el.e < 1.0) || !(std::abs(sinI) >= kEquatorialSinInclination) ||
      !(mu > 0.0)) {
    return Status::kSingularElements;
  }
  const double e = el.e;
  const double a = p / (1.0 - e * e);
  const double cf = trig.cosF, sf = trig.sinF, ct = trig.cosTheta, st = trig.sinTheta;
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
  return fillSch(el, elementTrig(el), mu, B_SCH);
}

Status gaussMatrixAch(const OrbitalElements& el, double mu, Mat53& B_ACH) noexcept {
  return gaussMatrixAch(el, elementTrig(el), mu, B_ACH);
}

Status gaussMatrixAch(const OrbitalElements& el, const ElementTrig& trig, double mu, Mat53& B_ACH) noexcept {
  Mat53 B_SCH;
  const Status status = fillSch(el, trig, mu, B_SCH);
  if (status != Status::kOk) {
    B_ACH.setZero();
    return status;
  }
  B_ACH = B_SCH * dcmSchFromAngles(trig.cosTheta, trig.sinTheta, trig.cosI, trig.sinI, trig.cosRaan, trig.sinRaan);
  return status;
}

}  // namespace srpgnc::orbit
