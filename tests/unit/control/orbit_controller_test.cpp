// Oracles: the composition of independently tested parts (elements about the chosen origin,
// the gain, the attitude law, the SRP model) must hold at the controller's outputs; attitude
// frames are proper rotations whose z axis is the panel normal of the paper (text before
// Eq. 3); determinism (same input, same output); and bad input gives a status, never NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "controller_fixture.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::control;

namespace {
void expectAllFinite(const ControllerOutput& o) {
  EXPECT_TRUE(std::isfinite(o.alpha) && std::isfinite(o.beta) && std::isfinite(o.V) && std::isfinite(o.vDotControl));
  EXPECT_TRUE(o.chi_ACH.allFinite() && o.n_ACH.allFinite() && o.dcm_P_ACH.allFinite() && o.elementErrors.allFinite());
  EXPECT_TRUE(o.quat_ACH_P.coeffs().allFinite() && o.a_srp_ACH.allFinite());
  for (double x : {o.elements.a, o.elements.e, o.elements.i, o.elements.omega, o.elements.raan, o.elements.f}) {
    EXPECT_TRUE(std::isfinite(x));
  }
}
}  // namespace

TEST(OrbitController, StationkeepingStepComposesItsParts) {
  OrbitController ctrl;
  ASSERT_TRUE(ctrl.configure(test::stationkeepingParams()).ok());
  const ControllerInput in = test::stationkeepingInput();
  ControllerOutput out;
  ASSERT_EQ(ctrl.step(in, out), Status::kOk);
  expectAllFinite(out);
  // Elements about the shifted origin, in ACH axes.
  orbit::OrbitalElements el;
  ASSERT_EQ(orbit::elementsFromCartesian(out.r_SA_ACH - Vec3(167.77, 0, 0), out.v_SA_ACH, 4.0, el), Status::kOk);
  EXPECT_NEAR(out.elements.a, el.a, 1e-9);
  EXPECT_NEAR(out.elements.e, el.e, 1e-14);
  EXPECT_NEAR(out.r_SA_ACH.z(), -2000.0 * (1 - 0.0707), 1e-9);
  EXPECT_NEAR(out.elementErrors(orbit::kA), el.a - 2000.0, 1e-9);
  // The command is the attitude law's answer for the reported chi.
  AttitudeCommand cmd;
  EXPECT_EQ(ctrl.attitudeLaw().solve(out.chi_ACH, cmd), Status::kOk);
  EXPECT_EQ(out.alpha, cmd.alpha);
  EXPECT_EQ(out.beta, cmd.beta);
  EXPECT_LE(out.alpha, 15.0 * kDegToRad);
  EXPECT_GT(out.V, 0.0);
  EXPECT_LT(out.vDotControl, 0.0);  // the command decreases V
  // SRP acceleration of the command: the force model at that attitude; and dV/dt = -chi . g.
  EXPECT_TRUE(test::nearMixed(out.a_srp_ACH, ctrl.srp().accelerationACH(out.alpha, out.beta, in.sun.d), 0.0, 1e-15));
  EXPECT_NEAR(out.vDotControl, -out.chi_ACH.dot(out.a_srp_ACH), 1e-12 * std::abs(out.vDotControl));
  EXPECT_NEAR(out.g0, 7.6507e-8, 0.0001e-8);
}

TEST(OrbitController, AttitudeFramesAreProperRotations) {
  for (double alpha : {0.0, 0.1, 0.26, 1.5707963267948966}) {
    for (double beta : {-3.0, -0.5, 0.0, 2.0}) {
      ControllerOutput o;
      OrbitController::attitudeFrames(alpha, beta, o);
      EXPECT_LT((o.dcm_P_ACH * o.dcm_P_ACH.transpose() - Mat3::Identity()).norm(), 1e-14);
      EXPECT_NEAR(o.dcm_P_ACH.determinant(), 1.0, 1e-14);
      EXPECT_TRUE(test::nearMixed(o.n_ACH, srp::panelNormalACH(alpha, beta), 1e-15, 0.0));
      EXPECT_LT((o.quat_ACH_P.toRotationMatrix() - o.dcm_P_ACH.transpose()).norm(), 1e-14);
      // The panel normal seen in P is +z.
      EXPECT_TRUE(test::nearMixed(o.dcm_P_ACH * o.n_ACH, Vec3::UnitZ(), 1e-14, 0.0));
      EXPECT_NEAR(std::acos(-o.n_ACH.x()), alpha, 1e-7);  // alpha = angle between -n and the sunlight
    }
  }
}

