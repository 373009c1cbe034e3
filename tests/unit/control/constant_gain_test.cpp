// Oracles: the closed form V = 1/2 dx^T K dx and its gradient (central differences), and the
// unit dependence docs/design.md §4 warns about (km vs m changes the law).
#include <gtest/gtest.h>

#include "srpgnc/control/constant_gain.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::control;
using namespace srpgnc::orbit;

namespace {
GainInput stationkeepingInput() {
  GainInput in;
  in.x << 2707.0, 0.3107, 1.4807, -0.5 * kPi, 0.5 * kPi + 0.1;
  in.xRef << 2000.0, 0.0707, 0.5 * kPi, -0.5 * kPi, 0.5 * kPi;
  in.g0 = 7.65e-8;
  in.mu = 4.0;
  OrbitalElements el{in.x(0), in.x(1), in.x(2), in.x(3), in.x(4), 0.2, 0.0};
  EXPECT_EQ(gaussMatrixAch(el, 4.0, in.B_ACH), Status::kOk);
  return in;
}
}  // namespace

TEST(ConstantGain, IdentityGainInKilometres) {
  ConstantGain gain;
  ASSERT_TRUE(gain.configure(ConstantGainParams{}).ok());
  const GainInput in = stationkeepingInput();
  GainOutput out;
  ASSERT_EQ(gain.evaluate(in, out), Status::kOk);
  const double da = 0.707, de = 0.24, di = 1.4807 - 0.5 * kPi, draan = 0.1;
  EXPECT_NEAR(out.V, 0.5 * (da * da + de * de + di * di + draan * draan), 1e-12);
  EXPECT_NEAR(out.gradV(kA), da / 1000.0, 1e-15);
  EXPECT_TRUE(test::nearMixed(out.chi_ACH, Vec3(-(out.gradV.transpose() * in.B_ACH).transpose()), 0.0, 1e-15));
  // Central differences of V.
  for (int j = 0; j < 5; ++j) {
    GainInput p = in, m = in;
    const double h = j == kA ? 1e-3 : 1e-7;
    p.x(j) += h;
    m.x(j) -= h;
    GainOutput op, om;
    ASSERT_EQ(gain.evaluate(p, op), Status::kOk);
    ASSERT_EQ(gain.evaluate(m, om), Status::kOk);
    EXPECT_TRUE(test::nearMixed(out.gradV(j), (op.V - om.V) / (2 * h), 1e-12, 1e-7)) << j;
  }
}

TEST(ConstantGain, UnitOfSemiMajorAxisChangesTheLaw) {
  ConstantGain km, m;
  ASSERT_TRUE(km.configure(ConstantGainParams{}).ok());
  ConstantGainParams pm;
  pm.aUnit = 1.0;
  ASSERT_TRUE(m.configure(pm).ok());
  const GainInput in = stationkeepingInput();
  GainOutput okm, om;
  ASSERT_EQ(km.evaluate(in, okm), Status::kOk);
  ASSERT_EQ(m.evaluate(in, om), Status::kOk);
  EXPECT_NEAR(om.gradV(kA), 1e6 * okm.gradV(kA), 1e-9);
  // Only the a term changes, by the factor 1e6: chi_m - chi_km = -(1e6 - 1) dV/da|_km B_a.
  const Vec3 expected = -(1e6 - 1.0) * okm.gradV(kA) * in.B_ACH.row(kA).transpose();
  EXPECT_TRUE(test::nearMixed(Vec3(om.chi_ACH - okm.chi_ACH), expected, 0.0, 1e-12));
  EXPECT_GT(expected.norm(), 1e3 * okm.chi_ACH.norm());
}

TEST(ConstantGain, RejectsBadParameters) {
  ConstantGain gain;
  ConstantGainParams p;
  p.k[1] = -1.0;
  EXPECT_STREQ(gain.configure(p).field, "k");
  p = ConstantGainParams{};
  p.aUnit = 0.0;
  EXPECT_STREQ(gain.configure(p).field, "a_unit");
}
