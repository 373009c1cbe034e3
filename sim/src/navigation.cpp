#include "srpgnc/sim/navigation.hpp"

#include <algorithm>
#include <cmath>

#include "srpgnc/core/constants.hpp"
#include "srpgnc/nav/measurement_models.hpp"

namespace srpgnc::sim {

double standardNormal(std::mt19937_64& rng) noexcept {
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double NavigationStats::rmsPositionError() const noexcept {
  return settledSteps > 0 ? std::sqrt(sumSquaredPositionError / static_cast<double>(settledSteps)) : 0.0;
}
double NavigationStats::rmsVelocityError() const noexcept {
  return settledSteps > 0 ? std::sqrt(sumSquaredVelocityError / static_cast<double>(settledSteps)) : 0.0;
}
double NavigationStats::meanNees() const noexcept {
  return settledSteps > 0 ? sumNees / static_cast<double>(settledSteps) : 0.0;
}
double NavigationStats::meanNisPerDof() const noexcept {
  return nisDof > 0 ? sumNis / static_cast<double>(nisDof) : 0.0;
}
double NavigationStats::coverage3Sigma() const noexcept {
  return settledSteps > 0 ? static_cast<double>(covered3Sigma) / (3.0 * static_cast<double>(settledSteps)) : 0.0;
}

namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw ConfigError(std::string("navigation.") + field, rule);
}

Mat3 diagonalInN(const Mat3& dcm_ACH_N, double sigma) {
  return dcm_ACH_N.transpose() * (sigma * sigma * Mat3::Identity()) * dcm_ACH_N;
}

}  // namespace

