// Oracles: Gauss's law through the Laplacian (-4 pi G rho inside, 0 outside: the solid-angle
// sum is 4 pi or 0); a = -grad U and the gradient as the Jacobian of a, by central
// differences; the far field of a point mass of the same mass; the cube's symmetry (no force at
// the centre).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"
#include "test_meshes.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::gravity;

namespace {
Vec3 accel(const PolyhedronGravity& g, const Vec3& r) {
  Vec3 a = Vec3::Zero();
  EXPECT_EQ(g.acceleration(r, a), Status::kOk);
  return a;
}
}  // namespace

TEST(PolyhedronGravity, LaplacianIsGaussLawInsideAndZeroOutside) {
  const test::TestMesh mesh = test::ellipsoid(300.0, 250.0, 200.0, 3);
  ground::PolyhedronModel model;
  ASSERT_EQ(model.build(mesh.vertices, mesh.faces, 4.0).status, Status::kOk);
  const PolyhedronGravity& poly = model.gravity();
  std::mt19937 rng(test::testSeed());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int k = 0; k < 400; ++k) {
    const Vec3 p = 400.0 * test::drawVec3(rng, u);
    const double q = std::pow(p.x() / 300.0, 2) + std::pow(p.y() / 250.0, 2) + std::pow(p.z() / 200.0, 2);
    if (std::abs(q - 1.0) < 0.1) continue;  // skip the shell between the mesh and the ellipsoid
    PolyhedronEvaluation e;
    (void)poly.evaluate(p, e);
    if (q < 1.0) {
      ++inside;
      EXPECT_NEAR(e.laplacian, -4.0 * kPi * poly.gRho(), 1e-10 * poly.gRho());
      EXPECT_NEAR(e.gradient.trace(), e.laplacian, 1e-9 * poly.gRho());
    } else {
      ++outside;
      EXPECT_NEAR(e.laplacian, 0.0, 1e-10 * poly.gRho());
      EXPECT_NEAR(e.gradient.trace(), 0.0, 1e-9 * poly.gRho());
    }
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
}

TEST(PolyhedronGravity, AccelerationAndGradientMatchFiniteDifferences) {
  const test::TestMesh mesh = test::ellipsoid(300.0, 250.0, 200.0, 2);
  ground::PolyhedronModel model;
  ASSERT_EQ(model.build(mesh.vertices, mesh.faces, 4.0).status, Status::kOk);
  const PolyhedronGravity& poly = model.gravity();
  for (const Vec3& p : {Vec3(500.0, 100.0, -50.0), Vec3(0.0, 0.0, 350.0), Vec3(50.0, -30.0, 20.0)}) {
    PolyhedronEvaluation e;
    (void)poly.evaluate(p, e);
    const double h = 0.01;
    Vec3 grad;
    Mat3 jac;
    for (int i = 0; i < 3; ++i) {
      Vec3 dr = Vec3::Zero();
      dr(i) = h;
      PolyhedronEvaluation ep, em;
      (void)poly.evaluate(p + dr, ep);
      (void)poly.evaluate(p - dr, em);
      grad(i) = (ep.potential - em.potential) / (2 * h);
      jac.col(i) = (ep.acceleration - em.acceleration) / (2 * h);
    }
    EXPECT_TRUE(test::nearMixed(e.acceleration, Vec3(-grad), 0.0, 1e-7)) << p.transpose();
    EXPECT_LT((e.gradient - jac).norm(), 1e-6 * e.gradient.norm()) << p.transpose();
  }
}

TEST(PolyhedronGravity, FarFieldIsAPointMassAndCubeCentreHasNoForce) {
  const test::TestMesh c = test::cube(100.0);
  ground::PolyhedronModel model;
  ASSERT_EQ(model.build(c.vertices, c.faces, 4.0).status, Status::kOk);
  const PolyhedronGravity& poly = model.gravity();
  EXPECT_NEAR(model.volume(), 8e6, 1e-6);
  const Vec3 far(1e4, 2e3, -3e3);
  // Cube: no quadrupole; the degree-4 term is ~ 15 |Cbar40| (h/r)^4 ~ 1e-8 of the point mass
  // at r = 100 h. (Farther out, the edge and face sums of Werner & Scheeres cancel to
  // ~1e-16 (r/h)^2 relative: the formulation's own floor, 1e-8 at 1000 h.)
  EXPECT_TRUE(test::nearMixed(accel(poly, far), pointMassAcceleration(4.0, far), 0.0, 5e-8));
  EXPECT_LT(accel(poly, Vec3::Zero()).norm(), 1e-15 * 4.0 / (100.0 * 100.0));
  PolyhedronEvaluation e;
  (void)poly.evaluate(far, e);
  EXPECT_NEAR(e.potential, pointMassPotential(4.0, far), 5e-8 * std::abs(e.potential));
}

