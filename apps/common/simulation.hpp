#pragma once
//! The closed-loop scenario simulation: full-fidelity dynamics (gravity field, solar tide,
//! optical SRP along the real heliocentric orbit) integrated by CVODE in N, the controller's
//! step() every control period with a zero-order hold, events for impact and escape.
#include <functional>
#include <string>
#include <vector>

#include "cvode_integrator.hpp"
#include "scenario.hpp"

namespace srpgnc::app {

//! One row of trajectory.csv.
struct Sample {
  double t = 0.0;                         //!< [s] since the epoch
  Vec3 r_ACH = Vec3::Zero();              //!< [m] about the centre
  Vec3 v_ACH = Vec3::Zero();              //!< [m/s] inertial velocity, ACH axes
  orbit::OrbitalElements elements{};      //!< about the controller origin
  Status elementsStatus = Status::kOk;
  double alpha = 0.0, beta = 0.0;         //!< [rad] command in force
  Vec3 chi = Vec3::Zero();                //!< chi the command in force was computed from
  double V = 0.0;                         //!< Lyapunov function at the row's state
  double vDotControl = 0.0;               //!< control part of dV/dt at the row's state, command in force
  double dSun = 0.0;                      //!< [m]
  double g0 = 0.0;                        //!< [m/s^2]
  double energy = 0.0;                    //!< [m^2/s^2] osculating two-body energy about the centre
};

struct Event {
  std::string type;    //!< "impact", "escape_radius", "escape_energy"
  double t = 0.0;      //!< [s]
  std::string detail;
};

struct SimulationResult {
  std::vector<Sample> samples;
  std::vector<Event> events;
  IntegratorStats stats;
  double wallSeconds = 0.0;
  long controlUpdates = 0;
  long alphaAtLimit = 0;                  //!< updates with alpha = alpha_max
  std::array<long, 4> controllerStatusCounts{};  //!< ok, no authority, singular, non-finite
  orbit::OrbitalElements initialCentre{}; //!< initial elements about the body centre
  orbit::OrbitalElements initialController{};
  orbit::OrbitalElements reference{};     //!< about the shifted origin
  double referenceXOffset = 0.0;          //!< [m]
  double referenceEq21E = 0.0;            //!< e_r from Eq. 21 (for the record, even when e is tabulated)
  double dEpoch = 0.0;                    //!< [m]
  double g0Epoch = 0.0;                   //!< [m/s^2]
  double rImpact = 0.0;                   //!< [m]
  std::string numericalError;             //!< non-empty when CVODE failed (exit code 3)
};

//! Progress callback: simulated seconds so far.
using Progress = std::function<void(double tSimulated)>;

//! Run a scenario. Never throws for a numerical failure: the result carries it with the data
//! produced up to then. Throws InputError for inconsistent input found while setting up.
[[nodiscard]] SimulationResult simulate(const Scenario& scenario, const Progress& progress = {});

//! Orbit-mean convergence (DESIGN.md §7): trailing one-orbit means of a and e within the
//! tolerances, held for one more orbit. tConverged is the start of the first such window.
struct Convergence {
  double period = 0.0;       //!< [s] the orbit period the windows span
  bool converged = false;
  double tConverged = 0.0;   //!< [s] start of the first window
  double tConfirmed = 0.0;   //!< [s] tConverged + 2 periods: when the criterion is known to hold
  bool strictConverged = false;
  double tStrictConverged = 0.0;
  bool finalMeanAvailable = false;
  double finalMeanDa = 0.0;  //!< [m] mean of a - a_r over the last orbit
  double finalMeanDe = 0.0;  //!< [-]
};
[[nodiscard]] Convergence analyseConvergence(const std::vector<Sample>& samples, double aRef, double eRef, double period,
                                             double tolA, double tolE, double strictTolA, double strictTolE);

}  // namespace srpgnc::app