Navigation::Navigation(const SimConfig& config, const TruthDynamics& dynamics)
    : config_(config), dynamics_(dynamics), rng_(config.navigation.seed) {
  const NavigationConfig& nc = config.navigation;
  if (const ParamStatus st = spin_.configure(config.body.rotation); !st.ok())
    throw ConfigError(std::string("body.rotation.") + st.field, st.rule);
  require(nc.shape != nullptr, "shape", "is required (the landmarks' and the altimeter's mesh)");
  for (const Vec3& v : nc.shape->vertices()) vertices_.push_back(v);
  for (const gravity::PolyhedronFace& f : nc.shape->faces()) faces_.push_back(f.v);
  const auto nv = static_cast<long>(vertices_.size());
  require(nc.landmarkCount >= 1 && nc.landmarkCount <= nv, "landmarkCount", "must be in [1, the mesh's vertices]");
  require(std::isfinite(nc.landmarkSigma) && nc.landmarkSigma >= 0.0, "landmarkSigma", "must be >= 0");
  require(nc.camera.imagePeriod > 0.0 && std::isfinite(nc.camera.imagePeriod), "camera.imagePeriod", "must be > 0");
  require(nc.camera.halfFieldOfView > 0.0 && nc.camera.halfFieldOfView < 0.5 * kPi, "camera.halfFieldOfView",
          "must be in (0, 90) deg");
  require(nc.camera.maxLandmarksPerImage >= 1, "camera.maxLandmarksPerImage", "must be >= 1");
  require(nc.camera.bearingSigma > 0.0 && std::isfinite(nc.camera.bearingSigma), "camera.bearingSigma", "must be > 0");
  require(nc.altimeter.period >= 0.0 && std::isfinite(nc.altimeter.period), "altimeter.period", "must be >= 0");
  require(nc.altimeter.sigma > 0.0 && std::isfinite(nc.altimeter.sigma), "altimeter.sigma", "must be > 0");
  require(nc.gravityDegree >= 0 && nc.gravityDegree <= nc.field.degree, "gravityDegree",
          "must be 0 or at most the degree of the scenario's spherical-harmonic field");
  for (const double s : {nc.initialPositionSigma, nc.initialVelocitySigma, nc.initialSrpScaleSigma})
    require(std::isfinite(s) && s >= 0.0, "initialSigma", "must be >= 0");
  require(std::isfinite(nc.settleTime) && nc.settleTime >= 0.0, "settleTime", "must be >= 0");
  require(!(config.errors.navPositionSigma > 0.0 || config.errors.navVelocitySigma > 0.0 ||
            !config.errors.navPositionBias_ACH.isZero() || !config.errors.navVelocityBias_ACH.isZero()),
          "enabled", "excludes the injected navigation errors of `errors` (the filter's estimate is the error)");

  for (const gravity::Face& f : faces_) {
    Occluder o;
    o.p0 = vertices_[static_cast<std::size_t>(f[0])];
    o.e1 = vertices_[static_cast<std::size_t>(f[1])] - o.p0;
    o.e2 = vertices_[static_cast<std::size_t>(f[2])] - o.p0;
    occluders_.push_back(o);
  }
  buildGrid();

  // Landmarks: vertices spread evenly over the list; outward normals from the faces around each.
  std::vector<Vec3> vertexNormals(vertices_.size(), Vec3::Zero());
  for (const gravity::Face& f : faces_) {
    const Vec3& a = vertices_[static_cast<std::size_t>(f[0])];
    const Vec3 n = (vertices_[static_cast<std::size_t>(f[1])] - a).cross(vertices_[static_cast<std::size_t>(f[2])] - a);
    for (const std::int32_t v : f) vertexNormals[static_cast<std::size_t>(v)] += n;  // area-weighted
  }
  for (long k = 0; k < nc.landmarkCount; ++k) {
    const auto i = static_cast<std::size_t>(k * nv / nc.landmarkCount);
    truth_.push_back(vertices_[i]);
    normals_.push_back(vertexNormals[i].normalized());
    catalogue_.push_back(vertices_[i] + nc.landmarkSigma * Vec3(gauss(), gauss(), gauss()));
  }

  nav::NavFilterParams p;
  p.model.epoch = config.epoch;
  p.model.orbit = config.body.orbit;
  p.model.rotation = config.body.rotation;
  p.model.mu = config.controller.mu;
  p.model.gravityDegree = nc.gravityDegree;
  if (nc.gravityDegree > 0) {
    p.model.field = nc.field;
    p.model.field.mu = config.controller.mu;  // the knowledge mu scales the knowledge field
  }
  p.model.solarTide = true;
  p.model.srp = config.controller.srp;
  p.model.maxStep = nc.maxStep;
  p.noise = nc.noise;
  p.gate = nc.gate;
  p.divergencePositionSigma = nc.divergencePositionSigma;
  p.landmarks_B = catalogue_;
  p.shapeVertices_B = vertices_;
  p.shapeFaces = faces_;

  // The initial estimate about the truth, errors in ACH axes at the epoch.
  const Mat3& dcm_ACH_N = dynamics.at(0.0).dcm_ACH_N;
  const Mat3 dcm_N_ACH = dcm_ACH_N.transpose();
  stats_.srpScaleTruth = config.truth.srpParams.sigma / config.controller.srp.sigma;
  Vec3 dr = nc.initialPositionError_ACH, dv = nc.initialVelocityError_ACH;
  double scale = nc.initialSrpScale;
  if (nc.drawInitialError) {
    dr = nc.initialPositionSigma * Vec3(gauss(), gauss(), gauss());
    dv = nc.initialVelocitySigma * Vec3(gauss(), gauss(), gauss());
    scale = stats_.srpScaleTruth + nc.initialSrpScaleSigma * gauss();
  }
  nav::NavVector x0 = nav::NavVector::Zero();
  x0.segment<3>(nav::kPositionIndex) = dcm_N_ACH * (config.r0_ACH + dr);
  x0.segment<3>(nav::kVelocityIndex) = dcm_N_ACH * (config.v0_ACH + dv);
  x0[nav::kSrpScaleIndex] = scale;
  nav::NavMatrix p0 = nav::NavMatrix::Zero();
  p0.block<3, 3>(nav::kPositionIndex, nav::kPositionIndex) = diagonalInN(dcm_ACH_N, nc.initialPositionSigma);
  p0.block<3, 3>(nav::kVelocityIndex, nav::kVelocityIndex) = diagonalInN(dcm_ACH_N, nc.initialVelocitySigma);
  p0(nav::kSrpScaleIndex, nav::kSrpScaleIndex) = nc.initialSrpScaleSigma * nc.initialSrpScaleSigma;
  const double gm = nc.noise.gaussMarkovSigma;
  p0.block<3, 3>(nav::kAccelerationIndex, nav::kAccelerationIndex) = gm * gm * Mat3::Identity();
  p0 = 0.5 * (p0 + p0.transpose()).eval();
  if (const ParamStatus st = filter_.configure(p, 0.0, x0, p0); !st.ok())
    throw ConfigError(std::string("navigation.") + st.field, st.rule);
  estimate_ = filter_.estimate();
  measurements_.reserve(static_cast<std::size_t>(nc.camera.maxLandmarksPerImage) + 1);
}

