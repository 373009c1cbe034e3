#pragma once
//! Optical SRP force model of a flat panel (paper Eqs. 1-4), attitude by pitch alpha and clock
//! beta in ACH axes, sunlight along +x_ACH (docs/design.md §1).
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"

namespace srpgnc::srp {

struct OpticalSrpParams {
  double sigma = 0.0;                          //!< [m^2/kg] area-to-mass ratio A/m, > 0
  double rho = 0.0;                            //!< [-] total reflectivity, in [0, 1]
  double s = 0.0;                              //!< [-] specular fraction, in [0, 1]
  double epsFront = 0.0;                       //!< [-] front emissivity, in [0, 1]
  double epsBack = 0.0;                        //!< [-] back emissivity, in [0, 1]; eps_f + eps_b > 0
  double lambertian = kLambertianCoefficient;  //!< [-] diffuse coefficient B_L, in [0, 1]
};

//! Optical coefficients of Eq. 2.
struct OpticalCoefficients {
  double c1 = 0.0;  //!< [-] 2 rho s
  double c2 = 0.0;  //!< [-] B_L rho (1 - s) + B_L (eps_f - eps_b)/(eps_f + eps_b)
  double c3 = 0.0;  //!< [-] 1 - rho s

  [[nodiscard]] double sum() const noexcept { return c1 + c2 + c3; }
};

//! [N/m^2] solar radiation pressure P(d) = E_E d_E^2 / (c d^2) at Sun distance d [m] (Eq. 1).
[[nodiscard]] inline double solarPressure(double d) noexcept {
  constexpr double kP0 = kSolarFluxAtEarth / kSpeedOfLightPaper * kSunEarthDistancePaper * kSunEarthDistancePaper;
  return kP0 / (d * d);
}

//! Eq. 3 per unit g0 in its two scalar parts, for cos alpha = ca, sin alpha = sa: the axial
//! component along +x_ACH and the lateral magnitude, directed along -(sin beta, cos beta) in the
//! (y, z)_ACH plane. The one implementation of Eq. 3 (force, attitude cost, attitude law).
struct SrpForceParts {
  double axial = 0.0;    //!< [-] cos a (C1 cos^2 a + C2 cos a + C3)
  double lateral = 0.0;  //!< [-] cos a (C1 cos a + C2) sin a
};
[[nodiscard]] inline SrpForceParts srpForceParts(const OpticalCoefficients& c, double ca, double sa) noexcept {
  return {ca * (c.c1 * ca * ca + c.c2 * ca + c.c3), ca * (c.c1 * ca + c.c2) * sa};
}

//! [-] unit panel normal n^ACH for pitch alpha [rad] and clock beta [rad] (text before Eq. 3).
[[nodiscard]] Vec3 panelNormalACH(double alpha, double beta) noexcept;

//! ACH -> P for the attitude (alpha, beta): rows x_P = dn/dalpha (unit), y_P = z_P x x_P, z_P = n.
[[nodiscard]] Mat3 panelFrameACH(double alpha, double beta) noexcept;
//! The same from the cosines and sines of alpha and beta (no trigonometry).
[[nodiscard]] Mat3 panelFrameACH(double cosAlpha, double sinAlpha, double cosBeta, double sinBeta) noexcept;

class OpticalSrp {
 public:
  [[nodiscard]] ParamStatus configure(const OpticalSrpParams& params) noexcept;

  [[nodiscard]] const OpticalCoefficients& coefficients() const noexcept { return coeff_; }
  [[nodiscard]] const OpticalSrpParams& params() const noexcept { return params_; }

  //! [m/s^2] characteristic acceleration g0 = sigma P(d) at Sun distance d [m] (Eq. 1).
  [[nodiscard]] double g0(double d) const noexcept { return params_.sigma * solarPressure(d); }

  //! [m/s^2] SRP acceleration in ACH for attitude (alpha, beta) [rad] at Sun distance d [m]
  //! (Eq. 3). alpha outside [0, pi/2] is the caller's error (asserted).
  [[nodiscard]] Vec3 accelerationACH(double alpha, double beta, double d) const noexcept;

  //! [-] unit-g0 acceleration direction-and-magnitude ghat^ACH (Eq. 3 divided by g0).
  [[nodiscard]] Vec3 unitAccelerationACH(double alpha, double beta) const noexcept;
  //! The same from the attitude's panel normal n^ACH (panelNormalACH): no trigonometry.
  [[nodiscard]] Vec3 unitAccelerationACH(const Vec3& n_ACH) const noexcept;

  //! [rad] cone angle lambda between the force and +x_ACH (Eq. 4).
  [[nodiscard]] double coneAngle(double alpha) const noexcept;

 private:
  OpticalSrpParams params_{};
  OpticalCoefficients coeff_{};
};

}  // namespace srpgnc::srp
