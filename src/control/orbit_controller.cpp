#include "srpgnc/control/orbit_controller.hpp"

#include <cmath>

#include "srpgnc/core/math.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"

namespace srpgnc::control {

using namespace orbit;

ParamStatus OrbitController::configure(const ControllerParams& p) noexcept {
  configured_ = false;
  if (!std::isfinite(p.mu) || !(p.mu > 0.0)) return {Status::kInvalidParameter, "mu", "must be > 0"};
  if (const ParamStatus st = srp_.configure(p.srp); !st.ok()) return st;
  if (const ParamStatus st = law_.configure(srp_.coefficients(), p.alphaMax); !st.ok()) return st;
  if (p.origin != ElementOrigin::kCentre && p.origin != ElementOrigin::kShifted) {
    return {Status::kInvalidParameter, "origin", "must be set: kCentre or kShifted (no default; docs/control.md)"};
  }
  if (p.gain == GainKind::kConstant) {
    if (const ParamStatus st = constantGain_.configure(p.constantGain); !st.ok()) return st;
  } else {
    if (const ParamStatus st = qlawGain_.configure(p.qlaw); !st.ok()) return st;
    if (const ParamStatus st = qlawGain_.configureSrp(srp_.coefficients(), p.alphaMax); !st.ok()) return st;
  }
  const OrbitalElements& r = p.reference;
  const double refValues[] = {r.a, r.e, r.i, r.omega, r.raan, p.xOffset};
  for (double v : refValues) {
    if (!std::isfinite(v)) return {Status::kNonFinite, "reference", "must be finite"};
  }
  if (!(r.a > 0.0)) return {Status::kInvalidParameter, "reference.a", "must be > 0"};
  if (!(r.e > 0.0) || !(r.e < 1.0)) return {Status::kInvalidParameter, "reference.e", "must be in (0, 1)"};
  if (!std::isfinite(p.escapeGuardApoapsis) || p.escapeGuardApoapsis < 0.0 ||
      (p.escapeGuardApoapsis > 0.0 && p.escapeGuardApoapsis <= r.a * (1.0 + r.e))) {
    return {Status::kInvalidParameter, "escapeGuardApoapsis",
            "must be 0 (off) or above the reference apoapsis a_r (1 + e_r)"};
  }
  if (!(p.starkRescueMargin >= 0.0 && p.starkRescueMargin <= 1e-2)) {
    return {Status::kInvalidParameter, "starkRescueMargin", "must be in [0, 0.01] m^2/s^2"};
  }
  if (!(r.i > 0.0) || !(r.i < kPi)) return {Status::kInvalidParameter, "reference.i", "must be in (0, 180) deg"};
  params_ = p;
  xRef_ << r.a, r.e, r.i, r.omega, r.raan;
  configured_ = true;
  return {};
}

Status OrbitController::steer(ControlMode mode, const Vec3& chi_ACH, double d, ControllerOutput& out) const noexcept {
  out.mode = mode;
  out.chi_ACH = chi_ACH;
  AttitudeCommand cmd;
  const Status st = law_.solve(out.chi_ACH, cmd);
  if (st == Status::kNonFinite) return st;
  out.alpha = cmd.alpha;
  out.beta = cmd.beta;
  // No Lyapunov function is steered here: V and vDotControl stay 0 (the mode says so).
  attitudeFrames(cmd, out);
  out.a_srp_ACH = srp_.g0(d) * srp_.unitAccelerationACH(out.n_ACH);
  return st;
}

void OrbitController::attitudeFrames(double alpha, double beta, ControllerOutput& out) noexcept {
  AttitudeCommand cmd;
  cmd.cosAlpha = std::cos(alpha);
  cmd.sinAlpha = std::sin(alpha);
  cmd.cosBeta = std::cos(beta);
  cmd.sinBeta = std::sin(beta);
  attitudeFrames(cmd, out);
}

void OrbitController::attitudeFrames(const AttitudeCommand& cmd, ControllerOutput& out) noexcept {
  out.dcm_P_ACH = srp::panelFrameACH(cmd.cosAlpha, cmd.sinAlpha, cmd.cosBeta, cmd.sinBeta);
  out.n_ACH = out.dcm_P_ACH.row(2).transpose();
  out.quat_ACH_P = Eigen::Quaterniond(Mat3(out.dcm_P_ACH.transpose()));
  out.quat_ACH_P.normalize();
}

Status OrbitController::step(const ControllerInput& in, ControllerOutput& out) const noexcept {
  out = ControllerOutput{};  // the idle attitude's frames until a command is found
  if (!configured_) return Status::kNotConfigured;
  if (!allFinite(in.r_SA_N) || !allFinite(in.v_SA_N) || !allFinite(in.sun.r_AO_N) || !allFinite(in.sun.v_AO_N) ||
      !std::isfinite(in.sun.d) || !(in.sun.d > 0.0)) {
    return Status::kNonFinite;
  }
  const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
  out.r_SA_ACH = ach.dcm_ACH_N * in.r_SA_N;
  out.v_SA_ACH = ach.dcm_ACH_N * in.v_SA_N;
  out.g0 = srp_.g0(in.sun.d);

  ElementTrig trig;
  out.elementsStatus = elementsFromCartesian(out.r_SA_ACH - controllerOrigin_ACH(params_), out.v_SA_ACH, params_.mu,
                                             out.elements, &trig);
  if (out.elementsStatus == Status::kNonFinite) return Status::kNonFinite;
  out.energy = orbit::twoBodyEnergy(out.r_SA_ACH, out.v_SA_ACH, params_.mu);
  out.stark = orbit::starkConfinement(out.r_SA_ACH, out.v_SA_ACH, params_.mu, out.g0 * srp_.coefficients().sum(),
                                      Vec3::UnitX());

  // Escape guard: unbound, or apoapsis r_a = -mu/E - r_p... written without elements as
  // r_a = a (1 + e) with a = -mu / (2E), e from the angular momentum (h^2 = mu a (1 - e^2)).
  if (params_.escapeGuardApoapsis > 0.0) {
    bool guard = out.energy >= 0.0;
    if (!guard) {
      const double a = -params_.mu / (2.0 * out.energy);
      const double h2 = out.r_SA_ACH.cross(out.v_SA_ACH).squaredNorm();
      const double e = std::sqrt(std::max(0.0, 1.0 - h2 / (params_.mu * a)));
      guard = a * (1.0 + e) > params_.escapeGuardApoapsis;
    }
    if (guard) return steer(ControlMode::kEscapeGuard, -out.v_SA_ACH, in.sun.d, out);
  }
  if (params_.starkRescue && params_.controlEnabled && out.stark.margin < params_.starkRescueMargin) {
    const Vec3 chi = std::isfinite(out.stark.margin)
                         ? orbit::starkMarginGradientV(out.r_SA_ACH, out.v_SA_ACH, Vec3::UnitX(), out.stark)
                         : Vec3(-out.v_SA_ACH);  // no barrier at any energy: remove energy
    return steer(ControlMode::kStarkRescue, chi, in.sun.d, out);
  }

  GainInput gi;
  gi.x = orbit::slowElements(out.elements);
  gi.xRef = xRef_;
  gi.g0 = out.g0;
  gi.mu = params_.mu;
  gi.trig = &trig;
  out.elementErrors = wrappedElementErrors(gi.x, xRef_);
  if (out.elementsStatus != Status::kOk || gaussMatrixAch(out.elements, trig, params_.mu, gi.B_ACH) != Status::kOk) {
    out.a_srp_ACH = srp_.accelerationACH(0.0, 0.0, in.sun.d);
    return Status::kSingularElements;
  }
  const Gain& gain = params_.gain == GainKind::kQlaw ? static_cast<const Gain&>(qlawGain_) : constantGain_;
  GainOutput go;
  if (const Status st = gain.evaluate(gi, go); st != Status::kOk) {
    out.a_srp_ACH = srp_.accelerationACH(0.0, 0.0, in.sun.d);
    return st;
  }
  if (!go.chi_ACH.allFinite() || !std::isfinite(go.V)) {  // e.g. g0 so small that x^ overflows
    out.a_srp_ACH = srp_.accelerationACH(0.0, 0.0, in.sun.d);
    return Status::kNonFinite;
  }
  out.chi_ACH = go.chi_ACH;
  out.V = go.V;

  Status status = Status::kOk;
  AttitudeCommand cmd;
  if (params_.controlEnabled) {
    status = law_.solve(go.chi_ACH, cmd);
  } else {
    cmd.jPerG0 = law_.costPerG0(go.chi_ACH, 0.0, 0.0);
  }
  if (status == Status::kNonFinite) return status;
  out.alpha = cmd.alpha;
  out.beta = cmd.beta;
  out.vDotControl = cmd.jPerG0 * out.g0;
  attitudeFrames(cmd, out);
  out.a_srp_ACH = out.g0 * srp_.unitAccelerationACH(out.n_ACH);
  return status;
}

ParamStatus designFrozenReference(const FrozenReferenceDesign& d, double mu, const srp::OpticalSrpParams& srpParams,
                                  ControllerParams& params, FrozenReference& out) noexcept {
  out = FrozenReference{};
  ephemeris::HeliocentricOrbit helio;
  if (const ParamStatus st = helio.configure(d.bodyOrbit); !st.ok()) return st;
  srp::OpticalSrp srp;
  if (const ParamStatus st = srp.configure(srpParams); !st.ok()) return st;
  if (!std::isfinite(d.e) || d.e < 0.0 || d.e >= 1.0)
    return {Status::kInvalidParameter, "e", "must be in [0, 1) (0: Eq. 21)"};
  ephemeris::HeliocentricState sun;
  helio.evaluate(d.epoch, sun);
  FrozenOrbitParams p;
  p.a = d.a;
  p.g0 = srp.g0(sun.d);
  p.sunDistance = sun.d;
  p.coefficientSum = srp.coefficients().sum();
  p.mu = mu;
  p.muSun = d.bodyOrbit.muSun;
  p.aSb = d.bodyOrbit.a;
  p.eSb = d.bodyOrbit.e;
  p.form = d.form;
  FrozenOrbitDesign design;
  if (const ParamStatus st = FrozenTerminatorOrbit::design(p, design); !st.ok()) return st;
  const double e = d.e > 0.0 ? d.e : design.elements.e;
  out.elements = FrozenTerminatorOrbit::terminatorElements(d.a, e);
  out.xOffset = FrozenTerminatorOrbit::xOffset(d.a, e, p.g0, p.coefficientSum, mu);
  out.eq21E = design.elements.e;
  out.sunDistance = sun.d;
  out.g0 = p.g0;
  params.mu = mu;
  params.srp = srpParams;
  params.reference = out.elements;
  params.xOffset = out.xOffset;
  return {};
}

}  // namespace srpgnc::control
