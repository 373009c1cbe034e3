#pragma once
//! Navigation in the loop (docs/navigation.md): the truth generator of the measurements (a
//! camera pointed at the body centre seeing lit, facing, unhidden landmarks of the shape; a laser
//! altimeter along the boresight), with their noise, and the flight core's filter
//! (nav/nav_filter.hpp) stepped on them at the control ticks, whose estimate the controller flies.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "srpgnc/nav/nav_filter.hpp"
#include "srpgnc/sim/truth_dynamics.hpp"

namespace srpgnc::sim {

//! A standard normal draw by Box-Muller from two 53-bit uniforms: the same numbers on every
//! platform (std::normal_distribution is implementation-defined).
[[nodiscard]] double standardNormal(std::mt19937_64& rng) noexcept;

//! What the filter did over a run, and how its estimate compared with the truth at its steps.
struct NavigationStats {
  long steps = 0, images = 0, bearings = 0, ranges = 0;
  long accepted = 0, rejected = 0, singular = 0;
  std::array<long, kStatusCount> statusSteps{};  //!< filter steps per Status they ended with
  [[nodiscard]] long count(Status s) const noexcept { return statusSteps[static_cast<std::size_t>(s)]; }
  // After settleTime:
  long settledSteps = 0;
  double sumSquaredPositionError = 0.0;  //!< [m^2] of |r_est - r|^2
  double sumSquaredVelocityError = 0.0;  //!< [m^2/s^2]
  long covered3Sigma = 0;                //!< position components (3 per step) inside +-3 sigma
  double sumNees = 0.0;                  //!< of the 6 position and velocity states
  double sumNis = 0.0;                   //!< of the accepted measurements
  long nisDof = 0;
  double srpScaleTruth = 1.0;                          //!< truth sigma over the knowledge sigma
  double srpScaleEstimate = 1.0, srpScaleSigma = 0.0;  //!< at the end
  [[nodiscard]] double rmsPositionError() const noexcept;
  [[nodiscard]] double rmsVelocityError() const noexcept;
  [[nodiscard]] double meanNees() const noexcept;
  [[nodiscard]] double meanNisPerDof() const noexcept;
  [[nodiscard]] double coverage3Sigma() const noexcept;
};

//! The estimate error at the latest filter step, for the samples (ACH axes at that step).
struct NavigationError {
  bool active = false;
  double t = 0.0;                  //!< [s] of the step
  Vec3 dr_ACH = Vec3::Zero();      //!< [m] estimate - truth
  Vec3 dv_ACH = Vec3::Zero();      //!< [m/s]
  Vec3 sigmaR_ACH = Vec3::Zero();  //!< [m] 1 sigma per axis
  Vec3 sigmaV_ACH = Vec3::Zero();  //!< [m/s]
  double srpScale = 1.0, srpScaleSigma = 0.0;
  double nees = 0.0;  //!< [-] e^T P^-1 e of the 6 position and velocity states
  double nis = 0.0;   //!< [-] sum of y^T S^-1 y of the step's accepted measurements
  int nisDof = 0;     //!< their degrees of freedom
};

class Navigation {
 public:
  //! Throws ConfigError naming the field (navigation.*).
  Navigation(const SimConfig& config, const TruthDynamics& dynamics);

  //! The measurements of the truth state y at the tick t, and the filter's step on them with the
  //! attitude (alpha, beta) the controller held since the last tick.
  void step(double t, const State6& y, double alpha, double beta);

  //! The estimate of the last step as the controller's state (r, v in N).
  [[nodiscard]] State6 estimateState() const noexcept;
  [[nodiscard]] const nav::Estimate& estimate() const noexcept { return estimate_; }
  [[nodiscard]] const NavigationStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const NavigationError& error() const noexcept { return error_; }
  [[nodiscard]] const nav::NavFilter& filter() const noexcept { return filter_; }

  //! The truth generator's visibility rule (public for its tests): landmark k (landmarksTruth(),
  //! outward normal landmarkNormals()) is seen from r_B (body-fixed) with the Sun along sun_B
  //! when it is lit, faces the camera, lies inside the field of view about -r_B and no face
  //! hides it.
  [[nodiscard]] bool visible(const Vec3& r_B, const Vec3& sun_B, std::size_t k) const noexcept;
  [[nodiscard]] const std::vector<Vec3>& landmarksTruth() const noexcept { return truth_; }
  [[nodiscard]] const std::vector<Vec3>& landmarkNormals() const noexcept { return normals_; }

 private:
  const SimConfig& config_;
  const TruthDynamics& dynamics_;
  std::vector<Vec3> vertices_;
  std::vector<gravity::Face> faces_;
  //! The faces for the visibility test: a vertex and two edges.
  struct Occluder {
    Vec3 p0, e1, e2;
  };
  std::vector<Occluder> occluders_;
  //! A uniform grid over the shape's bounding box: each cell lists the occluders whose bounding
  //! box (slightly inflated) overlaps it, in compressed rows (O(faces) memory and build time).
  //! A sight line visits only the cells it crosses (Amanatides and Woo's traversal).
  struct Grid {
    Vec3 lo = Vec3::Zero(), cell = Vec3::Ones();
    int n = 1;                          //!< cells per axis
    std::vector<std::int32_t> offsets;  //!< n^3 + 1 row starts into `items`
    std::vector<std::int32_t> items;    //!< occluder indices
  } grid_;
  void buildGrid();
  std::vector<Vec3> truth_, normals_, catalogue_;
  frames::BodyFixedFrame spin_;
  nav::NavFilter filter_;
  nav::Estimate estimate_{};
  std::vector<nav::Measurement> measurements_;
  std::mt19937_64 rng_;
  double nextImage_ = 0.0, nextRange_ = 0.0;
  NavigationStats stats_{};
  NavigationError error_{};
  [[nodiscard]] double gauss() noexcept;
};

}  // namespace srpgnc::sim
