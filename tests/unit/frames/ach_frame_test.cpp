// Oracles: the definition of ACH (docs/design.md §1: x = Sun->asteroid, z = orbit normal), DCM
// properties (orthonormal, det = +1), and central finite differences of the DCM for the
// angular velocity (dC/dt = -[omega x] C with omega in the target frame).
#include <gtest/gtest.h>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/frames/rotations.hpp"
#include "bennu_fixture.hpp"
#include "test_support.hpp"

using namespace srpgnc;

namespace {
ephemeris::HeliocentricOrbit bennuOrbit() { return test::bennuHeliocentricOrbit(); }
frames::AchFrame achAt(const ephemeris::HeliocentricOrbit& orbit, time::Epoch t) {
  ephemeris::HeliocentricState s;
  orbit.evaluate(t, s);
  return frames::AchFrame::fromHeliocentricState(s);
}
}  // namespace

TEST(Rotations, ElementaryRotationsAreProperAndCompose) {
  for (double a : {-2.0, 0.3, 1.7}) {
    for (const Mat3& m : {frames::rot1(a), frames::rot2(a), frames::rot3(a)}) {
      EXPECT_LT((m * m.transpose() - Mat3::Identity()).norm(), 1e-15);
      EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
    }
    EXPECT_LT((frames::rot3(a) * frames::rot3(0.4) - frames::rot3(a + 0.4)).norm(), 1e-15);
  }
  // Passive convention: rotating the frame by +90 deg about z sees the old x axis at -y.
  EXPECT_TRUE(test::nearMixed(frames::rot3(0.5 * kPi) * Vec3::UnitX(), -Vec3::UnitY(), 1e-15, 0.0));
}

TEST(AchFrame, AxesFollowTheDefinition) {
  const auto orbit = bennuOrbit();
  for (double day : {0.0, 50.0, 5114.0}) {
    const time::Epoch t = orbit.elements().epoch.plusSeconds(day * kSecondsPerDay);
    ephemeris::HeliocentricState s;
    orbit.evaluate(t, s);
    const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(s);
    const Mat3& c = ach.dcm_ACH_N;
    EXPECT_LT((c * c.transpose() - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(c.determinant(), 1.0, 1e-14);
    // x_ACH is the Sun -> asteroid direction: the asteroid sits on +x at distance d.
    EXPECT_TRUE(test::nearMixed(c * s.r_AO_N, Vec3(s.d, 0.0, 0.0), 1e-3, 1e-14));
    // z_ACH is along the heliocentric angular momentum: the velocity has no z component.
    EXPECT_NEAR((c * s.v_AO_N).z(), 0.0, 1e-9);
    EXPECT_GT((c * s.v_AO_N).y(), 0.0);
    // Round trip N -> ACH -> N.
    const Vec3 w(1.0, -2.0, 3.0);
    EXPECT_TRUE(test::nearMixed(c.transpose() * (c * w), w, 1e-14, 0.0));
  }
}

TEST(AchFrame, AngularVelocityMatchesFiniteDifferenceOfTheDcm) {
  const auto orbit = bennuOrbit();
  const time::Epoch t = time::Epoch::fromJulianDate(2460676.5);
  const double h = 600.0;  // [s] central-difference step: error ~ (fdot h)^2 ~ 1e-12
  const frames::AchFrame a0 = achAt(orbit, t);
  const Mat3 dC = (achAt(orbit, t.plusSeconds(h)).dcm_ACH_N - achAt(orbit, t.plusSeconds(-h)).dcm_ACH_N) / (2 * h);
  // dC_ACH_N/dt = -[w_ACH x] C_ACH_N, with w in ACH axes.
  const Mat3 skew = -dC * a0.dcm_ACH_N.transpose();
  const Vec3 omega_ACH(skew(2, 1), skew(0, 2), skew(1, 0));
  EXPECT_TRUE(test::nearMixed(a0.dcm_ACH_N * a0.omega_ACH_N_N, omega_ACH, 0.0, 1e-8));
  EXPECT_TRUE(test::nearMixed(a0.dcm_ACH_N * a0.omega_ACH_N_N, Vec3(0, 0, a0.omega_ACH_N_N.norm()), 1e-20, 1e-12));
}
