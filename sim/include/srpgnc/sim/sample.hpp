#pragma once
//! One output row of a run (trajectory.csv; scenarios/README.md documents each column).
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/sim/zero_order_hold.hpp"

namespace srpgnc::sim {

//! [m^2/s^2] the Stark margin written where none exists (orbit energies here are ~1e-3).
inline constexpr double kNoStarkBarrier = -1.0;

struct Sample {
  double t = 0.0;                     //!< [s] since the epoch
  Vec3 r_SA_ACH = Vec3::Zero();       //!< [m] about the centre
  Vec3 v_SA_ACH = Vec3::Zero();       //!< [m/s] inertial velocity, ACH axes
  Mat3 dcm_ACH_N = Mat3::Identity();  //!< the truth's ACH axes at t (N components to ACH components)
  orbit::OrbitalElements elements{};  //!< about the controller's origin (its own signals)
  Status elementsStatus = Status::kOk;
  //! About the reference orbit's own origin r - x_offset x_ACH: what convergence is judged on.
  orbit::OrbitalElements elementsRef{};
  Status elementsRefStatus = Status::kOk;
  double alpha = 0.0, beta = 0.0;              //!< [rad] command in force
  double alphaActual = 0.0, betaActual = 0.0;  //!< [rad] the panel's attitude (differs while slewing)
  Vec3 chi_ACH = Vec3::Zero();                 //!< chi the command in force was computed from
  double V = 0.0;                              //!< Lyapunov function at the row's state (0 when singular)
  double vDotControl =
      0.0;  //!< [V/s] control part of dV/dt at the row's state, command in force (0 in the escape guard)
  Status controllerStatus = Status::kOk;  //!< controller status at the row's state
  double dSun = 0.0;                      //!< [m]
  double g0 = 0.0;                        //!< [m/s^2]
  double sunlit = 1.0;                    //!< [-] visible fraction of the solar disc (truth.shadow)
  double energy = 0.0;                    //!< [m^2/s^2] osculating two-body energy about the centre
  //! [m^2/s^2] E* - E of the Stark model at the row's state (ControllerOutput::stark):
  //! kNoStarkBarrier where no energy confines the orbit at its b1 and L.
  double starkMargin = 0.0;
  bool starkConfined = false;                                   //!< the Stark model confines the row's state
  control::ControlMode mode = control::ControlMode::kLyapunov;  //!< what the command in force was chosen for
  NavigationError nav{};  //!< the navigation filter's error at its latest step (inactive without it)
};

//! The sample of state y at t under the command held (the controller's diagnostics at the row's
//! state come from hold.evaluate(), shared with a control update at the same tick).
[[nodiscard]] Sample makeSample(double t, const State6& y, ZeroOrderHold& hold, const TruthDynamics& dynamics) noexcept;

//! True when every number of the sample is finite.
[[nodiscard]] bool allFinite(const Sample& s) noexcept;

}  // namespace srpgnc::sim
