#pragma once
// Bennu's heliocentric orbit (JPL Horizons, epoch 2011-01-01 TDB, ecliptic J2000) and the
// OSIRIS-REx-like spacecraft of the paper's Table 2, as a flight program would hard-code them.
#include "srpgnc/srpgnc.hpp"

namespace example {

inline srpgnc::ephemeris::HeliocentricElements bennuOrbit() {
  using namespace srpgnc;
  ephemeris::HeliocentricElements el;
  el.epoch = time::Epoch::fromJulianDate(2455562.5);
  el.a = 1.1263910258948120 * kAstronomicalUnit;
  el.e = 0.2037450762416414;
  el.i = degToRad(6.0349437702479403);
  el.raan = degToRad(2.060866195696420);
  el.omega = degToRad(66.22306084084298);
  el.meanAnomaly = degToRad(101.7039520024729);
  return el;
}

inline constexpr double kBennuMu = 4.0;  // [m^3/s^2] paper Table 1

inline srpgnc::srp::OpticalSrpParams osirisRex() {
  return {1.0 / 74.0, 0.5, 2.0 / 3.0, 0.5, 0.5, srpgnc::kLambertianCoefficient};  // Table 2
}

inline srpgnc::time::Epoch paperEpoch() { return srpgnc::time::Epoch::fromJulianDate(2460676.5); }  // 2025-01-01 TDB

}  // namespace example
