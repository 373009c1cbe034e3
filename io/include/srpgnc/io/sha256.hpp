#pragma once
//! SHA-256 (FIPS 180-4) of a file's bytes, as lower-case hex, for the provenance of generated data.
#include <string>

namespace srpgnc::io {

[[nodiscard]] std::string sha256Hex(const std::string& bytes);
//! Throws InputError when the file cannot be read.
[[nodiscard]] std::string sha256OfFile(const std::string& path);

}  // namespace srpgnc::io
