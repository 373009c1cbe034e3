// Light from a polyhedral body. Oracles: far away, a fine sphere mesh is the Lambert sphere of
// srp/body_light.hpp (reflected light and equilibrium emission at every phase angle, arriving
// from the centre); near it, an isothermal sphere is a uniform Lambertian emitter, whose
// irradiance moments at distance r are closed forms at any distance: with radiance L and the
// visible cap's half-angle t (sin t = R/r), int_cap L cos^k(theta) dOmega =
// 2 pi L (1 - cos^(k+1) t)/(k + 1) (k = 1: the flux pi L (R/r)^2, k = 2: the normal force on an
// absorbing plate facing the body).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/ground/shape_light.hpp"
#include "srpgnc/srp/body_light.hpp"
#include "test_meshes.hpp"

using namespace srpgnc;

namespace {
constexpr double kLitRadius = 250.0;
srp::BodyLightParams litParams(srp::ThermalModel thermal) {
  srp::BodyLightParams p;
  p.radius = kLitRadius;
  p.bondAlbedo = 0.25;
  p.thermal = thermal;
  return p;
}
//! The sphere of the mesh's own area (its faces lie inside the vertices' sphere).
double areaRadius(const test::TestMesh& mesh) {
  double area = 0.0;
  for (const gravity::Face& f : mesh.faces) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(f[0])];
    area += 0.5 * (mesh.vertices[static_cast<std::size_t>(f[1])] - a)
                      .cross(mesh.vertices[static_cast<std::size_t>(f[2])] - a)
                      .norm();
  }
  return std::sqrt(area / (4.0 * kPi));
}
}  // namespace

TEST(ShapeLight, FarFromASphereMeshItIsTheLambertSphere) {
  const test::TestMesh mesh = test::ellipsoid(kLitRadius, kLitRadius, kLitRadius, 4);  // 5120 faces
  const ground::ShapeLight shape(mesh.vertices, mesh.faces);
  srp::BodyLightParams point = litParams(srp::ThermalModel::kEquilibrium);
  point.radius = areaRadius(mesh);
  srp::BodyLight light;
  ASSERT_TRUE(light.configure(point).ok());
  const Vec3 sun(0.0, 0.0, 1.0);
  // The limit: at distance r the near faces are closer than the centre, by O(R/r) (2.5e-3 at
  // 300 R); at 1e5 R what remains is the mesh's.
  const double r = 1e5 * kLitRadius;
  // The error is measured against the full disc's irradiance at phase 0 (the thin crescent at
  // high phase is the mesh's terminator, faceted).
  ASSERT_TRUE(light.configure(point).ok());
  const double full = light.irradiance(Vec3(0.0, 0.0, r), sun).total();
  double worst = 0.0;
  for (double phaseDeg = 0.0; phaseDeg <= 150.0; phaseDeg += 15.0) {
    const double a = phaseDeg * kDegToRad;
    const Vec3 r_SB = r * Vec3(std::sin(a), 0.3 * std::sin(a), std::cos(a)).normalized();
    for (const auto thermal : {srp::ThermalModel::kNone, srp::ThermalModel::kEquilibrium}) {
      srp::BodyLightParams p = point;
      p.thermal = thermal;
      ASSERT_TRUE(light.configure(p).ok());
      const Vec3 flux = shape.fluxVector(r_SB, sun, p);
      const double expected = light.irradiance(r_SB, sun).total();
      const double rel = std::abs(flux.norm() - expected) / full;
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 3e-4) << phaseDeg;
      // From the centre: the direction of -r within the body's angular radius.
      EXPECT_LT((flux.normalized() + r_SB.normalized()).norm(), kLitRadius / r) << phaseDeg;
    }
  }
  std::printf("far field, 5120-face sphere vs Lambert sphere: worst error %.2e of the full disc's\n", worst);
}

TEST(ShapeLight, NearAnIsothermalSphereTheMomentsAreClosedForms) {
  const test::TestMesh mesh = test::ellipsoid(kLitRadius, kLitRadius, kLitRadius, 5);  // 20480 faces
  const ground::ShapeLight shape(mesh.vertices, mesh.faces);
  const double radius = areaRadius(mesh);
  srp::BodyLightParams p = litParams(srp::ThermalModel::kIsothermal);
  p.bondAlbedo = 0.0;                                          // no reflected light: the emission alone, uniform
  const double radiance = (1.0 - p.bondAlbedo) / (4.0 * kPi);  // over E, all faces
  const Vec3 sun(0.0, 0.0, 1.0);
  for (const double r : {2.0 * kLitRadius, 8.0 * kLitRadius}) {
    const Vec3 r_SB = r * Vec3(0.6, -0.48, 0.64);  // a unit direction
    const Vec3 axis = -r_SB.normalized();          // towards the centre
    double m1 = 0.0, m2 = 0.0;
    shape.forEachSource(r_SB, sun, p, [&](const Vec3& source, double ratio) {
      const double c = source.dot(axis);
      m1 += ratio * c;
      m2 += ratio * c * c;
    });
    const double cosT = std::sqrt(1.0 - (radius / r) * (radius / r));
    const double closed1 = 2.0 * kPi * radiance * (1.0 - std::pow(cosT, 2)) / 2.0;
    const double closed2 = 2.0 * kPi * radiance * (1.0 - std::pow(cosT, 3)) / 3.0;
    std::printf("isothermal sphere at r = %.0f m: flux %.3e rel err %.1e, 2nd moment rel err %.1e\n", r, m1,
                m1 / closed1 - 1.0, m2 / closed2 - 1.0);
    EXPECT_NEAR(m1 / closed1, 1.0, 1e-3) << r;
    EXPECT_NEAR(m2 / closed2, 1.0, 1e-3) << r;
    EXPECT_NEAR(closed1, 0.25 * (1.0 - p.bondAlbedo) * std::pow(radius / r, 2), 1e-15);  // pi L (R/r)^2
  }
}

TEST(ShapeLight, TheNightSideSendsNoReflectedLight) {
  const test::TestMesh mesh = test::ellipsoid(kLitRadius, kLitRadius, kLitRadius, 3);
  const ground::ShapeLight shape(mesh.vertices, mesh.faces);
  // Straight behind the body only night faces are seen; they reflect nothing and, without
  // thermal inertia, emit nothing; an isothermal body emits there as anywhere.
  const Vec3 r_SB(0.0, 0.0, -2000.0), sun(0.0, 0.0, 1.0);
  EXPECT_EQ(shape.fluxVector(r_SB, sun, litParams(srp::ThermalModel::kEquilibrium)).norm(), 0.0);
  EXPECT_GT(shape.fluxVector(r_SB, sun, litParams(srp::ThermalModel::kIsothermal)).norm(), 0.0);
}