double Navigation::gauss() noexcept { return standardNormal(rng_); }

void Navigation::buildGrid() {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Vec3& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).maxCoeff(), pad = 1e-6 * size;
  lo -= Vec3::Constant(pad);
  hi += Vec3::Constant(pad);
  // About two faces per cell, at most 64 cells per axis.
  grid_.n = std::clamp(static_cast<int>(std::cbrt(0.5 * static_cast<double>(occluders_.size()))), 1, 64);
  grid_.lo = lo;
  grid_.cell = (hi - lo) / grid_.n;
  const auto n = static_cast<std::size_t>(grid_.n);
  const auto cellOf = [&](double x, int axis) {
    return std::clamp(static_cast<int>(std::floor((x - lo[axis]) / grid_.cell[axis])), 0, grid_.n - 1);
  };
  // Two passes over the faces' inflated boxes: count per cell, then fill.
  std::vector<std::int32_t> count(n * n * n + 1, 0);
  const auto forCells = [&](const Occluder& o, auto&& visit) {
    const Vec3 b = o.p0 + o.e1, c = o.p0 + o.e2;
    const Vec3 fLo = o.p0.cwiseMin(b).cwiseMin(c) - Vec3::Constant(pad);
    const Vec3 fHi = o.p0.cwiseMax(b).cwiseMax(c) + Vec3::Constant(pad);
    for (int i = cellOf(fLo.x(), 0); i <= cellOf(fHi.x(), 0); ++i)
      for (int j = cellOf(fLo.y(), 1); j <= cellOf(fHi.y(), 1); ++j)
        for (int k = cellOf(fLo.z(), 2); k <= cellOf(fHi.z(), 2); ++k)
          visit((static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)) * n + static_cast<std::size_t>(k));
  };
  for (const Occluder& o : occluders_) forCells(o, [&](std::size_t cell) { ++count[cell + 1]; });
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  grid_.offsets = count;
  grid_.items.assign(static_cast<std::size_t>(count.back()), 0);
  for (std::size_t f = 0; f < occluders_.size(); ++f) {
    forCells(occluders_[f], [&](std::size_t cell) {
      grid_.items[static_cast<std::size_t>(count[cell]++)] = static_cast<std::int32_t>(f);
    });
  }
}

