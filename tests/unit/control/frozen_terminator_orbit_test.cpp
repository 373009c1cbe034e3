// Oracle: the paper's Table 4 and the 2 km reference orbit (e_r = 0.0707, x_offset ~ 168 m),
// reproduced to the printed digits by the paper-matching form of Eq. 21 (docs/design.md §5), and the
// printed form's 2.1 % offset.
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/srp/optical_srp.hpp"

using namespace srpgnc;
using namespace srpgnc::control;

namespace {
FrozenOrbitParams bennuDesign(double aKm, double sigma, FrozenEccentricityForm form) {
  srp::OpticalSrp srp;
  EXPECT_TRUE(srp.configure({sigma, 0.5, 2.0 / 3.0, 0.8, 0.8, kLambertianCoefficient}).ok());
  FrozenOrbitParams p;
  p.a = aKm * 1000.0;
  p.sunDistance = 0.897115 * kAstronomicalUnit;  // srpgnc ephemeris at 2025-01-01 TDB
  p.g0 = srp.g0(p.sunDistance);
  p.coefficientSum = srp.coefficients().sum();
  p.mu = 4.0;
  p.aSb = 1.1263910258948120 * kAstronomicalUnit;
  p.eSb = 0.2037450762416414;
  p.form = form;
  return p;
}
double designedE(double aKm, double sigma, FrozenEccentricityForm form) {
  FrozenOrbitDesign d;
  EXPECT_TRUE(FrozenTerminatorOrbit::design(bennuDesign(aKm, sigma, form), d).ok());
  return d.elements.e;
}
}  // namespace

TEST(FrozenTerminatorOrbit, ReproducesTable4AndTheReferenceOrbit) {
  const auto form = FrozenEccentricityForm::kPaperMatching;
  struct Row {
    double aKm, sigma, printed;
  };
  const Row rows[] = {{1.5, 1.0 / 74.0, 0.0815},
                      {1.0, 1.0 / 74.0, 0.0997},
                      {1.5, 1.0 / 31.0, 0.0342},
                      {1.0, 1.0 / 31.0, 0.0419},
                      {2.0, 1.0 / 74.0, 0.0707}};
  for (const Row& r : rows) {
    const double e = designedE(r.aKm, r.sigma, form);
    std::printf("a = %.1f km sigma = 1/%.0f: e_r = %.5f (paper %.4f)\n", r.aKm, 1.0 / r.sigma, e, r.printed);
    EXPECT_NEAR(e, r.printed, 0.00005) << r.aKm << " km";  // the printed digits
  }
}

TEST(FrozenTerminatorOrbit, PrintedFormIsTwoPercentLower) {
  for (double aKm : {1.0, 1.5, 2.0}) {
    const double matching = designedE(aKm, 1.0 / 74.0, FrozenEccentricityForm::kPaperMatching);
    const double printed = designedE(aKm, 1.0 / 74.0, FrozenEccentricityForm::kPrinted);
    EXPECT_NEAR(1.0 - printed / matching, 0.021, 0.001) << aKm;
  }
}

TEST(FrozenTerminatorOrbit, OffsetAndGeometryAtTwoKilometres) {
  FrozenOrbitDesign d;
  ASSERT_TRUE(
      FrozenTerminatorOrbit::design(bennuDesign(2.0, 1.0 / 74.0, FrozenEccentricityForm::kPaperMatching), d).ok());
  EXPECT_NEAR(d.xOffset, 168.0, 1.0);
  EXPECT_DOUBLE_EQ(d.elements.i, 0.5 * kPi);
  EXPECT_DOUBLE_EQ(d.elements.omega, -0.5 * kPi);
  EXPECT_DOUBLE_EQ(d.elements.raan, 0.5 * kPi);
  // Eq. 22 against published numbers instead of the same formula: the paper's stationkeeping
  // state (reference periapsis + 5 mm/s along y_ACH) has, about the body centre, a = 2.707 km,
  // e = 0.3107, i = 1.4807 rad (docs/design.md §7, independent implementation; paper: 2.71, 0.311);
  // the periapsis sits x_offset from the centre, so these hold only with the right x_offset.
  const FrozenOrbitParams p = bennuDesign(2.0, 1.0 / 74.0, FrozenEccentricityForm::kPaperMatching);
  const double xOffset = FrozenTerminatorOrbit::xOffset(2000.0, 0.0707, p.g0, p.coefficientSum, 4.0);
  Vec3 r, v;
  ASSERT_EQ(orbit::cartesianFromElements(FrozenTerminatorOrbit::terminatorElements(2000.0, 0.0707), 4.0, r, v),
            Status::kOk);
  orbit::OrbitalElements centre;
  ASSERT_EQ(orbit::elementsFromCartesian(r + Vec3(xOffset, 0.0, 0.0), v + Vec3(0.0, 0.005, 0.0), 4.0, centre),
            Status::kOk);
  EXPECT_NEAR(centre.a, 2707.0, 0.5);
  EXPECT_NEAR(centre.e, 0.3107, 5e-5);
  EXPECT_NEAR(centre.i, 1.4807, 1e-4);  // printed to 4 digits; our g0 is 0.14 % low (docs/design.md §3): 1.48078
  // Scaling of Eq. 22 (limiting behaviour, not the formula): x_offset is linear in g0 and in
  // C1 + C2 + C3, inversely proportional to mu, and vanishes without SRP.
  EXPECT_NEAR(FrozenTerminatorOrbit::xOffset(2000.0, 0.0707, 2.0 * p.g0, p.coefficientSum, 4.0), 2.0 * xOffset,
              1e-12 * xOffset);
  EXPECT_NEAR(FrozenTerminatorOrbit::xOffset(2000.0, 0.0707, p.g0, p.coefficientSum, 8.0), 0.5 * xOffset,
              1e-12 * xOffset);
  EXPECT_EQ(FrozenTerminatorOrbit::xOffset(2000.0, 0.0707, 0.0, p.coefficientSum, 4.0), 0.0);
  // The design is independent of the epoch: g0 d^2 is constant.
  FrozenOrbitParams far = p;
  far.sunDistance *= 1.2;
  far.g0 /= 1.44;
  FrozenOrbitDesign d2;
  ASSERT_TRUE(FrozenTerminatorOrbit::design(far, d2).ok());
  EXPECT_NEAR(d2.elements.e, d.elements.e, 1e-14);
}

TEST(FrozenTerminatorOrbit, RejectsBadInput) {
  FrozenOrbitParams p = bennuDesign(2.0, 1.0 / 74.0, FrozenEccentricityForm::kPaperMatching);
  FrozenOrbitDesign d;
  p.a = -1.0;
  EXPECT_STREQ(FrozenTerminatorOrbit::design(p, d).field, "a");
  p = bennuDesign(2.0, 1.0 / 74.0, FrozenEccentricityForm::kPaperMatching);
  p.eSb = 1.0;
  EXPECT_STREQ(FrozenTerminatorOrbit::design(p, d).field, "e_sb");
  p.eSb = 0.2;
  p.mu = NAN;
  EXPECT_EQ(FrozenTerminatorOrbit::design(p, d).status, Status::kNonFinite);
}
