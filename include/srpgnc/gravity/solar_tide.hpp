#pragma once
//! Solar tidal (third-body differential) acceleration on the spacecraft relative to the small
//! body, in a cancellation-free form (Battin 1999, §8.4, the function f(q)).
#include <cmath>

#include "srpgnc/core/types.hpp"

namespace srpgnc::gravity {

//! Battin's f(q) = (1 + q)^{3/2} - 1, evaluated without cancellation for small q.
[[nodiscard]] inline double battinF(double q) noexcept {
  const double s = std::sqrt(1.0 + q);
  return q * (3.0 + 3.0 * q + q * q) / (1.0 + (1.0 + q) * s);
}

//! [m/s^2] tidal acceleration of the Sun (gravitational parameter muSun [m^3/s^2]) on a
//! spacecraft at r_SA [m] from the small body, with the small body at r_AO [m] from the Sun:
//!   a = -muSun [ (r_AO + r_SA)/|r_AO + r_SA|^3 - r_AO/|r_AO|^3 ]
//!     = -muSun/|r_AO|^3 [ r_SA + f(q) r_SO ],  r_SO = r_AO + r_SA,
//! where 1 + q = |r_AO|^2 / |r_SO|^2 and q = -r_SA.(r_SA + 2 r_AO)/|r_SO|^2 is formed without
//! subtracting nearly equal terms.
//! Both vectors in the same frame; the result is in that frame.
[[nodiscard]] inline Vec3 solarTidalAcceleration(double muSun, const Vec3& r_SA, const Vec3& r_AO) noexcept {
  const Vec3 r_SO = r_AO + r_SA;
  // |r_AO|^2 = |r_SO - r_SA|^2 = |r_SO|^2 (1 + q), q = r_SA.(r_SA - 2 r_SO)/|r_SO|^2.
  const double q = -r_SA.dot(r_SA + 2.0 * r_AO) / r_SO.squaredNorm();
  const double dAO2 = r_AO.squaredNorm();
  const double dAO3 = dAO2 * std::sqrt(dAO2);
  return (-muSun / dAO3) * (r_SA + battinF(q) * r_SO);
}

}  // namespace srpgnc::gravity
