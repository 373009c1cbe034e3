#pragma once
//! The exception types of the I/O layer: a bad input, with a message that names the file, the
//! key and the value (exit code 2), and an output that cannot be written (exit code 5).
#include <stdexcept>
#include <string>

#include "srpgnc/core/status.hpp"

namespace srpgnc::io {

//! The one text of a core configure() status: "PREFIX.field rule" ("heliocentric_orbit.e must
//! be in [0, 1)"); PREFIX names the block the parameters came from ("" for none).
[[nodiscard]] inline std::string paramStatusText(const std::string& prefix, const ParamStatus& st) {
  return prefix + (prefix.empty() ? "" : ".") + st.field + " " + st.rule;
}

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  //! A bad value of a YAML key: `keyPath` ("spacecraft.rho") and `detail` ("value '2' must be
  //! in [0, 1]") kept apart from the message, so that a reader that merged documents (a
  //! campaign's base and overrides) can name the file and line where the value was written.
  InputError(const std::string& message, std::string keyPath, std::string detail)
      : std::runtime_error(message), keyPath_(std::move(keyPath)), detail_(std::move(detail)) {}
  [[nodiscard]] const std::string& keyPath() const noexcept { return keyPath_; }
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

 private:
  std::string keyPath_, detail_;
};

//! An output that could not be written (folder, file, full disk), naming the path. Exit code 5.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace srpgnc::io
