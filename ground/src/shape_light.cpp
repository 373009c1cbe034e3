#include "srpgnc/ground/shape_light.hpp"

#include "srpgnc/ground/polyhedron_model.hpp"

namespace srpgnc::ground {

ShapeLight::ShapeLight(std::span<const Vec3> vertices, std::span<const gravity::Face> faces) {
  panels_.reserve(faces.size());
  for (const gravity::Face& f : faces) {
    const Vec3& a = vertices[static_cast<std::size_t>(f[0])];
    const Vec3& b = vertices[static_cast<std::size_t>(f[1])];
    const Vec3& c = vertices[static_cast<std::size_t>(f[2])];
    const Vec3 twiceArea = (b - a).cross(c - a);
    const double n = twiceArea.norm();
    if (!(n > 0.0)) continue;  // degenerate face: no area, no light
    panels_.push_back({(a + b + c) / 3.0, twiceArea / n, 0.5 * n});
  }
}

ShapeLight ShapeLight::fromModel(const PolyhedronModel& model) {
  std::vector<gravity::Face> faces;
  faces.reserve(model.faceCount());
  for (const gravity::PolyhedronFace& f : model.faces()) faces.push_back(f.v);
  return ShapeLight(model.vertices(), faces);
}

Vec3 ShapeLight::fluxVector(const Vec3& r_SB, const Vec3& sun_B, const srp::BodyLightParams& light) const {
  Vec3 sum = Vec3::Zero();
  forEachSource(r_SB, sun_B, light, [&](const Vec3& source, double ratio) { sum += ratio * source; });
  return sum;
}

}  // namespace srpgnc::ground
