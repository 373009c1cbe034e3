#pragma once
// Bennu's heliocentric orbit from the JPL Horizons elements staged in
// $SRPGNC_SHARED_DIR/data/bennu/bennu_heliocentric_elements.txt (epoch JD 2455562.5 TDB, ecliptic J2000),
// shared by the tests that need a real ephemeris without reading files.
#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"

namespace srpgnc::test {

inline ephemeris::HeliocentricElements bennuHorizons2011() {
  ephemeris::HeliocentricElements el;
  el.epoch = time::Epoch::fromJulianDate(2455562.5);
  el.a = 1.1263910258948120 * kAstronomicalUnit;
  el.e = 0.2037450762416414;
  el.i = 6.0349437702479403 * kDegToRad;
  el.raan = 2.060866195696420 * kDegToRad;
  el.omega = 66.22306084084298 * kDegToRad;
  el.meanAnomaly = 101.7039520024729 * kDegToRad;
  return el;
}

inline ephemeris::HeliocentricOrbit bennuHeliocentricOrbit() {
  ephemeris::HeliocentricOrbit orbit;
  (void)orbit.configure(bennuHorizons2011());
  return orbit;
}

}  // namespace srpgnc::test
