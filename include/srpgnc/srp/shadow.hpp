#pragma once
//! The body's shadow (docs/dynamics.md): the fraction of the solar disc a spacecraft sees past a
//! spherical body, with the Sun's finite angular radius (umbra, penumbra and the annular case).
//! The two discs' overlap on the sky, treated as plane circles of angular radii a (Sun) and b
//! (body) whose centres are c apart (Montenbruck and Gill, Satellite Orbits, 2000, §3.4.2); the
//! plane approximation of the caps errs by O(a^2 b) relative: below 1e-6 at 0.3 deg and 10 deg.
//! The disc is uniformly bright (no limb darkening). No allocation, no exceptions.
#include "srpgnc/core/types.hpp"

namespace srpgnc::srp {

//! The angles of one configuration, all [rad].
struct ShadowAngles {
  double sun = 0.0;         //!< a: apparent radius of the Sun
  double body = 0.0;        //!< b: apparent radius of the body
  double separation = 0.0;  //!< c: angle between the directions to the Sun and to the body centre
};

//! The angles seen from the spacecraft at r_SB (from the body centre) with the Sun at r_OB (from
//! the body centre), for a body of radius bodyRadius and the Sun of radius sunRadius [m]. A
//! spacecraft inside the body sees it fill half the sky (b = pi/2).
[[nodiscard]] ShadowAngles shadowAngles(const Vec3& r_SB, const Vec3& r_OB, double bodyRadius,
                                        double sunRadius) noexcept;

//! [-] the visible fraction of the solar disc, in [0, 1]: 1 outside the penumbra cone, 0 in the
//! umbra, 1 - b^2/a^2 in the annular region, the lens-shaped overlap between.
[[nodiscard]] double sunlitFraction(const ShadowAngles& g) noexcept;

//! The two boundaries as smooth functions for root finding, [rad]: penumbra = c - (a + b)
//! changes sign on entering or leaving the penumbra cone, umbra = c - |b - a| on entering or
//! leaving the umbra (or the annular region). Positive outside each.
struct ShadowBoundaries {
  double penumbra = 0.0;
  double umbra = 0.0;
};
[[nodiscard]] inline ShadowBoundaries shadowBoundaries(const ShadowAngles& g) noexcept {
  const double d = g.body - g.sun;
  return {g.separation - (g.sun + g.body), g.separation - (d < 0.0 ? -d : d)};
}

//! True where the spacecraft at r_SB is clear of the penumbra cone (with a margin of 1e-4 of its
//! radius plus 1 mm), without a trigonometric function: the cone of the internal tangents to the
//! Sun and the body, apex x0 = R d/(R_sun + R) sunward of the body centre, half-angle f with
//! sin f = (R_sun + R)/d, behind the circle where it touches the body. Where it is true the
//! sunlit fraction is exactly 1 (the cone is c = a + b), so callers may skip shadowAngles().
[[nodiscard]] bool clearOfShadow(const Vec3& r_SB, const Vec3& r_OB, double bodyRadius, double sunRadius) noexcept;

}  // namespace srpgnc::srp
