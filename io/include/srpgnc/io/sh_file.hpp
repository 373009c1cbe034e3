#pragma once
//! The srpgnc spherical-harmonic coefficient file (docs/gravity_file_format.md): a CSV with a
//! "# key = value" header (mu, reference radius, normalization, degree, source mesh and its
//! SHA-256) and rows "n,m,C,S" of fully normalized coefficients.
#include <map>
#include <string>

#include "srpgnc/gravity/sh_gravity.hpp"

namespace srpgnc::io {

using ShCoefficients16 = gravity::ShCoefficients<kMaxGravityDegree>;

//! Largest '# degree' a coefficient file may declare (the file may hold more than the library's
//! capacity; a degree above it is refused before any table is sized).
inline constexpr int kMaxFileDegree = 1000;
//! [m] bounds of '# reference_radius_m': from a boulder to a large asteroid (Ceres is 470 km);
//! outside them the file is not a small-body field (1e-300 or 1e308 are not radii).
inline constexpr double kMinReferenceRadius = 1.0;
inline constexpr double kMaxReferenceRadius = 1.0e6;

struct ShFile {
  ShCoefficients16 coefficients;              //!< truncated to the requested degree
  int fileDegree = 0;                         //!< degree stored in the file
  std::map<std::string, std::string> header;  //!< every header entry, for provenance
};

//! Write `c` with the given extra header entries (in the order of the map).
void writeShFile(const std::string& path, const ShCoefficients16& c, const std::map<std::string, std::string>& header);

//! Read a file; `degree` < 0 takes the file's degree, otherwise truncates to `degree` (which
//! must not exceed the file's degree or the capacity). Errors name the file and the line.
[[nodiscard]] ShFile readShFile(const std::string& path, int degree = -1);

}  // namespace srpgnc::io
