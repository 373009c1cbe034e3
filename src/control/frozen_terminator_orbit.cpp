#include "srpgnc/control/frozen_terminator_orbit.hpp"

#include <cmath>

namespace srpgnc::control {

double FrozenTerminatorOrbit::xOffset(double a, double e, double g0, double coefficientSum, double mu) noexcept {
  // Eq. 22 with R0 = a (1 - e), the periapsis radius about the shifted origin.
  const double r0 = a * (1.0 - e);
  return r0 * r0 * r0 * g0 * coefficientSum / mu * (1.0 - e) * (1.0 + 0.25 * e);
}

orbit::OrbitalElements FrozenTerminatorOrbit::terminatorElements(double a, double e) noexcept {
  orbit::OrbitalElements el;
  el.a = a;
  el.e = e;
  el.i = 0.5 * kPi;
  el.omega = -0.5 * kPi;
  el.raan = 0.5 * kPi;
  el.f = 0.0;
  el.p = orbit::semiLatusRectum(a, e);
  return el;
}

ParamStatus FrozenTerminatorOrbit::design(const FrozenOrbitParams& p, FrozenOrbitDesign& out) noexcept {
  out = FrozenOrbitDesign{};
  struct Field {
    double v;
    const char* name;
  };
  const Field positive[] = {{p.a, "a"},
                            {p.g0, "g0"},
                            {p.sunDistance, "sun_distance"},
                            {p.coefficientSum, "coefficient_sum"},
                            {p.mu, "mu"},
                            {p.muSun, "mu_sun"},
                            {p.aSb, "a_sb"}};
  for (const Field& f : positive) {
    if (!std::isfinite(f.v)) return {Status::kNonFinite, f.name, "must be finite"};
    if (!(f.v > 0.0)) return {Status::kInvalidParameter, f.name, "must be > 0"};
  }
  if (!std::isfinite(p.eSb) || p.eSb < 0.0 || p.eSb >= 1.0) {
    return {Status::kInvalidParameter, "e_sb", "must be in [0, 1)"};
  }
  const double semiLatus = p.form == FrozenEccentricityForm::kPrinted ? p.aSb * (1.0 - p.eSb * p.eSb) : p.aSb;
  // Eq. 21.
  const double tanLambda =
      1.5 * p.g0 * p.coefficientSum * p.sunDistance * p.sunDistance * std::sqrt(p.a / (p.mu * p.muSun * semiLatus));
  out.lambda = std::atan(tanLambda);
  const double e = std::cos(out.lambda);
  out.elements = terminatorElements(p.a, e);
  out.xOffset = xOffset(p.a, e, p.g0, p.coefficientSum, p.mu);
  return {};
}

}  // namespace srpgnc::control
