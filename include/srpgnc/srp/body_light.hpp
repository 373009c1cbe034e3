#pragma once
//! Light from the body (docs/dynamics.md): the sunlight the body reflects and the heat it
//! emits, as irradiance at the spacecraft relative to the solar irradiance at the body, in the
//! point-source (far-field) limit of a spherical body of radius R. The radiation arrives from
//! the body centre; the spacecraft's response is the facet model's (FacetSrp::accelerationP).
//!   reflected:   E/E_sun = p (R/r)^2 Phi(phase), geometric albedo p = A/q from the Bond albedo A
//!                and the phase integral q = 2 int_0^pi Phi(a) sin(a) da of the phase law;
//!   equilibrium: each surface element re-emits what it absorbs at once, (1 - A) E_sun cos(i),
//!                as a Lambertian emitter on the day side (zero thermal inertia): the Lambert
//!                sphere's law with (1 - A) for A, E/E_sun = (2/3)(1 - A)(R/r)^2 Phi_L(phase);
//!   isothermal:  the whole surface at one temperature (a fast rotator), E/E_sun = (1 - A)(R/r)^2/4.
//! No allocation, no exceptions.
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"

namespace srpgnc::srp {

//! How the reflected light depends on the phase angle (Sun-body-spacecraft), normalised to 1 at 0.
enum class PhaseLaw {
  kLambert,  //!< a Lambertian sphere: Phi_L = (sin a + (pi - a) cos a)/pi, q = 3/2 (so p = 2A/3)
  kLinear,   //!< a linear magnitude law: Phi = 10^(-0.4 beta a), beta [mag/rad] (asteroid photometry)
};

//! The body's own emission.
enum class ThermalModel {
  kNone,         //!< reflected light only
  kEquilibrium,  //!< instantaneous radiative equilibrium, day side only (zero thermal inertia)
  kIsothermal,   //!< uniform temperature over the whole surface (fast rotator)
};

struct BodyLightParams {
  double radius = 0.0;                     //!< [m] R of the sphere, > 0
  double bondAlbedo = 0.0;                 //!< [-] A, in [0, 1]
  PhaseLaw phaseLaw = PhaseLaw::kLambert;  //!< of the reflected light
  double phaseSlope = 0.0;                 //!< [mag/rad] beta of kLinear, in [0, 10]
  ThermalModel thermal = ThermalModel::kEquilibrium;
};

//! [-] the Lambert sphere's phase function at phase angle a [rad] in [0, pi].
[[nodiscard]] double lambertPhase(double phase) noexcept;

//! The irradiance at the spacecraft over the solar irradiance at the body, [-], by origin.
struct BodyIrradiance {
  double reflected = 0.0;
  double thermal = 0.0;
  [[nodiscard]] double total() const noexcept { return reflected + thermal; }
};

class BodyLight {
 public:
  [[nodiscard]] ParamStatus configure(const BodyLightParams& params) noexcept;

  //! [-] Phi(a) of the configured law at phase angle a [rad] in [0, pi].
  [[nodiscard]] double phaseFunction(double phase) const noexcept;
  //! [-] q = 2 int_0^pi Phi(a) sin(a) da: 3/2 (Lambert), 2 (1 + e^(-k pi))/(1 + k^2) with
  //! k = 0.4 ln(10) beta (linear).
  [[nodiscard]] double phaseIntegral() const noexcept { return q_; }

  //! The irradiance ratios at r_SB [m] from the body centre with the Sun along the unit vector
  //! sun_B (from the body centre, same axes). Inside the sphere (r < R) the surface value.
  [[nodiscard]] BodyIrradiance irradiance(const Vec3& r_SB, const Vec3& sun_B) const noexcept;

  [[nodiscard]] const BodyLightParams& params() const noexcept { return params_; }

 private:
  BodyLightParams params_{};
  double q_ = 1.5;  //!< the phase integral
  double k_ = 0.0;  //!< [1/rad] 0.4 ln(10) beta
};

}  // namespace srpgnc::srp