TEST(OrbitController, SameInputSameOutput) {
  OrbitController ctrl;
  ASSERT_TRUE(ctrl.configure(test::stationkeepingParams()).ok());
  const ControllerInput in = test::stationkeepingInput();
  ControllerOutput a, b;
  ASSERT_EQ(ctrl.step(in, a), Status::kOk);
  ASSERT_EQ(ctrl.step(in, b), Status::kOk);
  EXPECT_EQ(a.alpha, b.alpha);
  EXPECT_EQ(a.beta, b.beta);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.chi_ACH, b.chi_ACH);
}

TEST(OrbitController, ControlOffFliesSunFacingButReportsV) {
  ControllerParams p = test::stationkeepingParams();
  p.controlEnabled = false;
  OrbitController ctrl;
  ASSERT_TRUE(ctrl.configure(p).ok());
  ControllerOutput off, on;
  ASSERT_EQ(ctrl.step(test::stationkeepingInput(), off), Status::kOk);
  EXPECT_EQ(off.alpha, 0.0);
  EXPECT_EQ(off.beta, 0.0);
  EXPECT_TRUE(test::nearMixed(off.n_ACH, Vec3(-1, 0, 0), 1e-15, 0.0));
  OrbitController ctrlOn;
  ASSERT_TRUE(ctrlOn.configure(test::stationkeepingParams()).ok());
  ASSERT_EQ(ctrlOn.step(test::stationkeepingInput(), on), Status::kOk);
  EXPECT_EQ(off.V, on.V);
  EXPECT_EQ(off.chi_ACH, on.chi_ACH);
  EXPECT_GE(off.vDotControl, on.vDotControl);
}

TEST(OrbitController, CentreOriginUsesElementsAboutTheCentre) {
  ControllerParams p = test::stationkeepingParams();
  p.origin = ElementOrigin::kCentre;
  OrbitController ctrl;
  ASSERT_TRUE(ctrl.configure(p).ok());
  ControllerOutput out;
  ASSERT_EQ(ctrl.step(test::stationkeepingInput(), out), Status::kOk);
  // docs/design.md §7: about the centre a = 2.707 km, e = 0.3107.
  EXPECT_NEAR(out.elements.a, 2707.0, 1.0);
  EXPECT_NEAR(out.elements.e, 0.3107, 0.0002);
}

TEST(OrbitController, ConstantGainSelectable) {
  ControllerParams p = test::stationkeepingParams();
  p.gain = GainKind::kConstant;
  OrbitController ctrl;
  ASSERT_TRUE(ctrl.configure(p).ok());
  ControllerOutput out;
  ASSERT_EQ(ctrl.step(test::stationkeepingInput(), out), Status::kOk);
  ConstantGain gain;
  ASSERT_TRUE(gain.configure(ConstantGainParams{}).ok());
  GainInput gi;
  gi.x << out.elements.a, out.elements.e, out.elements.i, out.elements.omega, out.elements.raan;
  gi.xRef << 2000.0, 0.0707, 0.5 * kPi, -0.5 * kPi, 0.5 * kPi;
  ASSERT_EQ(orbit::gaussMatrixAch(out.elements, 4.0, gi.B_ACH), Status::kOk);
  GainOutput go;
  ASSERT_EQ(gain.evaluate(gi, go), Status::kOk);
  EXPECT_EQ(out.V, go.V);
}

TEST(OrbitController, SingularAndNonFiniteInputs) {
  OrbitController ctrl;
  ControllerOutput out;
  EXPECT_EQ(ctrl.step(test::stationkeepingInput(), out), Status::kNotConfigured);
  ASSERT_TRUE(ctrl.configure(test::stationkeepingParams()).ok());

  ControllerInput in = test::stationkeepingInput();
  in.r_SA_N.x() = NAN;
  EXPECT_EQ(ctrl.step(in, out), Status::kNonFinite);
  expectAllFinite(out);
  EXPECT_EQ(out.alpha, 0.0);

  in = test::stationkeepingInput();
  in.v_SA_N *= 10.0;  // hyperbolic
  EXPECT_EQ(ctrl.step(in, out), Status::kSingularElements);
  expectAllFinite(out);
  EXPECT_EQ(out.alpha, 0.0);
  EXPECT_EQ(out.elementsStatus, Status::kHyperbolic);

  // Circular about the shifted origin: omega undefined.
  in = test::stationkeepingInput();
  const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
  in.r_SA_N = ach.dcm_ACH_N.transpose() * Vec3(167.77, 0.0, -2000.0);
  in.v_SA_N = ach.dcm_ACH_N.transpose() * Vec3(0.0, std::sqrt(4.0 / 2000.0), 0.0);
  EXPECT_EQ(ctrl.step(in, out), Status::kSingularElements);
  expectAllFinite(out);

  in = test::stationkeepingInput();
  in.sun.d = 0.0;
  EXPECT_EQ(ctrl.step(in, out), Status::kNonFinite);
  expectAllFinite(out);
}

