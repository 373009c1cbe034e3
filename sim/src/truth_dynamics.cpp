#include "srpgnc/sim/truth_dynamics.hpp"

#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/math.hpp"
#include "srpgnc/srp/shadow.hpp"

#include <algorithm>
#include <cmath>

namespace srpgnc::sim {

namespace {
void require(const ParamStatus& st, const std::string& where) {
  if (!st.ok()) throw ConfigError(where + "." + st.field, st.rule);
}
}  // namespace

TruthDynamics::TruthDynamics(const SimConfig& config) : config_(&config), mu_(config.body.mu) {
  checkConfig(config);
  require(helio_.configure(config.body.orbit), "body.orbit");
  require(spin_.configure(config.body.rotation), "body.rotation");
  require(srp_.configure(config.truth.srpParams), "truth.srpParams");
  if (!config.truth.facets.empty()) require(facets_.configure(config.truth.facets, config.truth.mass), "truth");
  shadowSphere_ = config.truth.shadowRadius;
  if (config.truth.shadow == ShadowModel::kShape) {
    shape_.emplace(ground::ShapeShadow::fromModel(*config.truth.polyhedron));
    shadowSphere_ = shape_->circumscribingRadius();
  }
  if (config.truth.gravity == GravityModel::kSphericalHarmonics)
    require(sh_.configure(config.truth.field), "truth.field");
  if (config.truth.bodyLight != BodyLightModel::kNone) {
    require(bodyLight_.configure(config.truth.bodyLightParams), "truth.bodyLightParams");
    if (config.truth.bodyLight == BodyLightModel::kShape)
      shapeLight_.emplace(ground::ShapeLight::fromModel(*config.truth.polyhedron));
    if (config.truth.facets.empty()) {
      const srp::Facet plate = srp::plateFacet(config.truth.srpParams);
      require(lightResponse_.configure({&plate, 1}, 1.0), "truth.srpParams");
    } else {
      lightResponse_ = facets_;
    }
  }
}

void TruthDynamics::hold(double t, double alpha, double beta) noexcept {
  const double rate = config_->truth.maxSlewRate;
  if (rate > 0.0 && slew_.started) {
    double a0 = alpha_, b0 = beta_;
    attitudeAt(t, a0, b0);
    const Vec3 from = srp::panelNormalACH(a0, b0), to = srp::panelNormalACH(alpha, beta);
    const Vec3 ortho = to - from.dot(to) * from;  // the part of the target normal to `from`
    const double angle = std::atan2(ortho.norm(), from.dot(to));
    slew_.t0 = t;
    slew_.from = from;
    slew_.rate = rate;
    slew_.duration = angle > 0.0 ? angle / rate : 0.0;
    slew_.across = angle > 0.0 ? Vec3(ortho / ortho.norm()) : Vec3::Zero();
  }
  slew_.started = true;
  alpha_ = alpha;
  beta_ = beta;
}

void TruthDynamics::attitudeAt(double t, double& alpha, double& beta) const noexcept {
  if (!(t < slew_.t0 + slew_.duration)) {
    alpha = alpha_;
    beta = beta_;
    return;
  }
  // On the great circle from `from` towards the target, phi = rate (t - t0) from `from`. The
  // cone alpha <= alpha_max is a spherical cap smaller than a hemisphere, hence convex: the
  // arc stays inside it.
  const double phi = slew_.rate * std::max(0.0, t - slew_.t0);
  const Vec3 n = std::cos(phi) * slew_.from + std::sin(phi) * slew_.across;
  alpha = std::acos(std::clamp(-n.x(), -1.0, 1.0));
  beta = std::atan2(n.y(), n.z());
}

void TruthDynamics::beginSegment(double t0, double t1) noexcept {
  // A segment that starts where the last one ended takes its end state (the same evaluation).
  if (t0 == segment_.t1) {
    segment_.s0 = segment_.s1;
  } else {
    helio_.evaluate(config_->epoch.plusSeconds(t0), segment_.s0);
  }
  segment_.t0 = t0;
  segment_.t1 = t1;
  helio_.evaluate(config_->epoch.plusSeconds(t1), segment_.s1);
  if (config_->truth.gravity != GravityModel::kPointMass) {
    const double w0 = spin_.spinAngle(config_->epoch.plusSeconds(t0));
    segment_.cosW0 = std::cos(w0);
    segment_.sinW0 = std::sin(w0);
  }
}

ephemeris::HeliocentricState TruthDynamics::sunAt(double t) const noexcept {
  ephemeris::HeliocentricState s;
  const Segment& g = segment_;
  const double h = g.t1 - g.t0;
  if (!(h > 0.0) || t < g.t0 || t > g.t1) {
    helio_.evaluate(config_->epoch.plusSeconds(t), s);
    return s;
  }
  // Cubic Hermite on [t0, t1] from the exact positions and velocities at the ends.
  const double u = (t - g.t0) / h, u2 = u * u, u3 = u2 * u;
  const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u, h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
  const double d00 = 6.0 * u2 - 6.0 * u, d10 = 3.0 * u2 - 4.0 * u + 1.0, d01 = -d00, d11 = 3.0 * u2 - 2.0 * u;
  s.r_AO_N = h00 * g.s0.r_AO_N + h10 * h * g.s0.v_AO_N + h01 * g.s1.r_AO_N + h11 * h * g.s1.v_AO_N;
  s.v_AO_N = (d00 * g.s0.r_AO_N + d01 * g.s1.r_AO_N) / h + d10 * g.s0.v_AO_N + d11 * g.s1.v_AO_N;
  s.d = s.r_AO_N.norm();
  s.fdot = s.r_AO_N.cross(s.v_AO_N).norm() / (s.d * s.d);
  s.f = g.s0.f + u * (g.s1.f - g.s0.f);  // diagnostics only (the anomaly advances ~1e-4 rad per segment)
  return s;
}

const TimeTerms& TruthDynamics::at(double t) const noexcept {
  if (t != cache_.t) {
    cache_.sun = sunAt(t);
    cache_.dcm_ACH_N = frames::AchFrame::fromHeliocentricState(cache_.sun).dcm_ACH_N;
    if (config_->truth.gravity != GravityModel::kPointMass) {
      // Inside a segment, W = W0 + rate (t - t0) by the angle sum, with the series of the small
      // turn (not sincos of W itself, reduced from its value since the reference epoch).
      const double dw = spin_.spinRate() * (t - segment_.t0);
      if (t >= segment_.t0 && t <= segment_.t1 && std::abs(dw) <= kSinCosSeriesMax) {
        double s = 0.0, c = 1.0;
        sinCosSeries(dw, s, c);
        cache_.dcm_ACAF_N =
            spin_.dcm_ACAF_N(segment_.cosW0 * c - segment_.sinW0 * s, segment_.sinW0 * c + segment_.cosW0 * s);
      } else {
        cache_.dcm_ACAF_N = spin_.dcm_ACAF_N(config_->epoch.plusSeconds(t));
      }
    }
    cache_.t = t;
  }
  return cache_;
}

const Mat3& TruthDynamics::panelFrame(double alpha, double beta) const noexcept {
  if (alpha != panel_.alpha || beta != panel_.beta) {
    panel_.dcm_P_ACH = srp::panelFrameACH(alpha, beta);
    panel_.alpha = alpha;
    panel_.beta = beta;
  }
  return panel_.dcm_P_ACH;
}

Vec3 TruthDynamics::srpAccelerationACH(double alpha, double beta, double d) const noexcept {
  if (facets_.count() == 0) {
    // The plate's force direction per unit g0 depends on the attitude only: its trigonometry
    // once per attitude held (OpticalSrp::accelerationACH is g0(d) times the same vector).
    if (alpha != plate_.alpha || beta != plate_.beta) {
      plate_.unit_ACH = srp_.unitAccelerationACH(alpha, beta);
      plate_.alpha = alpha;
      plate_.beta = beta;
    }
    return srp_.g0(d) * plate_.unit_ACH;
  }
  return facets_.accelerationACH(panelFrame(alpha, beta), d);  // the frame of the attitude held
}

double TruthDynamics::sunlitFraction(double t, const Vec3& r_N) const noexcept {
  if (config_->truth.shadow == ShadowModel::kNone) return 1.0;
  // The Sun from the body centre is -r_AO (r_AO: the body from the Sun).
  const TimeTerms& c = at(t);
  if (shape_) return shape_->sunlitFraction(c.dcm_ACAF_N * r_N, c.dcm_ACAF_N * -c.sun.r_AO_N, kSunRadius);
  if (srp::clearOfShadow(r_N, -c.sun.r_AO_N, shadowSphere_, kSunRadius))
    return 1.0;  // most of an orbit: no trigonometry
  return srp::sunlitFraction(srp::shadowAngles(r_N, -c.sun.r_AO_N, shadowSphere_, kSunRadius));
}

void TruthDynamics::shadowRoots(double t, const Vec3& r_N, double* g) const noexcept {
  if (config_->truth.shadow == ShadowModel::kNone) return;
  const srp::ShadowBoundaries b =
      srp::shadowBoundaries(srp::shadowAngles(r_N, -at(t).sun.r_AO_N, shadowSphere_, kSunRadius));
  g[0] = b.penumbra;
  g[1] = b.umbra;
}

Vec3 TruthDynamics::bodyLightAccelerationN(double t, const Vec3& r_N, double alpha, double beta) const noexcept {
  const TruthModel& truth = config_->truth;
  if (truth.bodyLight == BodyLightModel::kNone) return Vec3::Zero();
  const TimeTerms& c = at(t);
  const Mat3 dcm_P_N = panelFrame(alpha, beta) * c.dcm_ACH_N;
  const double pressure = srp::solarPressure(c.sun.d);  // [N/m^2] of the Sun at the body
  const Vec3 sun_N = -c.sun.r_AO_N / c.sun.d;
  Vec3 a_P = Vec3::Zero();
  if (truth.bodyLight == BodyLightModel::kPoint) {
    const double r = r_N.norm();
    const double ratio = bodyLight_.irradiance(r_N, sun_N).total();
    if (r > 0.0) a_P = lightResponse_.accelerationP(dcm_P_N * Vec3(-r_N / r), pressure * ratio);
  } else {
    const Mat3 dcm_P_B = dcm_P_N * c.dcm_ACAF_N.transpose();
    shapeLight_->forEachSource(c.dcm_ACAF_N * r_N, c.dcm_ACAF_N * sun_N, truth.bodyLightParams,
                               [&](const Vec3& source_B, double ratio) {
                                 a_P += lightResponse_.accelerationP(dcm_P_B * source_B, pressure * ratio);
                               });
  }
  return dcm_P_N.transpose() * a_P;
}

Vec3 TruthDynamics::acceleration(double t, const Vec3& r_N) const noexcept {
  const TimeTerms& c = at(t);
  const TruthModel& truth = config_->truth;
  // Gravity and tide depend on (t, r) only: at a control tick the integrator restarts where its
  // last stage ended, and only the attitude's terms below change (one field evaluation less per
  // segment).
  if (!(t == lastFree_.t && r_N == lastFree_.r_N)) {
    lastFree_.t = t;
    lastFree_.r_N = r_N;
    lastFree_.a_N = attitudeFreeAcceleration(c, r_N);
  }
  Vec3 a_N = lastFree_.a_N;
  if (truth.srp) {
    double alpha = 0.0, beta = 0.0;
    attitudeAt(t, alpha, beta);  // the held command, or the slewing normal's attitude
    a_N += sunlitFraction(t, r_N) * (c.dcm_ACH_N.transpose() * srpAccelerationACH(alpha, beta, c.sun.d));
    a_N += bodyLightAccelerationN(t, r_N, alpha, beta);
  }
  return a_N;
}

Vec3 TruthDynamics::attitudeFreeAcceleration(const TimeTerms& c, const Vec3& r_N) const noexcept {
  const TruthModel& truth = config_->truth;
  Vec3 a_N = Vec3::Zero();
  switch (truth.gravity) {
    case GravityModel::kPointMass:
      a_N = gravity::pointMassAcceleration(mu_, r_N);
      break;
    case GravityModel::kSphericalHarmonics: {
      Vec3 a_ACAF = Vec3::Zero();
      if (sh_.acceleration(c.dcm_ACAF_N * r_N, a_ACAF) == Status::kInsideReferenceSphere) ++insideSphere_;
      a_N = c.dcm_ACAF_N.transpose() * a_ACAF;
      break;
    }
    case GravityModel::kPolyhedron: {
      Vec3 a_ACAF = Vec3::Zero();
      (void)truth.polyhedron->gravity().acceleration(c.dcm_ACAF_N * r_N,
                                                     a_ACAF);  // non-finite r: a = 0, caught by the sample check
      a_N = c.dcm_ACAF_N.transpose() * a_ACAF;
      break;
    }
  }
  if (truth.solarTide) a_N += gravity::solarTidalAcceleration(config_->body.orbit.muSun, r_N, c.sun.r_AO_N);
  return a_N;
}

int TruthDynamics::rhs(double t, const State6& y, State6& dy) const noexcept {
  const Vec3 a = acceleration(t, Vec3(y[0], y[1], y[2]));
  dy = {y[3], y[4], y[5], a.x(), a.y(), a.z()};
  return 0;
}

}  // namespace srpgnc::sim
