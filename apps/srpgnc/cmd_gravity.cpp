//! `srpgnc gravity-from-shape SHAPE --degree N --mu MU --ref-radius-m R|auto --out FILE`
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli_args.hpp"
#include "commands.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/shape_field.hpp"

namespace srpgnc::app {

int commandGravityFromShape(const std::vector<std::string>& args) {
  const CliArgs cli(args, {"--degree", "--mu", "--ref-radius-m", "--out"}, {});
  if (cli.positional().size() != 1) {
    throw InputError("usage: srpgnc gravity-from-shape SHAPE --degree N --mu MU_M3_PER_S2 --ref-radius-m R|auto --out FILE");
  }
  const int degree = cli.integer("--degree", 0, kMaxGravityDegree);
  const double mu = cli.number("--mu", NAN);
  if (!std::isfinite(mu)) throw InputError("missing option --mu (m^3/s^2)");
  const std::string radiusText = cli.require("--ref-radius-m");
  const double radius = radiusText == "auto" ? 0.0 : cli.number("--ref-radius-m", NAN);
  if (radiusText != "auto" && !(radius > 0.0)) throw InputError("option --ref-radius-m: value '" + radiusText + "' must be > 0 or 'auto'");
  const std::string outFile = cli.require("--out");
  {
    std::error_code ec;
    if (std::filesystem::weakly_canonical(outFile, ec) == std::filesystem::weakly_canonical(cli.positional()[0], ec)) {
      throw InputError("option --out: '" + outFile + "' is the input shape file: it would be overwritten");
    }
  }

  const ShapeField field = computeShapeField(cli.positional()[0], degree, mu, radius);
  writeShFile(outFile, field.coefficients, field.header);

  const auto& c = field.coefficients;
  const Mat3& I = field.mass.inertiaPerMass;
  std::printf("mesh              %s (%s): %zu vertices, %zu faces, %zu duplicates merged, %zu unused dropped\n",
              field.mesh.file.c_str(), field.mesh.format.c_str(), field.mesh.vertices.size(), field.mesh.faces.size(),
              field.mesh.mergedVertices, field.mesh.unusedVertices);
  std::printf("volume            %.6e m^3 (density for mu = %g: %.2f kg/m^3)\n", field.mass.volume, mu,
              mu / (6.67430e-11 * field.mass.volume));
  std::printf("centre of mass    (%.4f, %.4f, %.4f) m from the mesh origin (subtracted)\n", field.mass.centroid.x(),
              field.mass.centroid.y(), field.mass.centroid.z());
  std::printf("inertia / mass    diag (%.2f, %.2f, %.2f) m^2, products xy %.3g xz %.3g yz %.3g m^2 (%.2e of the smallest moment)\n",
              I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2),
              std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))}) / I.diagonal().minCoeff());
  std::printf("max vertex radius %.4f m about the centre of mass; reference radius %.4f m%s\n", field.maxVertexRadius,
              c.radius, radiusText == "auto" ? " (auto: rounded up to the metre)" : "");
  std::printf("C20 %.9e  C22 %.9e  S22 %.9e  C40 %.9e\n", c.c(2, 0), c.c(2, 2), c.s(2, 2), c.degree >= 4 ? c.c(4, 0) : 0.0);
  std::printf("wrote             %s (degree %d)\n", outFile.c_str(), c.degree);
  return 0;
}

}  // namespace srpgnc::app
