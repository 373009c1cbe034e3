#pragma once
//! Two-body heliocentric orbit of the small body from osculating elements at an epoch
//! (ecliptic and equinox of J2000, the frame N of docs/design.md §1).
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/time/epoch.hpp"

namespace srpgnc::ephemeris {

struct HeliocentricElements {
  time::Epoch epoch;         //!< [s TDB] epoch of the elements
  double a = 0.0;            //!< [m] semi-major axis
  double e = 0.0;            //!< [-] eccentricity, in [0, 1)
  double i = 0.0;            //!< [rad] inclination to the ecliptic of J2000
  double raan = 0.0;         //!< [rad] longitude of the ascending node
  double omega = 0.0;        //!< [rad] argument of perihelion
  double meanAnomaly = 0.0;  //!< [rad] mean anomaly at epoch
  double muSun = kMuSun;     //!< [m^3/s^2] gravitational parameter of the Sun
};

//! Heliocentric state of the small body A relative to the Sun O at one instant.
struct HeliocentricState {
  Vec3 r_AO_N = Vec3::Zero();  //!< [m] position of A relative to the Sun, N axes
  Vec3 v_AO_N = Vec3::Zero();  //!< [m/s] velocity of A relative to the Sun, N axes
  double d = 0.0;              //!< [m] Sun distance |r_AO|
  double f = 0.0;              //!< [rad] true anomaly f_sb
  double fdot = 0.0;           //!< [rad/s] true-anomaly rate fdot_sb = h / d^2
};

class HeliocentricOrbit {
 public:
  //! Validate and store the elements. a > 0, 0 <= e < 1, finite angles, muSun > 0.
  [[nodiscard]] ParamStatus configure(const HeliocentricElements& elements) noexcept;

  //! State at epoch t. Requires a successful configure() (asserted).
  void evaluate(time::Epoch t, HeliocentricState& out) const noexcept;

  [[nodiscard]] const HeliocentricElements& elements() const noexcept { return elements_; }
  //! [rad/s] mean motion.
  [[nodiscard]] double meanMotion() const noexcept { return meanMotion_; }

 private:
  HeliocentricElements elements_{};
  Mat3 dcm_N_PF_ = Mat3::Identity();  //!< perifocal -> N
  double meanMotion_ = 0.0;
  double p_ = 0.0;
  bool configured_ = false;
};

}  // namespace srpgnc::ephemeris
