// Oracles: the exact discrete Kalman filter of a linear-Gaussian case (free space, white
// acceleration noise, position fixes: closed-form transition and noise matrices); central
// differences of the knowledge dynamics and of every measurement model; the closed form of a
// sphere's altimeter range; each status from the situation that defines it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "bennu_fixture.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/nav/measurement_models.hpp"
#include "srpgnc/nav/nav_filter.hpp"
#include "test_meshes.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::nav;

namespace {

const time::Epoch kNavEpoch = time::Epoch::fromJulianDate(2460676.5);

//! Bennu's pole and spin (Lauretta et al. 2019: RA 85.46 deg, Dec -60.36 deg, 4.296 h).
frames::BodyRotationParams bennuSpin() {
  frames::BodyRotationParams r;
  r.poleRa = 85.46 * kDegToRad;
  r.poleDec = -60.36 * kDegToRad;
  r.referenceEpoch = kNavEpoch;
  r.spinRate = kTwoPi / (4.296 * 3600.0);
  return r;
}

//! The knowledge model of S2: Bennu's mu, a degree-6 field of small random coefficients about a
//! 250 m sphere, the tide, the paper's panel.
NavFilterParams s2Knowledge(int degree) {
  NavFilterParams p;
  p.model.epoch = kNavEpoch;
  p.model.orbit = test::bennuHorizons2011();
  p.model.rotation = bennuSpin();
  p.model.mu = 4.0;
  p.model.gravityDegree = degree;
  p.model.field.mu = 4.0;
  p.model.field.radius = 250.0;
  p.model.field.degree = kMaxGravityDegree;
  p.model.field.c(0, 0) = 1.0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int n = 2; n <= kMaxGravityDegree; ++n)
    for (int m = 0; m <= n; ++m) {
      p.model.field.c(n, m) = u(rng) / n;
      if (m > 0) p.model.field.s(n, m) = u(rng) / n;
    }
  p.model.srp = {1.0 / 74.0, 0.5, 2.0 / 3.0, 0.8, 0.8, kLambertianCoefficient};
  p.noise.gaussMarkovSigma = 1e-9;
  p.noise.gaussMarkovTau = 3600.0;
  return p;
}

NavVector s2State() {
  NavVector x = NavVector::Zero();
  x.segment<3>(kPositionIndex) = Vec3(1200.0, -1500.0, 700.0);
  x.segment<3>(kVelocityIndex) = Vec3(0.02, 0.025, -0.03);
  x[kSrpScaleIndex] = 1.1;
  x.segment<3>(kAccelerationIndex) = Vec3(2e-9, -1e-9, 3e-9);
  return x;
}

NavMatrix diagonal(double pos, double vel, double scale, double accel) {
  NavVector d;
  d << pos, pos, pos, vel, vel, vel, scale, accel, accel, accel;
  return d.array().square().matrix().asDiagonal();
}

}  // namespace

