#pragma once
//! Osculating Keplerian elements <-> Cartesian state about a point (docs/design.md §2). The frame of
//! the angles is the frame of the Cartesian vectors (ACH axes in the controller).
#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"

namespace srpgnc::orbit {

//! [-] eccentricity below which omega and f are reported as undefined (kNearCircular).
inline constexpr double kCircularEccentricity = 1e-9;
//! [-] sin(i) below which raan is reported as undefined (kNearEquatorial).
inline constexpr double kEquatorialSinInclination = 1e-9;
//! [-] |1 - e| below which the orbit is reported as parabolic.
inline constexpr double kParabolicTolerance = 1e-12;

struct OrbitalElements {
  double a = 0.0;      //!< [m] semi-major axis (negative for hyperbolic; 0 when parabolic)
  double e = 0.0;      //!< [-] eccentricity
  double i = 0.0;      //!< [rad] inclination, [0, pi]
  double omega = 0.0;  //!< [rad] argument of periapsis, [-pi, pi) (0 when near circular)
  double raan = 0.0;   //!< [rad] right ascension of the ascending node, [-pi, pi) (0 when near equatorial)
  double f = 0.0;      //!< [rad] true anomaly, [-pi, pi) (argument of latitude when near circular)
  double p = 0.0;      //!< [m] semi-latus rectum h^2/mu (always defined for r x v != 0)
};

//! Cosines and sines of the angles of a set of elements: inclination i, node raan, argument of
//! latitude theta = omega + f and true anomaly f.
struct ElementTrig {
  double cosI = 1.0, sinI = 0.0;
  double cosRaan = 1.0, sinRaan = 0.0;
  double cosTheta = 1.0, sinTheta = 0.0;
  double cosF = 1.0, sinF = 0.0;
};

//! The same by std::cos and std::sin of the angles.
[[nodiscard]] ElementTrig elementTrig(const OrbitalElements& el) noexcept;

//! Elements of the state (r, v) [m, m/s] relative to the origin, gravitational parameter mu
//! [m^3/s^2]. Never produces NaN: singular cases return a status and conventional angle values
//! (circular: omega = 0, f = argument of latitude; equatorial: raan = 0, node on +x).
//! kNonFinite for NaN/inf input or r x v = 0 (rectilinear; every output then 0).
//! With `trig`, also the cosines and sines of the angles, from the vectors (no trigonometry).
[[nodiscard]] Status elementsFromCartesian(const Vec3& r, const Vec3& v, double mu, OrbitalElements& out,
                                           ElementTrig* trig = nullptr) noexcept;

//! Position and velocity from elements (uses p, e, i, omega, raan, f; a only through p when
//! el.p == 0, i.e. p = a(1 - e^2)). kInvalidParameter when p <= 0, e < 0 or 1 + e cos f <= 0.
[[nodiscard]] Status cartesianFromElements(const OrbitalElements& el, double mu, Vec3& r, Vec3& v) noexcept;

//! Semi-latus rectum from a and e (for building elements by hand).
[[nodiscard]] inline double semiLatusRectum(double a, double e) noexcept { return a * (1.0 - e * e); }

//! [s] Keplerian period 2 pi sqrt(a^3 / mu) of an ellipse, a [m] > 0, mu [m^3/s^2].
[[nodiscard]] inline double orbitalPeriod(double a, double mu) noexcept { return kTwoPi * std::sqrt(a * a * a / mu); }

//! [m^2/s^2] two-body energy v^2/2 - mu/r of (r, v) [m, m/s] about the point of mu.
[[nodiscard]] inline double twoBodyEnergy(const Vec3& r, const Vec3& v, double mu) noexcept {
  return 0.5 * v.squaredNorm() - mu / r.norm();
}

//! The five slow elements (a, e, i, omega, raan) the Gauss equations, gains and convergence
//! monitors work on, in that order.
[[nodiscard]] inline Vec5 slowElements(const OrbitalElements& el) noexcept {
  Vec5 x;
  x << el.a, el.e, el.i, el.omega, el.raan;
  return x;
}
//! Elements from the five slow ones and a true anomaly f [rad] (p = a(1 - e^2)).
[[nodiscard]] inline OrbitalElements elementsOf(const Vec5& x, double f) noexcept {
  OrbitalElements el;
  el.a = x(0);
  el.e = x(1);
  el.i = x(2);
  el.omega = x(3);
  el.raan = x(4);
  el.f = f;
  el.p = semiLatusRectum(el.a, el.e);
  return el;
}

//! [-] DCM from the frame of the elements to the orbit's SCH frame (r, theta = h x r, h):
//! dcm_SCH_X = R3(omega + f) R1(i) R3(raan).
[[nodiscard]] Mat3 dcmSchFromElements(const OrbitalElements& el) noexcept;
//! The same from the cosines and sines of theta = omega + f, i and raan (no trigonometry).
[[nodiscard]] Mat3 dcmSchFromAngles(double cosTheta, double sinTheta, double cosI, double sinI, double cosRaan,
                                    double sinRaan) noexcept;

}  // namespace srpgnc::orbit
