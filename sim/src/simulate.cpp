#include "srpgnc/sim/simulate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/frames/ach_frame.hpp"

namespace srpgnc::sim {

namespace {

//! [-] relative slack when matching the time CVODE returned with a tick or an output time: with a
//! stop time CVODE returns tout exactly, up to the rounding of k * period.
constexpr double kTimeMatchRelative = 1e-9;
bool sameTime(double a, double b) { return std::abs(a - b) <= kTimeMatchRelative * std::max(1.0, std::abs(b)); }

//! Samples at the output cadence (and the final state): checked finite, fed to the convergence
//! monitor, to the result and to the observer.
class SampleRecorder {
 public:
  SampleRecorder(const SimConfig& config, ZeroOrderHold& hold, const TruthDynamics& dynamics, SimObserver& observer,
                 SimResult& result)
      : config_(config),
        hold_(hold),
        dynamics_(dynamics),
        observer_(observer),
        result_(result),
        convergence_(config.controller.reference, config.controller.mu, config.outputCadence) {}

  [[nodiscard]] double nextOutputTime() const noexcept { return static_cast<double>(next_) * config_.outputCadence; }

  //! Record the sample at t; onCadence feeds the convergence windows. False: the sample was not
  //! finite, an event was recorded and the run must stop.
  bool record(double t, const State6& y, bool onCadence) {
    const Sample s = makeSample(t, y, hold_, dynamics_);
    if (!allFinite(s)) {
      addEvent(result_, observer_,
               {EventKind::kNonFiniteState, t, "a sample value is not finite (state, elements or controller)"});
      return false;
    }
    if (onCadence) {
      convergence_.add(t, s.elementsRef);
      ++next_;
    }
    const double r = s.r_SA_ACH.norm();
    result_.rMin = result_.sampleCount == 0 ? r : std::min(result_.rMin, r);
    if (result_.sampleCount == 0) {
      result_.starkMarginInitial = result_.starkMarginMin = s.starkMargin;
      result_.starkConfinedInitial = s.starkConfined;
    }
    result_.starkMarginMin = std::min(result_.starkMarginMin, s.starkMargin);
    result_.rMax = std::max(result_.rMax, r);
    result_.tEnd = t;
    ++result_.sampleCount;
    if (config_.keepSamples) result_.samples.push_back(s);
    observer_.onSample(s);
    return true;
  }

  [[nodiscard]] const Convergence& convergence() const noexcept { return convergence_.result(); }

  static void addEvent(SimResult& result, SimObserver& observer, const Event& e) {
    result.events.push_back(e);
    observer.onEvent(e);
  }

