#include "srpgnc/nav/nav_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "srpgnc/nav/measurement_models.hpp"

namespace srpgnc::nav {

namespace {

bool finiteNonNegative(double v) noexcept { return std::isfinite(v) && v >= 0.0; }

// The worse of two step conditions (kOk < kMeasurementRejected < kSingularInnovation <
// kFilterDiverged < kNonFinite).
int severity(Status s) noexcept {
  switch (s) {
    case Status::kMeasurementRejected:
      return 1;
    case Status::kSingularInnovation:
      return 2;
    case Status::kFilterDiverged:
      return 3;
    case Status::kNonFinite:
      return 4;
    default:
      return 0;
  }
}

}  // namespace

ParamStatus NavFilter::configure(const NavFilterParams& p, double t0, const NavVector& x0,
                                 const NavMatrix& P0) noexcept {
  configured_ = false;
  const NavModelParams& m = p.model;
  if (!std::isfinite(m.maxStep) || !(m.maxStep > 0.0)) return {Status::kInvalidParameter, "maxStep", "must be > 0"};
  if (!finiteNonNegative(m.mu)) return {Status::kInvalidParameter, "mu", "must be >= 0"};
  if (m.gravityDegree < 0 || m.gravityDegree > kMaxGravityDegree)
    return {Status::kInvalidParameter, "gravityDegree", "must be in [0, 16]"};
  if (m.gravityDegree > 0) {
    if (m.field.degree < m.gravityDegree)
      return {Status::kInvalidParameter, "gravityDegree", "must be <= the field's degree"};
    if (!(std::abs(m.field.mu - m.mu) <= 1e-12 * m.mu)) return {Status::kInvalidParameter, "field.mu", "must equal mu"};
    gravity::ShCoefficients<kMaxGravityDegree> truncated = m.field;
    truncated.degree = m.gravityDegree;
    if (const ParamStatus st = sh_.configure(truncated); !st.ok()) return st;
  }
  if (const ParamStatus st = helio_.configure(m.orbit); !st.ok()) return st;
  if (const ParamStatus st = spin_.configure(m.rotation); !st.ok()) return st;
  if (!finiteNonNegative(m.srp.sigma)) return {Status::kInvalidParameter, "sigma", "must be >= 0"};
  if (m.srp.sigma > 0.0) {
    if (const ParamStatus st = srp_.configure(m.srp); !st.ok()) return st;
  }
  const NavNoiseParams& n = p.noise;
  if (!finiteNonNegative(n.accelerationPsd)) return {Status::kInvalidParameter, "accelerationPsd", "must be >= 0"};
  if (!finiteNonNegative(n.srpScalePsd)) return {Status::kInvalidParameter, "srpScalePsd", "must be >= 0"};
  if (!finiteNonNegative(n.gaussMarkovSigma)) return {Status::kInvalidParameter, "gaussMarkovSigma", "must be >= 0"};
  if (n.gaussMarkovSigma > 0.0 && !(std::isfinite(n.gaussMarkovTau) && n.gaussMarkovTau > 0.0))
    return {Status::kInvalidParameter, "gaussMarkovTau", "must be > 0"};
  if (!(p.gate > 0.0)) return {Status::kInvalidParameter, "gate", "must be > 0"};
  if (!(p.divergencePositionSigma > 0.0)) return {Status::kInvalidParameter, "divergencePositionSigma", "must be > 0"};
  if (p.updateIterations < 1 || p.updateIterations > 20)
    return {Status::kInvalidParameter, "updateIterations", "must be in [1, 20]"};
  if (p.maxConsecutiveRejections < 0) return {Status::kInvalidParameter, "maxConsecutiveRejections", "must be >= 0"};
  for (const Vec3& l : p.landmarks_B)
    if (!l.allFinite()) return {Status::kNonFinite, "landmarks", "must be finite"};
  for (const gravity::Face& f : p.shapeFaces)
    for (const std::int32_t v : f)
      if (v < 0 || static_cast<std::size_t>(v) >= p.shapeVertices_B.size())
        return {Status::kInvalidParameter, "shapeFaces", "must index shapeVertices"};
  if (!std::isfinite(t0)) return {Status::kNonFinite, "t0", "must be finite"};
  if (!x0.allFinite()) return {Status::kNonFinite, "x0", "must be finite"};
  if (!P0.allFinite()) return {Status::kNonFinite, "P0", "must be finite"};
  if ((P0 - P0.transpose()).cwiseAbs().maxCoeff() > 1e-12 * P0.cwiseAbs().maxCoeff())
    return {Status::kInvalidParameter, "P0", "must be symmetric"};
  if ((P0.diagonal().array() < 0.0).any()) return {Status::kInvalidParameter, "P0", "must have a diagonal >= 0"};

  params_ = p;
  qc_.setZero();
  for (int k = 0; k < 3; ++k) qc_(kVelocityIndex + k, kVelocityIndex + k) = n.accelerationPsd;
  qc_(kSrpScaleIndex, kSrpScaleIndex) = n.srpScalePsd;
  est_ = Estimate{};
  est_.t = t0;
  est_.x = x0;
  est_.P = P0;
  if (n.gaussMarkovSigma > 0.0) {
    const double q = 2.0 * n.gaussMarkovSigma * n.gaussMarkovSigma / n.gaussMarkovTau;
    for (int k = 0; k < 3; ++k) qc_(kAccelerationIndex + k, kAccelerationIndex + k) = q;
  } else {
    // No Gauss-Markov state: w and everything it correlates with stay zero.
    est_.x.segment<3>(kAccelerationIndex).setZero();
    est_.P.middleRows<3>(kAccelerationIndex).setZero();
    est_.P.middleCols<3>(kAccelerationIndex).setZero();
  }
  est_.status = Status::kOk;
  consecutiveRejections_ = 0;
  cache_ = TimeTerms{};
  configured_ = true;
  return {};
}

const NavFilter::TimeTerms& NavFilter::at(double t) const noexcept {
  if (t != cache_.t) {
    const time::Epoch epoch = params_.model.epoch.plusSeconds(t);
    helio_.evaluate(epoch, cache_.sun);
    cache_.dcm_ACH_N = frames::AchFrame::fromHeliocentricState(cache_.sun).dcm_ACH_N;
    cache_.dcm_ACAF_N = spin_.dcm_ACAF_N(epoch);
    cache_.t = t;
  }
  return cache_;
}

void NavFilter::derivatives(double t, const NavVector& x, double alpha, double beta, NavVector& xDot,
                            NavMatrix* a) const noexcept {
  const TimeTerms& c = at(t);
  const NavModelParams& m = params_.model;
  const Vec3 r = x.segment<3>(kPositionIndex);
  Vec3 g = Vec3::Zero();
  Mat3 gradient = Mat3::Zero();
  if (m.gravityDegree == 0) {
    if (m.mu > 0.0) {
      const double rn = r.norm(), r3 = rn * rn * rn;
      const Vec3 u = r / rn;
      g = (-m.mu / r3) * r;
      gradient = (m.mu / r3) * (3.0 * u * u.transpose() - Mat3::Identity());
    }
  } else {
    Vec3 g_B = Vec3::Zero();
    Mat3 gradient_B = Mat3::Zero();
    (void)sh_.accelerationAndGradient(c.dcm_ACAF_N * r, g_B, gradient_B);  // inside R: the series still
    g = c.dcm_ACAF_N.transpose() * g_B;
    gradient = c.dcm_ACAF_N.transpose() * gradient_B * c.dcm_ACAF_N;
  }
  if (m.solarTide) {
    g += gravity::solarTidalAcceleration(m.orbit.muSun, r, c.sun.r_AO_N);
    const Vec3 rSO = c.sun.r_AO_N + r;
    const double d = rSO.norm();
    const Vec3 s = rSO / d;
    gradient += (-m.orbit.muSun / (d * d * d)) * (Mat3::Identity() - 3.0 * s * s.transpose());
  }
  Vec3 aSrp = Vec3::Zero();  // the knowledge force of the attitude, per unit scale
  if (m.srp.sigma > 0.0) aSrp = c.dcm_ACH_N.transpose() * srp_.accelerationACH(alpha, beta, c.sun.d);
  const Vec3 w = x.segment<3>(kAccelerationIndex);
  const bool gm = gaussMarkov();
  xDot.setZero();
  xDot.segment<3>(kPositionIndex) = x.segment<3>(kVelocityIndex);
  xDot.segment<3>(kVelocityIndex) = g + x[kSrpScaleIndex] * aSrp + w;
  if (gm) xDot.segment<3>(kAccelerationIndex) = -w / params_.noise.gaussMarkovTau;
  if (a == nullptr) return;
  a->setZero();
  a->block<3, 3>(kPositionIndex, kVelocityIndex).setIdentity();
  a->block<3, 3>(kVelocityIndex, kPositionIndex) = gradient;
  a->block<3, 1>(kVelocityIndex, kSrpScaleIndex) = aSrp;
  if (gm) {
    a->block<3, 3>(kVelocityIndex, kAccelerationIndex).setIdentity();
    a->block<3, 3>(kAccelerationIndex, kAccelerationIndex) = -Mat3::Identity() / params_.noise.gaussMarkovTau;
  }
}

void NavFilter::propagate(double t1, double alpha, double beta) noexcept {
  // RK4 steps of x, Phi (Phi' = A Phi, Phi(0) = I) and the noise integral Q (Q' = A Q + Q A^T +
  // Qc, Q(0) = 0, so that Q(h) = int Phi Qc Phi^T); then P = Phi P Phi^T + Q.
  // The stages of classical RK4 (nodes c, weights w); the products are coefficient-based
  // (lazyProduct): for 10 x 10 as fast as Eigen's blocked kernel, and a third of its compile time.
  constexpr std::array<double, 4> c = {0.0, 0.5, 0.5, 1.0}, w = {1.0, 2.0, 2.0, 1.0};
  const NavMatrix eye = NavMatrix::Identity();
  while (est_.t < t1) {
    const double t = est_.t;
    const double h = std::min(params_.model.maxStep, t1 - t);
    std::array<NavVector, 4> kx;
    std::array<NavMatrix, 4> kPhi, kQ;
    NavMatrix a;
    for (std::size_t i = 0; i < 4; ++i) {
      const double ch = c[i] * h;
      const NavVector xi = i == 0 ? est_.x : NavVector(est_.x + ch * kx[i - 1]);
      derivatives(t + ch, xi, alpha, beta, kx[i], &a);
      if (i == 0) {
        kPhi[0] = a;
        kQ[0] = qc_;
      } else {
        kPhi[i] = a.lazyProduct(eye + ch * kPhi[i - 1]);
        const NavMatrix aq = a.lazyProduct(ch * kQ[i - 1]);  // Q symmetric: A Q + Q A^T = A Q + (A Q)^T
        kQ[i] = aq + aq.transpose() + qc_;
      }
    }
    NavVector dx = NavVector::Zero();
    NavMatrix phi = eye, q = NavMatrix::Zero();
    for (std::size_t i = 0; i < 4; ++i) {
      dx += (w[i] * h / 6.0) * kx[i];
      phi += (w[i] * h / 6.0) * kPhi[i];
      q += (w[i] * h / 6.0) * kQ[i];
    }
    est_.x += dx;
    const NavMatrix p = phi.lazyProduct(est_.P).lazyProduct(phi.transpose()) + q;
    est_.P = 0.5 * (p + p.transpose());
    est_.t = (h == t1 - t) ? t1 : t + h;
  }
}

bool NavFilter::predict(double t, const NavVector& x, const Measurement& m, Predicted& out) const noexcept {
  out = Predicted{};
  const Vec3 r = x.segment<3>(kPositionIndex);
  switch (m.kind) {
    case MeasurementKind::kBearing: {
      if (m.landmark < 0 || static_cast<std::size_t>(m.landmark) >= params_.landmarks_B.size()) return false;
      const Mat3& dcm = at(t).dcm_ACAF_N;
      const Vec3 l_N = dcm.transpose() * params_.landmarks_B[static_cast<std::size_t>(m.landmark)];
      const BearingPrediction b = predictBearing(r, l_N);
      if (!(b.range > 0.0)) return false;
      out.dim = 2;
      out.residual.head<2>() = b.residual(m.value);
      out.h.block<2, 3>(0, kPositionIndex) = b.jacobian();
      return true;
    }
    case MeasurementKind::kRange: {
      if (params_.shapeFaces.empty()) return false;
      const Mat3& dcm = at(t).dcm_ACAF_N;
      const RangePrediction rp = predictRange(dcm * r, params_.shapeVertices_B, params_.shapeFaces);
      if (!rp.hit) return false;
      out.dim = 1;
      out.residual[0] = m.range - rp.range;
      out.h.block<1, 3>(0, kPositionIndex) = rp.dRange_dr_B * dcm;
      return true;
    }
    case MeasurementKind::kPosition:
      out.dim = 3;
      out.residual = m.value - r;
      out.h.block<3, 3>(0, kPositionIndex).setIdentity();
      return true;
  }
  return false;
}

void NavFilter::update(double t, const Measurement& m) noexcept {
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
  using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  using Gain = Eigen::Matrix<double, kNavStates, Eigen::Dynamic, 0, kNavStates, 3>;
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, kNavStates, 0, 3, kNavStates>;
  Predicted pr;
  if (!(std::isfinite(m.sigma) && m.sigma > 0.0) || !predict(t, est_.x, m, pr)) {
    ++est_.singular;
    return;
  }
  const int dim = pr.dim;
  const Small r = Small::Identity(dim, dim) * (m.sigma * m.sigma);
  // The iterated update (Gauss-Newton on the measurement, Bell & Cathey 1993): relinearised at
  // x_i, x_{i+1} = x0 + K_i (y_i - H_i (x0 - x_i)); one iteration is the plain EKF.
  const NavVector x0 = est_.x;
  NavVector xi = x0;
  Rows h;
  Gain k;
  for (int it = 0; it < params_.updateIterations; ++it) {
    if (it > 0 && !predict(t, xi, m, pr)) break;  // keep the last gain
    const SmallVec y = pr.residual.head(dim);
    h = pr.h.topRows(dim);
    const Small s = h.lazyProduct(est_.P).lazyProduct(h.transpose()) + r;
    const Eigen::LLT<Small> llt(s);
    if (llt.info() != Eigen::Success || !s.allFinite()) {
      ++est_.singular;
      return;
    }
    if (it == 0) {  // the gate, on the prior's innovation
      const double nis = y.dot(llt.solve(y));
      if (!std::isfinite(nis) || std::sqrt(nis) > params_.gate) {
        ++est_.rejected;
        ++consecutiveRejections_;
        return;
      }
      est_.nis += nis;
    }
    // K = P H^T S^-1, from S K^T = H P.
    k = llt.solve(h.lazyProduct(est_.P)).transpose();
    const NavVector next = x0 + k * (y - h * (x0 - xi));
    // Settled when a further relinearisation moved no position or velocity component by more
    // than 1e-3 of its prior sigma.
    const bool settled =
        ((next - xi).head<6>().cwiseAbs().array() <= 1e-3 * est_.P.diagonal().head<6>().cwiseSqrt().array()).all();
    xi = next;
    if (settled) break;
  }
  est_.x = xi;
  const NavMatrix ikh = NavMatrix::Identity() - k.lazyProduct(h);
  const NavMatrix p = ikh.lazyProduct(est_.P).lazyProduct(ikh.transpose()) +
                      k.lazyProduct(r).lazyProduct(k.transpose());  // Joseph form
  est_.P = 0.5 * (p + p.transpose());
  ++est_.accepted;
  est_.nisDof += dim;
  consecutiveRejections_ = 0;
}

Status NavFilter::step(const NavInput& in, Estimate& out) noexcept {
  if (!configured_) {
    out.status = Status::kNotConfigured;
    return out.status;
  }
  est_.accepted = est_.rejected = est_.singular = est_.nisDof = 0;
  est_.nis = 0.0;
  if (est_.status == Status::kNonFinite) {  // stopped
    out = est_;
    return out.status;
  }
  if (!std::isfinite(in.t) || !std::isfinite(in.alpha) || !std::isfinite(in.beta)) {
    est_.status = Status::kNonFinite;
    out = est_;
    return out.status;
  }
  if (in.t < est_.t) {  // a step back in time: nothing done
    out = est_;
    out.status = Status::kInvalidParameter;
    return out.status;
  }
  if (in.t > est_.t) propagate(in.t, in.alpha, in.beta);
  for (const Measurement& m : in.measurements) update(est_.t, m);
  Status st = Status::kOk;
  const auto worse = [&st](Status s) {
    if (severity(s) > severity(st)) st = s;
  };
  if (est_.rejected > 0) worse(Status::kMeasurementRejected);
  if (est_.singular > 0) worse(Status::kSingularInnovation);
  const double positionSigma = std::sqrt(est_.P.block<3, 3>(kPositionIndex, kPositionIndex).trace());
  if (!(positionSigma <= params_.divergencePositionSigma) ||
      (params_.maxConsecutiveRejections > 0 && consecutiveRejections_ >= params_.maxConsecutiveRejections))
    worse(Status::kFilterDiverged);
  if (!est_.x.allFinite() || !est_.P.allFinite()) worse(Status::kNonFinite);
  est_.status = st;
  out = est_;
  return st;
}

}  // namespace srpgnc::nav
