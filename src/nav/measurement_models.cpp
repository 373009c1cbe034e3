#include "srpgnc/nav/measurement_models.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

namespace srpgnc::nav {

void lineOfSightAxes(const Vec3& u, Vec3& e1, Vec3& e2) noexcept {
  // z x u, or x x u when u is within about 0.6 deg of the z axis.
  Vec3 a = Vec3::UnitZ().cross(u);
  if (a.squaredNorm() < 1e-4) a = Vec3::UnitX().cross(u);
  e1 = a.normalized();
  e2 = u.cross(e1);
}

BearingPrediction predictBearing(const Vec3& r_N, const Vec3& l_N) noexcept {
  BearingPrediction p;
  const Vec3 los = l_N - r_N;
  p.range = los.norm();
  p.u_N = los / p.range;
  lineOfSightAxes(p.u_N, p.e1_N, p.e2_N);
  return p;
}

RayHit castRay(const Vec3& o, const Vec3& d, std::span<const Vec3> vertices,
               std::span<const gravity::Face> faces) noexcept {
  RayHit best;
  best.s = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Vec3& p0 = vertices[static_cast<std::size_t>(faces[f][0])];
    const double s = rayTriangleCrossing(o, d, p0, vertices[static_cast<std::size_t>(faces[f][1])] - p0,
                                         vertices[static_cast<std::size_t>(faces[f][2])] - p0);
    if (s > 0.0 && s < best.s) {
      best.hit = true;
      best.s = s;
      best.face = static_cast<int>(f);
    }
  }
  if (!best.hit) best.s = 0.0;
  return best;
}

RangePrediction predictRange(const Vec3& r_B, std::span<const Vec3> vertices,
                             std::span<const gravity::Face> faces) noexcept {
  RangePrediction out;
  const double r = r_B.norm();
  if (!(r > 0.0) || !std::isfinite(r)) return out;
  const Vec3 b = -r_B / r;
  const RayHit h = castRay(r_B, b, vertices, faces);
  if (!h.hit) return out;
  const gravity::Face& f = faces[static_cast<std::size_t>(h.face)];
  const Vec3& p0 = vertices[static_cast<std::size_t>(f[0])];
  const Vec3 n =
      (vertices[static_cast<std::size_t>(f[1])] - p0).cross(vertices[static_cast<std::size_t>(f[2])] - p0).normalized();
  // s = n.(p0 - r)/(n.b) with b = -r/|r|: ds/dr = -n^T/e + (c/e^2) n^T (I - b b^T)/|r|.
  const double c = n.dot(p0 - r_B), e = n.dot(b);
  out.hit = true;
  out.range = h.s;
  const Mat3 turn = (Mat3::Identity() - b * b.transpose()) / r;
  out.dRange_dr_B = -n.transpose() / e + (c / (e * e)) * (n.transpose() * turn);
  return out;
}

}  // namespace srpgnc::nav
