// Light from the body in the truth dynamics. Oracles: the point source's closed form (a Lambert
// sphere of p = 2A/3 and day-side equilibrium emission, written out here) acting on an absorbing
// plate as a = -sigma P E/E_sun cos(theta) s^ (s^ towards the body; Eq. 3 with C1 = C2 = 0,
// C3 = 1); near a polyhedral sphere at uniform temperature, the normal force on an absorbing
// plate facing it, sigma P 2 pi L (1 - cos^3 t)/3 (sin t = R/r), exact at any distance; the
// faceted spacecraft's response equal to the plate's for one facet.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "bennu_fixture.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"
#include "srpgnc/srp/body_light.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "polyhedron_truth.hpp"

using namespace srpgnc;
using namespace srpgnc::sim;

namespace {
constexpr double kLightMu = 4.0;  // [m^3/s^2]
constexpr double kLightBodyR = 245.0;
constexpr double kLightAlbedo = 0.2;

//! An absorbing plate (rho = 0, eps_f = eps_b: C1 = C2 = 0, C3 = 1) about a point mass.
SimConfig absorbingPlateConfig() {
  SimConfig c;
  c.epoch = time::Epoch::fromJulianDate(2460676.5);
  c.duration = 1000.0;
  c.body.mu = kLightMu;
  c.body.orbit = test::bennuHorizons2011();
  c.body.rotation.pole = frames::PoleModel::kAlongAchZ;
  c.body.rotation.spinRate = kTwoPi / hoursToSeconds(4.29);
  c.truth.srpParams = {1.0 / 74.0, 0.0, 0.0, 0.5, 0.5, kLambertianCoefficient};
  c.truth.solarTide = false;
  c.truth.bodyLight = BodyLightModel::kPoint;
  c.truth.bodyLightParams.radius = kLightBodyR;
  c.truth.bodyLightParams.bondAlbedo = kLightAlbedo;
  c.controller.alphaMax = degToRad(15.0);
  c.controller.mu = kLightMu;
  c.controller.srp = c.truth.srpParams;
  c.controller.reference = {2000.0, 0.01, 0.5, 0.0, 0.0, 0.0, 0.0};
  c.r0_ACH = Vec3(0.0, 2000.0, 0.0);
  c.v0_ACH = Vec3(0.0, 0.0, 0.04);
  c.events.impactRadius = 300.0;
  return c;
}
}  // namespace

