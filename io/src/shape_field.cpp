#include "srpgnc/io/shape_field.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/sha256.hpp"
#include "srpgnc/version.hpp"
#include "srpgnc/sim/number_text.hpp"

namespace srpgnc::io {

namespace {
//! printf into a string; the attribute lets -Wformat check every call.
[[gnu::format(printf, 1, 2)]] std::string fmt(const char* format, ...) {
  char buf[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}
}  // namespace

ShapeField computeShapeField(const std::string& meshFile, int degree, double mu, double refRadius) {
  if (degree < 0 || degree > kMaxGravityDegree) {
    throw InputError("option --degree: value " + std::to_string(degree) + " must be in [0, " +
                     std::to_string(kMaxGravityDegree) + "] (the library's capacity)");
  }
  if (!(mu > 0.0) || !std::isfinite(mu)) throw InputError("option --mu: value must be > 0 (m^3/s^2)");
  ShapeField out;
  out.mesh = loadMesh(meshFile);
  out.mass = ground::massProperties(out.mesh.vertices, out.mesh.faces);
  for (const Vec3& v : out.mesh.vertices)
    out.maxVertexRadius = std::max(out.maxVertexRadius, (v - out.mass.centroid).norm());
  const double radius = refRadius > 0.0 ? refRadius : std::ceil(out.maxVertexRadius);
  if (ground::shCoefficientsFromPolyhedron<kMaxGravityDegree>(out.mesh.vertices, out.mesh.faces, out.mass.centroid,
                                                              degree, radius, mu, out.coefficients) != Status::kOk) {
    throw InputError(meshFile + ": cannot compute the coefficients (degree " + std::to_string(degree) + ", radius " +
                     sim::numberText(radius) + " m)");
  }
  const Mat3& I = out.mass.inertiaPerMass;
  out.header["source_mesh"] = std::filesystem::path(meshFile).filename().string();
  out.header["source_sha256"] = sha256OfFile(meshFile);
  out.header["source_vertices_faces"] = std::to_string(out.mesh.vertices.size()) + " " +
                                        std::to_string(out.mesh.faces.size()) + " (" +
                                        std::to_string(out.mesh.mergedVertices) + " duplicates merged)";
  out.header["density_model"] = "constant";
  out.header["frame"] = "mesh axes; origin at the constant-density centre of mass";
  out.header["centre_of_mass_offset_m"] =
      fmt("%.6f %.6f %.6f", out.mass.centroid.x(), out.mass.centroid.y(), out.mass.centroid.z());
  out.header["volume_m3"] = fmt("%.9e", out.mass.volume);
  out.header["inertia_per_mass_diag_m2"] = fmt("%.6f %.6f %.6f", I(0, 0), I(1, 1), I(2, 2));
  out.header["inertia_per_mass_xy_xz_yz_m2"] = fmt("%.6f %.6f %.6f", I(0, 1), I(0, 2), I(1, 2));
  out.header["max_vertex_radius_m"] = fmt("%.4f", out.maxVertexRadius);
  out.header["generated_by"] = std::string("srpgnc gravity-from-shape (srpgnc ") + kVersionString + ")";
  return out;
}

}  // namespace srpgnc::io
