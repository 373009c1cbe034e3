#include "srpgnc/orbit/elements.hpp"

#include <cmath>

#include "srpgnc/core/math.hpp"

namespace srpgnc::orbit {

ElementTrig elementTrig(const OrbitalElements& el) noexcept {
  const double theta = el.omega + el.f;
  return {std::cos(el.i),  std::sin(el.i),  std::cos(el.raan), std::sin(el.raan),
          std::cos(theta), std::sin(theta), std::cos(el.f),    std::sin(el.f)};
}

Status elementsFromCartesian(const Vec3& r, const Vec3& v, double mu, OrbitalElements& out,
                             ElementTrig* trig) noexcept {
  out = OrbitalElements{};
  if (trig != nullptr) *trig = ElementTrig{};
  if (!allFinite(r) || !allFinite(v) || !std::isfinite(mu) || mu <= 0.0) return Status::kNonFinite;
  const Vec3 h = r.cross(v);
  const double hMag = h.norm();
  const double rMag = r.norm();
  if (!(hMag > 0.0) || !(rMag > 0.0)) return Status::kNonFinite;

  const double p = hMag * hMag / mu;
  // Eccentricity components in the orbit plane from the vis-viva-free forms:
  // e cos f = p/r - 1, e sin f = h (r.v) / (mu r).
  const double eCosF = p / rMag - 1.0;
  const double eSinF = hMag * r.dot(v) / (mu * rMag);
  const double e = std::sqrt(eCosF * eCosF + eSinF * eSinF);
  const double hxy = std::sqrt(h.x() * h.x() + h.y() * h.y());
  const double i = std::atan2(hxy, h.z());
  const double sinI = hxy / hMag;

  const bool circular = e < kCircularEccentricity;
  const bool equatorial = sinI < kEquatorialSinInclination;

  // Node direction (ascending); +x by convention when equatorial.
  const double raan = equatorial ? 0.0 : std::atan2(h.x(), -h.y());
  const Vec3 nodeHat = equatorial ? Vec3(Vec3::UnitX()) : Vec3(-h.y() / hxy, h.x() / hxy, 0.0);  // z x h
  const Vec3 inPlanePerp = (h / hMag).cross(nodeHat);               // 90 deg ahead of the node in the orbit plane
  const double u = std::atan2(r.dot(inPlanePerp), r.dot(nodeHat));  // argument of latitude
  const double f = circular ? u : std::atan2(eSinF, eCosF);

  // atan2 results lie in [-pi, pi]; only pi itself and the difference u - f need wrapping.
  const auto wrapOnce = [](double x) noexcept {
    if (x >= kPi) return x - kTwoPi;
    if (x < -kPi) return x + kTwoPi;
    return x;
  };
  out.p = p;
  out.e = e;
  out.i = i;
  out.raan = wrapOnce(raan);
  out.f = wrapOnce(f);
  out.omega = circular ? 0.0 : wrapOnce(u - f);
  if (trig != nullptr) {
    // The arguments of the atan2 calls above, normalised (r lies in the plane of nodeHat and
    // inPlanePerp; theta = omega + f is u up to 2 pi).
    const double cu = r.dot(nodeHat) / rMag, su = r.dot(inPlanePerp) / rMag;
    trig->cosI = h.z() / hMag;
    trig->sinI = sinI;
    trig->cosRaan = equatorial ? 1.0 : -h.y() / hxy;
    trig->sinRaan = equatorial ? 0.0 : h.x() / hxy;
    trig->cosTheta = cu;
    trig->sinTheta = su;
    trig->cosF = circular ? cu : eCosF / e;
    trig->sinF = circular ? su : eSinF / e;
  }

  const double oneMinusE2 = (1.0 - e) * (1.0 + e);
  if (std::abs(1.0 - e) < kParabolicTolerance) {
    out.a = 0.0;
    return Status::kParabolic;
  }
  out.a = p / oneMinusE2;
  if (e > 1.0) return Status::kHyperbolic;
  if (circular && equatorial) return Status::kNearCircularEquatorial;
  if (circular) return Status::kNearCircular;
  if (equatorial) return Status::kNearEquatorial;
  return Status::kOk;
}

Mat3 dcmSchFromElements(const OrbitalElements& el) noexcept {
  return dcmSchFromAngles(std::cos(el.omega + el.f), std::sin(el.omega + el.f), std::cos(el.i), std::sin(el.i),
                          std::cos(el.raan), std::sin(el.raan));
}

Mat3 dcmSchFromAngles(double ct, double st, double ci, double si, double cO, double sO) noexcept {
  // R3(theta) R1(i) R3(raan) multiplied out (rows: r, theta, h).
  Mat3 m;
  m << cO * ct - sO * st * ci, sO * ct + cO * st * ci, st * si, -cO * st - sO * ct * ci, -sO * st + cO * ct * ci,
      ct * si, sO * si, -cO * si, ci;
  return m;
}

Status cartesianFromElements(const OrbitalElements& el, double mu, Vec3& r, Vec3& v) noexcept {
  r.setZero();
  v.setZero();
  const double p = el.p > 0.0 ? el.p : semiLatusRectum(el.a, el.e);
  const double vals[] = {p, el.e, el.i, el.omega, el.raan, el.f, mu};
  for (double x : vals) {
    if (!std::isfinite(x)) return Status::kNonFinite;
  }
  const double cf = std::cos(el.f), sf = std::sin(el.f);
  const double denom = 1.0 + el.e * cf;
  if (!(p > 0.0) || el.e < 0.0 || !(denom > 0.0) || !(mu > 0.0)) return Status::kInvalidParameter;
  const double rMag = p / denom;
  const double vScale = std::sqrt(mu / p);
  // In SCH: r = (r, 0, 0), v = sqrt(mu/p) (e sin f, 1 + e cos f, 0).
  const Mat3 dcm_X_SCH = dcmSchFromElements(el).transpose();
  r = dcm_X_SCH * Vec3(rMag, 0.0, 0.0);
  v = dcm_X_SCH * Vec3(vScale * el.e * sf, vScale * denom, 0.0);
  return Status::kOk;
}

}  // namespace srpgnc::orbit
