#pragma once
//! One table per enum maps its values to the stable names used in YAML, CSV and JSON, both
//! ways (printing and parsing read the same table). constexpr, no allocation.
#include <array>
#include <cstddef>
#include <string_view>

namespace srpgnc {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

//! The name of `value` in `table`, or "unknown" when the table lacks it.
template <class E, std::size_t N>
[[nodiscard]] constexpr const char* nameOf(const std::array<EnumName<E>, N>& table, E value) noexcept {
  for (const EnumName<E>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "unknown";
}

//! Parse `name`: true and `out` set when the table holds it.
template <class E, std::size_t N>
[[nodiscard]] constexpr bool valueOf(const std::array<EnumName<E>, N>& table, std::string_view name, E& out) noexcept {
  for (const EnumName<E>& entry : table) {
    if (name == entry.name) {
      out = entry.value;
      return true;
    }
  }
  return false;
}

}  // namespace srpgnc
