#pragma once
//! The onboard measurement models of the navigation filter (docs/navigation.md): the predicted
//! measurement and its Jacobian with respect to the spacecraft position, for
//!   - an optical landmark bearing: the unit vector from the spacecraft to a surface landmark, in
//!     N axes (the camera's attitude known from its star tracker), reduced to its two components
//!     along axes normal to the predicted line of sight (the residual the filter updates on);
//!   - a laser-altimeter range: the distance from the spacecraft to the surface along the
//!     boresight, pointed at the body centre (-r/|r|), cast against a triangle mesh;
//!   - a position fix: the position itself (an orbit determination from the ground, and the
//!     linear case in which the filter is the exact Kalman filter).
//! Pure functions of their arguments: no allocation, no exceptions.
#include <cmath>
#include <span>

#include "srpgnc/core/types.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"

namespace srpgnc::nav {

//! The two unit vectors normal to the unit vector u (and to each other), e1 x e2 = u: the axes of
//! a bearing residual. Continuous in u away from u = +-z (e1 is along z x u).
void lineOfSightAxes(const Vec3& u, Vec3& e1, Vec3& e2) noexcept;

//! A bearing predicted from position r_N to the landmark at l_N (both [m] about the body centre,
//! N axes): the unit line of sight, its axes and the range.
struct BearingPrediction {
  Vec3 u_N = Vec3::Zero();   //!< [-] unit vector spacecraft -> landmark
  Vec3 e1_N = Vec3::Zero();  //!< [-] first residual axis (lineOfSightAxes)
  Vec3 e2_N = Vec3::Zero();  //!< [-] second residual axis
  double range = 0.0;        //!< [m] |l - r|
  //! [1/m] d(e_i . u)/d r_N: rows -e_i^T / range (e_i is normal to u).
  [[nodiscard]] Eigen::Matrix<double, 2, 3> jacobian() const noexcept {
    Eigen::Matrix<double, 2, 3> h;
    h.row(0) = -e1_N.transpose() / range;
    h.row(1) = -e2_N.transpose() / range;
    return h;
  }
  //! [rad] the residual of a measured unit vector: its components along e1, e2 (zero when it is
  //! the prediction; small-angle offsets of the line of sight otherwise).
  [[nodiscard]] Vec2 residual(const Vec3& measured_N) const noexcept {
    return {e1_N.dot(measured_N), e2_N.dot(measured_N)};
  }
};
[[nodiscard]] BearingPrediction predictBearing(const Vec3& r_N, const Vec3& l_N) noexcept;

//! The parameter s of the crossing of the line o + s d with the triangle (p0, p0 + e1, p0 + e2),
//! either side (Moller-Trumbore), or -1 when it misses the triangle or runs parallel to it.
[[nodiscard]] inline double rayTriangleCrossing(const Vec3& o, const Vec3& d, const Vec3& p0, const Vec3& e1,
                                                const Vec3& e2) noexcept {
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -1.0;
  const double inv = 1.0 / det;
  const Vec3 t = o - p0;
  const double u = t.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return -1.0;
  const Vec3 q = t.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return -1.0;
  return e2.dot(q) * inv;
}

//! The nearest crossing of the ray o + s d (s > 0) with a face of a triangle mesh (both sides;
//! Moller-Trumbore). d need not be unit: s is in units of |d|.
struct RayHit {
  bool hit = false;
  double s = 0.0;  //!< ray parameter of the crossing
  int face = -1;   //!< index of the face crossed
};
[[nodiscard]] RayHit castRay(const Vec3& o, const Vec3& d, std::span<const Vec3> vertices,
                             std::span<const gravity::Face> faces) noexcept;

//! An altimeter range predicted at r_B (body-fixed axes, [m] about the centre) to the mesh along
//! the boresight -r_B/|r_B|: hit false when the ray misses (it cannot for a star-shaped body
//! about its centre).
struct RangePrediction {
  bool hit = false;
  double range = 0.0;                //!< [m]
  Eigen::RowVector3d dRange_dr_B{};  //!< [-] d range / d r_B (the boresight turns with r)
};
[[nodiscard]] RangePrediction predictRange(const Vec3& r_B, std::span<const Vec3> vertices,
                                           std::span<const gravity::Face> faces) noexcept;

}  // namespace srpgnc::nav
