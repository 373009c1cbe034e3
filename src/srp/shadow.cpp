#include "srpgnc/srp/shadow.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/core/constants.hpp"

namespace srpgnc::srp {

ShadowAngles shadowAngles(const Vec3& r_SB, const Vec3& r_OB, double bodyRadius, double sunRadius) noexcept {
  const Vec3 toSun = r_OB - r_SB;  // spacecraft -> Sun
  const Vec3 toBody = -r_SB;       // spacecraft -> body centre
  const double dSun = toSun.norm(), dBody = toBody.norm();
  ShadowAngles g;
  g.sun = std::asin(std::min(1.0, sunRadius / dSun));
  g.body = dBody > bodyRadius ? std::asin(bodyRadius / dBody) : 0.5 * kPi;
  // atan2 of the cross and dot products: accurate at small and large separations alike.
  g.separation = std::atan2(toSun.cross(toBody).norm(), toSun.dot(toBody));
  return g;
}

bool clearOfShadow(const Vec3& r_SB, const Vec3& r_OB, double bodyRadius, double sunRadius) noexcept {
  const double d = r_OB.norm();
  const double sinF = (sunRadius + bodyRadius) / d;
  if (!(sinF < 1.0)) return false;
  const double behind = -r_SB.dot(r_OB) / d;  // along the anti-Sun axis from the body centre
  // Sunward of the circle where the cone touches the body (R sin f towards the Sun), the body is
  // behind the spacecraft, not between it and the Sun.
  if (behind < -bodyRadius * sinF) return true;
  const double fromApex = bodyRadius / sinF + behind;
  const double off2 = std::max(0.0, r_SB.squaredNorm() - behind * behind);  // squared distance from the axis
  const double coneRadius = fromApex * sinF / std::sqrt(1.0 - sinF * sinF);
  const double limit = coneRadius * (1.0 + 1e-4) + 1e-3;
  return off2 > limit * limit;
}

double sunlitFraction(const ShadowAngles& g) noexcept {
  const double a = g.sun, b = g.body, c = g.separation;
  if (c >= a + b) return 1.0;                      // no overlap
  if (c <= b - a) return 0.0;                      // the body covers the whole disc
  if (c <= a - b) return 1.0 - (b * b) / (a * a);  // the body inside the disc
  // The lens: the two circular segments cut by the common chord, x from the Sun's centre.
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double covered =
      a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) + b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - covered / (kPi * a * a), 0.0, 1.0);
}

}  // namespace srpgnc::srp
