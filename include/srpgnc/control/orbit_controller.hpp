#pragma once
//! The SRP-based orbit controller behind configure()/step() (paper §"SRP-based orbit control"):
//! osculating elements about the controller origin -> gain -> chi -> optimal attitude (Eq. 9).
//! step() is noexcept and never allocates.
#include <Eigen/Geometry>

#include "srpgnc/control/attitude_law.hpp"
#include "srpgnc/control/constant_gain.hpp"
#include "srpgnc/control/deadband.hpp"
#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/control/qlaw_gain.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/orbit/stark.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/core/enum_table.hpp"
#include "srpgnc/time/epoch.hpp"

namespace srpgnc::control {

enum class GainKind { kConstant, kQlaw };
inline constexpr std::array<EnumName<GainKind>, 2> kGainKindNames{
    {{GainKind::kConstant, "constant"}, {GainKind::kQlaw, "qlaw"}}};

//! Origin of the controller's osculating elements (docs/design.md §2, §7). No default: kUnset makes
//! configure() fail with the field named.
enum class ElementOrigin {
  kUnset,    //!< not chosen: configure() fails
  kShifted,  //!< r_SA - x_offset x_ACH: the origin of the reference orbit
  kCentre,   //!< the asteroid centre of mass
};
inline constexpr std::array<EnumName<ElementOrigin>, 2> kElementOriginNames{
    {{ElementOrigin::kCentre, "centre"}, {ElementOrigin::kShifted, "shifted"}}};

//! What the command of an update was chosen for.
enum class ControlMode {
  kLyapunov,     //!< the Lyapunov / Q-law command (Eq. 9 with the gain's chi)
  kEscapeGuard,  //!< escape guard: the attitude that removes orbital energy fastest (chi = -v)
  kDeadband,     //!< deadband: Sun-facing while the orbit-mean errors are inside the band (DeadbandMonitor)
  kStarkRescue,  //!< Stark rescue: the attitude that raises the confinement margin fastest (chi = its v-gradient)
};
inline constexpr std::array<EnumName<ControlMode>, 4> kControlModeNames{{{ControlMode::kLyapunov, "lyapunov"},
                                                                         {ControlMode::kEscapeGuard, "escape_guard"},
                                                                         {ControlMode::kDeadband, "deadband"},
                                                                         {ControlMode::kStarkRescue, "stark_rescue"}}};

struct ControllerParams {
  double mu = 0.0;                     //!< [m^3/s^2] gravitational parameter of the body, > 0
  srp::OpticalSrpParams srp{};         //!< spacecraft optical properties and sigma
  double alphaMax = 15.0 * kDegToRad;  //!< [rad] maximum pitch, in (0, pi/2]
  bool controlEnabled = true;          //!< false: fly Sun-facing (alpha = 0) but still report V, chi
  GainKind gain = GainKind::kQlaw;
  ConstantGainParams constantGain{};
  QlawParams qlaw{};
  ElementOrigin origin = ElementOrigin::kUnset;  //!< must be chosen (docs/control.md)
  orbit::OrbitalElements reference{};            //!< target elements about the shifted origin (ACH axes)
  double xOffset = 0.0;                          //!< [m] shifted origin at xOffset x_ACH from the body centre
  //! [m] escape guard (docs/control.md): when the osculating orbit about the body centre is
  //! unbound or its apoapsis radius exceeds this, the command is the attitude that makes
  //! dE/dt = v . a_srp smallest (the attitude law with chi = -v); 0 (the paper): off.
  double escapeGuardApoapsis = 0.0;
  //! Stark rescue (docs/control.md): while the confinement margin of the state
  //! (ControllerOutput::stark) is below starkRescueMargin [m^2/s^2], in [0, 0.01], the command is
  //! the attitude that raises the margin fastest (the attitude law with chi = d margin/dv;
  //! chi = -v where no energy confines). After the escape guard, before the Lyapunov law. On by
  //! default (it loses no case the paper's law captures: docs/capture.md); false: the paper's law.
  bool starkRescue = true;
  double starkRescueMargin = 0.0;
  //! Deadband on the one-orbit mean a and e errors about the reference origin (deadband.hpp);
  //! both 0 (the paper): off. Applied by the caller that keeps the history (sim::ZeroOrderHold).
  DeadbandParams deadband{};
};

struct ControllerInput {
  Vec3 r_SA_N = Vec3::Zero();          //!< [m] spacecraft relative to the body, N axes
  Vec3 v_SA_N = Vec3::Zero();          //!< [m/s] inertial velocity relative to the body, N axes
  ephemeris::HeliocentricState sun{};  //!< heliocentric state of the body at t
};

//! ACH -> P of the idle attitude alpha = beta = 0 (srp::panelFrameACH(0, 0)): x_P = z_ACH,
//! y_P = y_ACH, z_P = n = -x_ACH.
[[nodiscard]] inline Mat3 idlePanelFrameACH() noexcept {
  Mat3 m;
  m << 0.0, 0.0, 1.0,  //
      0.0, 1.0, 0.0,   //
      -1.0, 0.0, 0.0;
  return m;
}

struct ControllerOutput {
  double alpha = 0.0;                 //!< [rad] commanded pitch
  double beta = 0.0;                  //!< [rad] commanded clock
  Vec3 n_ACH = Vec3(-1.0, 0.0, 0.0);  //!< [-] panel normal in ACH (alpha = 0: -x_ACH)
  //! [-] ACH -> panel frame P: z_P = n, x_P = dn/dalpha (unit), y_P = z_P x x_P.
  Mat3 dcm_P_ACH = idlePanelFrameACH();
  //! Rotation matrix = dcm_ACH_P (idle: a turn of -90 deg about y_ACH).
  Eigen::Quaterniond quat_ACH_P = Eigen::Quaterniond(std::sqrt(0.5), 0.0, -std::sqrt(0.5), 0.0);
  Vec3 chi_ACH = Vec3::Zero();                //!< steering vector the command was computed from
  double V = 0.0;                             //!< Lyapunov function value
  double vDotControl = 0.0;                   //!< [V/s] control part of dV/dt at the command (0 in kEscapeGuard)
  double g0 = 0.0;                            //!< [m/s^2] sigma P(d)
  orbit::OrbitalElements elements{};          //!< osculating elements about the controller origin
  Status elementsStatus = Status::kOk;        //!< classification of those elements
  Vec5 elementErrors = Vec5::Zero();          //!< [m, -, rad, rad, rad] x - x_r (angles wrapped)
  Vec3 r_SA_ACH = Vec3::Zero();               //!< [m] position in ACH axes (about the centre)
  Vec3 v_SA_ACH = Vec3::Zero();               //!< [m/s] inertial velocity in ACH axes
  Vec3 a_srp_ACH = Vec3::Zero();              //!< [m/s^2] SRP acceleration of the command
  ControlMode mode = ControlMode::kLyapunov;  //!< what the command was chosen for
  double energy = 0.0;                        //!< [m^2/s^2] osculating two-body energy about the centre
  //! Confinement of the state in the Stark model (orbit/stark.hpp): mu and the Sun-facing force
  //! g0 (C1 + C2 + C3) along +x_ACH, from the controller's knowledge.
  orbit::StarkConfinement stark{};
};

//! [m] origin of the reference orbit in ACH axes: x_offset x_ACH from the body centre (Eq. 22).
[[nodiscard]] inline Vec3 referenceOrigin_ACH(const ControllerParams& p) noexcept { return {p.xOffset, 0.0, 0.0}; }
//! [m] origin of the controller's own elements in ACH axes: the reference origin (kShifted) or
//! the body centre (kCentre).
[[nodiscard]] inline Vec3 controllerOrigin_ACH(const ControllerParams& p) noexcept {
  return p.origin == ElementOrigin::kShifted ? referenceOrigin_ACH(p) : Vec3::Zero();
}

//! A frozen terminator orbit to target (Eqs. 21-22), designed at an epoch.
struct FrozenReferenceDesign {
  double a = 0.0;  //!< [m] semi-major axis about the shifted origin
  double e = 0.0;  //!< [-] tabulated e_r (Table 4); 0 takes Eq. 21's value
  FrozenEccentricityForm form = FrozenEccentricityForm::kPaperMatching;  //!< form of Eq. 21
  time::Epoch epoch;                                                     //!< [s TDB] design epoch (Sun distance and g0)
  ephemeris::HeliocentricElements bodyOrbit{};                           //!< heliocentric orbit of the body
};

//! What the design gives: the reference elements, the origin offset, and the numbers behind them.
struct FrozenReference {
  orbit::OrbitalElements elements{};  //!< about the shifted origin (ACH axes), f = 0 (periapsis)
  double xOffset = 0.0;               //!< [m] Eq. 22 with the e_r used
  double eq21E = 0.0;                 //!< [-] e_r of Eq. 21 (for the record when e is tabulated)
  double sunDistance = 0.0;           //!< [m] at the design epoch
  double g0 = 0.0;                    //!< [m/s^2] sigma P(d) at the design epoch
};

//! Design a frozen terminator reference for a spacecraft `srp` around a body `mu` and write it
//! into `params` (reference, xOffset, mu, srp): the one call a user needs before choosing the
//! gain, origin and derivative. Fails with the field named (a, e, srp.*, bodyOrbit.*, mu).
[[nodiscard]] ParamStatus designFrozenReference(const FrozenReferenceDesign& design, double mu,
                                                const srp::OpticalSrpParams& srp, ControllerParams& params,
                                                FrozenReference& out) noexcept;

class OrbitController {
 public:
  [[nodiscard]] ParamStatus configure(const ControllerParams& params) noexcept;

