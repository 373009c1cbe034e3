#include "srpgnc/ground/shape_shadow.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/srp/shadow.hpp"

namespace srpgnc::ground {

namespace {
//! The segment from o to o + d (parameter in (0, 1)) crosses triangle t (Moller-Trumbore, both sides).
bool crosses(const Vec3& o, const Vec3& d, const Vec3& p0, const Vec3& e1, const Vec3& e2) noexcept {
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0) return false;  // parallel to the plane
  const double inv = 1.0 / det;
  const Vec3 s = o - p0;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = e2.dot(q) * inv;
  return t > 0.0 && t < 1.0;
}
}  // namespace

ShapeShadow::ShapeShadow(std::span<const Vec3> vertices, std::span<const gravity::Face> faces) {
  for (const Vec3& v : vertices) rMax_ = std::max(rMax_, v.norm());
  triangles_.reserve(faces.size());
  for (const gravity::Face& f : faces) {
    const Vec3& a = vertices[static_cast<std::size_t>(f[0])];
    triangles_.push_back(
        {a, vertices[static_cast<std::size_t>(f[1])] - a, vertices[static_cast<std::size_t>(f[2])] - a});
  }
  // Sunflower (Vogel) pattern: radius sqrt((k + 1/2) / N), angle k times the golden angle.
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < kSamples; ++k) {
    const double rho = std::sqrt((k + 0.5) / kSamples), phi = golden * k;
    disc_[static_cast<std::size_t>(k)] = {rho * std::cos(phi), rho * std::sin(phi)};
  }
}

ShapeShadow ShapeShadow::fromModel(const PolyhedronModel& model) {
  std::vector<gravity::Face> faces;
  faces.reserve(model.faceCount());
  for (const gravity::PolyhedronFace& f : model.faces()) faces.push_back(f.v);
  return ShapeShadow(model.vertices(), faces);
}

double ShapeShadow::sunlitFraction(const Vec3& r_SB, const Vec3& r_OB, double sunRadius) const noexcept {
  // Past the circumscribing sphere's penumbra cone no ray can be blocked.
  if (srp::clearOfShadow(r_SB, r_OB, rMax_, sunRadius)) return 1.0;
  if (srp::shadowBoundaries(srp::shadowAngles(r_SB, r_OB, rMax_, sunRadius)).penumbra >= 0.0) return 1.0;
  const Vec3 axis = (r_OB - r_SB).normalized();
  const Vec3 u = axis.unitOrthogonal(), w = axis.cross(u);
  int lit = 0;
  for (const auto& [x, y] : disc_) {
    const Vec3 d = r_OB + sunRadius * (x * u + y * w) - r_SB;
    const bool blocked = std::any_of(triangles_.begin(), triangles_.end(),
                                     [&](const Triangle& t) { return crosses(r_SB, d, t.p0, t.e1, t.e2); });
    lit += blocked ? 0 : 1;
  }
  return static_cast<double>(lit) / kSamples;
}

}  // namespace srpgnc::ground
