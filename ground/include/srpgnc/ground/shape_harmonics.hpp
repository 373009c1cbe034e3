#pragma once
//! Exact constant-density spherical-harmonic coefficients and mass properties of a closed
//! polyhedron (Werner 1997, "Spherical harmonic coefficients for the potential of a constant-
//! density polyhedron", Comput. Geosci. 23): the body is the signed sum of the tetrahedra
//! (origin, face); the interior solid harmonics r^n P_nm e^{i m lambda} are homogeneous
//! polynomials of degree n, so each tetrahedron integral is |det|/(n + 3) times a triangle
//! integral, done exactly by a collapsed 10 x 10 Gauss-Legendre rule (exact to degree 19).
#include <cmath>
#include <span>

#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"

namespace srpgnc::ground {

using gravity::Face;
using gravity::ShCoefficients;
using gravity::shNormalization;

struct MassProperties {
  double volume = 0.0;                 //!< [m^3]
  Vec3 centroid = Vec3::Zero();        //!< [m] centre of mass (constant density)
  Mat3 inertiaPerMass = Mat3::Zero();  //!< [m^2] inertia tensor about the centroid divided by the mass
};

//! Volume, centroid and inertia of a closed outward-oriented mesh (exact for the polyhedron).
[[nodiscard]] MassProperties massProperties(std::span<const Vec3> vertices, std::span<const Face> faces) noexcept;

//! Gauss-Legendre nodes and weights on [0, 1] (10 points).
struct GaussLegendre10 {
  double x[10];
  double w[10];
};
[[nodiscard]] GaussLegendre10 gaussLegendre10() noexcept;

//! Fully normalized coefficients of degree <= `degree` of the mesh about `origin` (mesh axes),
//! reference radius `radius` [m], scaled to `mu` [m^3/s^2]. Cbar_00 = 1 by construction.
//! kInvalidParameter (out untouched) when degree is outside [0, N], radius or mu is not finite
//! and > 0, or a face index is out of range.
template <int N>
[[nodiscard]] Status shCoefficientsFromPolyhedron(std::span<const Vec3> vertices, std::span<const Face> faces,
                                                  const Vec3& origin, int degree, double radius, double mu,
                                                  ShCoefficients<N>& out) noexcept {
  if (degree < 0 || degree > N || !std::isfinite(radius) || !(radius > 0.0) || !std::isfinite(mu) || !(mu > 0.0)) {
    return Status::kInvalidParameter;
  }
  for (const Face& f : faces) {
    for (const std::int32_t k : f) {
      if (k < 0 || static_cast<std::size_t>(k) >= vertices.size()) return Status::kInvalidParameter;
    }
  }
  out = ShCoefficients<N>{};
  out.mu = mu;
  out.radius = radius;
  out.degree = degree;
  const GaussLegendre10 gl = gaussLegendre10();
  std::array<double, (N + 1) * (N + 1)> re{}, im{};  // sum over faces of det x triangle integral
  double re_nm[N + 1][N + 1], im_nm[N + 1][N + 1];
  double volume = 0.0;
  for (const Face& f : faces) {
    const Vec3 a = (vertices[static_cast<std::size_t>(f[0])] - origin) / radius;
    const Vec3 b = (vertices[static_cast<std::size_t>(f[1])] - origin) / radius;
    const Vec3 c = (vertices[static_cast<std::size_t>(f[2])] - origin) / radius;
    const double det = 6.0 * gravity::signedTetrahedronVolume(a, b, c);  // radius units
    volume += det / 6.0;
    std::array<double, (N + 1) * (N + 1)> triRe{}, triIm{};
    for (int i = 0; i < 10; ++i) {
      for (int j = 0; j < 10; ++j) {
        // Duffy collapse of the standard triangle: u = xi, v = eta (1 - xi), dA = (1 - xi) dxi deta.
        const double u = gl.x[i], v = gl.x[j] * (1.0 - gl.x[i]);
        const double weight = gl.w[i] * gl.w[j] * (1.0 - gl.x[i]);
        const Vec3 p = u * a + v * b + (1.0 - u - v) * c;
        const double r2 = p.squaredNorm();
        // Interior solid harmonics I_nm = r^n P_nm e^{i m lambda}:
        // I_mm = (2m - 1)(x + i y) I_{m-1,m-1}; I_nm = ((2n - 1) z I_{n-1,m} - (n + m - 1) r^2 I_{n-2,m})/(n - m).
        re_nm[0][0] = 1.0;
        im_nm[0][0] = 0.0;
        for (int m = 0; m <= degree; ++m) {
          if (m > 0) {
            const double k = 2.0 * m - 1.0;
            re_nm[m][m] = k * (p.x() * re_nm[m - 1][m - 1] - p.y() * im_nm[m - 1][m - 1]);
            im_nm[m][m] = k * (p.x() * im_nm[m - 1][m - 1] + p.y() * re_nm[m - 1][m - 1]);
          }
          for (int n = m + 1; n <= degree; ++n) {
            const double prevRe = n - 2 >= m ? re_nm[n - 2][m] : 0.0;
            const double prevIm = n - 2 >= m ? im_nm[n - 2][m] : 0.0;
            re_nm[n][m] = ((2.0 * n - 1.0) * p.z() * re_nm[n - 1][m] - (n + m - 1.0) * r2 * prevRe) / (n - m);
            im_nm[n][m] = ((2.0 * n - 1.0) * p.z() * im_nm[n - 1][m] - (n + m - 1.0) * r2 * prevIm) / (n - m);
          }
        }
        for (int n = 0; n <= degree; ++n) {
          for (int m = 0; m <= n; ++m) {
            triRe[static_cast<std::size_t>(n * (N + 1) + m)] += weight * re_nm[n][m];
            triIm[static_cast<std::size_t>(n * (N + 1) + m)] += weight * im_nm[n][m];
          }
        }
      }
    }
    for (int n = 0; n <= degree; ++n) {
      for (int m = 0; m <= n; ++m) {
        const std::size_t k = static_cast<std::size_t>(n * (N + 1) + m);
        re[k] += det / (n + 3.0) * triRe[k];
        im[k] += det / (n + 3.0) * triIm[k];
      }
    }
  }
  // Cbar_nm + i Sbar_nm = sqrt((2 - delta)(n - m)!/((2n + 1)(n + m)!)) (1/V) int I_nm dV.
  for (int n = 0; n <= degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double factor = shNormalization(n, m) / (2.0 * n + 1.0) / volume;
      const std::size_t k = static_cast<std::size_t>(n * (N + 1) + m);
      out.c(n, m) = factor * re[k];
      out.s(n, m) = m == 0 ? 0.0 : factor * im[k];
    }
  }
  return Status::kOk;
}

}  // namespace srpgnc::ground
