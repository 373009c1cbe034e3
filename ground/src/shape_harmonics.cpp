#include "srpgnc/ground/shape_harmonics.hpp"

#include <cmath>

#include "srpgnc/core/constants.hpp"

namespace srpgnc::ground {

GaussLegendre10 gaussLegendre10() noexcept {
  GaussLegendre10 g{};
  constexpr int kN = 10;
  for (int i = 0; i < kN; ++i) {
    // Newton on P_10 from the Chebyshev-like guess; 100 iterations is a generous fixed bound.
    double x = std::cos(kPi * (i + 0.75) / (kN + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= kN; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = kN * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    g.x[i] = 0.5 * (1.0 - x);                  // map [-1, 1] -> [0, 1]
    g.w[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // = (2/((1-x^2) P'^2)) / 2
  }
  return g;
}

MassProperties massProperties(std::span<const Vec3> vertices, std::span<const Face> faces) noexcept {
  MassProperties mp;
  // The tetrahedra are summed about a point of the mesh (the mean of its vertices), not about
  // the origin: a mesh far from its own origin would lose its centroid to cancellation (every
  // tetrahedron's volume and moment huge, their sum small).
  Vec3 p0 = Vec3::Zero();
  for (const Vec3& v : vertices) p0 += v;
  if (!vertices.empty()) p0 /= static_cast<double>(vertices.size());
  Vec3 moment = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // int x x^T dV about p0
  for (const Face& f : faces) {
    const Vec3 a = vertices[static_cast<std::size_t>(f[0])] - p0;
    const Vec3 b = vertices[static_cast<std::size_t>(f[1])] - p0;
    const Vec3 c = vertices[static_cast<std::size_t>(f[2])] - p0;
    const double vol = gravity::signedTetrahedronVolume(a, b, c);
    const Vec3 s = a + b + c;
    mp.volume += vol;
    moment += vol * s / 4.0;
    // Simplex (0, a, b, c): int x x^T dV = V/20 (a a^T + b b^T + c c^T + s s^T).
    second += vol / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const Vec3 fromP0 = moment / mp.volume;
  mp.centroid = p0 + fromP0;
  const Mat3 centred = second / mp.volume - fromP0 * fromP0.transpose();
  mp.inertiaPerMass = centred.trace() * Mat3::Identity() - centred;
  return mp;
}

}  // namespace srpgnc::ground
