#include "srpgnc/control/energy_removal.hpp"

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/kepler.hpp"

namespace srpgnc::control {

Status energyRemovalPerOrbit(const orbit::OrbitalElements& el, double mu, const SrpAttitudeLaw& law,
                             const srp::OpticalCoefficients& coefficients, double g0, int samples,
                             EnergyRemoval& out) noexcept {
  out = EnergyRemoval{};
  if (!(el.a > 0.0 && el.e >= 0.0 && el.e < 1.0 && mu > 0.0 && g0 > 0.0 && samples >= 8)) {
    return Status::kInvalidParameter;
  }
  out.period = kTwoPi * std::sqrt(el.a * el.a * el.a / mu);
  const double cSum = coefficients.sum();
  double sum = 0.0;
  for (int k = 0; k < samples; ++k) {
    orbit::OrbitalElements at = el;
    const double meanAnomaly = kTwoPi * k / samples;
    at.f = ephemeris::trueAnomalyFromEccentric(ephemeris::eccentricAnomalyFromMean(meanAnomaly, el.e), el.e);
    Vec3 r, v;
    if (orbit::cartesianFromElements(at, mu, r, v) != Status::kOk) return Status::kInvalidParameter;
    AttitudeCommand cmd;
    if (law.solve(-v, cmd) == Status::kNonFinite) return Status::kNonFinite;
    // J/g0 = -chi . ghat = v . ghat at the command; the Sun-facing force is cSum along +x.
    sum += g0 * (cmd.jPerG0 - cSum * v.x());
  }
  out.perOrbit = sum / samples * out.period;
  return Status::kOk;
}

}  // namespace srpgnc::control
