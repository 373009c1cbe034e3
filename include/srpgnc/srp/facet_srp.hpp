#pragma once
//! The optical SRP of a spacecraft made of flat facets (docs/dynamics.md): each lit facet feels
//! Eq. 3 with its own area, normal and optical coefficients, the forces summed. The facets are
//! fixed in the panel frame P of the attitude (alpha, beta) (z_P: the panel normal, x_P =
//! dn/dalpha; panelFrameACH), so one facet of normal z_P with the panel's optics is the paper's
//! flat plate. Fixed capacity: no allocation, no exceptions.
#include <array>
#include <cstddef>
#include <span>

#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/srp/optical_srp.hpp"

namespace srpgnc::srp {

struct Facet {
  double area = 0.0;                       //!< [m^2] > 0
  Vec3 normal_P = Vec3::UnitZ();           //!< [-] outward normal of the front side, P axes (normalised by configure)
  double rho = 0.0;                        //!< [-] total reflectivity of the lit side, in [0, 1]
  double s = 0.0;                          //!< [-] specular fraction, in [0, 1]
  double epsFront = 0.0;                   //!< [-] front emissivity, in [0, 1]
  double epsBack = 0.0;                    //!< [-] back emissivity, in [0, 1]; eps_f + eps_b > 0
  double bFront = kLambertianCoefficient;  //!< [-] Lambertian coefficient of the front, in [0, 1]
  double bBack = kLambertianCoefficient;   //!< [-] of the back
  bool twoSided = false;                   //!< lit from behind too (the back then faces the Sun, eps and B swapped)
};

//! The paper's flat plate of `plate` as one facet of area sigma (per kilogram: configure with a
//! mass of 1 kg): the panel normal, the plate's optics, lit from behind too with the same rho
//! and s (the paper's Eq. 3 is the front's; the back faces only light from the body).
[[nodiscard]] Facet plateFacet(const OpticalSrpParams& plate) noexcept;

class FacetSrp {
 public:
  static constexpr std::size_t kMaxFacets = 32;

  //! 1..kMaxFacets facets, mass > 0 [kg].
  [[nodiscard]] ParamStatus configure(std::span<const Facet> facets, double mass) noexcept;

  //! [m/s^2] SRP acceleration in ACH for attitude (alpha, beta) [rad] at Sun distance d [m]:
  //! P(d)/m sum over lit sides of -A cos(theta) [C3 s^ + (C1 cos(theta) + C2) n], s^ = -x_ACH the
  //! direction to the Sun, n the lit side's normal, cos(theta) = n . s^ > 0.
  [[nodiscard]] Vec3 accelerationACH(double alpha, double beta, double d) const noexcept;
  //! The same for the panel frame dcm_P_ACH of the attitude (panelFrameACH), when the caller has it.
  [[nodiscard]] Vec3 accelerationACH(const Mat3& dcm_P_ACH, double d) const noexcept;

  //! [m/s^2] in P axes: the acceleration of light arriving from the unit direction source_P (P
  //! axes, towards the source) at pressure [N/m^2] (irradiance over c): each side facing the
  //! source feels Eq. 3 with cos(theta) = n . source_P. The Sun's is accelerationACH; the body's
  //! light (srp/body_light.hpp) arrives from the body.
  [[nodiscard]] Vec3 accelerationP(const Vec3& source_P, double pressure) const noexcept;

  [[nodiscard]] std::size_t count() const noexcept { return count_; }

 private:
  struct Entry {
    double area = 0.0;
    Vec3 normal_P = Vec3::UnitZ();
    OpticalCoefficients front{}, back{};  //!< Eq. 2 of each side facing the Sun
    bool twoSided = false;
  };
  std::array<Entry, kMaxFacets> facets_{};
  std::size_t count_ = 0;
  double mass_ = 0.0;
};

}  // namespace srpgnc::srp
