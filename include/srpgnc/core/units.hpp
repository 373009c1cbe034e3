#pragma once
//! Unit conversions at the edges (docs/conventions.md: SI inside, units in the names outside, converted
//! once by named functions). Every YAML key, CSV column and CLI option with a non-SI unit goes
//! through one of these.
#include "srpgnc/core/constants.hpp"

namespace srpgnc {

inline constexpr double kMetresPerKilometre = 1000.0;
inline constexpr double kSecondsPerHour = 3600.0;
inline constexpr double kMetresPerMillimetre = 1e-3;

[[nodiscard]] constexpr double kmToM(double km) noexcept { return km * kMetresPerKilometre; }
[[nodiscard]] constexpr double mToKm(double m) noexcept { return m / kMetresPerKilometre; }
[[nodiscard]] constexpr double hoursToSeconds(double h) noexcept { return h * kSecondsPerHour; }
[[nodiscard]] constexpr double secondsToHours(double s) noexcept { return s / kSecondsPerHour; }
[[nodiscard]] constexpr double daysToSeconds(double d) noexcept { return d * kSecondsPerDay; }
[[nodiscard]] constexpr double secondsToDays(double s) noexcept { return s / kSecondsPerDay; }
[[nodiscard]] constexpr double degToRad(double deg) noexcept { return deg * kDegToRad; }
[[nodiscard]] constexpr double radToDeg(double rad) noexcept { return rad / kDegToRad; }
[[nodiscard]] constexpr double mmpsToMps(double mmps) noexcept { return mmps * kMetresPerMillimetre; }
[[nodiscard]] constexpr double metresToAu(double m) noexcept { return m / kAstronomicalUnit; }
[[nodiscard]] constexpr double auToMetres(double au) noexcept { return au * kAstronomicalUnit; }

}  // namespace srpgnc
