#pragma once
//! Compile-time capacities of the fixed-allocation library (docs/conventions.md: one header).

namespace srpgnc {

//! Maximum spherical-harmonic degree and order of the gravity field (paper Table 1: 16x16).
inline constexpr int kMaxGravityDegree = 16;
//! Number of controlled orbital elements (a, e, i, omega, raan).
inline constexpr int kNumControlledElements = 5;
//! Maximum number of iterations of the Kepler equation solver.
inline constexpr int kKeplerMaxIterations = 12;

}  // namespace srpgnc
