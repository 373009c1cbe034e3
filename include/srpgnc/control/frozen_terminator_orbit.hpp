#pragma once
//! Frozen terminator orbits with the shifted origin (paper Eqs. 21-22, docs/design.md §5).
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/enum_table.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/orbit/elements.hpp"

namespace srpgnc::control {

//! Which form of Eq. 21 gives e_r.
enum class FrozenEccentricityForm {
  kPaperMatching,  //!< without the factor (1 - e_sb^2): reproduces Table 4 and e_r = 0.0707 at 2 km
  kPrinted,        //!< Eq. 21 as printed, with a_sb (1 - e_sb^2): 2.1 % lower at Bennu
};
inline constexpr std::array<EnumName<FrozenEccentricityForm>, 2> kFrozenEccentricityFormNames{
    {{FrozenEccentricityForm::kPaperMatching, "paper_matching"}, {FrozenEccentricityForm::kPrinted, "printed"}}};

struct FrozenOrbitParams {
  double a = 0.0;               //!< [m] semi-major axis about the shifted origin, > 0
  double g0 = 0.0;              //!< [m/s^2] sigma P(d) at the design epoch, > 0
  double sunDistance = 0.0;     //!< [m] Sun distance d at the design epoch, > 0
  double coefficientSum = 0.0;  //!< [-] C1 + C2 + C3, > 0
  double mu = 0.0;              //!< [m^3/s^2] small body, > 0
  double muSun = kMuSun;        //!< [m^3/s^2]
  double aSb = 0.0;             //!< [m] heliocentric semi-major axis of the small body, > 0
  double eSb = 0.0;             //!< [-] heliocentric eccentricity, in [0, 1)
  FrozenEccentricityForm form = FrozenEccentricityForm::kPaperMatching;
};

struct FrozenOrbitDesign {
  orbit::OrbitalElements elements;  //!< a, e_r, i = pi/2, omega = -pi/2, raan = pi/2, f = 0 (ACH axes)
  double xOffset = 0.0;             //!< [m] origin offset along +x_ACH (anti-Sun), Eq. 22
  double lambda = 0.0;              //!< [rad] Lambda of Eq. 21
};

class FrozenTerminatorOrbit {
 public:
  //! e_r from Eq. 21 (the chosen form) and x_offset from Eq. 22.
  [[nodiscard]] static ParamStatus design(const FrozenOrbitParams& params, FrozenOrbitDesign& out) noexcept;

  //! [m] Eq. 22 for a given (a, e_r), e.g. the tabulated e_r of the paper.
  [[nodiscard]] static double xOffset(double a, double e, double g0, double coefficientSum, double mu) noexcept;

  //! Reference elements of the terminator geometry (docs/design.md §5): orbit normal along +x_ACH,
  //! periapsis toward -z_ACH.
  [[nodiscard]] static orbit::OrbitalElements terminatorElements(double a, double e) noexcept;
};

}  // namespace srpgnc::control
