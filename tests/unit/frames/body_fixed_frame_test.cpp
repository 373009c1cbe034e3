// Oracles: the IAU pole convention (the pole's RA/Dec recovered from the DCM after undoing the
// obliquity rotation), Bennu's known obliquity to its orbit (177.5 deg, shared/data/README.md),
// the spin angle definition W = W0 + rate t, and the limiting case that a point-mass field is
// the same whatever the spin (docs/design.md §1).
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/frames/rotations.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "test_support.hpp"

using namespace srpgnc;

namespace {
frames::BodyRotationParams bennuPole(double spinRate) {
  frames::BodyRotationParams p;
  p.pole = frames::PoleModel::kIauRaDec;
  p.poleRa = 85.46097 * kDegToRad;
  p.poleDec = -60.35860 * kDegToRad;
  p.primeMeridianAngle = 140.68835 * kDegToRad;
  p.referenceEpoch = time::Epoch{0.0};
  p.spinRate = spinRate;
  return p;
}
}  // namespace

TEST(BodyFixedFrame, IauPoleRecoversRightAscensionAndDeclination) {
  frames::BodyFixedFrame frame;
  ASSERT_TRUE(frame.configure(bennuPole(kTwoPi / (4.29 * 3600.0))).ok());
  const Vec3 pole_EQ = frames::rot1(-kObliquityJ2000) * frame.pole_N();
  EXPECT_NEAR(std::atan2(pole_EQ.y(), pole_EQ.x()), 85.46097 * kDegToRad, 1e-12);
  EXPECT_NEAR(std::asin(pole_EQ.z()), -60.35860 * kDegToRad, 1e-12);
  // The body z axis is the pole at every epoch.
  for (double t : {0.0, 1e5, 7.9e8}) {
    const Mat3 c = frame.dcm_ACAF_N(time::Epoch{t});
    EXPECT_TRUE(test::nearMixed(c * frame.pole_N(), Vec3::UnitZ(), 1e-14, 0.0));
    EXPECT_NEAR(c.determinant(), 1.0, 1e-14);
    EXPECT_LT((c * c.transpose() - Mat3::Identity()).norm(), 1e-14);
  }
}

TEST(BodyFixedFrame, BennuObliquityToItsOrbitIsRetrograde) {
  frames::BodyFixedFrame frame;
  ASSERT_TRUE(frame.configure(bennuPole(1e-4)).ok());
  // Orbit normal of the Horizons elements in ecliptic J2000.
  const double i = 6.0349437702479403 * kDegToRad, raan = 2.060866195696420 * kDegToRad;
  const Vec3 normal(std::sin(raan) * std::sin(i), -std::cos(raan) * std::sin(i), std::cos(i));
  EXPECT_NEAR(std::acos(normal.dot(frame.pole_N())) / kDegToRad, 177.54, 0.01);
}

TEST(BodyFixedFrame, SpinAngleIsExactAtEveryCall) {
  const double rate = kTwoPi / (4.29 * 3600.0);
  frames::BodyFixedFrame frame;
  ASSERT_TRUE(frame.configure(bennuPole(rate)).ok());
  const Mat3 c0 = frame.dcm_ACAF_N(time::Epoch{0.0});
  for (double t : {1.0, 3600.0, 35.0 * 86400.0, 25.0 * 365.25 * 86400.0}) {
    const Mat3 expected = frames::rot3(rate * t) * c0;  // rotation about the body z axis
    EXPECT_LT((frame.dcm_ACAF_N(time::Epoch{t}) - expected).norm(), 1e-9) << "t = " << t;
  }
  // One full period brings the frame back.
  EXPECT_LT((frame.dcm_ACAF_N(time::Epoch{4.29 * 3600.0}) - c0).norm(), 1e-12);
}

