#pragma once
//! Asteroid-Centered Hill frame (docs/design.md §1): x = Sun->asteroid, z = heliocentric orbit normal,
//! y = z x x. It rotates at the true-anomaly rate fdot_sb about z.
#include "srpgnc/core/types.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/rotations.hpp"

namespace srpgnc::frames {

struct AchFrame {
  Mat3 dcm_ACH_N = Mat3::Identity();  //!< [-] maps N components to ACH components
  Vec3 omega_ACH_N_N = Vec3::Zero();  //!< [rad/s] angular velocity of ACH relative to N, N axes

  //! The ACH frame at the instant of a heliocentric state.
  [[nodiscard]] static AchFrame fromHeliocentricState(const ephemeris::HeliocentricState& s) noexcept {
    const Vec3 x = s.r_AO_N / s.d;
    const Vec3 z = s.r_AO_N.cross(s.v_AO_N).normalized();
    const Vec3 y = z.cross(x);
    return AchFrame{dcmFromRows(x, y, z), s.fdot * z};
  }
};

}  // namespace srpgnc::frames
