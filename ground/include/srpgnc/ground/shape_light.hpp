#pragma once
//! Light from a polyhedral body near it (docs/dynamics.md): the sunlight each face reflects and
//! the heat it emits, summed over the faces that the spacecraft sees. Each face is a Lambertian
//! source of radiance L (reflected: A E cos(i)/pi on the lit side; equilibrium emission:
//! (1 - A) E cos(i)/pi on the lit side; isothermal: (1 - A) E/(4 pi) everywhere, E the solar
//! irradiance, i the Sun's incidence), small against its distance rho: it sends the irradiance
//! L cos(e) A_face/rho^2 along the line from its centroid (e the emission angle towards the
//! spacecraft). A face counts when it faces the spacecraft; neither the faces' cast shadows on
//! one another nor their hiding one another from the spacecraft are modelled: exact for a
//! convex body, an approximation for concavities (Bennu is nearly convex). Far away, a sphere
//! mesh gives the point-source laws of srp/body_light.hpp (the Lambert sphere).
#include <cmath>
#include <span>
#include <vector>

#include "srpgnc/core/types.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/srp/body_light.hpp"

namespace srpgnc::ground {

class PolyhedronModel;

class ShapeLight {
 public:
  //! The mesh (vertices [m] in the body-fixed frame, outward-oriented faces).
  ShapeLight(std::span<const Vec3> vertices, std::span<const gravity::Face> faces);
  [[nodiscard]] static ShapeLight fromModel(const PolyhedronModel& model);

  //! Calls visit(source_B, ratio) for every face that sends light to r_SB [m] (mesh axes), with
  //! the Sun along the unit vector sun_B: source_B the unit direction from the spacecraft to the
  //! face, ratio its irradiance over the solar irradiance (Bond albedo and thermal model of
  //! `light`; its phase law and radius do not apply: each face is Lambertian).
  template <class Visit>
  void forEachSource(const Vec3& r_SB, const Vec3& sun_B, const srp::BodyLightParams& light, Visit&& visit) const {
    const double albedo = light.bondAlbedo;
    const double reflected = albedo * kInvPi, emitted = (1.0 - albedo) * kInvPi;
    for (const Panel& p : panels_) {
      const Vec3 d = r_SB - p.centroid;  // from the face to the spacecraft
      const double up = p.normal.dot(d);
      if (!(up > 0.0)) continue;  // faces away from the spacecraft
      const double rho2 = d.squaredNorm();
      const double cosI = p.normal.dot(sun_B);
      double radiance = 0.0;  // over E
      if (cosI > 0.0) radiance = reflected * cosI;
      if (light.thermal == srp::ThermalModel::kEquilibrium && cosI > 0.0) radiance += emitted * cosI;
      if (light.thermal == srp::ThermalModel::kIsothermal) radiance += 0.25 * emitted;
      if (radiance == 0.0) continue;
      const double rho = std::sqrt(rho2);
      // L cos(e) A / rho^2 with cos(e) = up / rho.
      visit(Vec3(-d / rho), radiance * p.area * up / (rho2 * rho));
    }
  }

  //! [-] the sum of the sources' ratios times their directions (the irradiance vector over E).
  [[nodiscard]] Vec3 fluxVector(const Vec3& r_SB, const Vec3& sun_B, const srp::BodyLightParams& light) const;

  [[nodiscard]] std::size_t faceCount() const noexcept { return panels_.size(); }

 private:
  static constexpr double kInvPi = 0.31830988618379067;
  struct Panel {
    Vec3 centroid, normal;  //!< [m], unit outward
    double area;            //!< [m^2]
  };
  std::vector<Panel> panels_;
};

}  // namespace srpgnc::ground
