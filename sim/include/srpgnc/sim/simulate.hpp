#pragma once
//! The closed loop: truth dynamics integrated in N (CVODE or ARKODE, IntegratorOptions), the
//! controller's step() at every control tick with a zero-order hold, samples at the output
//! cadence, events for impact, escape, numerical failure and non-finite states. No files, no YAML: a SimConfig in, a
//! SimResult out, samples streamed to an observer.
#include <vector>

#include "srpgnc/sim/convergence.hpp"
#include "srpgnc/sim/events.hpp"
#include "srpgnc/sim/sample.hpp"
#include "srpgnc/sim/sim_config.hpp"

namespace srpgnc::sim {

//! One knot of the flown panel attitude (SimObserver::onAttitude).
struct AttitudeKnot {
  double t = 0.0;                     //!< [s] since the epoch
  double alpha = 0.0, beta = 0.0;     //!< [rad] the panel's attitude in ACH
  Mat3 dcm_ACH_N = Mat3::Identity();  //!< the truth's ACH axes at t (N components to ACH components)
  bool beforeUpdate = false;          //!< the last knot of a command, at the update that ends it
};

//! How a caller sees a run as it goes (CSV writer, progress bar, Python arrays, campaign
//! statistics). Every method has an empty default.
class SimObserver {
 public:
  virtual ~SimObserver() = default;
  virtual void onSample(const Sample& /*sample*/) {}
  virtual void onEvent(const Event& /*event*/) {}
  //! After each control update at t [s]: the controller's output (the command now held).
  virtual void onControlUpdate(double /*t*/, const control::ControllerOutput& /*output*/) {}
  //! The flown panel attitude as knots of a piecewise-linear history: at t = 0, at each control
  //! update once before the new command (its flag `beforeUpdate`) and once after it, and along
  //! a slew every kSlewKnotAngle and at its end. Linear interpolation between consecutive knots
  //! reproduces the flown attitude (a jump at an update lies between its two knots, which share t).
  virtual void onAttitude(const AttitudeKnot& /*knot*/) {}
  //! After each control tick: simulated time so far and the run length [s].
  virtual void onProgress(double /*t*/, double /*duration*/) {}
  //! Polled after each tick: true stops the run (an event kStopped; the result is incomplete).
  virtual bool stopRequested() { return false; }
};

struct SimResult {
  std::vector<Sample> samples;  //!< every sample when config.keepSamples
  std::vector<Event> events;
  Convergence convergence{};
  IntegratorStats solver{};
  ControlStats control{};
  bool navigationEnabled = false;
  NavigationStats navigation{};                //!< the filter's statistics (config.navigation)
  orbit::OrbitalElements initialCentre{};      //!< initial elements about the body centre
  orbit::OrbitalElements initialController{};  //!< initial elements about the controller origin
  orbit::OrbitalElements initialReference{};   //!< initial elements about the reference origin
  double dEpoch = 0.0;                         //!< [m] Sun distance at the epoch
  double g0Epoch = 0.0;                        //!< [m/s^2] truth g0 at the epoch
  double tEnd = 0.0;                           //!< [s] last sample
  double rMin = 0.0, rMax = 0.0;               //!< [m] over the samples
  //! The Stark model's margin (Sample::starkMargin) at the first sample and its least over the samples.
  double starkMarginInitial = 0.0, starkMarginMin = 0.0;
  bool starkConfinedInitial = false;  //!< the Stark model confines the initial state
  long sampleCount = 0;
  long insideReferenceSphereEvaluations = 0;
  //! The body's shadow (truth.shadow), from the integrator's stops at its boundaries:
  double timeInShadow = 0.0;  //!< [s] with part of the solar disc hidden (penumbra, umbra or annular)
  double timeInUmbra = 0.0;   //!< [s] inside the inner cone (umbra, or the annular region far away)
  long shadowEntries = 0;     //!< entries into the penumbra cone
  double wallSeconds = 0.0;
  bool complete = true;  //!< false when stopped by the observer

  //! A numerical failure or a non-finite state: the run's numbers stop there (exit code 3).
  [[nodiscard]] bool failed() const noexcept;
  //! The message of the first failure event, "" when none.
  [[nodiscard]] std::string failureMessage() const;
};

//! Run the closed loop. Throws ConfigError for a configuration that cannot run (checkConfig);
//! a numerical failure is an event in the result, never an exception.
[[nodiscard]] SimResult simulate(const SimConfig& config, SimObserver& observer);
[[nodiscard]] SimResult simulate(const SimConfig& config);

//! Configure every component simulate() configures (checkConfig, the truth models, the
//! controller and its hold, the events, the integrator) and integrate nothing: throws the
//! ConfigError simulate() would throw. What `srpgnc validate` and the scenario reader check.
void checkRunnable(const SimConfig& config);

}  // namespace srpgnc::sim