TEST(NavFilter, LinearGaussianCaseIsTheExactKalmanFilter) {
  // Free space (no gravity, no tide, no SRP): r' = v, v' = white noise of PSD q; position fixes
  // every 600 s. The exact filter steps 600 s in one closed form (Phi = [I hI; 0 I], Q = q [h^3/3
  // I, h^2/2 I; h^2/2 I, h I]); the EKF takes ten RK4 steps of 60 s, exact for these cubics.
  NavFilterParams p = s2Knowledge(0);
  p.model.mu = 0.0;
  p.model.solarTide = false;
  p.model.srp.sigma = 0.0;
  p.noise = {};
  p.noise.accelerationPsd = 1e-10;
  p.gate = std::numeric_limits<double>::infinity();
  NavFilter f;
  const NavVector x0 = s2State();
  const NavMatrix p0 = diagonal(100.0, 1e-3, 0.2, 0.0);
  ASSERT_TRUE(f.configure(p, 0.0, x0, p0).ok());

  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  Vec6 x = x0.head<6>();
  Mat6 P = p0.topLeftCorner<6, 6>();
  const double h = 600.0, q = p.noise.accelerationPsd, sigma = 3.0;
  Mat6 phi = Mat6::Identity();
  phi.topRightCorner<3, 3>() = h * Mat3::Identity();
  Mat6 qd;
  qd << (h * h * h / 3.0) * Mat3::Identity(), (h * h / 2.0) * Mat3::Identity(), (h * h / 2.0) * Mat3::Identity(),
      h * Mat3::Identity();
  qd *= q;
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>().setIdentity();
  std::mt19937_64 rng(test::testSeed());
  std::normal_distribution<double> noise(0.0, sigma);
  for (int k = 1; k <= 30; ++k) {
    Measurement m;
    m.kind = MeasurementKind::kPosition;
    m.value = Vec3(1200.0 + 0.02 * h * k + noise(rng), -1500.0 + 0.025 * h * k + noise(rng), 700.0 - 0.03 * h * k);
    m.sigma = sigma;
    Estimate e;
    ASSERT_EQ(f.step({h * k, 0.0, 0.0, {&m, 1}}, e), Status::kOk);
    // The oracle: predict, then the textbook update.
    x = phi * x;
    P = phi * P * phi.transpose() + qd;
    const Mat3 s = H * P * H.transpose() + sigma * sigma * Mat3::Identity();
    const Eigen::Matrix<double, 6, 3> K = P * H.transpose() * s.inverse();
    x += K * (m.value - H * x);
    P = (Mat6::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose()).eval();
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(e.x[i], x[i], 1e-10 * (1.0 + std::abs(x[i]))) << "step " << k << " state " << i;
      for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(e.P(i, j), P(i, j), 1e-9 * std::sqrt(P(i, i) * P(j, j))) << "step " << k << " P " << i << j;
    }
    // The SRP scale has no force to act on: its variance stays where it began.
    EXPECT_EQ(e.P(kSrpScaleIndex, kSrpScaleIndex), p0(kSrpScaleIndex, kSrpScaleIndex));
    EXPECT_EQ(e.nisDof, 3);
  }
}

TEST(NavFilter, DynamicsJacobianMatchesCentralDifferences) {
  for (const int degree : {0, 6}) {
    NavFilter f;
    const NavFilterParams p = s2Knowledge(degree);
    ASSERT_TRUE(f.configure(p, 0.0, s2State(), diagonal(1.0, 1e-4, 0.1, 1e-9)).ok());
    const NavVector x = s2State();
    const double t = 5000.0, alpha = 0.2, beta = -0.7;
    NavVector f0;
    NavMatrix a;
    f.derivatives(t, x, alpha, beta, f0, &a);
    NavVector steps;
    steps << 0.1, 0.1, 0.1, 1e-4, 1e-4, 1e-4, 1e-3, 1e-9, 1e-9, 1e-9;
    for (int j = 0; j < kNavStates; ++j) {
      NavVector xp = x, xm = x, fp, fm;
      xp[j] += steps[j];
      xm[j] -= steps[j];
      f.derivatives(t, xp, alpha, beta, fp, nullptr);
      f.derivatives(t, xm, alpha, beta, fm, nullptr);
      const NavVector column = (fp - fm) / (2.0 * steps[j]);
      for (int i = 0; i < kNavStates; ++i)
        EXPECT_NEAR(a(i, j), column[i], 1e-7 * a.col(j).cwiseAbs().maxCoeff() + 1e-20)
            << "degree " << degree << " dx'" << i << "/dx" << j;
    }
  }
}

