// Oracles: the loop's own contracts checked from outside. The observer sees exactly the samples
// the result keeps (and all of them when the result keeps none); a stop request ends the run
// at the next tick as an incomplete run; a controller whose knowledge makes the gain overflow
// (sigma so small that g0 underflows) is a non_finite_state event, never a finite-looking
// sample; a configuration that cannot run is a ConfigError naming the field. The run is built
// without any YAML: a SimConfig filled in C++ as a user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/core/math.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/sim/simulate.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/io/scenario.hpp"
#include "bennu_fixture.hpp"
#include "test_support.hpp"
#include "polyhedron_truth.hpp"

using namespace srpgnc;
using namespace srpgnc::sim;

namespace {
//! S2 with point-mass gravity, two days, built by hand.
SimConfig s2PointMass(double days = 2.0) {
  SimConfig c;
  c.epoch = time::Epoch::fromJulianDate(2460676.5);
  c.duration = daysToSeconds(days);
  c.body.mu = 4.0;
  c.body.orbit = test::bennuHorizons2011();
  c.body.rotation.pole = frames::PoleModel::kAlongAchZ;
  c.body.rotation.spinRate = kTwoPi / hoursToSeconds(4.29);
  c.truth.srpParams = {1.0 / 74.0, 0.5, 2.0 / 3.0, 0.5, 0.5, kLambertianCoefficient};
  control::FrozenReferenceDesign d;
  d.a = 2000.0;
  d.e = 0.0707;
  d.epoch = c.epoch;
  d.bodyOrbit = c.body.orbit;
  control::FrozenReference ref;
  EXPECT_TRUE(control::designFrozenReference(d, c.body.mu, c.truth.srpParams, c.controller, ref).ok());
  c.controller.alphaMax = degToRad(15.0);
  c.controller.origin = control::ElementOrigin::kCentre;
  c.controller.qlaw.angleDerivative = control::AngleDistanceDerivative::kPaper;
  Vec3 r, v;
  orbit::OrbitalElements el = ref.elements;
  EXPECT_EQ(orbit::cartesianFromElements(el, c.body.mu, r, v), Status::kOk);
  c.r0_ACH = r + Vec3(ref.xOffset, 0.0, 0.0);
  c.v0_ACH = v + Vec3(0.0, 0.005, 0.0);
  c.events.impactRadius = 290.0;
  return c;
}

class Recorder final : public SimObserver {
 public:
  std::vector<Sample> samples;
  std::vector<Event> events;
  long progress = 0;
  long stopAfter = -1;
  void onSample(const Sample& s) override { samples.push_back(s); }
  void onEvent(const Event& e) override { events.push_back(e); }
  void onProgress(double, double) override { ++progress; }
  bool stopRequested() override { return stopAfter >= 0 && progress >= stopAfter; }
};
}  // namespace

TEST(Simulate, ObserverSeesExactlyTheKeptSamples) {
  SimConfig c = s2PointMass();
  Recorder rec;
  const SimResult kept = simulate(c, rec);
  ASSERT_FALSE(kept.failed());
  ASSERT_EQ(rec.samples.size(), kept.samples.size());
  EXPECT_EQ(kept.sampleCount, static_cast<long>(kept.samples.size()));
  for (std::size_t k = 0; k < rec.samples.size(); ++k) EXPECT_EQ(rec.samples[k].r_SA_ACH, kept.samples[k].r_SA_ACH);
  // 2 days at 600 s: samples 0, 600, ..., 172800 s.
  EXPECT_EQ(kept.samples.size(), 289u);
  EXPECT_EQ(rec.progress, 575);  // ticks 1..575 (the last tick ends the run)
  c.keepSamples = false;
  Recorder streamed;
  const SimResult lean = simulate(c, streamed);
  EXPECT_TRUE(lean.samples.empty());
  ASSERT_EQ(streamed.samples.size(), rec.samples.size());
  EXPECT_EQ(streamed.samples.back().r_SA_ACH, rec.samples.back().r_SA_ACH);
  EXPECT_EQ(lean.tEnd, kept.tEnd);
}

