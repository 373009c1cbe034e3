#include "srpgnc/sim/sim_config.hpp"
#include "srpgnc/sim/number_text.hpp"

#include <cmath>
#include <string>

namespace srpgnc::sim {

namespace {
void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw ConfigError(field, rule);
}
bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }
//! Concatenation by append (GCC 12 warns falsely on `"literal" + std::string`).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}
}  // namespace

void checkConfig(const SimConfig& c) {
  require(positiveFinite(c.duration), "duration", "must be finite and > 0");
  require(positiveFinite(c.controlPeriod), "controlPeriod", "must be finite and > 0");
  require(positiveFinite(c.outputCadence), "outputCadence", "must be finite and > 0");
  require(positiveFinite(c.body.mu), "body.mu", "must be finite and > 0");
  require(c.integrator.method != IntegratorOptions::Method::kRk4 || positiveFinite(c.integrator.fixedStep),
          "integrator.fixedStep", "must be finite and > 0 for rk4");
  require(c.r0_ACH.allFinite() && c.v0_ACH.allFinite(), "r0_ACH/v0_ACH", "must be finite");
  require(positiveFinite(c.events.impactRadius), "events.impactRadius", "must be finite and > 0");
  require(positiveFinite(c.events.escapeRadius), "events.escapeRadius", "must be finite and > 0");
  const double r0 = c.r0_ACH.norm();
  require(r0 > c.events.impactRadius, "r0_ACH",
          cat("starts inside the body (|r0| = ", numberText(r0), " m <= impact radius ",
              numberText(c.events.impactRadius), " m)"));
  require(r0 < c.events.escapeRadius, "events.escapeRadius",
          cat("(", numberText(c.events.escapeRadius), " m) must exceed the initial radius ", numberText(r0), " m"));
  require(std::isfinite(c.truth.maxSlewRate) && c.truth.maxSlewRate >= 0.0, "truth.maxSlewRate",
          "must be finite and >= 0 (0: at once)");
  if (c.truth.shadow == ShadowModel::kShape) {
    require(c.truth.gravity == GravityModel::kPolyhedron && c.truth.polyhedron != nullptr, "truth.shadow",
            "`shape` casts the polyhedron of a polyhedral truth gravity: there is none");
  }
  if (c.truth.shadow == ShadowModel::kSphere) {
    require(positiveFinite(c.truth.shadowRadius), "truth.shadowRadius", "must be finite and > 0");
    require(c.truth.shadowRadius < c.r0_ACH.norm(), "truth.shadowRadius",
            cat("(", numberText(c.truth.shadowRadius), " m) must be below the initial radius ",
                numberText(c.r0_ACH.norm()), " m"));
  }
  if (c.truth.bodyLight == BodyLightModel::kShape) {
    require(c.truth.gravity == GravityModel::kPolyhedron && c.truth.polyhedron != nullptr, "truth.bodyLight",
            "`shape` sums the faces of the polyhedron of a polyhedral truth gravity: there is none");
    require(c.truth.bodyLightParams.phaseLaw == srp::PhaseLaw::kLambert, "truth.bodyLightParams.phaseLaw",
            "must be Lambert with `shape` (each face is a Lambertian source)");
  }
  switch (c.truth.gravity) {
    case GravityModel::kPointMass:
      break;
    case GravityModel::kSphericalHarmonics:
      require(c.truth.field.degree >= 0 && c.truth.field.degree <= kMaxGravityDegree, "truth.field.degree",
              cat("must be in [0, ", std::to_string(kMaxGravityDegree), "]"));
      require(positiveFinite(c.truth.field.radius), "truth.field.radius", "must be finite and > 0");
      // The series diverges inside its reference sphere: the impact event must come first.
      require(c.events.impactRadius >= c.truth.field.radius, "events.impactRadius",
              cat("(", numberText(c.events.impactRadius), " m) is below the field's reference radius ",
                  numberText(c.truth.field.radius), " m: the series would be evaluated where it diverges"));
      break;
    case GravityModel::kPolyhedron:
      require(c.truth.polyhedron != nullptr && c.truth.polyhedron->faceCount() > 0, "truth.polyhedron",
              "must be a built model");
      // Inside the body the field is that of a solid: the impact event must come first.
      require(c.truth.polyhedron->maxVertexRadius() <= c.events.impactRadius * (1.0 + 1e-9), "truth.polyhedron",
              cat("reaches ", numberText(c.truth.polyhedron->maxVertexRadius()),
                  " m from the centre of mass, beyond the impact radius ", numberText(c.events.impactRadius),
                  " m: the spacecraft could fly through the body without an impact event"));
      break;
  }
}

}  // namespace srpgnc::sim
