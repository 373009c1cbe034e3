#pragma once
//! The exception types of the I/O layer: a bad input, with a message that names the file, the
//! key and the value (exit code 2), and an output that cannot be written (exit code 5).
#include <stdexcept>
#include <string>

namespace srpgnc::io {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

//! An output that could not be written (folder, file, full disk), naming the path. Exit code 5.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace srpgnc::io