TEST(OrbitController, RejectsBadConfiguration) {
  struct Bad {
    const char* name;
    void (*mutate)(ControllerParams&);
    const char* field;
  };
  const Bad bad[] = {
      {"mu", [](ControllerParams& p) { p.mu = -4.0; }, "mu"},
      {"sigma", [](ControllerParams& p) { p.srp.sigma = -1.0; }, "sigma"},
      {"alpha_max 0", [](ControllerParams& p) { p.alphaMax = 0.0; }, "alpha_max"},
      {"alpha_max 120", [](ControllerParams& p) { p.alphaMax = 120.0 * kDegToRad; }, "alpha_max"},
      {"reference e >= 1", [](ControllerParams& p) { p.reference.e = 1.0; }, "reference.e"},
      {"reference a <= 0", [](ControllerParams& p) { p.reference.a = 0.0; }, "reference.a"},
      {"negative weight", [](ControllerParams& p) { p.qlaw.w[3] = -1.0; }, "w"},
      {"negative K",
       [](ControllerParams& p) {
         p.gain = GainKind::kConstant;
         p.constantGain.k[0] = -1.0;
       },
       "k"},
      {"origin unset", [](ControllerParams& p) { p.origin = ElementOrigin::kUnset; }, "origin"},
      {"derivative unset", [](ControllerParams& p) { p.qlaw.angleDerivative = AngleDistanceDerivative::kUnset; },
       "angle_derivative"},
      {"NaN offset", [](ControllerParams& p) { p.xOffset = NAN; }, "reference"},
  };
  for (const Bad& b : bad) {
    ControllerParams p = test::stationkeepingParams();
    b.mutate(p);
    OrbitController ctrl;
    const ParamStatus st = ctrl.configure(p);
    EXPECT_FALSE(st.ok()) << b.name;
    EXPECT_STREQ(st.field, b.field) << b.name;
    ControllerOutput out;
    EXPECT_EQ(ctrl.step(test::stationkeepingInput(), out), Status::kNotConfigured) << b.name;
  }
}

TEST(OrbitController, EscapeGuardSwitchesOnTheApoapsisAndRemovesEnergyFastest) {
  // Oracles: the apoapsis from the project's elements about the centre (a (1 + e)) for the
  // switch; a brute-force (alpha, beta) grid over the cone for the command: no admissible
  // attitude gives a smaller dE/dt = v . a_srp.
  control::ControllerParams p = test::stationkeepingParams();
  const control::ControllerInput in = test::stationkeepingInput(0.008);  // +8 mm/s: apoapsis about 5 km
  frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
  const Vec3 r = ach.dcm_ACH_N * in.r_SA_N, v = ach.dcm_ACH_N * in.v_SA_N;
  orbit::OrbitalElements el;
  ASSERT_EQ(orbit::elementsFromCartesian(r, v, p.mu, el), Status::kOk);
  const double apoapsis = el.a * (1.0 + el.e);
  ASSERT_GT(apoapsis, 4000.0);

  control::OrbitController off;
  ASSERT_TRUE(off.configure(p).ok());
  control::ControllerOutput outOff;
  (void)off.step(in, outOff);
  EXPECT_EQ(outOff.mode, control::ControlMode::kLyapunov);

  for (const double threshold : {apoapsis * 1.001, apoapsis * 0.999}) {
    p.escapeGuardApoapsis = threshold;
    control::OrbitController c;
    ASSERT_TRUE(c.configure(p).ok());
    control::ControllerOutput out;
    ASSERT_EQ(c.step(in, out), Status::kOk);
    if (threshold > apoapsis) {
      EXPECT_EQ(out.mode, control::ControlMode::kLyapunov);
      EXPECT_EQ(out.alpha, outOff.alpha);
      EXPECT_EQ(out.beta, outOff.beta);
      continue;
    }
    EXPECT_EQ(out.mode, control::ControlMode::kEscapeGuard);
    EXPECT_EQ(out.vDotControl, 0.0);  // one meaning, dV/dt: no V is steered in the guard
    EXPECT_NEAR(out.energy, 0.5 * v.squaredNorm() - p.mu / r.norm(), 1e-18);
    const double dEdt = v.dot(out.a_srp_ACH);
    double best = 1e300;
    for (int ia = 0; ia <= 300; ++ia) {
      for (int ib = 0; ib < 720; ++ib) {
        const double alpha = p.alphaMax * ia / 300.0, beta = -kPi + 2.0 * kPi * ib / 720.0;
        best = std::min(best, v.dot(c.srp().accelerationACH(alpha, beta, in.sun.d)));
      }
    }
    EXPECT_LE(dEdt, best + 1e-6 * std::abs(best)) << "grid found a smaller dE/dt";
    EXPECT_GT(dEdt, best - 1e-3 * std::abs(best)) << "the grid is fine enough to come within 0.1 %";
    EXPECT_LT(dEdt, 0.0);  // SRP can remove energy here
  }
  // Unbound (E >= 0): the guard whatever the threshold.
  control::ControllerInput fast = in;
  fast.v_SA_N *= 2.0;
  p.escapeGuardApoapsis = 1e7;
  control::OrbitController c;
  ASSERT_TRUE(c.configure(p).ok());
  control::ControllerOutput out;
  (void)c.step(fast, out);
  EXPECT_GT(out.energy, 0.0);
  EXPECT_EQ(out.mode, control::ControlMode::kEscapeGuard);
  // A guard at or below the reference apoapsis would fight stationkeeping: rejected.
  p.escapeGuardApoapsis = p.reference.a * (1.0 + p.reference.e);
  control::OrbitController bad;
  EXPECT_EQ(std::string(bad.configure(p).field), "escapeGuardApoapsis");
  p.escapeGuardApoapsis = -1.0;
  EXPECT_FALSE(bad.configure(p).ok());
}