TEST(Simulate, StopRequestEndsAnIncompleteRun) {
  Recorder rec;
  rec.stopAfter = 10;
  const SimResult r = simulate(s2PointMass(), rec);
  EXPECT_FALSE(r.complete);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, EventKind::kStopped);
  EXPECT_NEAR(r.events[0].t, 10 * 300.0, 1e-9);
  EXPECT_FALSE(r.failed());
}

TEST(Simulate, NonFiniteControllerSignalIsAnEventNotAZero) {
  // Before: such runs finished with exit 0 and zeros in the CSV.
  SimConfig c = s2PointMass();
  c.controller.srp.sigma = 1e-308;  // knowledge only: g0 underflows, the Q-law's x^ overflows
  Recorder rec;
  const SimResult r = simulate(c, rec);
  ASSERT_TRUE(r.failed());
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().kind, EventKind::kNonFiniteState);
  for (const Sample& s : rec.samples) EXPECT_TRUE(allFinite(s));
  EXPECT_NE(r.failureMessage().find("non_finite_state"), std::string::npos);
}

TEST(Simulate, ConfigurationErrorsNameTheField) {
  const auto message = [](const std::function<void(SimConfig&)>& change) -> std::string {
    SimConfig c = s2PointMass();
    change(c);
    try {
      (void)simulate(c);
    } catch (const ConfigError& ex) {
      return ex.what();
    }
    return "(no error)";
  };
  EXPECT_NE(
      message([](SimConfig& c) { c.controller.origin = control::ElementOrigin::kUnset; }).find("controller.origin"),
      std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.duration = NAN; }).find("duration"), std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.r0_ACH = Vec3(100.0, 0.0, 0.0); }).find("starts inside the body"),
            std::string::npos);
  EXPECT_NE(message([](SimConfig& c) {
              c.truth.gravity = GravityModel::kSphericalHarmonics;
              c.truth.field.mu = 4.0;
              c.truth.field.radius = 300.0;
            }).find("below the field's reference radius"),
            std::string::npos);
  EXPECT_NE(message([](SimConfig& c) { c.truth.gravity = GravityModel::kPolyhedron; }).find("truth.polyhedron"),
            std::string::npos);
  // A body that reaches beyond the impact sphere (found by the fuzzer: a vertex 2e12 m out).
  EXPECT_NE(message([](SimConfig& c) {
              test::usePolyhedronTruth(c, test::cube(400.0), 4.0);  // corners 693 m out, impact radius 290 m
            }).find("beyond the impact radius"),
            std::string::npos);
}

TEST(TruthDynamics, SegmentInterpolationOfTheSunChangesNothingTheDynamicsSee) {
  // Oracle: the exact two-body ephemeris at interior times of 300 s segments. What the dynamics
  // use are the Sun direction x_ACH (SRP direction, tide) and the orbit normal z_ACH (the SRP
  // clock angle), and the distance (1/d^2): all must agree to 1e-12 rad / relative. Measured:
  // |dr| 2.0e-3 m (1.5e-14 of d) and |dv| 1.0e-5 m/s (3e-10 of the speed).
  const SimConfig c = s2PointMass();
  TruthDynamics dyn(c);
  ephemeris::HeliocentricOrbit helio;
  ASSERT_TRUE(helio.configure(c.body.orbit).ok());
  double worstR = 0.0, worstV = 0.0, worstAxis = 0.0;
  for (double t0 : {0.0, 1.5e6, 2.9e6}) {
    dyn.beginSegment(t0, t0 + 300.0);
    for (double dt : {37.0, 150.0, 299.0}) {
      ephemeris::HeliocentricState exact;
      helio.evaluate(c.epoch.plusSeconds(t0 + dt), exact);
      const TimeTerms& terms = dyn.at(t0 + dt);
      const Mat3 dcmExact = frames::AchFrame::fromHeliocentricState(exact).dcm_ACH_N;
      worstR = std::max(worstR, (terms.sun.r_AO_N - exact.r_AO_N).norm());
      worstV = std::max(worstV, (terms.sun.v_AO_N - exact.v_AO_N).norm());
      worstAxis = std::max(worstAxis, (terms.dcm_ACH_N - dcmExact).cwiseAbs().maxCoeff());
      EXPECT_NEAR(terms.sun.d, exact.d, 1e-12 * exact.d);
      EXPECT_NEAR(terms.sun.fdot, exact.fdot, 1e-8 * exact.fdot);
    }
  }
  std::printf("Sun interpolation over 300 s: |dr| <= %.2e m, |dv| <= %.2e m/s, ACH axes <= %.2e rad\n", worstR, worstV,
              worstAxis);
  EXPECT_LT(worstAxis, 1e-12);
  EXPECT_LT(worstR, 2e-2);
  EXPECT_LT(worstV, 1e-4);
}

