#pragma once
//! The most Stark energy SRP inside the cone can remove in one orbit (docs/capture.md): the
//! integral over one osculating Kepler period of min over admissible attitudes of
//! dE/dt = v . (a_srp(alpha, beta) - F x_ACH), E the Stark energy (orbit/stark.hpp) and F the
//! Sun-facing force (the Sun-facing attitude changes nothing). The attitude is the attitude law's
//! for chi = -v; the integral is the trapezoid rule in the mean anomaly (spectrally accurate for
//! a smooth periodic integrand). With the Stark margin it tells how many orbits a case needs to
//! become confined: -margin / |W|. No allocation, no exceptions.
#include "srpgnc/control/attitude_law.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/orbit/elements.hpp"

namespace srpgnc::control {

struct EnergyRemoval {
  double perOrbit = 0.0;  //!< [m^2/s^2] W <= 0: the energy change of one orbit, best attitude throughout
  double period = 0.0;    //!< [s] of the osculating orbit
};

//! W for the osculating orbit `el` (about the body centre, ACH axes; a > 0, e < 1) about mu
//! [m^3/s^2], with the attitude law `law` (its optics and cone) and g0 [m/s^2], sampled at
//! `samples` >= 8 mean anomalies. kInvalidParameter for an unbound orbit or bad arguments.
[[nodiscard]] Status energyRemovalPerOrbit(const orbit::OrbitalElements& el, double mu, const SrpAttitudeLaw& law,
                                           const srp::OpticalCoefficients& coefficients, double g0, int samples,
                                           EnergyRemoval& out) noexcept;

}  // namespace srpgnc::control
