// A closed loop from C++ without any YAML file: the paper's S2 with point-mass gravity, solar
// tide and SRP for 35 days, built as a sim::SimConfig, run by sim::simulate(), samples streamed
// to an observer that tracks the Lyapunov function V.
#include <cstdio>

#include "bennu.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace {
class VTracker final : public srpgnc::sim::SimObserver {
 public:
  double first = -1.0, last = 0.0;
  void onSample(const srpgnc::sim::Sample& s) override {
    if (first < 0.0) first = s.V;
    last = s.V;
  }
};
}  // namespace

int main() {
  using namespace srpgnc;
  sim::SimConfig c;
  c.epoch = example::paperEpoch();
  c.duration = daysToSeconds(35.0);
  c.body.mu = example::kBennuMu;
  c.body.orbit = example::bennuOrbit();
  c.body.rotation.pole = frames::PoleModel::kAlongMinusAchZ;
  c.body.rotation.spinRate = kTwoPi / hoursToSeconds(4.29);
  c.truth.gravity = sim::GravityModel::kPointMass;
  c.truth.srpParams = example::osirisRex();
  control::FrozenReferenceDesign design;
  design.a = 2000.0;
  design.e = 0.0707;
  design.epoch = c.epoch;
  design.bodyOrbit = c.body.orbit;
  control::FrozenReference ref;
  if (!control::designFrozenReference(design, c.body.mu, c.truth.srpParams, c.controller, ref).ok()) return 1;
  c.controller.alphaMax = degToRad(15.0);
  c.controller.origin = control::ElementOrigin::kCentre;
  c.controller.qlaw.angleDerivative = control::AngleDistanceDerivative::kExact;
  Vec3 r, v;
  if (orbit::cartesianFromElements(ref.elements, c.body.mu, r, v) != Status::kOk) return 1;
  c.r0_ACH = r + Vec3(ref.xOffset, 0.0, 0.0);  // the reference periapsis
  c.v0_ACH = v + Vec3(0.0, 0.005, 0.0);        // + 5 mm/s along y_ACH
  c.events.impactRadius = 290.0;               // [m] Bennu's circumscribing radius
  c.keepSamples = false;                       // streamed to the observer only
  VTracker tracker;
  const sim::SimResult res = sim::simulate(c, tracker);
  std::printf("simulated %.1f d in %.3f s: %ld samples, %ld RHS evaluations, %zu events\n", secondsToDays(res.tEnd),
              res.wallSeconds, res.sampleCount, res.solver.rhsEvals, res.events.size());
  std::printf("V: %.4e -> %.4e; r in [%.0f, %.0f] m\n", tracker.first, tracker.last, res.rMin, res.rMax);
  const sim::Convergence& conv = res.convergence;
  std::printf("converged (orbit mean about the reference origin): %s, window start %.1f d\n",
              conv.converged ? "yes" : "no", secondsToDays(conv.tConverged));
  // What stationkeeping promises: bound, and converged within the run.
  const bool ok = res.events.empty() && !res.failed() && conv.converged;
  std::printf("closed loop: %s\n", ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
