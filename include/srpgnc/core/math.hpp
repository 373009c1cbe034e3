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

//! [rad] largest |x| for sinCosSeries.
inline constexpr double kSinCosSeriesMax = 0.5;

//! sin x and cos x for |x| <= kSinCosSeriesMax by their Taylor series to x^15 and x^14 (the
//! first terms left out are below 1e-18 there): a few multiply-adds where libm's sincos, exact
//! for any argument, takes about ten times as long. For small turns (a Newton step, a spin
//! angle over one step).
inline void sinCosSeries(double x, double& s, double& c) noexcept {
  const double x2 = x * x;
  c = 1.0 + x2 * (-1.0 / 2.0 +
                  x2 * (1.0 / 24.0 +
                        x2 * (-1.0 / 720.0 +
                              x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0 +
                                                          x2 * (1.0 / 479001600.0 + x2 * (-1.0 / 87178291200.0)))))));
  s = x * (1.0 + x2 * (-1.0 / 6.0 +
                       x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 +
                                                                       x2 * (-1.0 / 39916800.0 +
                                                                             x2 * (1.0 / 6227020800.0 +
                                                                                   x2 * (-1.0 / 1307674368000.0))))))));
}

[[nodiscard]] inline bool allFinite(const Vec3& v) noexcept {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace srpgnc
