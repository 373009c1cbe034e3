// Oracles: closed forms for the cube (Cbar40 = -(7/90)(h/R)^4, Cbar44/Cbar40 = sqrt(5/7), all
// degree-2 terms 0), the homogeneous ellipsoid (C20 = (2c^2 - a^2 - b^2)/(10 R^2),
// C22 = (a^2 - b^2)/(20 R^2), MacMillan 1930), a polyhedral sphere (only C00, to the mesh's
// error), the translation property of the centre of mass, the exactness of the Gauss rule, and
// the polyhedron model itself (its field must match the series outside the Brillouin sphere).
#include <gtest/gtest.h>

#include <cmath>

#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/ground/shape_harmonics.hpp"
#include "test_meshes.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::gravity;
using namespace srpgnc::ground;

namespace {
ShCoefficients<16> field(const test::TestMesh& m, const Vec3& origin, int degree, double radius) {
  ShCoefficients<16> c;
  EXPECT_EQ(shCoefficientsFromPolyhedron<16>(m.vertices, m.faces, origin, degree, radius, 4.0, c), Status::kOk);
  return c;
}
}  // namespace

TEST(ShapeHarmonics, GaussLegendreIsExactToDegree19) {
  const GaussLegendre10 g = gaussLegendre10();
  for (int p = 0; p <= 19; ++p) {
    double sum = 0.0;
    for (int i = 0; i < 10; ++i) sum += g.w[i] * std::pow(g.x[i], p);
    EXPECT_NEAR(sum, 1.0 / (p + 1.0), 1e-15) << p;
  }
}

