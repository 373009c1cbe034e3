// Oracles: round trips Cartesian -> elements -> Cartesian over random orbits; the conservation
// laws behind the elements (vis-viva, |h| = sqrt(mu p)); the stationkeeping initial state of
// docs/design.md §7, whose elements about the centre an independent implementation gives as
// a = 2.707 km, e = 0.3107, i = 1.4807 rad; and limiting cases for each singular class.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::orbit;

//! Round-trip tolerance: 1e-12 relative (a few thousand ulp through the trigonometry).
constexpr double kRoundTripRel = 1e-12;

namespace {
//! Random elliptic elements: a in [300, 10300] m, e in [1e-4, 0.95], i in (0, pi), angles uniform.
OrbitalElements drawElements(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OrbitalElements el;
  el.a = 300.0 + 1e4 * u(rng);
  el.e = 1e-4 + 0.95 * u(rng);
  el.i = 1e-3 + (kPi - 2e-3) * u(rng);
  el.omega = kTwoPi * u(rng) - kPi;
  el.raan = kTwoPi * u(rng) - kPi;
  el.f = kTwoPi * u(rng) - kPi;
  return el;
}
}  // namespace

TEST(Elements, CartesianRoundTripOverRandomOrbits) {
  std::mt19937 rng(test::testSeed());
  const double mu = 4.0;
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const OrbitalElements el = drawElements(rng);
    Vec3 r, v;
    ASSERT_EQ(cartesianFromElements(el, mu, r, v), Status::kOk);
    OrbitalElements back;
    ASSERT_EQ(elementsFromCartesian(r, v, mu, back), Status::kOk);
    Vec3 r2, v2;
    ASSERT_EQ(cartesianFromElements(back, mu, r2, v2), Status::kOk);
    const double err = std::max((r2 - r).norm() / r.norm(), (v2 - v).norm() / v.norm());
    worst = std::max(worst, err);
    ASSERT_LT(err, kRoundTripRel) << "orbit " << k;
    EXPECT_TRUE(test::nearMixed(back.a, el.a, 0.0, 1e-11));
    EXPECT_TRUE(test::nearMixed(back.e, el.e, 1e-12, 1e-10));
    EXPECT_NEAR(back.i, el.i, 1e-11);
  }
  std::printf("worst Cartesian round-trip relative error %.3e\n", worst);
}

TEST(Elements, VisVivaAndAngularMomentum) {
  const double mu = 4.0;
  const Vec3 r(1500.0, -400.0, 900.0), v(0.01, 0.04, -0.02);
  OrbitalElements el;
  ASSERT_EQ(elementsFromCartesian(r, v, mu, el), Status::kOk);
  EXPECT_TRUE(test::nearMixed(el.a, 1.0 / (2.0 / r.norm() - v.squaredNorm() / mu), 0.0, 1e-13));
  EXPECT_TRUE(test::nearMixed(std::sqrt(mu * el.p), r.cross(v).norm(), 0.0, 1e-14));
  EXPECT_TRUE(test::nearMixed(el.p / (1.0 + el.e * std::cos(el.f)), r.norm(), 0.0, 1e-13));
}

TEST(Elements, StationkeepingInitialStateAboutTheCentre) {
  // Reference orbit about the shifted origin: a = 2 km, e = 0.0707, x_offset = 168 m (docs/design.md
  // §7; Eq. 22 gives 167.8 m with g0 = 7.651e-8 and 168.0 m with the paper's 7.661e-8, and the
  // quoted i = 1.4807 needs 167.9-168.0 m since i = atan2(a(1-e), x_offset) here); periapsis at
  // -a(1-e) z_ACH, +5 mm/s along y_ACH.
  const double mu = 4.0, a = 2000.0, e = 0.0707, xOffset = 168.0;
  const double vp = std::sqrt(mu * (1.0 + e) / (a * (1.0 - e)));
  const Vec3 r(xOffset, 0.0, -a * (1.0 - e));
  const Vec3 v(0.0, vp + 0.005, 0.0);
  OrbitalElements el;
  ASSERT_EQ(elementsFromCartesian(r, v, mu, el), Status::kOk);
  EXPECT_NEAR(el.a, 2707.0, 0.5);
  EXPECT_NEAR(el.e, 0.3107, 0.00005);
  EXPECT_NEAR(el.i, 1.4807, 0.00005);
  // Periapsis on the -z side: omega = -pi/2 (the paper's +pi/2 is a sign slip, docs/design.md §7).
  EXPECT_NEAR(el.omega, -0.5 * kPi, 1e-9);
  EXPECT_NEAR(el.raan, 0.5 * kPi, 1e-12);
  // About the shifted origin the reference itself is recovered.
  OrbitalElements ref;
  ASSERT_EQ(elementsFromCartesian(r - Vec3(xOffset, 0, 0), Vec3(0, vp, 0), mu, ref), Status::kOk);
  EXPECT_NEAR(ref.a, a, 1e-9);
  EXPECT_NEAR(ref.e, e, 1e-12);
  EXPECT_NEAR(ref.i, 0.5 * kPi, 1e-12);
  EXPECT_NEAR(ref.omega, -0.5 * kPi, 1e-12);
  EXPECT_NEAR(ref.f, 0.0, 1e-12);
}

