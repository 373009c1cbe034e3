//! `srpgnc gravity-from-shape SHAPE --degree N --mu MU --ref-radius-m R|auto --out FILE`
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "commands.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/output_file.hpp"
#include "srpgnc/io/shape_field.hpp"

namespace srpgnc::app {

int commandGravityFromShape(const GravityFromShapeOptions& o) {
  // The option ranges (degree 0..16, mu > 0) are CLI11's; the radius and the file pair are ours.
  double radius = 0.0;  // "auto"
  if (o.refRadius != "auto") {
    std::size_t used = 0;
    try {
      radius = std::stod(o.refRadius, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != o.refRadius.size() || !std::isfinite(radius) || !(radius > 0.0)) {
      throw InputError("option --ref-radius-m: value '" + o.refRadius + "' must be a finite number > 0 or 'auto'");
    }
  }
  if (!std::isfinite(o.mu_m3PerS2)) throw InputError("option --mu: value must be finite");
  {
    std::error_code ec;
    if (std::filesystem::weakly_canonical(o.out, ec) == std::filesystem::weakly_canonical(o.shape, ec)) {
      throw InputError("option --out: '" + o.out + "' is the input shape file: it would be overwritten");
    }
  }
  const double mu = o.mu_m3PerS2;
  const bool autoRadius = o.refRadius == "auto";

  const ShapeField field = computeShapeField(o.shape, o.degree, mu, radius);
  {
    // The folder of a file output is locked while it is written (a device is written in place).
    const std::string folder = std::filesystem::path(o.out).parent_path().string();
    std::optional<OutputFolderLock> lock;
    if (!writesInPlace(o.out)) lock.emplace(folder.empty() ? "." : folder);
    writeShFile(o.out, field.coefficients, field.header);
  }

  const auto& c = field.coefficients;
  const Mat3& I = field.mass.inertiaPerMass;
  std::printf("mesh              %s (%s): %zu vertices, %zu faces, %zu duplicates merged, %zu unused dropped\n",
              field.mesh.file.c_str(), field.mesh.format.c_str(), field.mesh.vertices.size(), field.mesh.faces.size(),
              field.mesh.mergedVertices, field.mesh.unusedVertices);
  std::printf("volume            %.6e m^3 (density for mu = %g: %.2f kg/m^3)\n", field.mass.volume, mu,
              mu / (6.67430e-11 * field.mass.volume));
  std::printf("centre of mass    (%.4f, %.4f, %.4f) m from the mesh origin (subtracted)\n", field.mass.centroid.x(),
              field.mass.centroid.y(), field.mass.centroid.z());
  std::printf(
      "inertia / mass    diag (%.2f, %.2f, %.2f) m^2, products xy %.3g xz %.3g yz %.3g m^2 (%.2e of the smallest "
      "moment)\n",
      I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2),
      std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))}) / I.diagonal().minCoeff());
  std::printf("max vertex radius %.4f m about the centre of mass; reference radius %.4f m%s\n", field.maxVertexRadius,
              c.radius, autoRadius ? " (auto: rounded up to the metre)" : "");
  std::printf("C20 %.9e  C22 %.9e  S22 %.9e  C40 %.9e\n", c.c(2, 0), c.c(2, 2), c.s(2, 2),
              c.degree >= 4 ? c.c(4, 0) : 0.0);
  std::printf("wrote             %s (degree %d)\n", o.out.c_str(), c.degree);
  return 0;
}

}  // namespace srpgnc::app