TEST(TruthDynamics, ANewHoldAtTheLastStateChangesOnlyTheAttitudeTerms) {
  // Oracle: a fresh TruthDynamics evaluated once at (t, y) under the new command. The reused
  // gravity and tide of the last evaluation at the same (t, y) (a restart at a control tick)
  // must give the same derivative to the last bit; under the old command, the SRP difference.
  SimConfig c = s2PointMass();
  c.truth.gravity = GravityModel::kSphericalHarmonics;  // a degree-2 field by hand
  c.truth.field.mu = 4.0;
  c.truth.field.radius = 250.0;
  c.truth.field.degree = 2;
  c.truth.field.c(0, 0) = 1.0;
  c.truth.field.c(2, 0) = -0.02;
  c.truth.field.c(2, 2) = 0.005;
  c.truth.field.s(2, 2) = -0.003;
  const State6 y{1200.0, -500.0, 1500.0, 0.01, 0.03, -0.02};
  const double t = 600.0;
  TruthDynamics reused(c), fresh(c);
  for (TruthDynamics* d : {&reused, &fresh}) d->beginSegment(300.0, 600.0);
  reused.hold(0.0, 0.2, 1.1);
  State6 before{}, after{}, direct{};
  (void)reused.rhs(t, y, before);
  reused.hold(t, 0.1, -0.4);
  (void)reused.rhs(t, y, after);
  fresh.hold(0.0, 0.1, -0.4);
  (void)fresh.rhs(t, y, direct);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(after[k], direct[k]) << k;
  const Vec3 dSrp = reused.at(t).dcm_ACH_N.transpose() * (reused.srpAccelerationACH(0.1, -0.4, reused.at(t).sun.d) -
                                                          reused.srpAccelerationACH(0.2, 1.1, reused.at(t).sun.d));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(after[3 + k] - before[3 + k], dSrp(k), 1e-20) << k;
}

