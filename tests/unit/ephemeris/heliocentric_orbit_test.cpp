// Oracles: two-body invariants (energy, angular momentum, period), the elements -> Cartesian map
// of srpgnc::orbit (an independent code path through true anomaly), h = d^2 fdot, and the
// Horizons perihelion distance q = a(1 - e) of the staged Bennu elements.
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "bennu_fixture.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::ephemeris;

using test::bennuHorizons2011;

TEST(HeliocentricOrbit, StateMatchesElementMapAndInvariants) {
  HeliocentricOrbit orbit;
  ASSERT_TRUE(orbit.configure(bennuHorizons2011()).ok());
  const HeliocentricElements& el = orbit.elements();
  HeliocentricState s0;
  orbit.evaluate(el.epoch, s0);
  // Independent path: true anomaly from Kepler, then orbit::cartesianFromElements.
  const double f0 = trueAnomalyFromEccentric(eccentricAnomalyFromMean(el.meanAnomaly, el.e), el.e);
  orbit::OrbitalElements oe{el.a, el.e, el.i, el.omega, el.raan, f0, 0.0};
  Vec3 r, v;
  ASSERT_EQ(orbit::cartesianFromElements(oe, el.muSun, r, v), Status::kOk);
  EXPECT_TRUE(test::nearMixed(s0.r_AO_N, r, 1e-3, 1e-14));
  EXPECT_TRUE(test::nearMixed(s0.v_AO_N, v, 1e-9, 1e-14));

  const double energy0 = 0.5 * s0.v_AO_N.squaredNorm() - el.muSun / s0.d;
  const Vec3 h0 = s0.r_AO_N.cross(s0.v_AO_N);
  for (double days : {1.0, 100.0, 5114.0}) {
    HeliocentricState s;
    orbit.evaluate(el.epoch.plusSeconds(days * kSecondsPerDay), s);
    EXPECT_TRUE(test::nearMixed(0.5 * s.v_AO_N.squaredNorm() - el.muSun / s.d, energy0, 0.0, 1e-13));
    EXPECT_TRUE(test::nearMixed(s.r_AO_N.cross(s.v_AO_N), h0, 0.0, 1e-13));
    EXPECT_TRUE(test::nearMixed(s.d * s.d * s.fdot, h0.norm(), 0.0, 1e-13));
  }
  // One period later the state repeats.
  HeliocentricState sT;
  orbit.evaluate(el.epoch.plusSeconds(kTwoPi / orbit.meanMotion()), sT);
  EXPECT_TRUE(test::nearMixed(sT.r_AO_N, s0.r_AO_N, 1.0, 1e-12));
}

TEST(HeliocentricOrbit, PerihelionDistanceMatchesHorizonsQ) {
  HeliocentricOrbit orbit;
  ASSERT_TRUE(orbit.configure(bennuHorizons2011()).ok());
  // Horizons TP = JD 2455439.14194087, QR = 0.8968944004459729 au.
  HeliocentricState s;
  orbit.evaluate(time::Epoch::fromJulianDate(2455439.14194087), s);
  EXPECT_NEAR(s.d / kAstronomicalUnit, 0.8968944004459729, 2e-9);
  EXPECT_NEAR(s.f, 0.0, 1e-6);
}

TEST(HeliocentricOrbit, BennuAtPaperEpoch) {
  // docs/design.md §3: two-body propagation of the 2011 Horizons elements gives d = 0.8971 au at
  // 2025-01-01T00:00 TDB (3 deg before perihelion).
  HeliocentricOrbit orbit;
  ASSERT_TRUE(orbit.configure(bennuHorizons2011()).ok());
  HeliocentricState s;
  orbit.evaluate(time::Epoch::fromJulianDate(2460676.5), s);
  EXPECT_NEAR(s.d / kAstronomicalUnit, 0.8971, 0.00005);
  EXPECT_LT(s.f, 0.0);
  EXPECT_GT(s.f, -5.0 * kDegToRad);
}

TEST(HeliocentricOrbit, RejectsInvalidElements) {
  HeliocentricOrbit orbit;
  HeliocentricElements el = bennuHorizons2011();
  el.a = -1.0;
  ParamStatus st = orbit.configure(el);
  EXPECT_EQ(st.status, Status::kInvalidParameter);
  EXPECT_STREQ(st.field, "a");
  el = bennuHorizons2011();
  el.e = 1.0;
  st = orbit.configure(el);
  EXPECT_STREQ(st.field, "e");
  el = bennuHorizons2011();
  el.i = std::nan("");
  EXPECT_EQ(orbit.configure(el).status, Status::kNonFinite);
  el = bennuHorizons2011();
  el.muSun = 0.0;
  EXPECT_STREQ(orbit.configure(el).field, "mu_sun");
}
