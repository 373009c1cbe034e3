#include "srpgnc/sim/convergence.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"

namespace srpgnc::sim {

ConvergenceMonitor::ConvergenceMonitor(const orbit::OrbitalElements& reference, double mu, double cadence)
    : xRef_(orbit::slowElements(reference)) {
  result_.period = orbit::orbitalPeriod(reference.a, mu);
  const long w = std::lround(result_.period / cadence);
  window_ = w >= 1 ? static_cast<std::size_t>(w) : 1;
  mean_.reset(window_, Vec5::Zero());
}

void ConvergenceMonitor::judge(Criterion& c, double t, double meanA, double meanE, bool& ok, double& tStart) const {
  if (ok) return;
  const bool inside = std::abs(meanA) < c.tolA && std::abs(meanE) < c.tolE;
  if (!inside) {
    c.run = 0;
    return;
  }
  // The first window's start; the window of the first trailing mean may reach a fraction of a
  // cadence before t = 0 (window_ is the period over the cadence, rounded), where no sample is.
  if (c.run == 0) c.runStart = std::max(0.0, t - result_.period);
  ++c.run;
  // Windows ending at w + 1 consecutive samples hold: one more orbit after the first.
  if (c.run == static_cast<long>(window_) + 1) {
    ok = true;
    tStart = c.runStart;
  }
}

void ConvergenceMonitor::add(double t, const orbit::OrbitalElements& elementsRef) {
  const Vec5 err = orbit::wrappedElementErrors(orbit::slowElements(elementsRef), xRef_);
  mean_.add(err);
  // Trailing means over (j - w, j] exist from the (w + 1)-th sample on (as sample 0 opens the window).
  if (mean_.count() <= window_) return;
  const Vec5 mean = mean_.mean();
  judge(loose_, t, mean(0), mean(1), result_.converged, result_.tConverged);
  judge(strict_, t, mean(0), mean(1), result_.strictConverged, result_.tStrictConverged);
  result_.tConfirmed = result_.tConverged + 2.0 * result_.period;
  result_.finalMeanAvailable = true;
  result_.finalMeanErrors = mean;
}

}  // namespace srpgnc::sim