bool Navigation::visible(const Vec3& r_B, const Vec3& sun_B, std::size_t k) const noexcept {
  const Vec3& l_B = truth_[k];
  const Vec3& n_B = normals_[k];
  if (!(n_B.dot(sun_B) > 0.0)) return false;  // dark
  const Vec3 toLandmark = l_B - r_B;
  if (!(n_B.dot(-toLandmark) > 0.0)) return false;  // faces away from the camera
  const double r = r_B.norm(), d = toLandmark.norm();
  if (-r_B.dot(toLandmark) / (r * d) < std::cos(config_.navigation.camera.halfFieldOfView)) return false;
  // Hidden: a face crosses the line of sight before the landmark (its own faces meet it at s = 1;
  // Moller-Trumbore on the whole line, parameter s in (0, 1)). A crossing lies inside the shape's
  // box: only the faces of the grid cells the sight line crosses there are tested.
  const Vec3 boxLo = grid_.lo, boxHi = grid_.lo + grid_.n * grid_.cell;
  double sIn = 0.0, sOut = 1.0;  // the sight line's part inside the box (slabs)
  for (int axis = 0; axis < 3; ++axis) {
    const double along = toLandmark[axis];
    if (along == 0.0) {
      if (r_B[axis] < boxLo[axis] || r_B[axis] > boxHi[axis]) return true;
      continue;
    }
    double s0 = (boxLo[axis] - r_B[axis]) / along, s1 = (boxHi[axis] - r_B[axis]) / along;
    if (s0 > s1) std::swap(s0, s1);
    sIn = std::max(sIn, s0);
    sOut = std::min(sOut, s1);
  }
  if (sIn > sOut) return true;
  // Amanatides-Woo: from the cell of the entry point, step to the next cell boundary crossed.
  const Vec3 entry = r_B + sIn * toLandmark;
  int cell[3], step[3];
  double next[3], delta[3];
  for (int axis = 0; axis < 3; ++axis) {
    const double x = (entry[axis] - boxLo[axis]) / grid_.cell[axis];
    cell[axis] = std::clamp(static_cast<int>(std::floor(x)), 0, grid_.n - 1);
    const double rate = toLandmark[axis] / grid_.cell[axis];  // cells per unit of s
    step[axis] = rate > 0.0 ? 1 : -1;
    delta[axis] = rate != 0.0 ? std::abs(1.0 / rate) : INFINITY;
    const double boundary = rate > 0.0 ? cell[axis] + 1.0 : cell[axis];
    next[axis] = rate != 0.0 ? sIn + (boundary - x) / rate : INFINITY;
  }
  const auto n = static_cast<std::size_t>(grid_.n);
  for (;;) {
    const std::size_t c = (static_cast<std::size_t>(cell[0]) * n + static_cast<std::size_t>(cell[1])) * n +
                          static_cast<std::size_t>(cell[2]);
    for (auto it = grid_.offsets[c]; it < grid_.offsets[c + 1]; ++it) {
      const Occluder& o = occluders_[static_cast<std::size_t>(grid_.items[static_cast<std::size_t>(it)])];
      const double s = nav::rayTriangleCrossing(r_B, toLandmark, o.p0, o.e1, o.e2);
      if (s > 0.0 && s < 1.0 - 1e-6) return false;
    }
    const int axis = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    if (next[axis] > sOut) break;  // the landmark's cell was the last
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= grid_.n) break;
    next[axis] += delta[axis];
  }
  return true;
}