TEST(Elements, SingularCasesAreReportedNotNaN) {
  const double mu = 4.0;
  const double vc = std::sqrt(mu / 1000.0);
  struct Case {
    Vec3 r, v;
    Status expected;
  };
  const Case cases[] = {
      {Vec3(1000, 0, 0), Vec3(0, 0, vc), Status::kNearCircular},
      {Vec3(1000, 0, 0), Vec3(0, 1.1 * vc, 0), Status::kNearEquatorial},
      {Vec3(1000, 0, 0), Vec3(0, vc, 0), Status::kNearCircularEquatorial},
      {Vec3(1000, 0, 0), Vec3(0, 1.2 * vc, -0.1 * vc), Status::kOk},
      {Vec3(1000, 0, 0), Vec3(0, std::sqrt(2.0) * vc, 0.0), Status::kParabolic},
      {Vec3(1000, 0, 0), Vec3(0, 2.0 * vc, 0.3 * vc), Status::kHyperbolic},
      {Vec3(1000, 0, 0), Vec3(0.1, 0, 0), Status::kNonFinite},  // rectilinear
      {Vec3(NAN, 0, 0), Vec3(0, vc, 0), Status::kNonFinite},
      {Vec3(1000, 0, 0), Vec3(0, INFINITY, 0), Status::kNonFinite},
  };
  for (const Case& c : cases) {
    OrbitalElements el;
    EXPECT_EQ(elementsFromCartesian(c.r, c.v, mu, el), c.expected) << toString(c.expected);
    for (double x : {el.a, el.e, el.i, el.omega, el.raan, el.f, el.p}) EXPECT_TRUE(std::isfinite(x));
  }
  // Circular: f carries the argument of latitude so the position is still reproduced.
  OrbitalElements el;
  ASSERT_EQ(elementsFromCartesian(Vec3(0, 1000, 0), Vec3(0, 0, vc), mu, el), Status::kNearCircular);
  Vec3 r, v;
  ASSERT_EQ(cartesianFromElements(el, mu, r, v), Status::kOk);
  EXPECT_TRUE(test::nearMixed(r, Vec3(0, 1000, 0), 1e-9, 0.0));
  EXPECT_TRUE(test::nearMixed(v, Vec3(0, 0, vc), 1e-12, 0.0));
}

TEST(Elements, CartesianFromInvalidElements) {
  Vec3 r, v;
  OrbitalElements el{2000.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.0};
  el.a = -5.0;
  EXPECT_EQ(cartesianFromElements(el, 4.0, r, v), Status::kInvalidParameter);
  el = OrbitalElements{2000.0, 1.5, 1.0, 0.0, 0.0, 3.0, 0.0};  // beyond the asymptote
  EXPECT_EQ(cartesianFromElements(el, 4.0, r, v), Status::kInvalidParameter);
  el = OrbitalElements{2000.0, NAN, 1.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(cartesianFromElements(el, 4.0, r, v), Status::kNonFinite);
  EXPECT_TRUE(r.allFinite() && v.allFinite());
}

// Oracle: std::cos and std::sin of the angles elementsFromCartesian returns (elementTrig), for
// the cosines and sines it forms from the vectors, over random orbits and the singular classes
// (circular: theta = f = u; equatorial: raan = 0).
TEST(Elements, TrigFromTheVectorsMatchesTheAngles) {
  std::mt19937 rng(test::testSeed());
  const double mu = 4.0;
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    OrbitalElements el = drawElements(rng);
    if (k % 10 == 0) el.e = 0.0;  // circular
    if (k % 10 == 1) el.i = 0.0;  // equatorial
    Vec3 r, v;
    ASSERT_EQ(cartesianFromElements(el, mu, r, v), Status::kOk);
    OrbitalElements back;
    ElementTrig trig;
    (void)elementsFromCartesian(r, v, mu, back, &trig);
    const ElementTrig ref = elementTrig(back);
    const double got[] = {trig.cosI,     trig.sinI,     trig.cosRaan, trig.sinRaan,
                          trig.cosTheta, trig.sinTheta, trig.cosF,    trig.sinF};
    const double want[] = {ref.cosI,     ref.sinI,     ref.cosRaan, ref.sinRaan,
                           ref.cosTheta, ref.sinTheta, ref.cosF,    ref.sinF};
    for (int j = 0; j < 8; ++j) {
      worst = std::max(worst, std::abs(got[j] - want[j]));
      ASSERT_NEAR(got[j], want[j], 1e-13) << "orbit " << k << " value " << j;
    }
    // The Gauss matrix from either set (the controller's path and the elements' own).
    Mat53 fromTrig, fromAngles;
    const Status st = gaussMatrixAch(back, trig, mu, fromTrig);
    ASSERT_EQ(st, gaussMatrixAch(back, mu, fromAngles));
    if (st == Status::kOk) {
      ASSERT_LE((fromTrig - fromAngles).norm(), 1e-12 * fromAngles.norm()) << "orbit " << k;
    }
  }
  RecordProperty("worst_abs", std::to_string(worst));
}