TEST(TruthDynamics, BodyAxesInsideASegmentAreThoseOfTheSpinAngle) {
  // Oracle: frames::BodyFixedFrame at the spin angle W0 + rate (t - t0), its sine and cosine
  // from libm, W0 the angle at the segment's start. Inside a segment the truth turns the axes
  // of its start by the series of the small turn (core/math.hpp): the same matrix to rounding,
  // at the stages of a 300 s step and of a step of nearly 0.5 rad of spin (Bennu's 4.3 h: 1,217 s).
  // The axes from W itself (reduced from its value since the reference epoch, ~3e5 rad here)
  // agree to that reduction's rounding; outside the segment the truth takes them, bit for bit.
  SimConfig c = s2PointMass();
  c.truth.gravity = GravityModel::kSphericalHarmonics;
  c.truth.field.mu = 4.0;
  c.truth.field.radius = 250.0;
  c.truth.field.degree = 2;
  c.truth.field.c(0, 0) = 1.0;
  c.body.rotation.primeMeridianAngle = 2.9;
  frames::BodyFixedFrame spin;
  ASSERT_TRUE(spin.configure(c.body.rotation).ok());
  const double hMax = 0.99 * kSinCosSeriesMax / std::abs(c.body.rotation.spinRate);
  for (const double h : {300.0, hMax}) {
    for (const double t0 : {0.0, 8.64e5, 3.0e6}) {
      TruthDynamics d(c);
      d.beginSegment(t0, t0 + h);
      const double w0 = spin.spinAngle(c.epoch.plusSeconds(t0));
      for (const double u : {0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0}) {
        const double t = t0 + u * h;
        const double w = w0 + c.body.rotation.spinRate * (t - t0);
        const Mat3 exact = spin.dcm_ACAF_N(std::cos(w), std::sin(w));
        EXPECT_LT((d.at(t).dcm_ACAF_N - exact).cwiseAbs().maxCoeff(), 2e-15) << "t0 " << t0 << " h " << h << " u " << u;
        const Mat3 fromW = spin.dcm_ACAF_N(c.epoch.plusSeconds(t));
        EXPECT_LT((d.at(t).dcm_ACAF_N - fromW).cwiseAbs().maxCoeff(), 2e-10) << "t0 " << t0 << " h " << h << " u " << u;
      }
      const double outside = t0 + 1.5 * h;
      EXPECT_EQ(d.at(outside).dcm_ACAF_N, spin.dcm_ACAF_N(c.epoch.plusSeconds(outside)));
    }
  }
}

TEST(TruthDynamics, SlewFollowsTheGreatCircleAtTheRateLimit) {
  // Oracle: the closed form of a slew between two panel normals n1, n2 at rate w: at t0 + dt the
  // normal is at angle w dt from n1 in the plane of n1 and n2, it reaches n2 at angle/w and stays.
  SimConfig c = s2PointMass();
  c.truth.maxSlewRate = 0.05 * kDegToRad;
  TruthDynamics dyn(c);
  const double a1 = 0.1, b1 = 0.3, a2 = 0.25, b2 = -2.0;
  dyn.hold(0.0, a1, b1);  // the first attitude is set at once
  double alpha = 0.0, beta = 0.0;
  dyn.attitudeAt(10.0, alpha, beta);
  EXPECT_EQ(alpha, a1);
  EXPECT_EQ(beta, b1);
  dyn.hold(100.0, a2, b2);
  const Vec3 n1 = srp::panelNormalACH(a1, b1), n2 = srp::panelNormalACH(a2, b2);
  const double angle = std::acos(n1.dot(n2));
  const double duration = angle / c.truth.maxSlewRate;
  ASSERT_GT(duration, 300.0);  // longer than a control period: the next hold starts mid-slew
  const Vec3 normal = n1.cross(n2).normalized();
  for (const double dt : {0.0, 50.0, 0.5 * duration, duration - 1.0}) {
    dyn.attitudeAt(100.0 + dt, alpha, beta);
    const Vec3 n = srp::panelNormalACH(alpha, beta);
    EXPECT_NEAR(std::acos(std::clamp(n.dot(n1), -1.0, 1.0)), c.truth.maxSlewRate * dt, 1e-9) << dt;
    EXPECT_NEAR(n.dot(normal), 0.0, 1e-12) << "on the great circle";
    EXPECT_LE(alpha, std::max(a1, a2) + 1e-12) << "inside the cone";
  }
  dyn.attitudeAt(100.0 + duration + 1.0, alpha, beta);
  EXPECT_EQ(alpha, a2);
  EXPECT_EQ(beta, b2);
  // A new command mid-slew starts from where the panel is.
  dyn.hold(200.0, a1, b1);
  dyn.attitudeAt(200.0, alpha, beta);
  EXPECT_NEAR(std::acos(std::clamp(srp::panelNormalACH(alpha, beta).dot(n1), -1.0, 1.0)), c.truth.maxSlewRate * 100.0,
              1e-9);
  // The SRP force follows the slewing normal.
  const TimeTerms& terms = dyn.at(250.0);
  dyn.attitudeAt(250.0, alpha, beta);
  const Vec3 r(2000.0, 0.0, 0.0);
  const Vec3 expected = gravity::pointMassAcceleration(4.0, r) +
                        gravity::solarTidalAcceleration(c.body.orbit.muSun, r, terms.sun.r_AO_N) +
                        terms.dcm_ACH_N.transpose() * dyn.srp().accelerationACH(alpha, beta, terms.sun.d);
  EXPECT_LT((dyn.acceleration(250.0, r) - expected).norm(), 1e-20);
}