 private:
  const SimConfig& config_;
  ZeroOrderHold& hold_;
  const TruthDynamics& dynamics_;
  SimObserver& observer_;
  SimResult& result_;
  ConvergenceMonitor convergence_;
  long next_ = 0;
};

//! [rad] largest turn of the panel normal between two attitude knots along a slew: linear
//! interpolation of the quaternions of two knots phi apart leaves the great circle by about
//! phi^2 / 8 (1.9e-3 deg at 1 deg).
constexpr double kSlewKnotAngle = 1.0 * kPi / 180.0;

//! The flown attitude at t as a knot to the observer.
void emitAttitude(const TruthDynamics& dynamics, SimObserver& observer, double t, bool beforeUpdate) {
  AttitudeKnot k;
  k.t = t;
  dynamics.attitudeAt(t, k.alpha, k.beta);
  k.dcm_ACH_N = dynamics.at(t).dcm_ACH_N;
  k.beforeUpdate = beforeUpdate;
  observer.onAttitude(k);
}

//! The flown attitude on [t0, t1] (a segment without a control update) to the observer: the
//! knots along a slew under way and at its end.
void emitSlewKnots(const TruthDynamics& dynamics, double t0, double t1, SimObserver& observer) {
  const double tEnd = std::min(dynamics.slewEnd(), t1);
  if (!(tEnd > t0)) return;
  const double rate = dynamics.slewRate();
  const double dt = rate > 0.0 ? kSlewKnotAngle / rate : tEnd - t0;
  const long n = std::max(1L, static_cast<long>(std::ceil((tEnd - t0) / dt)));
  for (long k = 1; k <= n; ++k) {
    emitAttitude(dynamics, observer, k == n ? tEnd : t0 + static_cast<double>(k) * (tEnd - t0) / static_cast<double>(n),
                 false);
  }
}

State6 initialState(const SimConfig& c, const TruthDynamics& dynamics, SimResult& res) {
  const TimeTerms& t0 = dynamics.at(0.0);
  res.dEpoch = t0.sun.d;
  res.g0Epoch = dynamics.srp().g0(t0.sun.d);
  const control::ControllerParams& p = c.controller;
  (void)orbit::elementsFromCartesian(c.r0_ACH, c.v0_ACH, c.body.mu, res.initialCentre);
  (void)orbit::elementsFromCartesian(c.r0_ACH - control::controllerOrigin_ACH(p), c.v0_ACH, p.mu,
                                     res.initialController);
  (void)orbit::elementsFromCartesian(c.r0_ACH - control::referenceOrigin_ACH(p), c.v0_ACH, p.mu, res.initialReference);
  const Vec3 r = t0.dcm_ACH_N.transpose() * c.r0_ACH, v = t0.dcm_ACH_N.transpose() * c.v0_ACH;
  return {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
}

}  // namespace

bool SimResult::failed() const noexcept {
  return std::any_of(events.begin(), events.end(), [](const Event& e) {
    return e.kind == EventKind::kNumericalFailure || e.kind == EventKind::kNonFiniteState;
  });
}

std::string SimResult::failureMessage() const {
  for (const Event& e : events) {
    if (e.kind == EventKind::kNumericalFailure || e.kind == EventKind::kNonFiniteState) {
      return std::string(toString(e.kind)) + ": " + e.detail;
    }
  }
  return "";
}

void checkRunnable(const SimConfig& config) {
  TruthDynamics dynamics(config);
  const ZeroOrderHold hold(config, dynamics);
  const EventFunctions events(config.events, config.body.mu);
  (void)makeIntegrator(
      config.integrator, [](double, const State6&, State6&) { return 0; }, events.count(),
      [](double, const State6&, double*) {});
}

SimResult simulate(const SimConfig& config) {
  SimObserver none;
  return simulate(config, none);
}

SimResult simulate(const SimConfig& config, SimObserver& observer) {
  const auto wallStart = std::chrono::steady_clock::now();
  SimResult res;
  TruthDynamics dynamics(config);
  ZeroOrderHold hold(config, dynamics);
  const EventFunctions events(config.events, config.body.mu);
  SampleRecorder recorder(config, hold, dynamics, observer, res);
  if (config.keepSamples && config.outputCadence > 0.0 && config.duration > 0.0) {
    // One allocation for the rows on the cadence (and a few at events): no copies as it grows.
    constexpr double kMaxReserved = 1e7;  // rows: a bound on the guess, not on the run
    res.samples.reserve(static_cast<std::size_t>(std::min(config.duration / config.outputCadence + 8.0, kMaxReserved)));
  }
  const Integrator::Rhs rhs = [&dynamics](double t, const State6& y, State6& dy) { return dynamics.rhs(t, y, dy); };
  // The roots: the events that end the run, then the shadow's boundaries (kinks of the force,
  // where the integration restarts).
  const int nEvents = events.count();
  const std::unique_ptr<Integrator> integrator =
      makeIntegrator(config.integrator, rhs, nEvents + dynamics.shadowRootCount(),
                     [&events, &dynamics, nEvents](double t, const State6& y, double* g) {
                       events.evaluate(y, g);
                       dynamics.shadowRoots(t, Vec3(y[0], y[1], y[2]), g + nEvents);
                     });
  // Samples between control ticks come from a second integration (same method and
  // tolerances) started at the last stop of the main one: the main integration stops only at
  // ticks, slew ends and roots, so its solution does not depend on the output cadence.
  const std::unique_ptr<Integrator> sampler =
      makeIntegrator(config.integrator, rhs, 0, [](double, const State6&, double*) {});
  State6 y = initialState(config, dynamics, res);
  double t = 0.0;
  bool stopped = false;
  // The shadow's boundary functions (penumbra, umbra; negative inside) at (tt, yy) moved on by dt
  // along the velocity: where the spacecraft is, set at the start and after each crossing.
  const auto boundaries = [&dynamics](double tt, const State6& yy, double dt) {
    std::array<double, 2> g{1.0, 1.0};
    dynamics.shadowRoots(tt + dt, Vec3(yy[0] + dt * yy[3], yy[1] + dt * yy[4], yy[2] + dt * yy[5]), g.data());
    return g;
  };
  const std::array<double, 2> g0 = boundaries(t, y, 0.0);
  bool inShadow = g0[0] < 0.0, inUmbra = g0[1] < 0.0;
  const auto accumulateShadow = [&](double dt) {
    if (inShadow) res.timeInShadow += dt;
    if (inUmbra) res.timeInUmbra += dt;
  };
  // A shadow boundary found by the solver at t (from the last stop tFrom, yFrom): the root's time
  // and state come from the solver's interpolant (0.05 s and 1 cm off at 2 km with 1000 s
  // steps), so the boundary is refined on the solution itself: integrate to t as a stop time,
  // one Newton step on the boundary function (its rate by a central difference along the
  // velocity), and integrate to 1 microsecond past the refined time, so that the restart starts
  // on the far side of the kink and the solver does not find the same root again. The region
  // flags are the boundary functions' signs there; the time up to the boundary is counted first.
  const auto crossShadowBoundary = [&](double tFrom, const State6& yFrom, double tStop, std::size_t which) {
    const auto integrateTo = [&](double tEnd) {
      double ts = tFrom;
      y = yFrom;
      sampler->reset(tFrom, yFrom);
      (void)sampler->advance(tEnd, tEnd, ts, y);
      t = ts;
    };
    integrateTo(t);
    constexpr double kDt = 1.0, kPast = 1e-6;  // [s]
    const double rate = (boundaries(t, y, kDt)[which] - boundaries(t, y, -kDt)[which]) / (2.0 * kDt);
    if (rate != 0.0) integrateTo(std::clamp(t - boundaries(t, y, 0.0)[which] / rate + kPast, tFrom, tStop));
    accumulateShadow(t - tFrom);  // up to the boundary, in the region before it
    const std::array<double, 2> g = boundaries(t, y, 0.0);
    if (g[0] < 0.0 && !inShadow) ++res.shadowEntries;
    inShadow = g[0] < 0.0;
    inUmbra = g[1] < 0.0;
  };
  // The samples on the cadence strictly inside (t0, t1), from (t0, y0); false: stop the run.
  const auto recordInterior = [&](double t0, const State6& y0, double t1) {
    bool started = false;
    for (double tOut = recorder.nextOutputTime(); tOut < t1 && !sameTime(tOut, t1); tOut = recorder.nextOutputTime()) {
      if (!started) sampler->reset(t0, y0);
      started = true;
      double ts = t0;
      State6 ys = y0;
      (void)sampler->advance(tOut, tOut, ts, ys);
      if (!recorder.record(ts, ys, true)) return false;
    }
    return true;
  };
  // The integration from t to the control tick tTick, the samples on the way recorded, stopping
  // at the slew end tSlewEnd (a kink of the force inside the period) and restarting past it.
  enum class Reached { kTick, kRoot, kStopped };  // kStopped: a sample stopped the run (non-finite)
  const auto advanceToTick = [&](double tTick, double tSlewEnd) {
    for (;;) {
      const bool slewing = tSlewEnd > t && tSlewEnd < tTick && !sameTime(t, tSlewEnd);
      const double tStop = slewing ? tSlewEnd : tTick;
      const double tFrom = t;
      const State6 yFrom = y;
      bool root = integrator->advance(tStop, tStop, t, y) == Integrator::Outcome::kRoot;
      const auto& found = integrator->rootsFound();
      bool shadowBoundary = false;
      if (root && dynamics.shadowRootCount() > 0) {
        shadowBoundary =
            found[static_cast<std::size_t>(nEvents)] != 0 || found[static_cast<std::size_t>(nEvents) + 1] != 0;
        root = std::any_of(found.begin(), found.begin() + nEvents, [](int f) { return f != 0; });
      }
      if (shadowBoundary && !root) {
        crossShadowBoundary(tFrom, yFrom, tStop, found[static_cast<std::size_t>(nEvents)] != 0 ? 0 : 1);
      } else {
        accumulateShadow(t - tFrom);
      }
      if (!recordInterior(tFrom, yFrom, t)) return Reached::kStopped;
      if (root) {
        for (int k = 0; k < nEvents; ++k) {
          if (found[static_cast<std::size_t>(k)] != 0) SampleRecorder::addEvent(res, observer, {events.kind(k), t, ""});
        }
        (void)recorder.record(t, y, false);
        return Reached::kRoot;
      }
      if (sameTime(t, tTick)) hold.navigate(t, y);  // the filter's step, before the tick's sample
      if (sameTime(t, recorder.nextOutputTime()) && !recorder.record(t, y, true)) return Reached::kStopped;
      if (sameTime(t, tTick)) return Reached::kTick;
      // The slew ended or a shadow boundary was crossed: restart past the kink.
      if (shadowBoundary || (slewing && sameTime(t, tSlewEnd))) integrator->reset(t, y);
    }
  };
  try {
    integrator->reset(t, y);
    hold.navigate(t, y);
    hold.update(t, y);
    observer.onControlUpdate(t, hold.held());
    emitAttitude(dynamics, observer, t, false);
    stopped = !recorder.record(t, y, true);
    for (long tick = 1; !stopped; ++tick) {
      const double tTick = std::min(static_cast<double>(tick) * config.controlPeriod, config.duration);
      dynamics.beginSegment(t, tTick);
      const double tSegment = t;
      stopped = advanceToTick(tTick, dynamics.slewEnd()) != Reached::kTick;
      emitSlewKnots(dynamics, tSegment, t, observer);
      emitAttitude(dynamics, observer, t, !stopped && t < config.duration && !sameTime(t, config.duration));
      if (stopped || t >= config.duration || sameTime(t, config.duration)) break;
      hold.update(t, y);
      observer.onControlUpdate(t, hold.held());
      emitAttitude(dynamics, observer, t, false);
      integrator->reset(t, y);  // the right-hand side jumps: restart the multistep history
      observer.onProgress(t, config.duration);
      if (observer.stopRequested()) {
        SampleRecorder::addEvent(res, observer, {EventKind::kStopped, t, "stop requested"});
        res.complete = false;
        stopped = true;
      }
    }
    if (!stopped && res.tEnd < t - 1e-9) (void)recorder.record(t, y, false);  // final state off the cadence
  } catch (const NumericalError& ex) {
    SampleRecorder::addEvent(res, observer, {EventKind::kNumericalFailure, t, ex.what()});
  }
  res.convergence = recorder.convergence();
  res.solver = integrator->stats();
  res.control = hold.stats();
  if (const Navigation* nav = hold.navigation()) {
    res.navigationEnabled = true;
    res.navigation = nav->stats();
  }
  res.insideReferenceSphereEvaluations = dynamics.insideReferenceSphereEvaluations();
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return res;
}

}  // namespace srpgnc::sim
