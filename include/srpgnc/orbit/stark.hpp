#pragma once
//! Confinement in the Stark problem (docs/capture.md): a point mass mu and a constant force F
//! along the unit axis z^ (the Sun-facing SRP force, along +x_ACH). The motion separates in
//! parabolic coordinates xi = r + z, eta = r - z about the axis (z = r . z^), with the energy
//! E = v^2/2 - mu/r - F z, the momentum about the axis L = (r x v) . z^ and the separation
//! constants b1 + b2 = 2 mu:
//!   r^2 xidot^2/(2 xi) = b1 + E xi + (F/2) xi^2 - L^2/(2 xi),
//!   r^2 etadot^2/(2 eta) = b2 + E eta - (F/2) eta^2 - L^2/(2 eta).
//! eta is always bounded (the force pulls it back); xi is bounded when the cubic
//! P(xi) = (F/2) xi^3 + E xi^2 + b1 xi - L^2/2 (the allowed region is P >= 0) has a barrier, an
//! interval where it is negative, beyond the current xi. The barrier exists below the critical
//! energy E* where P's local minimum touches zero: P = P' = 0, i.e. xi* the larger root of
//! F xi^3 - 2 b1 xi + 2 L^2 = 0 and E* = -(b1 + (3/2) F xi*^2)/(2 xi*) (L = 0: E* = -sqrt(2 b1 F);
//! on the axis at the saddle of -mu/r - F z this is the saddle's energy -2 sqrt(mu F)).
//! The margin E* - E is the energy the orbit may gain (> 0) or must lose (< 0) at fixed b1 and L.
//! Closed form, no allocation, no exceptions.
#include "srpgnc/core/types.hpp"

namespace srpgnc::orbit {

struct StarkConfinement {
  bool confined = false;  //!< the barrier exists and the state is inside it (xi < the barrier)
  //! [m^2/s^2] E* - E; -infinity where no energy gives a barrier (b1 too small for L: lost at
  //! any energy at fixed b1 and L).
  double margin = 0.0;
  double energy = 0.0;  //!< [m^2/s^2] E
  double b1 = 0.0;      //!< [m^3/s^2] the separation constant of xi
  double L = 0.0;       //!< [m^2/s] momentum about the axis
  double xi = 0.0;      //!< [m] r + z of the state
  double xiStar = 0.0;  //!< [m] the barrier's place at E* (0 without one)
};

//! The confinement of (r, v) [m, m/s] (any inertial axes) about mu [m^3/s^2] > 0 with the force
//! F [m/s^2] > 0 along the unit vector axis.
[[nodiscard]] StarkConfinement starkConfinement(const Vec3& r, const Vec3& v, double mu, double F,
                                                const Vec3& axis) noexcept;

//! [m/s] the gradient of the margin E* - E with respect to the velocity at fixed position, for
//! the state c was computed from: -(1/xi*) db1/dv + (L/xi*^2) dL/dv - v, from dE*/db1 = -1/xi*
//! and dE*/dL = L/xi*^2 (the double-root conditions differentiated). The margin's rate under an
//! acceleration a is this gradient . a. Zero where no barrier exists (margin -infinity).
[[nodiscard]] Vec3 starkMarginGradientV(const Vec3& r, const Vec3& v, const Vec3& axis,
                                        const StarkConfinement& c) noexcept;

}  // namespace srpgnc::orbit
