#pragma once
//! Test oracle for the spherical-harmonic acceleration: the per-order partial sums of
//! Montenbruck & Gill (2000) Eq. 3.33 over a full table of the harmonics V_nm + i W_nm built by
//! their Eq. 3.29-3.30 (the library's previous evaluator). It shares nothing with
//! ShGravity::acceleration() but the coefficient struct: its own normalization, recursion and
//! sums, in plain loops.
#include <cmath>
#include <vector>

#include "srpgnc/gravity/sh_gravity.hpp"

namespace srpgnc::test {

//! [m/s^2] acceleration at r [m] (body-fixed) of the field `k`, degree k.degree.
template <int N>
[[nodiscard]] inline Vec3 shAccelerationOracle(const gravity::ShCoefficients<N>& k, const Vec3& r) {
  const int nMax = k.degree + 1;
  const auto at = [nMax](int n, int m) { return static_cast<std::size_t>(n * (nMax + 1) + m); };
  std::vector<double> v(static_cast<std::size_t>((nMax + 1) * (nMax + 1)), 0.0), w(v.size(), 0.0);
  const double R = k.radius, r2 = r.squaredNorm();
  const double x0 = r.x() * R / r2, y0 = r.y() * R / r2, z0 = r.z() * R / r2, rho2 = R * R / r2;
  v[at(0, 0)] = R / std::sqrt(r2);
  for (int m = 0; m <= nMax; ++m) {
    if (m > 0) {  // sectoral V_mm from V_{m-1,m-1}
      const double f = 2.0 * m - 1.0;
      v[at(m, m)] = f * (x0 * v[at(m - 1, m - 1)] - y0 * w[at(m - 1, m - 1)]);
      w[at(m, m)] = f * (x0 * w[at(m - 1, m - 1)] + y0 * v[at(m - 1, m - 1)]);
    }
    for (int n = m + 1; n <= nMax; ++n) {  // along the degree for this order
      const double a = (2.0 * n - 1.0) / (n - m), b = (n + m - 1.0) / (n - m);
      v[at(n, m)] = a * z0 * v[at(n - 1, m)] - (n >= m + 2 ? b * rho2 * v[at(n - 2, m)] : 0.0);
      w[at(n, m)] = a * z0 * w[at(n - 1, m)] - (n >= m + 2 ? b * rho2 * w[at(n - 2, m)] : 0.0);
    }
  }
  double ax = 0.0, ay = 0.0, az = 0.0;
  for (int n = 0; n <= k.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double norm = gravity::shNormalization(n, m);
      const double c = norm * k.c(n, m), s = m == 0 ? 0.0 : norm * k.s(n, m);
      const double vn1 = v[at(n + 1, m + 1)], wn1 = w[at(n + 1, m + 1)];
      if (m == 0) {
        ax -= c * vn1;
        ay -= c * wn1;
      } else {
        const double f = (n - m + 2.0) * (n - m + 1.0);
        ax += 0.5 * (-c * vn1 - s * wn1 + f * (c * v[at(n + 1, m - 1)] + s * w[at(n + 1, m - 1)]));
        ay += 0.5 * (-c * wn1 + s * vn1 + f * (-c * w[at(n + 1, m - 1)] + s * v[at(n + 1, m - 1)]));
      }
      az += (n - m + 1.0) * (-c * v[at(n + 1, m)] - s * w[at(n + 1, m)]);
    }
  }
  const double scale = k.mu / (R * R);
  return Vec3(scale * ax, scale * ay, scale * az);
}

}  // namespace srpgnc::test
