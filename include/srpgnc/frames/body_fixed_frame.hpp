#pragma once
//! Asteroid-Centered Asteroid-Fixed frame (ACAF): spins at a constant rate about its z axis (the
//! pole). The orientation is computed exactly from the spin angle W = W0 + rate (t - t0) at each
//! call (docs/design.md §1), never extrapolated.
#include "srpgnc/core/enum_table.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/time/epoch.hpp"

namespace srpgnc::frames {

enum class PoleModel {
  kIauRaDec,        //!< pole from right ascension / declination in equatorial J2000 (IAU convention)
  kAlongAchZ,       //!< pole along +z_ACH (the heliocentric orbit normal)
  kAlongMinusAchZ,  //!< pole along -z_ACH (retrograde rotator such as Bennu, idealised)
};
inline constexpr std::array<EnumName<PoleModel>, 3> kPoleModelNames{{{PoleModel::kIauRaDec, "iau_ra_dec"},
                                                                     {PoleModel::kAlongAchZ, "ach_z"},
                                                                     {PoleModel::kAlongMinusAchZ, "minus_ach_z"}}};

struct BodyRotationParams {
  PoleModel pole = PoleModel::kIauRaDec;
  double poleRa = 0.0;              //!< [rad] pole right ascension, equatorial J2000 (kIauRaDec)
  double poleDec = 0.0;             //!< [rad] pole declination, equatorial J2000 (kIauRaDec)
  double primeMeridianAngle = 0.0;  //!< [rad] spin angle W0 at `referenceEpoch`
  time::Epoch referenceEpoch;       //!< [s TDB] epoch of W0
  double spinRate = 0.0;            //!< [rad/s] constant spin rate 2 pi / T_rot (may be negative)
  //! [-] ACH orientation used to place the pole and the W = 0 meridian for the kAlongAchZ models:
  //! x of the pole frame = x_ACH at the reference epoch.
  Mat3 dcm_ACH_N_reference = Mat3::Identity();
};

class BodyFixedFrame {
 public:
  [[nodiscard]] ParamStatus configure(const BodyRotationParams& params) noexcept;

  //! [-] N -> ACAF at epoch t.
  [[nodiscard]] Mat3 dcm_ACAF_N(time::Epoch t) const noexcept;
  //! [rad] the spin angle W at epoch t, reduced to [-pi, pi].
  [[nodiscard]] double spinAngle(time::Epoch t) const noexcept;
  //! [-] N -> ACAF for the spin angle of cosine cosW and sine sinW: R3(W) times the pole frame.
  [[nodiscard]] Mat3 dcm_ACAF_N(double cosW, double sinW) const noexcept;
  //! [rad/s] the constant spin rate.
  [[nodiscard]] double spinRate() const noexcept { return params_.spinRate; }
  //! [rad/s] angular velocity of ACAF relative to N, in N axes (constant).
  [[nodiscard]] Vec3 omega_ACAF_N_N() const noexcept { return params_.spinRate * pole_N_; }
  //! [-] unit pole vector in N.
  [[nodiscard]] const Vec3& pole_N() const noexcept { return pole_N_; }

 private:
  BodyRotationParams params_{};
  Mat3 dcm_POLE_N_ = Mat3::Identity();  //!< N -> frame with z = pole, x = W = 0 meridian
  Vec3 pole_N_ = Vec3::UnitZ();
};

}  // namespace srpgnc::frames
