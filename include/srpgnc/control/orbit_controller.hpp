#pragma once
//! The SRP-based orbit controller behind configure()/step() (paper §"SRP-based orbit control"):
//! osculating elements about the controller origin -> gain -> chi -> optimal attitude (Eq. 9).
//! step() is noexcept and never allocates.
#include <Eigen/Geometry>

#include "srpgnc/control/attitude_law.hpp"
#include "srpgnc/control/constant_gain.hpp"
#include "srpgnc/control/qlaw_gain.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/time/epoch.hpp"

namespace srpgnc::control {

enum class GainKind { kConstant, kQlaw };

//! Origin of the controller's osculating elements (DESIGN.md §2, §7).
enum class ElementOrigin {
  kShifted,  //!< r_SA - x_offset x_ACH: the origin of the reference orbit
  kCentre,   //!< the asteroid centre of mass
};

struct ControllerParams {
  double mu = 0.0;                      //!< [m^3/s^2] gravitational parameter of the body, > 0
  srp::OpticalSrpParams srp{};          //!< spacecraft optical properties and sigma
  double alphaMax = 15.0 * kDegToRad;   //!< [rad] maximum pitch, in (0, pi/2]
  bool controlEnabled = true;           //!< false: fly Sun-facing (alpha = 0) but still report V, chi
  GainKind gain = GainKind::kQlaw;
  ConstantGainParams constantGain{};
  QlawParams qlaw{};
  ElementOrigin origin = ElementOrigin::kCentre;   //!< default: reproduces S2 with the 16x16 field
  orbit::OrbitalElements reference{};   //!< target elements about the shifted origin (ACH axes)
  double xOffset = 0.0;                 //!< [m] shifted origin at xOffset x_ACH from the body centre
};

struct ControllerInput {
  time::Epoch t;                        //!< [s TDB] time of the measurement
  Vec3 r_SA_N = Vec3::Zero();           //!< [m] spacecraft relative to the body, N axes
  Vec3 v_SA_N = Vec3::Zero();           //!< [m/s] inertial velocity relative to the body, N axes
  ephemeris::HeliocentricState sun{};   //!< heliocentric state of the body at t
};

struct ControllerOutput {
  double alpha = 0.0;                           //!< [rad] commanded pitch
  double beta = 0.0;                            //!< [rad] commanded clock
  Vec3 n_ACH = Vec3(-1.0, 0.0, 0.0);            //!< [-] panel normal in ACH (alpha = 0: -x_ACH)
  //! [-] ACH -> panel frame P: z_P = n, x_P = dn/dalpha (unit), y_P = z_P x x_P.
  Mat3 dcm_P_ACH = Mat3::Identity();
  Eigen::Quaterniond quat_ACH_P = Eigen::Quaterniond::Identity();  //!< rotation matrix = dcm_ACH_P
  Vec3 chi_ACH = Vec3::Zero();                  //!< steering vector the command was computed from
  double V = 0.0;                               //!< Lyapunov function value
  double vDotControl = 0.0;                     //!< [V/s] control part of dV/dt at the command
  double g0 = 0.0;                              //!< [m/s^2] sigma P(d)
  orbit::OrbitalElements elements{};            //!< osculating elements about the controller origin
  Status elementsStatus = Status::kOk;          //!< classification of those elements
  Vec5 elementErrors = Vec5::Zero();            //!< [m, -, rad, rad, rad] x - x_r (angles wrapped)
  Vec3 r_SA_ACH = Vec3::Zero();                 //!< [m] position in ACH axes (about the centre)
  Vec3 v_SA_ACH = Vec3::Zero();                 //!< [m/s] inertial velocity in ACH axes
  Vec3 a_srp_ACH = Vec3::Zero();                //!< [m/s^2] SRP acceleration of the command
};

class OrbitController {
 public:
  [[nodiscard]] ParamStatus configure(const ControllerParams& params) noexcept;

  //! One control update. Status: kOk; kNoControlAuthority (the least harmful attitude is
  //! commanded); kSingularElements (near-circular, near-equatorial or unbound: Sun-facing
  //! command, chi = 0); kNonFinite (non-finite input: Sun-facing command, all outputs finite);
  //! kNotConfigured.
  [[nodiscard]] Status step(const ControllerInput& in, ControllerOutput& out) const noexcept;

  [[nodiscard]] const ControllerParams& params() const noexcept { return params_; }
  [[nodiscard]] const srp::OpticalSrp& srp() const noexcept { return srp_; }
  [[nodiscard]] const SrpAttitudeLaw& attitudeLaw() const noexcept { return law_; }

  //! Panel frame and quaternion of an attitude (alpha, beta).
  static void attitudeFrames(double alpha, double beta, ControllerOutput& out) noexcept;

 private:
  ControllerParams params_{};
  srp::OpticalSrp srp_{};
  SrpAttitudeLaw law_{};
  ConstantGain constantGain_{};
  QlawGain qlawGain_{};
  Vec5 xRef_ = Vec5::Zero();
  bool configured_ = false;
};

}  // namespace srpgnc::control
