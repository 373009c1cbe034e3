#pragma once
//! The one way srpgnc reads a file it is given (scenario, campaign, body, coefficient, mesh,
//! journal; from the CLI and from Python): only a regular file (a FIFO, a device, /dev/zero or a
//! directory is refused before it is opened, so nothing blocks or streams forever), at most
//! `maxBytes` (checked from the file's size before any byte is read), and no line longer than
//! kMaxLineBytes. Every refusal is an InputError naming the file (exit code 2).
#include <cstddef>
#include <string>

namespace srpgnc::io {

//! [bytes] the longest line of any input file (the shipped files' longest is under 200).
inline constexpr std::size_t kMaxLineBytes = 1u << 20;
//! [bytes] limits per kind of file.
inline constexpr std::size_t kMaxCoefficientFileBytes = 16u << 20;     //!< a degree-16 file is ~10 KB
inline constexpr std::size_t kMaxMeshFileBytes = 512u << 20;           //!< millions of facets
inline constexpr std::size_t kMaxJournalBytes = std::size_t{1} << 30;  //!< ~3 million cases

//! Why `path` cannot be read as an input file ("does not exist", "is a FIFO, not a regular
//! file", "cannot be opened (Too many levels of symbolic links)"), "" when it can. Never throws.
[[nodiscard]] std::string inputFileProblem(const std::string& path);

//! The whole file `path` as text, checked as above.
[[nodiscard]] std::string readInputFile(const std::string& path, std::size_t maxBytes);

}  // namespace srpgnc::io
