#pragma once
//! The one way a number enters a message: the shortest text that reads back to the same double
//! (std::to_chars), so that 1e-300 is "1e-300" (not "0.000000") and 1e308 is "1e+308" (not 309
//! digits); and a quoted input value cut to a length a terminal shows.
#include <charconv>
#include <string>
#include <string_view>

namespace srpgnc::sim {

[[nodiscard]] inline std::string numberText(double v) {
  // The shortest round-trip digits, laid out as printf's %g would: plain for exponents from -5
  // to 9 (100000, 0.001), else in exponent notation (1e-06, 1e+308).
  char buf[400];
  const auto sci = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  const std::string_view text(buf, static_cast<std::size_t>(sci.ptr - buf));
  const std::size_t e = text.find('e');
  if (e == std::string_view::npos) return std::string(text);  // inf, nan
  int exponent = 0;
  std::from_chars(text.data() + e + (text[e + 1] == '+' ? 2 : 1), text.data() + text.size(), exponent);
  if (exponent < -5 || exponent > 9) return std::string(text);
  const auto fixed = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, fixed.ptr);
}

//! At most 200 characters of an echoed input value, the cut said ("... (900000 characters)").
[[nodiscard]] inline std::string echoText(std::string_view text) {
  constexpr std::size_t kMaxEcho = 200;
  if (text.size() <= kMaxEcho) return std::string(text);
  return std::string(text.substr(0, kMaxEcho)) + "... (" + std::to_string(text.size()) + " characters)";
}

}  // namespace srpgnc::sim
