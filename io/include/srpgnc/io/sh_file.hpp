#pragma once
//! The srpgnc spherical-harmonic coefficient file (docs/gravity_file_format.md): a CSV with a
//! "# key = value" header (mu, reference radius, normalization, degree, source mesh and its
//! SHA-256) and rows "n,m,C,S" of fully normalized coefficients.
#include <map>
#include <string>

#include "srpgnc/gravity/sh_gravity.hpp"

namespace srpgnc::io {

using ShCoefficients16 = gravity::ShCoefficients<kMaxGravityDegree>;

struct ShFile {
  ShCoefficients16 coefficients;             //!< truncated to the requested degree
  int fileDegree = 0;                        //!< degree stored in the file
  std::map<std::string, std::string> header; //!< every header entry, for provenance
};

//! Write `c` with the given extra header entries (in the order of the map).
void writeShFile(const std::string& path, const ShCoefficients16& c, const std::map<std::string, std::string>& header);

//! Read a file; `degree` < 0 takes the file's degree, otherwise truncates to `degree` (which
//! must not exceed the file's degree or the capacity). Errors name the file and the line.
[[nodiscard]] ShFile readShFile(const std::string& path, int degree = -1);

}  // namespace srpgnc::io