  //! One control update. Status: kOk; kNoControlAuthority (the least harmful attitude is
  //! commanded); kSingularElements (near-circular, near-equatorial or unbound: Sun-facing
  //! command, chi = 0); kNonFinite (non-finite input, or a gain that overflowed: Sun-facing
  //! command, all outputs finite); kNotConfigured. The gain's own status is passed on.
  [[nodiscard]] Status step(const ControllerInput& in, ControllerOutput& out) const noexcept;

  [[nodiscard]] const ControllerParams& params() const noexcept { return params_; }
  [[nodiscard]] const srp::OpticalSrp& srp() const noexcept { return srp_; }
  [[nodiscard]] const SrpAttitudeLaw& attitudeLaw() const noexcept { return law_; }

  //! Panel frame and quaternion of an attitude (alpha, beta).
  static void attitudeFrames(double alpha, double beta, ControllerOutput& out) noexcept;
  //! The same from a command's own cosines and sines.
  static void attitudeFrames(const AttitudeCommand& cmd, ControllerOutput& out) noexcept;

 private:
  ControllerParams params_{};
  srp::OpticalSrp srp_{};
  SrpAttitudeLaw law_{};
  ConstantGain constantGain_{};
  QlawGain qlawGain_{};
  Vec5 xRef_ = Vec5::Zero();
  bool configured_ = false;
  //! The command of a mode that steers chi directly (escape guard, Stark rescue), at Sun distance d.
  [[nodiscard]] Status steer(ControlMode mode, const Vec3& chi_ACH, double d, ControllerOutput& out) const noexcept;
};

}  // namespace srpgnc::control
