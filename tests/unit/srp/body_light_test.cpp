// Light from the body, point-source limit. Oracles: energy conservation (the Bond albedo is the
// share of the sunlight a body sends back, so the reflected irradiance integrated over a sphere
// about the body is A pi R^2 times the solar irradiance, and the emitted one (1 - A) pi R^2), by
// quadrature over the phase angle; the Lambert phase function's closed values; the linear law's
// phase integral against quadrature; the response of a plate to light from any direction as
// Eq. 3 of the flat plate rotated.
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/srp/body_light.hpp"
#include "srpgnc/srp/facet_srp.hpp"
#include "srpgnc/srp/optical_srp.hpp"

using namespace srpgnc;
using namespace srpgnc::srp;

namespace {
constexpr double kLightRadius = 245.0;
BodyLight configuredLight(PhaseLaw law, double slope, ThermalModel thermal, double albedo) {
  BodyLight light;
  BodyLightParams p;
  p.radius = kLightRadius;
  p.bondAlbedo = albedo;
  p.phaseLaw = law;
  p.phaseSlope = slope;
  p.thermal = thermal;
  EXPECT_TRUE(light.configure(p).ok());
  return light;
}
//! The power over a sphere of radius r about the body, over the solar irradiance [m^2]:
//! 2 pi r^2 int_0^pi E(a) sin(a) da by composite Simpson in the phase angle (the Sun along z).
BodyIrradiance powerOverSphere(const BodyLight& light, double r) {
  constexpr int kIntervals = 20000;
  const double h = kPi / kIntervals;
  BodyIrradiance sum;
  for (int k = 0; k <= kIntervals; ++k) {
    const double a = k * h;
    const double w = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    const BodyIrradiance e = light.irradiance(Vec3(r * std::sin(a), 0.0, r * std::cos(a)), Vec3::UnitZ());
    sum.reflected += w * e.reflected * std::sin(a);
    sum.thermal += w * e.thermal * std::sin(a);
  }
  const double scale = 2.0 * kPi * r * r * h / 3.0;
  return {sum.reflected * scale, sum.thermal * scale};
}
}  // namespace

TEST(BodyLight, LambertPhaseFunctionClosedValues) {
  EXPECT_NEAR(lambertPhase(0.0), 1.0, 1e-15);
  EXPECT_NEAR(lambertPhase(0.5 * kPi), 1.0 / kPi, 1e-15);
  EXPECT_NEAR(lambertPhase(kPi), 0.0, 1e-15);
}

TEST(BodyLight, ReflectedAndEmittedPowerConserveEnergy) {
  constexpr double kAlbedo = 0.3, kPower = kPi * kLightRadius * kLightRadius;
  const double slope = 0.04 / kDegToRad;  // 0.04 mag/deg
  for (const auto thermal : {ThermalModel::kEquilibrium, ThermalModel::kIsothermal}) {
    for (const auto law : {PhaseLaw::kLambert, PhaseLaw::kLinear}) {
      const BodyLight light = configuredLight(law, slope, thermal, kAlbedo);
      const BodyIrradiance p = powerOverSphere(light, 3000.0);
      EXPECT_NEAR(p.reflected / (kAlbedo * kPower), 1.0, 1e-10) << static_cast<int>(law);
      EXPECT_NEAR(p.thermal / ((1.0 - kAlbedo) * kPower), 1.0, 1e-10) << static_cast<int>(thermal);
    }
  }
}

TEST(BodyLight, PhaseIntegralOfTheLinearLawMatchesQuadrature) {
  for (const double slopePerDeg : {0.0, 0.02, 0.04, 0.08}) {
    const BodyLight light = configuredLight(PhaseLaw::kLinear, slopePerDeg / kDegToRad, ThermalModel::kNone, 0.1);
    constexpr int kIntervals = 20000;
    double q = 0.0;
    for (int k = 0; k <= kIntervals; ++k) {
      const double a = k * kPi / kIntervals;
      const double w = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      q += w * std::pow(10.0, -0.4 * slopePerDeg * a / kDegToRad) * std::sin(a);
    }
    q *= 2.0 * (kPi / kIntervals) / 3.0;
    EXPECT_NEAR(light.phaseIntegral(), q, 1e-12) << slopePerDeg;
    EXPECT_NEAR(light.phaseFunction(0.3), std::pow(10.0, -0.4 * slopePerDeg * 0.3 / kDegToRad), 1e-14);
  }
  EXPECT_DOUBLE_EQ(configuredLight(PhaseLaw::kLambert, 0.0, ThermalModel::kNone, 0.1).phaseIntegral(), 1.5);
}

