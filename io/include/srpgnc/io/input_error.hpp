#pragma once
//! The one exception type of the app layer: a bad input, with a message that names the file,
//! the key and the value. Mapped to exit code 2 by main().
#include <stdexcept>
#include <string>

namespace srpgnc::io {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace srpgnc::io
