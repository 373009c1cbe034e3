#include "srpgnc/ephemeris/heliocentric_orbit.hpp"

#include "srpgnc/core/assert.hpp"
#include <cmath>

#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/frames/rotations.hpp"

namespace srpgnc::ephemeris {

ParamStatus HeliocentricOrbit::configure(const HeliocentricElements& el) noexcept {
  configured_ = false;
  const double values[] = {el.epoch.tdbSecondsJ2000, el.a, el.e, el.i, el.raan, el.omega, el.meanAnomaly, el.muSun};
  for (double v : values) {
    if (!std::isfinite(v)) return {Status::kNonFinite, "heliocentric_orbit", "must be finite"};
  }
  if (el.a <= 0.0) return {Status::kInvalidParameter, "a", "must be > 0"};
  if (el.e < 0.0 || el.e >= 1.0) return {Status::kInvalidParameter, "e", "must be in [0, 1)"};
  if (el.muSun <= 0.0) return {Status::kInvalidParameter, "mu_sun", "must be > 0"};
  elements_ = el;
  meanMotion_ = std::sqrt(el.muSun / (el.a * el.a * el.a));
  p_ = el.a * (1.0 - el.e * el.e);
  // Perifocal -> ecliptic: R3(-raan) R1(-i) R3(-omega).
  dcm_N_PF_ = frames::rot3(-el.raan) * frames::rot1(-el.i) * frames::rot3(-el.omega);
  configured_ = true;
  return {};
}

void HeliocentricOrbit::evaluate(time::Epoch t, HeliocentricState& out) const noexcept {
  SRPGNC_ASSERT(configured_, configured_);
  if (!configured_) {  // Release: a state of zeros (d = 0), which every consumer rejects as non-finite input
    out = HeliocentricState{};
    return;
  }
  const double e = elements_.e;
  const double dt = time::secondsBetween(elements_.epoch, t);
  const double meanAnomaly = elements_.meanAnomaly + meanMotion_ * dt;
  const double ecc = eccentricAnomalyFromMean(meanAnomaly, e);
  // Position and velocity from E itself (the true anomaly's own sine and cosine are not needed):
  // r = a (1 - e cos E), perifocal (a (cos E - e), a sqrt(1 - e^2) sin E), and the velocity
  // d/dt of that with dE/dt = n a / r.
  const double a = elements_.a, beta = std::sqrt(1.0 - e * e);
  const double cE = std::cos(ecc), sE = std::sin(ecc);
  const double r = a * (1.0 - e * cE);
  const double vScale = meanMotion_ * a * a / r;
  const Vec3 r_PF(a * (cE - e), a * beta * sE, 0.0);
  const Vec3 v_PF(-vScale * sE, vScale * beta * cE, 0.0);
  out.r_AO_N = dcm_N_PF_ * r_PF;
  out.v_AO_N = dcm_N_PF_ * v_PF;
  out.d = out.r_AO_N.norm();  // |r_AO_N| to the last bit, as a state built from the vectors has it
  out.f = trueAnomalyFromEccentric(cE, sE, e);
  out.fdot = std::sqrt(elements_.muSun * p_) / (out.d * out.d);
}

}  // namespace srpgnc::ephemeris