void Navigation::step(double t, const State6& y, double alpha, double beta) {
  const NavigationConfig& nc = config_.navigation;
  const TimeTerms& c = dynamics_.at(t);
  const Mat3 dcm_B_N = spin_.dcm_ACAF_N(config_.epoch.plusSeconds(t));
  const Vec3 r_N(y[0], y[1], y[2]), v_N(y[3], y[4], y[5]);
  const Vec3 r_B = dcm_B_N * r_N, sun_B = dcm_B_N * (-c.sun.r_AO_N / c.sun.d);
  measurements_.clear();
  constexpr double kSlack = 1e-6;  // [s] a tick at a multiple of the period is on it
  if (t >= nextImage_ - kSlack) {
    ++stats_.images;
    for (std::size_t k = 0; k < truth_.size(); ++k) {
      if (static_cast<int>(measurements_.size()) >= nc.camera.maxLandmarksPerImage) break;
      if (!visible(r_B, sun_B, k)) continue;
      const Vec3 u = (dcm_B_N.transpose() * truth_[k] - r_N).normalized();
      Vec3 e1, e2;
      nav::lineOfSightAxes(u, e1, e2);
      nav::Measurement m;
      m.kind = nav::MeasurementKind::kBearing;
      m.landmark = static_cast<int>(k);
      m.sigma = nc.camera.bearingSigma;
      m.value = (u + m.sigma * (gauss() * e1 + gauss() * e2)).normalized();
      measurements_.push_back(m);
      ++stats_.bearings;
    }
    while (nextImage_ <= t + kSlack) nextImage_ += nc.camera.imagePeriod;
  }
  if (nc.altimeter.period > 0.0 && t >= nextRange_ - kSlack) {
    const nav::RangePrediction truth = nav::predictRange(r_B, vertices_, faces_);
    if (truth.hit) {
      nav::Measurement m;
      m.kind = nav::MeasurementKind::kRange;
      m.sigma = nc.altimeter.sigma;
      m.range = truth.range + m.sigma * gauss();
      measurements_.push_back(m);
      ++stats_.ranges;
    }
    while (nextRange_ <= t + kSlack) nextRange_ += nc.altimeter.period;
  }
  const Status st = filter_.step({t, alpha, beta, measurements_}, estimate_);
  ++stats_.steps;
  stats_.accepted += estimate_.accepted;
  stats_.rejected += estimate_.rejected;
  stats_.singular += estimate_.singular;
  ++stats_.statusSteps[static_cast<std::size_t>(st)];
  // The error of the estimate against the truth at this step.
  Eigen::Matrix<double, 6, 1> e;
  e << estimate_.position() - r_N, estimate_.velocity() - v_N;
  const Eigen::Matrix<double, 6, 6> p66 = estimate_.P.topLeftCorner<6, 6>();
  const Mat3& dcm_ACH_N = c.dcm_ACH_N;
  error_.active = true;
  error_.t = t;
  error_.dr_ACH = dcm_ACH_N * e.head<3>();
  error_.dv_ACH = dcm_ACH_N * e.tail<3>();
  error_.sigmaR_ACH = (dcm_ACH_N * p66.topLeftCorner<3, 3>() * dcm_ACH_N.transpose()).diagonal().cwiseSqrt();
  error_.sigmaV_ACH = (dcm_ACH_N * p66.bottomRightCorner<3, 3>() * dcm_ACH_N.transpose()).diagonal().cwiseSqrt();
  error_.srpScale = estimate_.srpScale();
  error_.srpScaleSigma = std::sqrt(estimate_.P(nav::kSrpScaleIndex, nav::kSrpScaleIndex));
  stats_.srpScaleEstimate = error_.srpScale;
  stats_.srpScaleSigma = error_.srpScaleSigma;
  error_.nees = e.dot(Eigen::LDLT<Eigen::Matrix<double, 6, 6>>(p66).solve(e));
  error_.nis = estimate_.nis;
  error_.nisDof = estimate_.nisDof;
  if (t >= nc.settleTime && st != Status::kNonFinite) {
    ++stats_.settledSteps;
    stats_.sumSquaredPositionError += e.head<3>().squaredNorm();
    stats_.sumSquaredVelocityError += e.tail<3>().squaredNorm();
    for (int i = 0; i < 3; ++i) stats_.covered3Sigma += std::abs(e[i]) <= 3.0 * std::sqrt(p66(i, i)) ? 1 : 0;
    stats_.sumNees += error_.nees;
    stats_.sumNis += estimate_.nis;
    stats_.nisDof += estimate_.nisDof;
  }
}

State6 Navigation::estimateState() const noexcept {
  const nav::NavVector& x = estimate_.x;
  return {x[0], x[1], x[2], x[3], x[4], x[5]};
}

}  // namespace srpgnc::sim
