#pragma once
//! Minimal "--name value" option parsing for the subcommands, with errors naming the option.
#include <map>
#include <optional>
#include <string>

#include "srpgnc/io/input_error.hpp"
#include <vector>

namespace srpgnc::app {

using namespace srpgnc::io;  // the CLI is the I/O layer's front end

class CliArgs {
 public:
  //! `valued`: options that take a value; `flags`: options without one. Anything else, or a
  //! valued option at the end of the line, is an InputError. Plain words go to positional().
  CliArgs(const std::vector<std::string>& args, const std::vector<std::string>& valued,
          const std::vector<std::string>& flags);

  [[nodiscard]] std::optional<std::string> value(const std::string& name) const;
  [[nodiscard]] std::string require(const std::string& name) const;
  [[nodiscard]] double number(const std::string& name, double fallback) const;
  [[nodiscard]] bool flag(const std::string& name) const;
  //! A required integer option within [lo, hi].
  [[nodiscard]] int integer(const std::string& name, int lo, int hi) const;
  [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace srpgnc::app