TEST(BodyLightInTheTruth, PointSourceOnAnAbsorbingPlateIsTheClosedForm) {
  SimConfig c = absorbingPlateConfig();
  const TruthDynamics truth(c);
  SimConfig dark = c;
  dark.truth.bodyLight = BodyLightModel::kNone;
  const double t = 100.0;
  const TimeTerms& terms = truth.at(t);
  const Vec3 sun_N = -terms.sun.r_AO_N.normalized();
  const double pressure = srp::solarPressure(terms.sun.d);
  int checked = 0;
  for (const double phaseDeg : {10.0, 60.0, 90.0, 135.0}) {
    // A position at that phase angle, 1.5 km from the centre.
    const Vec3 across = sun_N.cross(Vec3::UnitZ()).normalized();
    const double ph = phaseDeg * kDegToRad;
    const Vec3 r_N = 1500.0 * (std::cos(ph) * sun_N + std::sin(ph) * across);
    const double r = r_N.norm(), scale = (kLightBodyR / r) * (kLightBodyR / r);
    const double ratio = (2.0 / 3.0) * kLightAlbedo * scale * srp::lambertPhase(ph) +
                         (2.0 / 3.0) * (1.0 - kLightAlbedo) * scale * srp::lambertPhase(ph);
    for (const double alpha : {0.0, 0.2}) {
      for (const double beta : {0.0, 1.0, 2.5}) {
        const Vec3 towards = -r_N / r;
        const Vec3 n_N = terms.dcm_ACH_N.transpose() * srp::panelNormalACH(alpha, beta);
        const double cosT = std::abs(n_N.dot(towards));  // two-sided: the back faces it otherwise
        const Vec3 expected = -c.truth.srpParams.sigma * pressure * ratio * cosT * towards;
        const Vec3 got = truth.bodyLightAccelerationN(t, r_N, alpha, beta);
        EXPECT_LT((got - expected).norm(), 1e-12 * expected.norm() + 1e-25) << phaseDeg << " " << alpha;
        // And in the total acceleration, on top of the rest.
        TruthDynamics held(c), heldDark(dark);
        held.hold(0.0, alpha, beta);
        heldDark.hold(0.0, alpha, beta);
        EXPECT_LT((held.acceleration(t, r_N) - heldDark.acceleration(t, r_N) - expected).norm(),
                  1e-9 * expected.norm() + 1e-21);  // the rounding of |a| ~ 2e-6 m/s^2
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 24);
}

TEST(BodyLightInTheTruth, NearAnIsothermalSphereMeshTheForceIsTheClosedForm) {
  SimConfig c = absorbingPlateConfig();
  test::usePolyhedronTruth(c, test::ellipsoid(kLightBodyR, kLightBodyR, kLightBodyR, 5), kLightMu);
  if (HasFatalFailure()) return;
  c.truth.bodyLight = BodyLightModel::kShape;
  c.truth.bodyLightParams.bondAlbedo = 0.0;  // emission alone, uniform: L = E/(4 pi)
  c.truth.bodyLightParams.thermal = srp::ThermalModel::kIsothermal;
  const TruthDynamics truth(c);
  const double t = 50.0;
  const TimeTerms& terms = truth.at(t);
  const double pressure = srp::solarPressure(terms.sun.d);
  const double alpha = 0.25, beta = 0.7;
  const Vec3 n_N = terms.dcm_ACH_N.transpose() * srp::panelNormalACH(alpha, beta);
  for (const double r : {600.0, 2000.0}) {
    const Vec3 r_N = -r * n_N;  // the plate's front faces the body centre
    const double cosT = std::sqrt(1.0 - (kLightBodyR / r) * (kLightBodyR / r));
    const double m2 = 2.0 * kPi / (4.0 * kPi) * (1.0 - cosT * cosT * cosT) / 3.0;
    const Vec3 a = truth.bodyLightAccelerationN(t, r_N, alpha, beta);
    const double expected = c.truth.srpParams.sigma * pressure * m2;
    // The mesh's faces lie inside the sphere (20480 faces: 2e-4 of the area) and each is a point.
    EXPECT_NEAR(-a.dot(n_N) / expected, 1.0, 1e-3) << r;
    EXPECT_LT((a + a.dot(-n_N) * n_N).norm(), 1e-3 * expected) << r;  // no lateral part, by symmetry
  }
}

TEST(BodyLightInTheTruth, OneFacetSpacecraftFeelsWhatThePlateFeels) {
  SimConfig c = absorbingPlateConfig();
  c.truth.srpParams = {1.0 / 74.0, 0.5, 2.0 / 3.0, 0.8, 0.3, kLambertianCoefficient};
  SimConfig faceted = c;
  faceted.truth.facets = {srp::plateFacet(c.truth.srpParams)};
  faceted.truth.facets[0].area *= 1500.0;
  faceted.truth.mass = 1500.0;
  const TruthDynamics plate(c), facets(faceted);
  for (const Vec3& r_N : {Vec3(0.0, 2000.0, 0.0), Vec3(-1200.0, 300.0, 900.0), Vec3(1500.0, -400.0, -200.0)}) {
    const Vec3 a = plate.bodyLightAccelerationN(10.0, r_N, 0.2, 1.3);
    EXPECT_GT(a.norm(), 0.0);
    EXPECT_LT((facets.bodyLightAccelerationN(10.0, r_N, 0.2, 1.3) - a).norm(), 1e-14 * a.norm());
  }
}