TEST(BodyFixedFrame, AchPoleModels) {
  frames::BodyRotationParams p = bennuPole(1e-4);
  p.dcm_ACH_N_reference = frames::rot3(0.3) * frames::rot1(0.1);
  p.pole = frames::PoleModel::kAlongAchZ;
  frames::BodyFixedFrame frame;
  ASSERT_TRUE(frame.configure(p).ok());
  EXPECT_TRUE(test::nearMixed(frame.pole_N(), p.dcm_ACH_N_reference.row(2).transpose(), 1e-15, 0.0));
  p.pole = frames::PoleModel::kAlongMinusAchZ;
  ASSERT_TRUE(frame.configure(p).ok());
  EXPECT_TRUE(test::nearMixed(frame.pole_N(), -p.dcm_ACH_N_reference.row(2).transpose(), 1e-15, 0.0));
}

TEST(BodyFixedFrame, ZonalFieldThroughAcafMatchesTheClosedFormAboutThePole) {
  // Oracle: the J2 closed form a = -mu r/r^3 - (3/2) J2 mu R^2/r^5 [(1 - 5 (p.r)^2/r^2) r + 2 (p.r) p]
  // with the pole p built here from RA/Dec (equatorial J2000) and the obliquity, independently
  // of BodyFixedFrame: a field that depends on the pole (unlike a point mass) evaluated through
  // dcm_ACAF_N, at several spin rates and epochs (a zonal field must not see the spin angle).
  const double mu = 4.0, radius = 290.0, c20 = -0.0192;  // fully normalized C20
  const double j2 = -c20 * std::sqrt(5.0);
  gravity::ShCoefficients<2> k;
  k.mu = mu;
  k.radius = radius;
  k.degree = 2;
  k.c(0, 0) = 1.0;
  k.c(2, 0) = c20;
  gravity::ShGravity<2> field;
  ASSERT_TRUE(field.configure(k).ok());
  const frames::BodyRotationParams pole = bennuPole(0.0);
  const Vec3 pEq(std::cos(pole.poleDec) * std::cos(pole.poleRa), std::cos(pole.poleDec) * std::sin(pole.poleRa),
                 std::sin(pole.poleDec));
  // Equatorial -> ecliptic J2000: a rotation by the obliquity about x.
  const double ce = std::cos(kObliquityJ2000), se = std::sin(kObliquityJ2000);
  const Vec3 p(pEq.x(), ce * pEq.y() + se * pEq.z(), -se * pEq.y() + ce * pEq.z());
  const Vec3 r_N(1200.0, -800.0, 1500.0);
  const double rn = r_N.norm(), pr = p.dot(r_N);
  const Vec3 closed = -mu * r_N / std::pow(rn, 3) - 1.5 * j2 * mu * radius * radius / std::pow(rn, 5) *
                                                        ((1.0 - 5.0 * pr * pr / (rn * rn)) * r_N + 2.0 * pr * p);
  for (double rate : {0.0, 1e-4, 4.07e-4, -2e-3}) {
    frames::BodyFixedFrame frame;
    ASSERT_TRUE(frame.configure(bennuPole(rate)).ok());
    for (double t : {0.0, 12345.6, 8.6e6}) {
      const Mat3 c = frame.dcm_ACAF_N(time::Epoch{t});
      Vec3 a_ACAF;
      ASSERT_EQ(field.acceleration(c * r_N, a_ACAF), Status::kOk);
      EXPECT_TRUE(test::nearMixed(Vec3(c.transpose() * a_ACAF), closed, 0.0, 1e-13)) << "rate " << rate << " t " << t;
    }
  }
}

TEST(BodyFixedFrame, RejectsBadPoles) {
  frames::BodyFixedFrame frame;
  frames::BodyRotationParams p = bennuPole(1e-4);
  p.poleDec = 2.0;
  const ParamStatus st = frame.configure(p);
  EXPECT_EQ(st.status, Status::kInvalidParameter);
  EXPECT_STREQ(st.field, "pole_dec");
  p = bennuPole(std::nan(""));
  EXPECT_EQ(frame.configure(p).status, Status::kNonFinite);
}