TEST(NavFilter, MeasurementJacobiansMatchCentralDifferences) {
  // A residual y(x) = z - h(x) has dy/dx = -H at the prediction.
  const test::TestMesh mesh = test::ellipsoid(290.0, 260.0, 230.0, 3);
  NavFilterParams p = s2Knowledge(0);
  const std::vector<Vec3> landmarks = {Vec3(200.0, 150.0, 60.0), Vec3(-50.0, -240.0, 40.0)};
  p.landmarks_B = landmarks;
  p.shapeVertices_B = mesh.vertices;
  p.shapeFaces = mesh.faces;
  NavFilter f;
  const NavVector x = s2State();
  ASSERT_TRUE(f.configure(p, 0.0, x, diagonal(1.0, 1e-4, 0.1, 1e-9)).ok());
  const double t = 1234.0;
  std::vector<Measurement> ms(4);
  ms[0].kind = ms[1].kind = MeasurementKind::kBearing;
  ms[0].landmark = 0;
  ms[1].landmark = 1;
  ms[2].kind = MeasurementKind::kRange;
  ms[3].kind = MeasurementKind::kPosition;
  for (Measurement& m : ms) {
    m.sigma = 1.0;
    NavFilter::Predicted at0;
    // The measurement is the prediction turned slightly: residuals near zero, as in flight.
    ASSERT_TRUE(f.predict(t, x, m, at0));
    if (m.kind == MeasurementKind::kBearing) {
      const Mat3 dcm = [&] {
        frames::BodyFixedFrame spin;
        EXPECT_TRUE(spin.configure(p.model.rotation).ok());
        return spin.dcm_ACAF_N(kNavEpoch.plusSeconds(t));
      }();
      const Vec3 l_N = dcm.transpose() * landmarks[static_cast<std::size_t>(m.landmark)];
      const Vec3 u = (l_N - x.segment<3>(kPositionIndex)).normalized();
      m.value = u;  // at the prediction (away from it the residual axes turn: second order)
    } else if (m.kind == MeasurementKind::kRange) {
      m.range = 1.0;
      ASSERT_TRUE(f.predict(t, x, m, at0));
      m.range = 1.0 - at0.residual[0] + 0.3;  // predicted + 0.3 m
    } else {
      m.value = x.segment<3>(kPositionIndex) + Vec3(0.5, -0.2, 0.1);
    }
    NavFilter::Predicted nominal;
    ASSERT_TRUE(f.predict(t, x, m, nominal));
    for (int j = 0; j < 3; ++j) {
      NavVector xp = x, xm = x;
      const double step = 0.01;
      xp[j] += step;
      xm[j] -= step;
      NavFilter::Predicted a, b;
      ASSERT_TRUE(f.predict(t, xp, m, a));
      ASSERT_TRUE(f.predict(t, xm, m, b));
      for (int i = 0; i < nominal.dim; ++i) {
        const double column = (a.residual[i] - b.residual[i]) / (2.0 * step);
        EXPECT_NEAR(-nominal.h(i, j), column, 1e-6 * nominal.h.row(i).cwiseAbs().maxCoeff())
            << "kind " << static_cast<int>(m.kind) << " row " << i << " col " << j;
      }
    }
    for (int j = 3; j < kNavStates; ++j)
      for (int i = 0; i < nominal.dim; ++i) EXPECT_EQ(nominal.h(i, j), 0.0);
  }
}

TEST(NavMeasurements, AltimeterRangeOnASphereIsTheClosedForm) {
  // On a sphere mesh of radius R (vertices on it, faces inside by the chord's sagitta) the range
  // from r along -r is r - R to within the sagitta, and its gradient is the radial unit vector.
  const double radius = 250.0;
  const test::TestMesh mesh = test::ellipsoid(radius, radius, radius, 4);
  // The deepest point of a face is its centre, an angle of at most edge/sqrt(3) from its vertices
  // (the subdivided icosahedron's edges are within 25 % of 63.4 deg / 16).
  const double sagitta = radius * (1.0 - std::cos(1.25 * 63.4 * kDegToRad / 16.0 / std::sqrt(3.0)));
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0.3, -0.8, 0.5), Vec3(-0.2, 0.1, -0.97)}) {
    const Vec3 r = 2000.0 * dir.normalized();
    ASSERT_LT(sagitta, 0.5);
    const RangePrediction rp = predictRange(r, mesh.vertices, mesh.faces);
    ASSERT_TRUE(rp.hit);
    EXPECT_GE(rp.range, 2000.0 - radius - 1e-9);
    EXPECT_LE(rp.range, 2000.0 - radius + sagitta);
    // d range / dr: the radial unit vector plus the facet's tilt, small at 2 km.
    EXPECT_NEAR(rp.dRange_dr_B.dot(dir.normalized()), 1.0, 1e-9);
  }
}

