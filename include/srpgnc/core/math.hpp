#pragma once
//! Small numeric helpers shared across domains.
#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/types.hpp"

namespace srpgnc {

//! Wrap an angle to [-pi, pi).
[[nodiscard]] inline double wrapToPi(double angle) noexcept {
  if (angle >= -kPi && angle < kPi) return angle;        // what remainder returns there, without its cost
  const double wrapped = std::remainder(angle, kTwoPi);  // in [-pi, pi]
  return wrapped >= kPi ? wrapped - kTwoPi : wrapped;
}

//! Wrap an angle to [0, 2 pi).
[[nodiscard]] inline double wrapToTwoPi(double angle) noexcept {
  const double wrapped = std::fmod(angle, kTwoPi);
  return wrapped < 0.0 ? wrapped + kTwoPi : wrapped;
}

[[nodiscard]] inline bool allFinite(const Vec3& v) noexcept {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace srpgnc