TEST(BodyLight, FallsAsTheInverseSquareAndVanishesWithoutItsSources) {
  const BodyLight light = configuredLight(PhaseLaw::kLambert, 0.0, ThermalModel::kEquilibrium, 0.2);
  const Vec3 sun(0.0, 0.0, 1.0);
  const BodyIrradiance near = light.irradiance(Vec3(1000.0, 0.0, 0.0), sun);
  const BodyIrradiance far = light.irradiance(Vec3(2000.0, 0.0, 0.0), sun);
  EXPECT_NEAR(far.reflected / near.reflected, 0.25, 1e-15);
  // At phase 90 deg: p (R/r)^2 / pi with p = 2A/3.
  EXPECT_NEAR(near.reflected, (2.0 / 3.0) * 0.2 * std::pow(kLightRadius / 1000.0, 2) / kPi, 1e-17);
  // Behind the body (phase 180 deg) the day side is hidden: no reflected light, no day-side heat.
  const BodyIrradiance night = light.irradiance(Vec3(0.0, 0.0, -1000.0), sun);
  EXPECT_NEAR(night.reflected, 0.0, 1e-18);
  EXPECT_NEAR(night.thermal, 0.0, 1e-17);  // Phi_L(pi) = 0 to rounding of sin(pi)
  EXPECT_EQ(
      configuredLight(PhaseLaw::kLambert, 0.0, ThermalModel::kNone, 0.2).irradiance(Vec3(1000, 0, 0), sun).thermal,
      0.0);
}

TEST(BodyLight, RejectsParametersOutsideTheirRanges) {
  BodyLight light;
  BodyLightParams p;
  p.radius = 245.0;
  p.bondAlbedo = 1.5;
  EXPECT_EQ(light.configure(p).field, std::string_view("bondAlbedo"));
  p.bondAlbedo = 0.1;
  p.radius = 0.0;
  EXPECT_EQ(light.configure(p).field, std::string_view("radius"));
  p.radius = 245.0;
  p.phaseSlope = -1.0;
  EXPECT_EQ(light.configure(p).field, std::string_view("phaseSlope"));
}

TEST(FacetSrp, LightFromAnyDirectionIsTheSunsEquationRotated) {
  // Oracle: Eq. 3 of the flat plate (OpticalSrp) for the Sun at pitch alpha and clock beta: the
  // plate facet seeing a source along the direction the Sun would have in P axes feels the same
  // acceleration in those axes, per unit g0.
  OpticalSrpParams plate;
  plate.sigma = 1.0 / 74.0;
  plate.rho = 0.5;
  plate.s = 2.0 / 3.0;
  plate.epsFront = 0.7;
  plate.epsBack = 0.4;
  OpticalSrp eq3;
  ASSERT_TRUE(eq3.configure(plate).ok());
  FacetSrp facet;
  const Facet f = plateFacet(plate);
  ASSERT_TRUE(facet.configure({&f, 1}, 1.0).ok());
  const double d = 0.9 * kAstronomicalUnit, pressure = solarPressure(d);
  for (double alpha = 0.0; alpha <= 1.5; alpha += 0.25) {
    for (double beta = -3.0; beta <= 3.0; beta += 1.0) {
      const Mat3 dcm_P_ACH = panelFrameACH(alpha, beta);
      const Vec3 expected = dcm_P_ACH * eq3.accelerationACH(alpha, beta, d);
      const Vec3 got = facet.accelerationP(-dcm_P_ACH.col(0), pressure);
      EXPECT_LT((got - expected).norm(), 1e-15 * expected.norm()) << alpha << " " << beta;
      // From behind, the back (same rho and s, emissivities swapped) mirrors it through the plate.
      OpticalSrpParams swapped = plate;
      std::swap(swapped.epsFront, swapped.epsBack);
      OpticalSrp back;
      ASSERT_TRUE(back.configure(swapped).ok());
      Vec3 mirrored = dcm_P_ACH * back.accelerationACH(alpha, beta, d);
      mirrored.z() = -mirrored.z();
      Vec3 source = -dcm_P_ACH.col(0);
      source.z() = -source.z();
      EXPECT_LT((facet.accelerationP(source, pressure) - mirrored).norm(), 1e-15 * mirrored.norm());
    }
  }
}
