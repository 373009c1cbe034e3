#pragma once
//! Elementary frame rotations (passive: they map components in the old frame to components in
//! the frame rotated by `angle` about the named axis), as in Vallado's ROT1/ROT2/ROT3.
#include <cmath>

#include "srpgnc/core/types.hpp"

namespace srpgnc::frames {

[[nodiscard]] inline Mat3 rot1(double angle) noexcept {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return m;
}

[[nodiscard]] inline Mat3 rot2(double angle) noexcept {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

[[nodiscard]] inline Mat3 rot3(double angle) noexcept {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

//! DCM whose rows are the given unit axes (expressed in the "from" frame): maps "from"
//! components to components along (x, y, z).
[[nodiscard]] inline Mat3 dcmFromRows(const Vec3& x, const Vec3& y, const Vec3& z) noexcept {
  Mat3 m;
  m.row(0) = x.transpose();
  m.row(1) = y.transpose();
  m.row(2) = z.transpose();
  return m;
}

}  // namespace srpgnc::frames