TEST(OrbitController, StarkRescueEngagesBelowItsMarginAndRaisesTheMarginFastest) {
  // Oracles: the margin of orbit::starkConfinement (itself tested against the integrated Stark
  // flow) for the switch; a brute-force (alpha, beta) grid over the cone for the command: no
  // admissible attitude raises the margin faster, d margin/dt = (d margin/dv) . a_srp.
  control::ControllerParams p = test::stationkeepingParams();
  const control::ControllerInput in = test::stationkeepingInput(0.008);
  control::OrbitController off;
  ASSERT_TRUE(off.configure(p).ok());
  control::ControllerOutput ref;
  (void)off.step(in, ref);
  ASSERT_TRUE(std::isfinite(ref.stark.margin));
  const double F = ref.g0 * off.srp().coefficients().sum();
  const orbit::StarkConfinement direct = orbit::starkConfinement(ref.r_SA_ACH, ref.v_SA_ACH, p.mu, F, Vec3::UnitX());
  EXPECT_EQ(ref.stark.margin, direct.margin);
  EXPECT_EQ(ref.mode, control::ControlMode::kLyapunov);
  p.starkRescue = true;
  for (const double threshold : {std::max(0.0, ref.stark.margin) + 1e-5, ref.stark.margin - 1e-6}) {
    if (threshold < 0.0) continue;  // a margin below zero: only thresholds above it engage
    p.starkRescueMargin = threshold;
    control::OrbitController c;
    ASSERT_TRUE(c.configure(p).ok());
    control::ControllerOutput out;
    ASSERT_EQ(c.step(in, out), Status::kOk);
    if (ref.stark.margin >= threshold) {
      EXPECT_EQ(out.mode, control::ControlMode::kLyapunov);
      continue;
    }
    EXPECT_EQ(out.mode, control::ControlMode::kStarkRescue);
    EXPECT_EQ(out.vDotControl, 0.0);
    const Vec3 g = orbit::starkMarginGradientV(out.r_SA_ACH, out.v_SA_ACH, Vec3::UnitX(), out.stark);
    const double rate = g.dot(out.a_srp_ACH);
    double best = -1e300;
    for (int ia = 0; ia <= 150; ++ia) {
      for (int ib = 0; ib < 360; ++ib) {
        const double alpha = p.alphaMax * ia / 150.0, beta = -kPi + 2.0 * kPi * ib / 360.0;
        best = std::max(best, g.dot(c.srp().accelerationACH(alpha, beta, in.sun.d)));
      }
    }
    EXPECT_GE(rate, best - 1e-9 * std::abs(best)) << "grid found a faster rise";
    EXPECT_LT(rate, best + 2e-3 * std::abs(best)) << "the grid comes within 0.2 %";
    // Faster than the Sun-facing attitude, which changes no Stark energy.
    EXPECT_GT(rate, g.dot(c.srp().accelerationACH(0.0, 0.0, in.sun.d)));
  }
  p.starkRescueMargin = 1.0;  // far above any orbit's energy scale here
  control::OrbitController bad;
  EXPECT_EQ(std::string(bad.configure(p).field), "starkRescueMargin");
}
