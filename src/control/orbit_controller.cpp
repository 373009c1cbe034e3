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
  if (const ParamStatus st = constantGain_.configure(p.constantGain); !st.ok()) return st;
  if (const ParamStatus st = qlawGain_.configure(p.qlaw); !st.ok()) return st;
  const OrbitalElements& r = p.reference;
  const double refValues[] = {r.a, r.e, r.i, r.omega, r.raan, p.xOffset};
  for (double v : refValues) {
    if (!std::isfinite(v)) return {Status::kNonFinite, "reference", "must be finite"};
  }
  if (!(r.a > 0.0)) return {Status::kInvalidParameter, "reference.a", "must be > 0"};
  if (!(r.e > 0.0) || !(r.e < 1.0)) return {Status::kInvalidParameter, "reference.e", "must be in (0, 1)"};
  if (!(r.i > 0.0) || !(r.i < kPi)) return {Status::kInvalidParameter, "reference.i", "must be in (0, 180) deg"};
  params_ = p;
  xRef_ << r.a, r.e, r.i, r.omega, r.raan;
  configured_ = true;
  return {};
}

void OrbitController::attitudeFrames(double alpha, double beta, ControllerOutput& out) noexcept {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  const Vec3 zP(-ca, sa * sb, sa * cb);  // n^ACH
  const Vec3 xP(sa, ca * sb, ca * cb);   // dn/dalpha, unit and orthogonal to n
  const Vec3 yP = zP.cross(xP);
  out.n_ACH = zP;
  out.dcm_P_ACH.row(0) = xP.transpose();
  out.dcm_P_ACH.row(1) = yP.transpose();
  out.dcm_P_ACH.row(2) = zP.transpose();
  out.quat_ACH_P = Eigen::Quaterniond(Mat3(out.dcm_P_ACH.transpose()));
  out.quat_ACH_P.normalize();
}

Status OrbitController::step(const ControllerInput& in, ControllerOutput& out) const noexcept {
  out = ControllerOutput{};
  attitudeFrames(0.0, 0.0, out);
  if (!configured_) return Status::kNotConfigured;
  if (!allFinite(in.r_SA_N) || !allFinite(in.v_SA_N) || !allFinite(in.sun.r_AO_N) || !allFinite(in.sun.v_AO_N) ||
      !std::isfinite(in.sun.d) || !(in.sun.d > 0.0) || !std::isfinite(in.sun.fdot)) {
    return Status::kNonFinite;
  }
  const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(in.sun);
  out.r_SA_ACH = ach.dcm_ACH_N * in.r_SA_N;
  out.v_SA_ACH = ach.dcm_ACH_N * in.v_SA_N;
  out.g0 = srp_.g0(in.sun.d);

  const Vec3 origin_ACH = params_.origin == ElementOrigin::kShifted ? Vec3(params_.xOffset, 0.0, 0.0) : Vec3::Zero();
  out.elementsStatus = elementsFromCartesian(out.r_SA_ACH - origin_ACH, out.v_SA_ACH, params_.mu, out.elements);
  if (out.elementsStatus == Status::kNonFinite) return Status::kNonFinite;

  GainInput gi;
  gi.x << out.elements.a, out.elements.e, out.elements.i, out.elements.omega, out.elements.raan;
  gi.xRef = xRef_;
  gi.g0 = out.g0;
  gi.mu = params_.mu;
  out.elementErrors = gi.x - xRef_;
  out.elementErrors(kOmega) = wrapToPi(out.elementErrors(kOmega));
  out.elementErrors(kRaan) = wrapToPi(out.elementErrors(kRaan));
  if (out.elementsStatus != Status::kOk || gaussMatrixAch(out.elements, params_.mu, gi.B_ACH) != Status::kOk) {
    out.a_srp_ACH = srp_.accelerationACH(0.0, 0.0, in.sun.d);
    return Status::kSingularElements;
  }
  const Gain& gain = params_.gain == GainKind::kQlaw ? static_cast<const Gain&>(qlawGain_) : constantGain_;
  GainOutput go;
  if (gain.evaluate(gi, go) != Status::kOk) {
    out.a_srp_ACH = srp_.accelerationACH(0.0, 0.0, in.sun.d);
    return Status::kSingularElements;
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
  attitudeFrames(cmd.alpha, cmd.beta, out);
  out.a_srp_ACH = srp_.accelerationACH(cmd.alpha, cmd.beta, in.sun.d);
  return status;
}

}  // namespace srpgnc::control
