// Oracle: a brute-force evaluation of docs/design.md §7's criterion over the whole sample sequence
// (every trailing one-orbit window computed from scratch, then the first run of w + 1 windows
// inside the bounds), against the streaming ConvergenceMonitor, on synthetic element histories
// that converge, converge and leave, and never converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/sim/convergence.hpp"

using namespace srpgnc;
using namespace srpgnc::sim;

namespace {
constexpr double kGm = 4.0;

struct Brute {
  bool converged = false;
  double tStart = 0.0;
  double finalDa = 0.0;
};

Brute bruteForce(const std::vector<double>& t, const std::vector<double>& a, const std::vector<double>& e, double aRef,
                 double eRef, double period, std::size_t w) {
  Brute out;
  std::size_t run = 0;
  const double wd = static_cast<double>(w);
  for (std::size_t j = w; j < t.size(); ++j) {
    double sa = 0.0, se = 0.0;
    for (std::size_t k = j + 1 - w; k <= j; ++k) {
      sa += a[k];
      se += e[k];
    }
    const bool inside = std::abs(sa / wd - aRef) < kConvergedDa && std::abs(se / wd - eRef) < kConvergedDe;
    run = inside ? run + 1 : 0;
    if (run == w + 1 && !out.converged) {
      out.converged = true;
      out.tStart = std::max(0.0, t[j - w] - period);  // no window starts before the first sample
    }
    out.finalDa = sa / wd - aRef;
  }
  return out;
}

void compare(double amplitude, double decay, double drift) {
  orbit::OrbitalElements ref;
  ref.a = 2000.0;
  ref.e = 0.0707;
  ref.i = 0.5 * kPi;
  const double period = kTwoPi * std::sqrt(ref.a * ref.a * ref.a / kGm);
  const double cadence = 600.0;
  const std::size_t w = static_cast<std::size_t>(std::lround(period / cadence));
  ConvergenceMonitor monitor(ref, kGm, cadence);
  std::vector<double> t, a, e;
  for (int k = 0; k < 5040; ++k) {
    const double tk = static_cast<double>(k) * cadence;
    // Osculating swings of +-30 m and +-0.04 per orbit on top of a decaying (then drifting) error.
    const double envelope = amplitude * std::exp(-tk / decay) + drift * std::max(0.0, tk - 2.0e6);
    orbit::OrbitalElements el = ref;
    el.a = ref.a + envelope + 30.0 * std::sin(kTwoPi * tk / period);
    el.e = ref.e + 1e-4 * envelope + 0.04 * std::cos(kTwoPi * tk / period);
    monitor.add(tk, el);
    t.push_back(tk);
    a.push_back(el.a);
    e.push_back(el.e);
  }
  const Brute b = bruteForce(t, a, e, ref.a, ref.e, period, w);
  const Convergence& c = monitor.result();
  EXPECT_EQ(c.converged, b.converged);
  if (b.converged) {
    EXPECT_NEAR(c.tConverged, b.tStart, 1e-6);
    EXPECT_NEAR(c.tConfirmed, b.tStart + 2.0 * period, 1e-6);
  }
  ASSERT_TRUE(c.finalMeanAvailable);
  EXPECT_NEAR(c.finalMeanErrors(0), b.finalDa, 1e-6);
}
}  // namespace

TEST(ConvergenceMonitor, MatchesTheBruteForceCriterionWhenTheErrorDecays) { compare(600.0, 5.0e5, 0.0); }
TEST(ConvergenceMonitor, MatchesTheBruteForceCriterionWhenItNeverConverges) { compare(600.0, 1.0e9, 0.0); }
TEST(ConvergenceMonitor, FirstWindowIsKeptWhenTheOrbitLaterDrifts) { compare(600.0, 3.0e5, 1e-4); }

TEST(ConvergenceMonitor, InsideFromTheStartConvergesAtTimeZero) {
  // The first window ends at w cadences, a fraction of a cadence short of one period here
  // (w = lround(period / cadence)): its start is the first sample, t = 0, not before it.
  compare(0.0, 5.0e5, 0.0);
}

TEST(ConvergenceMonitor, AngleErrorsAreWrapped) {
  // Oracle: the wrapped difference. omega = -pi/2 + 2 pi - 0.01 is 0.01 rad below the reference.
  orbit::OrbitalElements ref;
  ref.a = 2000.0;
  ref.e = 0.07;
  ref.omega = -0.5 * kPi;
  ConvergenceMonitor monitor(ref, kGm, 600.0);
  orbit::OrbitalElements el = ref;
  el.omega = ref.omega + kTwoPi - 0.01;
  for (int k = 0; k < 1000; ++k) monitor.add(600.0 * k, el);  // two orbits of 469 samples
  ASSERT_TRUE(monitor.result().finalMeanAvailable);
  EXPECT_NEAR(monitor.result().finalMeanErrors(3), -0.01, 1e-12);
}
