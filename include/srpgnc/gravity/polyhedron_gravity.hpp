#pragma once
//! Constant-density polyhedron gravity (Werner & Scheeres 1997, Celest. Mech. 65, 313-344):
//! potential, acceleration, gradient and Laplacian of a closed, outward-oriented triangle mesh.
//! It is the oracle for the spherical-harmonic field and the model to use inside the Brillouin
//! sphere.
//!
//! The flight core only evaluates: it views face and edge tables that the ground built
//! (`srpgnc::ground::PolyhedronModel` checks a mesh and owns the tables), so nothing here
//! allocates or throws. The tables must outlive the evaluator.
#include <array>
#include <cstdint>
#include <span>

#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"

namespace srpgnc::gravity {

using Face = std::array<std::int32_t, 3>;  //!< 0-based vertex indices, counter-clockwise seen from outside

//! One face of the table: its vertices and the dyad n n^T of its outward unit normal.
struct PolyhedronFace {
  std::array<std::int32_t, 3> v{};  //!< 0-based vertex indices
  Mat3 dyad = Mat3::Zero();         //!< [-] n n^T
};

//! One undirected edge: its vertices, the edge dyad n_A n_A,e^T + n_B n_B,e^T and its length.
struct PolyhedronEdge {
  std::array<std::int32_t, 2> v{};  //!< 0-based vertex indices
  Mat3 dyad = Mat3::Zero();         //!< [-] Werner-Scheeres edge dyad E_e
  double length = 0.0;              //!< [m]
};

//! Read-only view of the tables of a checked mesh.
struct PolyhedronTables {
  std::span<const Vec3> vertices;  //!< [m] mesh frame
  std::span<const PolyhedronFace> faces;
  std::span<const PolyhedronEdge> edges;  //!< 3/2 of the faces for a closed triangle mesh
  double gRho = 0.0;                      //!< [1/s^2] G rho, so that G rho V = mu
};

struct PolyhedronEvaluation {
  double potential = 0.0;            //!< [m^2/s^2] U with a = -grad U (negative outside)
  Vec3 acceleration = Vec3::Zero();  //!< [m/s^2]
  Mat3 gradient = Mat3::Zero();      //!< [1/s^2] d a / d r
  double laplacian = 0.0;            //!< [1/s^2] trace of the gradient: -4 pi G rho inside, 0 outside
  double solidAngle = 0.0;           //!< [sr] sum of face solid angles: 4 pi inside, 0 outside
};

//! [m^3] signed volume of the tetrahedron (origin, a, b, c): positive when a, b, c are
//! counter-clockwise seen from outside (the one formula behind mesh volumes and moments).
[[nodiscard]] inline double signedTetrahedronVolume(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
  return a.dot(b.cross(c)) / 6.0;
}

class PolyhedronGravity {
 public:
  //! Take a view of the tables after checking their shape: at least 4 faces, 3F/2 edges, vertex
  //! indices in range, G rho finite and > 0.
  [[nodiscard]] ParamStatus configure(const PolyhedronTables& tables) noexcept;

  //! Evaluate at a point r [m] in the mesh frame. kNotConfigured before configure(),
  //! kNonFinite for a non-finite r (outputs zero).
  [[nodiscard]] Status evaluate(const Vec3& r, PolyhedronEvaluation& out) const noexcept;
  //! [m/s^2] acceleration only; same statuses as evaluate().
  [[nodiscard]] Status acceleration(const Vec3& r, Vec3& a) const noexcept;

  [[nodiscard]] std::size_t faceCount() const noexcept { return tables_.faces.size(); }
  [[nodiscard]] double gRho() const noexcept { return tables_.gRho; }  //!< [1/s^2] G rho

 private:
  PolyhedronTables tables_{};
  bool configured_ = false;
};

}  // namespace srpgnc::gravity
