#include "srpgnc/orbit/stark.hpp"

#include <cmath>
#include <limits>

namespace srpgnc::orbit {

StarkConfinement starkConfinement(const Vec3& r, const Vec3& v, double mu, double F, const Vec3& axis) noexcept {
  StarkConfinement out;
  const double rn = r.norm(), z = r.dot(axis);
  const double xi = rn + z, eta = rn - z;
  const double rdot = r.dot(v) / rn, zdot = v.dot(axis);
  out.energy = 0.5 * v.squaredNorm() - mu / rn - F * z;
  out.L = r.cross(v).dot(axis);
  out.xi = xi;
  const double L2 = out.L * out.L, E = out.energy;
  // b1 from the xi equation, or from the eta equation and b1 + b2 = 2 mu where xi is the smaller
  // (near the sunward axis xi -> 0 and its equation is 0/0).
  if (xi >= eta) {
    const double xidot = rdot + zdot;
    out.b1 = rn * rn * xidot * xidot / (2.0 * xi) + L2 / (2.0 * xi) - E * xi - 0.5 * F * xi * xi;
  } else {
    const double etadot = rdot - zdot;
    const double b2 = rn * rn * etadot * etadot / (2.0 * eta) + L2 / (2.0 * eta) - E * eta + 0.5 * F * eta * eta;
    out.b1 = 2.0 * mu - b2;
  }
  const double b1 = out.b1;
  // The double root: F x^3 - 2 b1 x + 2 L^2 = 0, i.e. t^3 + p t + q = 0 with p = -2 b1/F,
  // q = 2 L^2/F; its largest root by the trigonometric form (three real roots iff
  // 27 q^2 <= -4 p^3). Otherwise no energy gives a barrier.
  const double p = -2.0 * b1 / F, q = 2.0 * L2 / F;
  if (!(b1 > 0.0) || 27.0 * q * q > -4.0 * p * p * p) {
    out.margin = -std::numeric_limits<double>::infinity();
    return out;
  }
  const double m = 2.0 * std::sqrt(-p / 3.0);
  const double c = std::fmin(1.0, std::fmax(-1.0, 3.0 * q / (p * m)));  // (3q/(2p)) sqrt(-3/p)
  const double xiStar = m * std::cos(std::acos(c) / 3.0);
  const double eStar = -(b1 + 1.5 * F * xiStar * xiStar) / (2.0 * xiStar);
  out.xiStar = xiStar;
  out.margin = eStar - E;
  if (out.margin > 0.0) {
    // Below E* the barrier lies about P's local minimum, at the larger root of
    // P' = (3/2) F x^2 + 2 E x + b1; the state is confined on its inner side.
    const double xiMin = (-2.0 * E + std::sqrt(std::fmax(0.0, 4.0 * E * E - 6.0 * F * b1))) / (3.0 * F);
    out.confined = xi < xiMin;
  }
  return out;
}

Vec3 starkMarginGradientV(const Vec3& r, const Vec3& v, const Vec3& axis, const StarkConfinement& c) noexcept {
  if (!(c.xiStar > 0.0)) return Vec3::Zero();
  const double rn = r.norm(), z = r.dot(axis);
  const double xi = rn + z, eta = rn - z;
  const Vec3 rhat = r / rn;
  const Vec3 dL = axis.cross(r);  // L = v . (axis x r)
  Vec3 db1;
  if (xi >= eta) {
    const double xidot = rhat.dot(v) + v.dot(axis);
    db1 = (rn * rn * xidot / xi) * (rhat + axis) + (c.L / xi) * dL - xi * v;
  } else {
    const double etadot = rhat.dot(v) - v.dot(axis);
    db1 = -((rn * rn * etadot / eta) * (rhat - axis) + (c.L / eta) * dL - eta * v);  // b1 = 2 mu - b2
  }
  return -db1 / c.xiStar + (c.L / (c.xiStar * c.xiStar)) * dL - v;
}

}  // namespace srpgnc::orbit