TEST(PolyhedronGravity, MeshChecksNameTheFirstBadFace) {
  test::TestMesh m = test::cube(1.0);
  ground::MeshCheck ok = ground::PolyhedronModel::check(m.vertices, m.faces);
  EXPECT_EQ(ok.status, Status::kOk);
  // Open: drop a face.
  test::TestMesh open = m;
  open.faces.pop_back();
  EXPECT_EQ(ground::PolyhedronModel::check(open.vertices, open.faces).status, Status::kInvalidParameter);
  // Inconsistent: flip one face.
  test::TestMesh flipped = m;
  std::swap(flipped.faces[5][1], flipped.faces[5][2]);
  ground::MeshCheck st = ground::PolyhedronModel::check(flipped.vertices, flipped.faces);
  EXPECT_STREQ(st.problem, "inconsistent orientation (an edge used twice in one direction)");
  EXPECT_EQ(st.face, 5);
  // Inward: flip all faces.
  test::TestMesh inward = m;
  for (auto& f : inward.faces) std::swap(f[1], f[2]);
  EXPECT_STREQ(ground::PolyhedronModel::check(inward.vertices, inward.faces).problem,
               "faces point inward (negative volume)");
  // NaN vertex.
  test::TestMesh nan = m;
  nan.vertices[3].x() = NAN;
  st = ground::PolyhedronModel::check(nan.vertices, nan.faces);
  EXPECT_EQ(st.status, Status::kNonFinite);
  EXPECT_GE(st.face, 0);
  // Degenerate face.
  test::TestMesh degenerate = m;
  degenerate.faces[2] = {0, 0, 1};
  EXPECT_EQ(ground::PolyhedronModel::check(degenerate.vertices, degenerate.faces).face, 2);
  ground::PolyhedronModel model;
  EXPECT_NE(model.build(open.vertices, open.faces, 4.0).status, Status::kOk);
}

TEST(PolyhedronGravity, UnconfiguredOrBadInputReturnsAStatusNeverANumber) {
  // The flight core's contract: a status, zero outputs, never NaN with kOk.
  const PolyhedronGravity unconfigured;
  Vec3 a = Vec3::Constant(1.0);
  EXPECT_EQ(unconfigured.acceleration(Vec3(1000.0, 0.0, 0.0), a), Status::kNotConfigured);
  EXPECT_EQ(a, Vec3::Zero());
  const test::TestMesh m = test::cube(100.0);
  ground::PolyhedronModel model;
  ASSERT_EQ(model.build(m.vertices, m.faces, 4.0).status, Status::kOk);
  EXPECT_EQ(model.gravity().acceleration(Vec3(NAN, 0.0, 0.0), a), Status::kNonFinite);
  // Tables whose edges do not close the mesh are refused by configure().
  PolyhedronGravity g;
  const PolyhedronTables bad{{}, {}, {}, 1.0};
  EXPECT_FALSE(g.configure(bad).ok());
}

TEST(PolyhedronGravity, MeshChecksDoNotDependOnPositionOrScale) {
  // Before: a valid mesh 1e7 km from the origin was called degenerate, one scaled by 1e150
  // inward. Oracle: the same mesh at the origin passes; the checks are translation and scale
  // invariant, and a truly inward mesh is still caught after both.
  test::TestMesh m = test::cube(100.0);
  ASSERT_EQ(ground::PolyhedronModel::check(m.vertices, m.faces).status, Status::kOk);
  test::TestMesh far = m, huge = m, inward = m;
  for (Vec3& v : far.vertices) v += Vec3(1e10, -3e9, 2e9);
  for (Vec3& v : huge.vertices) v *= 1e150;
  for (Face& f : inward.faces) std::swap(f[1], f[2]);
  for (Vec3& v : inward.vertices) v = 1e150 * v + Vec3(1e160, 0.0, 0.0);
  EXPECT_EQ(ground::PolyhedronModel::check(far.vertices, far.faces).status, Status::kOk);
  EXPECT_EQ(ground::PolyhedronModel::check(huge.vertices, huge.faces).status, Status::kOk);
  EXPECT_STREQ(ground::PolyhedronModel::check(inward.vertices, inward.faces).problem,
               "faces point inward (negative volume)");
}
