#include "srpgnc/srp/optical_srp.hpp"

#include "srpgnc/core/assert.hpp"

#include <cmath>
#include <cstddef>
#include <iterator>

namespace srpgnc::srp {

namespace {
[[nodiscard]] bool inUnitInterval(double v) noexcept { return v >= 0.0 && v <= 1.0; }
}  // namespace

Vec3 panelNormalACH(double alpha, double beta) noexcept {
  const double sa = std::sin(alpha);
  return {-std::cos(alpha), sa * std::sin(beta), sa * std::cos(beta)};
}

Mat3 panelFrameACH(double alpha, double beta) noexcept {
  return panelFrameACH(std::cos(alpha), std::sin(alpha), std::cos(beta), std::sin(beta));
}

Mat3 panelFrameACH(double ca, double sa, double cb, double sb) noexcept {
  // z_P = n = (-ca, sa sb, sa cb); x_P = dn/dalpha = (sa, ca sb, ca cb); y_P = z_P x x_P = (0, cb, -sb).
  Mat3 dcm_P_ACH;
  dcm_P_ACH << sa, ca * sb, ca * cb,  //
      0.0, cb, -sb,                   //
      -ca, sa * sb, sa * cb;
  return dcm_P_ACH;
}

ParamStatus OpticalSrp::configure(const OpticalSrpParams& p) noexcept {
  struct Field {
    double value;
    const char* name;
  };
  const Field fields[] = {{p.sigma, "sigma"},        {p.rho, "rho"},          {p.s, "s"},
                          {p.epsFront, "eps_front"}, {p.epsBack, "eps_back"}, {p.lambertian, "lambertian"}};
  for (const Field& f : fields) {
    if (!std::isfinite(f.value)) return {Status::kNonFinite, f.name, "must be finite"};
  }
  if (p.sigma <= 0.0) return {Status::kInvalidParameter, "sigma", "must be > 0"};
  for (std::size_t k = 1; k < std::size(fields); ++k) {  // all but sigma are fractions
    if (!inUnitInterval(fields[k].value)) {
      return {Status::kInvalidParameter, fields[k].name, "must be in [0, 1]"};
    }
  }
  if (p.epsFront + p.epsBack <= 0.0) {
    return {Status::kInvalidParameter, "eps_front", "eps_front + eps_back must be > 0 (Eq. 2)"};
  }
  params_ = p;
  // Eq. 2.
  coeff_.c1 = 2.0 * p.rho * p.s;
  coeff_.c2 = p.lambertian * p.rho * (1.0 - p.s) + p.lambertian * (p.epsFront - p.epsBack) / (p.epsFront + p.epsBack);
  coeff_.c3 = 1.0 - p.rho * p.s;
  return {};
}

Vec3 OpticalSrp::unitAccelerationACH(double alpha, double beta) const noexcept {
  SRPGNC_ASSERT(alpha >= 0.0 && alpha <= 0.5 * kPi + 1e-12, alpha);
  const SrpForceParts f = srpForceParts(coeff_, std::cos(alpha), std::sin(alpha));  // Eq. 3
  return {f.axial, -f.lateral * std::sin(beta), -f.lateral * std::cos(beta)};
}

Vec3 OpticalSrp::unitAccelerationACH(const Vec3& n_ACH) const noexcept {
  // Eq. 3 with cos alpha = -n_x and (sin alpha sin beta, sin alpha cos beta) = (n_y, n_z).
  const double ca = -n_ACH.x();
  SRPGNC_ASSERT(ca >= -1e-12, ca);
  const SrpForceParts f = srpForceParts(coeff_, ca, 1.0);  // the lateral part per unit sin alpha
  return {f.axial, -f.lateral * n_ACH.y(), -f.lateral * n_ACH.z()};
}

Vec3 OpticalSrp::accelerationACH(double alpha, double beta, double d) const noexcept {
  return g0(d) * unitAccelerationACH(alpha, beta);
}

double OpticalSrp::coneAngle(double alpha) const noexcept {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  // Eq. 4 (atan2 keeps alpha = pi/2 finite).
  return std::atan2((coeff_.c1 * ca + coeff_.c2) * sa, coeff_.c1 * ca * ca + coeff_.c2 * ca + coeff_.c3);
}

}  // namespace srpgnc::srp