TEST(Simulate, AFastSlewIsTheZeroOrderHold) {
  // Limiting case: an open-loop schedule that alternates the pitch between 0 and 15 deg at every
  // update. At 1000 deg/s the panel gets there in 15 ms and the run matches the instantaneous
  // hold to the integrator's tolerance (measured 6e-4 m after two days); at 0.01 deg/s a 15 deg
  // slew takes 1500 s, longer than the 300 s period, and the orbit differs by hundreds of metres.
  SimConfig c = s2PointMass();
  auto schedule = std::make_shared<std::vector<std::array<double, 2>>>();
  for (int k = 0; k < 600; ++k) schedule->push_back({k % 2 == 0 ? 0.0 : 15.0 * kDegToRad, 0.3});
  c.commandSchedule = schedule;
  const SimResult base = simulate(c);
  c.truth.maxSlewRate = 1000.0 * kDegToRad;
  const SimResult quick = simulate(c);
  c.truth.maxSlewRate = 0.01 * kDegToRad;
  const SimResult slow = simulate(c);
  ASSERT_EQ(base.samples.size(), quick.samples.size());
  ASSERT_EQ(base.samples.size(), slow.samples.size());
  const double dQuick = (quick.samples.back().r_SA_ACH - base.samples.back().r_SA_ACH).norm();
  const double dSlow = (slow.samples.back().r_SA_ACH - base.samples.back().r_SA_ACH).norm();
  std::printf("final |dr| after 2 d: 1000 deg/s %.2e m, 0.01 deg/s %.2e m\n", dQuick, dSlow);
  EXPECT_LT(dQuick, 2e-2);
  EXPECT_GT(dSlow, 1.0);
  // Closed form at 0.01 deg/s: each 300 s period turns the panel by 3 deg towards the command,
  // which then reverses: the pitch stays in [0, 3] deg and lags the 15 deg commands by >= 12 deg.
  double lag = 0.0, highest = 0.0;
  for (const Sample& s : slow.samples) {
    lag = std::max(lag, std::abs(s.alphaActual - s.alpha));
    highest = std::max(highest, s.alphaActual);
  }
  EXPECT_LE(highest, 3.0 * kDegToRad + 1e-9);
  EXPECT_GE(lag, 12.0 * kDegToRad - 1e-9);
}

TEST(Simulate, DeadbandFliesSunFacingInsideTheBandOnly) {
  // Oracle: the deadband's definition checked from outside on every sample (Sun-facing exactly
  // when its mode says so, never before one orbit of updates; the mean itself is
  // Deadband.InsideExactlyWhenTheLastOrbitsMeansAreInTheBand's), against the same run without it.
  SimConfig c = s2PointMass(30.0);
  c.controller.qlaw.angleDerivative = control::AngleDistanceDerivative::kExact;  // the YAML default
  const SimResult plain = simulate(c);
  ASSERT_TRUE(plain.convergence.converged);
  c.controller.deadband = {50.0, 0.01};
  const SimResult band = simulate(c);
  const double period = kTwoPi * std::sqrt(std::pow(c.controller.reference.a, 3) / c.controller.mu);
  long deadbandSamples = 0;
  for (const Sample& s : band.samples) {
    if (s.mode != control::ControlMode::kDeadband) continue;
    ++deadbandSamples;
    EXPECT_EQ(s.alpha, 0.0);
    EXPECT_EQ(s.beta, 0.0);
    EXPECT_GE(s.t, period - c.controlPeriod) << "the band needs one orbit of updates";
  }
  EXPECT_GT(deadbandSamples, 0);
  EXPECT_GT(band.control.deadbandUpdates, 0);
  EXPECT_LT(band.control.slewAngle, plain.control.slewAngle) << "Sun-facing stretches cut attitude activity";
  for (const Sample& s : plain.samples) EXPECT_NE(s.mode, control::ControlMode::kDeadband);
  std::printf("deadband 50 m / 0.01: %.0f %% of updates Sun-facing, activity %.0f -> %.0f deg/day\n",
              100.0 * static_cast<double>(band.control.deadbandUpdates) / static_cast<double>(band.control.updates),
              radToDeg(plain.control.slewAngle) / 30.0, radToDeg(band.control.slewAngle) / 30.0);
}