TEST(NavFilter, EveryStatusIsReachedByItsSituation) {
  NavFilterParams p = s2Knowledge(0);
  const std::vector<Vec3> landmarks = {Vec3(200.0, 150.0, 60.0)};
  p.landmarks_B = landmarks;
  const NavVector x0 = s2State();
  const NavMatrix p0 = diagonal(10.0, 1e-4, 0.1, 1e-9);
  NavFilter f;
  Estimate e;
  EXPECT_EQ(f.step({60.0, 0.0, 0.0, {}}, e), Status::kNotConfigured);
  ASSERT_TRUE(f.configure(p, 0.0, x0, p0).ok());
  EXPECT_EQ(f.step({60.0, 0.0, 0.0, {}}, e), Status::kOk);
  EXPECT_EQ(e.t, 60.0);
  EXPECT_EQ(f.step({30.0, 0.0, 0.0, {}}, e), Status::kInvalidParameter);  // back in time
  Measurement fix;
  fix.kind = MeasurementKind::kPosition;
  fix.sigma = 1.0;
  fix.value = e.position() + Vec3(1000.0, 0.0, 0.0);  // 100 sigma off
  EXPECT_EQ(f.step({120.0, 0.0, 0.0, {&fix, 1}}, e), Status::kMeasurementRejected);
  EXPECT_EQ(e.rejected, 1);
  EXPECT_EQ(e.accepted, 0);
  Measurement bad;
  bad.kind = MeasurementKind::kBearing;
  bad.landmark = 3;  // no such landmark
  bad.sigma = 1e-4;
  EXPECT_EQ(f.step({180.0, 0.0, 0.0, {&bad, 1}}, e), Status::kSingularInnovation);
  bad.kind = MeasurementKind::kRange;  // no mesh
  EXPECT_EQ(f.step({240.0, 0.0, 0.0, {&bad, 1}}, e), Status::kSingularInnovation);
  EXPECT_EQ(e.singular, 1);
  // Divergence: the position sigma over its limit after a long dark propagation.
  NavFilterParams loose = p;
  loose.noise.accelerationPsd = 1e-6;
  loose.divergencePositionSigma = 200.0;
  ASSERT_TRUE(f.configure(loose, 0.0, x0, p0).ok());
  EXPECT_EQ(f.step({600.0, 0.0, 0.0, {}}, e), Status::kOk);
  EXPECT_EQ(f.step({20000.0, 0.0, 0.0, {}}, e), Status::kFilterDiverged);
  // Rejections in a row.
  NavFilterParams strict = p;
  strict.maxConsecutiveRejections = 2;
  ASSERT_TRUE(f.configure(strict, 0.0, x0, p0).ok());
  fix.value = x0.segment<3>(kPositionIndex) + Vec3(1000.0, 0.0, 0.0);
  EXPECT_EQ(f.step({1.0, 0.0, 0.0, {&fix, 1}}, e), Status::kMeasurementRejected);
  EXPECT_EQ(f.step({2.0, 0.0, 0.0, {&fix, 1}}, e), Status::kFilterDiverged);
  // A non-finite input stops the filter.
  EXPECT_EQ(f.step({std::nan(""), 0.0, 0.0, {}}, e), Status::kNonFinite);
  EXPECT_EQ(f.step({3.0, 0.0, 0.0, {}}, e), Status::kNonFinite);
  // Configuration errors name their field.
  NavFilterParams wrong = p;
  wrong.model.maxStep = 0.0;
  EXPECT_STREQ(f.configure(wrong, 0.0, x0, p0).field, "maxStep");
  wrong = p;
  wrong.noise.gaussMarkovTau = 0.0;
  EXPECT_STREQ(f.configure(wrong, 0.0, x0, p0).field, "gaussMarkovTau");
  wrong = p;
  wrong.model.gravityDegree = 6;
  wrong.model.field.mu = 5.0;
  EXPECT_STREQ(f.configure(wrong, 0.0, x0, p0).field, "field.mu");
  NavMatrix asym = p0;
  asym(0, 1) = 1.0;
  EXPECT_STREQ(f.configure(p, 0.0, x0, asym).field, "P0");
}

TEST(NavFilter, WithoutGaussMarkovTheAccelerationStaysZero) {
  NavFilterParams p = s2Knowledge(0);
  p.noise.gaussMarkovSigma = 0.0;
  p.noise.accelerationPsd = 1e-12;
  NavFilter f;
  ASSERT_TRUE(f.configure(p, 0.0, s2State(), diagonal(10.0, 1e-4, 0.1, 1e-8)).ok());
  Measurement fix;
  fix.kind = MeasurementKind::kPosition;
  fix.sigma = 1.0;
  fix.value = s2State().segment<3>(kPositionIndex);
  Estimate e;
  ASSERT_EQ(f.step({300.0, 0.1, 0.2, {&fix, 1}}, e), Status::kOk);
  EXPECT_TRUE(e.x.segment<3>(kAccelerationIndex).isZero(0.0));
  EXPECT_TRUE(e.P.middleRows<3>(kAccelerationIndex).isZero(0.0));
}
