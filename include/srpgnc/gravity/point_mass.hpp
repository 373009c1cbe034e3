#pragma once
//! Point-mass (Keplerian) gravity of the small body.
#include <cmath>

#include "srpgnc/core/types.hpp"

namespace srpgnc::gravity {

//! [m/s^2] acceleration -mu r / |r|^3 at position r [m] (any frame; result in the same frame).
[[nodiscard]] inline Vec3 pointMassAcceleration(double mu, const Vec3& r) noexcept {
  const double r2 = r.squaredNorm();
  return (-mu / (r2 * std::sqrt(r2))) * r;
}

//! [m^2/s^2] potential U = -mu / |r| (sign convention: a = -grad U).
[[nodiscard]] inline double pointMassPotential(double mu, const Vec3& r) noexcept { return -mu / r.norm(); }

}  // namespace srpgnc::gravity