// Output sampling. Oracles: the same run at other cadences (the samples must not perturb the
// integration: identical states at common times), and a tight reference of the same closed loop
// (Fehlberg 7(8) at rtol 1e-12) for every written row at cadences 60 s to 3600 s. Before the
// samples came from a second integration, a 60 s cadence moved S2 by 0.37 m at day 35 and rows
// between control updates were 8-12 mm off (a low-order interpolant over one 300 s step).
namespace {
std::vector<Sample> s2Samples(double cadence, const IntegratorOptions* integrator = nullptr, double days = 1.0) {
  io::Scenario sc = io::loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  sc.config.duration = daysToSeconds(days);
  sc.config.outputCadence = cadence;
  sc.config.keepSamples = true;
  if (integrator != nullptr) sc.config.integrator = *integrator;
  SimResult r = simulate(sc.config);
  EXPECT_FALSE(r.failed()) << r.failureMessage();
  return r.samples;
}
double distanceAt(const std::vector<Sample>& a, const std::vector<Sample>& b, double& worst, long& compared) {
  std::size_t j = 0;
  for (const Sample& s : a) {
    while (j < b.size() && b[j].t < s.t - 1e-6) ++j;
    if (j < b.size() && std::abs(b[j].t - s.t) <= 1e-6) {
      worst = std::max(worst, (s.r_SA_ACH - b[j].r_SA_ACH).norm());
      ++compared;
    }
  }
  return worst;
}
}  // namespace

TEST(Simulate, SamplesDoNotDependOnTheOutputCadence) {
  const std::vector<Sample> s60 = s2Samples(60.0), s300 = s2Samples(300.0), s600 = s2Samples(600.0);
  double worst = 0.0;
  long compared = 0;
  distanceAt(s600, s60, worst, compared);
  distanceAt(s300, s60, worst, compared);
  distanceAt(s600, s300, worst, compared);
  std::printf("cadences 60/300/600 s: %ld common rows, largest position difference %.3e m\n", compared, worst);
  EXPECT_GT(compared, 144 + 288);
  EXPECT_LE(worst, 1e-9);
}

TEST(Simulate, EveryRowMatchesATightReference) {
  IntegratorOptions tight;
  tight.method = IntegratorOptions::Method::kErkFehlberg78;
  tight.rtol = 1e-12;
  tight.atolPosition = 1e-9;
  tight.atolVelocity = 1e-14;
  const std::vector<Sample> reference = s2Samples(60.0, &tight);
  for (const double cadence : {60.0, 450.0, 600.0, 3600.0}) {
    double worst = 0.0;
    long compared = 0;
    distanceAt(s2Samples(cadence), reference, worst, compared);
    std::printf("cadence %.0f s: %ld rows, largest distance to the reference %.3e m\n", cadence, compared, worst);
    EXPECT_GE(compared, static_cast<long>(86400.0 / std::max(cadence, 60.0) / (cadence == 450.0 ? 2.0 : 1.0)));
    EXPECT_LE(worst, 1e-6) << "cadence " << cadence;
  }
}