TEST(ShapeHarmonics, CubeDegreeFourClosedForm) {
  const double h = 100.0, radius = 200.0;
  const ShCoefficients<16> c = field(test::cube(h), Vec3::Zero(), 8, radius);
  EXPECT_NEAR(c.c(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(c.c(4, 0), -(7.0 / 90.0) * std::pow(h / radius, 4), 1e-15);
  EXPECT_NEAR(c.c(4, 4) / c.c(4, 0), std::sqrt(5.0 / 7.0), 1e-13);
  for (int n = 1; n <= 3; ++n) {
    for (int m = 0; m <= n; ++m) {
      EXPECT_NEAR(c.c(n, m), 0.0, 1e-15) << n << "," << m;
      EXPECT_NEAR(c.s(n, m), 0.0, 1e-15) << n << "," << m;
    }
  }
}

TEST(ShapeHarmonics, EllipsoidDegreeTwoConvergesToClosedForm) {
  const double a = 300.0, b = 250.0, cAxis = 200.0, radius = 300.0;
  const double c20 = (2 * cAxis * cAxis - a * a - b * b) / (10 * radius * radius) / std::sqrt(5.0);
  const double c22 = (a * a - b * b) / (20 * radius * radius) / std::sqrt(5.0 / 12.0);
  double previous = INFINITY;
  for (int level = 3; level <= 5; ++level) {
    const ShCoefficients<16> k = field(test::ellipsoid(a, b, cAxis, level), Vec3::Zero(), 4, radius);
    const double err = std::max(std::abs(k.c(2, 0) / c20 - 1.0), std::abs(k.c(2, 2) / c22 - 1.0));
    std::printf("ellipsoid level %d (%d faces): relative error of C20, C22 %.2e\n", level, 20 << (2 * level), err);
    // The inscribed mesh error falls as the edge length squared: /4 per level.
    EXPECT_LT(err, 0.35 * previous);
    previous = err;
    EXPECT_NEAR(k.c(2, 1), 0.0, 1e-15);
    EXPECT_NEAR(k.s(2, 2), 0.0, 1e-15);
  }
  // Level 5 (20480 faces, edge ~ 0.03 of the radius): second-order convergence puts the error
  // at 3.6e-4 (measured); the bound leaves 40 % margin.
  EXPECT_LT(previous, 5e-4);
}

TEST(ShapeHarmonics, PolyhedralSphereHasOnlyC00) {
  const ShCoefficients<16> c = field(test::ellipsoid(250.0, 250.0, 250.0, 4), Vec3::Zero(), 16, 250.0);
  EXPECT_NEAR(c.c(0, 0), 1.0, 1e-14);
  double worst = 0.0;
  for (int n = 1; n <= 16; ++n) {
    for (int m = 0; m <= n; ++m) worst = std::max({worst, std::abs(c.c(n, m)), std::abs(c.s(n, m))});
  }
  std::printf("polyhedral sphere (5120 faces): max |Cbar_nm|, n >= 1: %.2e\n", worst);
  EXPECT_LT(worst, 1e-3);  // mesh error: icosahedral facets, edge ~ 0.06 R
}

TEST(ShapeHarmonics, TranslatedMeshMovesTheCentreOfMassByTheSameVector) {
  test::TestMesh m = test::ellipsoid(300.0, 250.0, 200.0, 2);
  const MassProperties base = massProperties(m.vertices, m.faces);
  const Vec3 shift(12.5, -40.0, 7.25);
  for (Vec3& v : m.vertices) v += shift;
  const MassProperties moved = massProperties(m.vertices, m.faces);
  EXPECT_TRUE(test::nearMixed(Vec3(moved.centroid - base.centroid), shift, 1e-12, 0.0));
  EXPECT_NEAR(moved.volume, base.volume, 1e-6);
  EXPECT_LT((moved.inertiaPerMass - base.inertiaPerMass).norm(), 1e-8 * base.inertiaPerMass.norm());
  // Coefficients about the centre of mass do not change, and C1m vanish there.
  const ShCoefficients<16> a = field(m, moved.centroid, 6, 300.0);
  for (Vec3& v : m.vertices) v -= shift;
  const ShCoefficients<16> b = field(m, base.centroid, 6, 300.0);
  for (int n = 0; n <= 6; ++n) {
    for (int mm = 0; mm <= n; ++mm) EXPECT_NEAR(a.c(n, mm), b.c(n, mm), 1e-13);
  }
  EXPECT_NEAR(a.c(1, 0), 0.0, 1e-14);
  EXPECT_NEAR(a.c(1, 1), 0.0, 1e-14);
  // Ellipsoid inertia per mass about the axes: (b^2 + c^2)/5 etc., to the mesh error.
  EXPECT_NEAR(base.inertiaPerMass(0, 0) / ((250.0 * 250.0 + 200.0 * 200.0) / 5.0), 1.0, 0.03);
}

// A mesh far from its own origin, and at another scale, has the same body. Oracle: translation
// and scale invariance, to the rounding of the moved vertices (a coordinate of 1e7 m carries
// 2e-9 m). Before: the tetrahedra were summed about the origin, and Bennu moved by 1e4 km lost
// its centroid to cancellation (C10 = -0.33, a reference radius of 82 km).
TEST(ShapeHarmonics, AMeshFarFromItsOriginKeepsItsCentroidAndField) {
  const test::TestMesh m = test::ellipsoid(300.0, 250.0, 200.0, 3);
  const MassProperties base = massProperties(m.vertices, m.faces);
  const ShCoefficients<16> c0 = field(m, base.centroid, 4, 300.0);
  for (const double offset : {1e5, 1e7, 1e9}) {
    test::TestMesh far = m;
    const Vec3 shift(offset, -0.7 * offset, 0.3 * offset);
    for (Vec3& v : far.vertices) v += shift;
    const MassProperties mp = massProperties(far.vertices, far.faces);
    const double ulp = 4.0 * offset * 2.2e-16;  // the rounding of a moved coordinate
    EXPECT_LT((mp.centroid - shift - base.centroid).norm(), 10.0 * ulp) << offset;
    EXPECT_NEAR(mp.volume / base.volume, 1.0, 100.0 * ulp / 300.0) << offset;
    PolyhedronModel model;
    ASSERT_EQ(model.build(far.vertices, far.faces, 4.0).status, Status::kOk) << offset;
    EXPECT_LT((model.centroid() - shift - base.centroid).norm(), 10.0 * ulp) << offset;
    const ShCoefficients<16> c = field(far, mp.centroid, 4, 300.0);
    EXPECT_LT(std::abs(c.c(1, 0)) + std::abs(c.c(1, 1)) + std::abs(c.s(1, 1)), 100.0 * ulp / 300.0) << offset;
    EXPECT_NEAR(c.c(2, 0), c0.c(2, 0), 1e3 * ulp / 300.0) << offset;
  }
  for (const double scale : {1e-3, 1e3}) {
    test::TestMesh scaled = m;
    for (Vec3& v : scaled.vertices) v *= scale;
    const MassProperties mp = massProperties(scaled.vertices, scaled.faces);
    EXPECT_NEAR(mp.volume / (base.volume * scale * scale * scale), 1.0, 1e-13) << scale;
    const ShCoefficients<16> c = field(scaled, mp.centroid, 4, 300.0 * scale);
    for (int n = 0; n <= 4; ++n)
      for (int k = 0; k <= n; ++k) EXPECT_NEAR(c.c(n, k), c0.c(n, k), 1e-13) << scale << " " << n << "," << k;
  }
}

TEST(ShapeHarmonics, SeriesMatchesThePolyhedronOutsideTheBrillouinSphere) {
  const test::TestMesh m = test::ellipsoid(300.0, 250.0, 200.0, 3);
  const MassProperties mp = massProperties(m.vertices, m.faces);
  ShCoefficients<16> c = field(m, mp.centroid, 16, 300.0);
  ShGravity<16> sh;
  ASSERT_TRUE(sh.configure(c).ok());
  PolyhedronModel model;
  ASSERT_EQ(model.build(m.vertices, m.faces, 4.0).status, Status::kOk);
  for (const Vec3& dir :
       {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 1).normalized(), Vec3(-1, 2, -0.5).normalized()}) {
    const Vec3 r = mp.centroid + 600.0 * dir;  // 2 R
    Vec3 a;
    ASSERT_EQ(sh.acceleration(r - mp.centroid, a), Status::kOk);
    Vec3 ap;
    ASSERT_EQ(model.gravity().acceleration(r, ap), Status::kOk);
    EXPECT_LT((a - ap).norm(), 1e-7 * ap.norm()) << dir.transpose();
  }
}

TEST(ShapeHarmonics, RuntimeDegreeAboveTheCapacityIsAStatusNotAnOverflow) {
  // Before: degree 17 into ShCoefficients<16> wrote past the arrays. Now a status, output untouched.
  const test::TestMesh m = test::cube(100.0);
  ShCoefficients<4> c;
  c.mu = 123.0;
  EXPECT_EQ(shCoefficientsFromPolyhedron<4>(m.vertices, m.faces, Vec3::Zero(), 5, 200.0, 4.0, c),
            Status::kInvalidParameter);
  EXPECT_EQ(c.mu, 123.0);
  EXPECT_EQ(shCoefficientsFromPolyhedron<4>(m.vertices, m.faces, Vec3::Zero(), -1, 200.0, 4.0, c),
            Status::kInvalidParameter);
  EXPECT_EQ(shCoefficientsFromPolyhedron<4>(m.vertices, m.faces, Vec3::Zero(), 4, 0.0, 4.0, c),
            Status::kInvalidParameter);
  EXPECT_EQ(shCoefficientsFromPolyhedron<4>(m.vertices, m.faces, Vec3::Zero(), 4, 200.0, 4.0, c), Status::kOk);
  EXPECT_NEAR(c.c(0, 0), 1.0, 1e-14);  // and a valid call still gives Cbar00 = 1
}
