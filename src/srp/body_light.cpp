#include "srpgnc/srp/body_light.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/core/constants.hpp"

namespace srpgnc::srp {

double lambertPhase(double phase) noexcept { return (std::sin(phase) + (kPi - phase) * std::cos(phase)) / kPi; }

ParamStatus BodyLight::configure(const BodyLightParams& p) noexcept {
  if (!(std::isfinite(p.radius) && p.radius > 0.0))
    return {Status::kInvalidParameter, "radius", "must be finite and > 0"};
  if (!(p.bondAlbedo >= 0.0 && p.bondAlbedo <= 1.0)) {
    return {Status::kInvalidParameter, "bondAlbedo", "must be in [0, 1]"};
  }
  if (!(p.phaseSlope >= 0.0 && p.phaseSlope <= 10.0)) {
    return {Status::kInvalidParameter, "phaseSlope", "must be in [0, 10] mag/rad"};
  }
  params_ = p;
  if (p.phaseLaw == PhaseLaw::kLinear) {
    // int_0^pi e^(-k a) sin(a) da = (1 + e^(-k pi))/(1 + k^2).
    k_ = 0.4 * std::log(10.0) * p.phaseSlope;
    q_ = 2.0 * (1.0 + std::exp(-k_ * kPi)) / (1.0 + k_ * k_);
  } else {
    k_ = 0.0;
    q_ = 1.5;
  }
  return {};
}

double BodyLight::phaseFunction(double phase) const noexcept {
  return params_.phaseLaw == PhaseLaw::kLinear ? std::exp(-k_ * phase) : lambertPhase(phase);
}

BodyIrradiance BodyLight::irradiance(const Vec3& r_SB, const Vec3& sun_B) const noexcept {
  const double r = std::max(r_SB.norm(), params_.radius);
  const double scale = (params_.radius / r) * (params_.radius / r);
  // Phase angle between the Sun and the spacecraft seen from the body centre (atan2: exact near 0 and pi).
  const double phase = std::atan2(sun_B.cross(r_SB).norm(), sun_B.dot(r_SB));
  const double albedo = params_.bondAlbedo;
  BodyIrradiance e;
  e.reflected = albedo / q_ * scale * phaseFunction(phase);
  switch (params_.thermal) {
    case ThermalModel::kNone:
      break;
    case ThermalModel::kEquilibrium:
      e.thermal = (2.0 / 3.0) * (1.0 - albedo) * scale * lambertPhase(phase);
      break;
    case ThermalModel::kIsothermal:
      e.thermal = 0.25 * (1.0 - albedo) * scale;
      break;
  }
  return e;
}

}  // namespace srpgnc::srp
