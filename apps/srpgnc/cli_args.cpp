#include "cli_args.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/io/input_error.hpp"

namespace srpgnc::app {

CliArgs::CliArgs(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                 const std::vector<std::string>& flags) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
    } else if (std::find(flags.begin(), flags.end(), a) != flags.end()) {
      flags_.push_back(a);
    } else if (std::find(valued.begin(), valued.end(), a) != valued.end()) {
      if (k + 1 >= args.size()) throw InputError("option " + a + " needs a value");
      values_[a] = args[++k];
    } else {
      throw InputError("unknown option '" + a + "'");
    }
  }
}

std::optional<std::string> CliArgs::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CliArgs::require(const std::string& name) const {
  const auto v = value(name);
  if (!v) throw InputError("missing required option " + name);
  return *v;
}

double CliArgs::number(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (v->empty() || used != v->size() || !std::isfinite(x)) {
    throw InputError("option " + name + ": value '" + *v + "' is not a number");
  }
  return x;
}

int CliArgs::integer(const std::string& name, int lo, int hi) const {
  const double x = number(name, NAN);
  if (std::isnan(x)) throw InputError("missing required option " + name);
  // Range before the cast: 1e10 is not an int.
  if (x != std::floor(x) || x < lo || x > hi) {
    throw InputError("option " + name + ": value '" + *value(name) + "' must be an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return static_cast<int>(x);
}

bool CliArgs::flag(const std::string& name) const {
  return std::find(flags_.begin(), flags_.end(), name) != flags_.end();
}

}  // namespace srpgnc::app
