#pragma once
//! Gauss variational equations for (a, e, i, omega, raan) (paper Eqs. 5-6 with the 1/sqrt(mu)
//! restored, docs/design.md §2; Vallado 2013 §9.3, Battin 1999 §10.4).
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/math.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/orbit/elements.hpp"

namespace srpgnc::orbit {

//! Row indices of the controlled element vector x = (a, e, i, omega, raan).
enum ElementIndex : int { kA = 0, kE = 1, kI = 2, kOmega = 3, kRaan = 4 };

//! [m, -, rad, rad, rad] x - x_r for (a, e, i, omega, raan) with the two node/periapsis angles
//! wrapped to [-pi, pi): the one definition of the element errors (gains, controller, runs).
[[nodiscard]] inline Vec5 wrappedElementErrors(const Vec5& x, const Vec5& xRef) noexcept {
  Vec5 d = x - xRef;
  d(kOmega) = wrapToPi(d(kOmega));
  d(kRaan) = wrapToPi(d(kRaan));
  return d;
}

//! B^SCH: d(a, e, i, omega, raan)/dt = B^SCH a^SCH for a perturbing acceleration in
//! (r, theta, h) components [m/s^2]. Units of the rows: a [s], e [s/m], angles [s/m].
//! kSingularElements (and B = 0) when e < kCircularEccentricity, sin i < kEquatorialSinInclination,
//! e >= 1 or p <= 0: B is unbounded there.
[[nodiscard]] Status gaussMatrixSch(const OrbitalElements& el, double mu, Mat53& B_SCH) noexcept;

//! B^ACH = B^SCH dcm_SCH_ACH for elements whose angles are in ACH axes (Eq. 5).
[[nodiscard]] Status gaussMatrixAch(const OrbitalElements& el, double mu, Mat53& B_ACH) noexcept;
//! The same with the angles' cosines and sines given (elementsFromCartesian's `trig`).
[[nodiscard]] Status gaussMatrixAch(const OrbitalElements& el, const ElementTrig& trig, double mu,
                                    Mat53& B_ACH) noexcept;

}  // namespace srpgnc::orbit
