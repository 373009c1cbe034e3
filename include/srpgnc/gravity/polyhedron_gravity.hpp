#pragma once
//! Constant-density polyhedron gravity (Werner & Scheeres 1997, Celest. Mech. 65, 313-344):
//! potential, acceleration, gradient and Laplacian of a closed, outward-oriented triangle mesh.
//! It is the oracle for the spherical-harmonic field and the model to use inside the Brillouin
//! sphere. build() allocates the face and edge tables once; evaluate() never allocates.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"

namespace srpgnc::gravity {

using Face = std::array<std::int32_t, 3>;  //!< 0-based vertex indices, counter-clockwise seen from outside

//! Geometry checks of a mesh, with the first offending face.
struct MeshCheck {
  Status status = Status::kOk;  //!< kOk, kNonFinite (a vertex), kInvalidParameter (topology)
  const char* problem = "";     //!< "open (an edge has != 2 faces)", "inconsistent orientation", ...
  std::int64_t face = -1;       //!< 0-based index of the first offending face (-1: whole mesh)
};

struct PolyhedronEvaluation {
  double potential = 0.0;              //!< [m^2/s^2] U with a = -grad U (negative outside)
  Vec3 acceleration = Vec3::Zero();    //!< [m/s^2]
  Mat3 gradient = Mat3::Zero();        //!< [1/s^2] d a / d r
  double laplacian = 0.0;              //!< [1/s^2] trace of the gradient: -4 pi G rho inside, 0 outside
  double solidAngle = 0.0;             //!< [sr] sum of face solid angles: 4 pi inside, 0 outside
};

class PolyhedronGravity {
 public:
  //! Check the mesh (closed, consistently oriented, outward, no degenerate face, finite) and
  //! build the tables; the density is set so that G rho V = mu [m^3/s^2].
  [[nodiscard]] MeshCheck build(std::span<const Vec3> vertices, std::span<const Face> faces, double mu);

  //! Evaluate at a point r [m] in the mesh frame.
  void evaluate(const Vec3& r, PolyhedronEvaluation& out) const noexcept;
  //! [m/s^2] acceleration only.
  [[nodiscard]] Vec3 acceleration(const Vec3& r) const noexcept;

  [[nodiscard]] double volume() const noexcept { return volume_; }
  [[nodiscard]] double gRho() const noexcept { return gRho_; }  //!< [1/s^2] G rho
  [[nodiscard]] const Vec3& centroid() const noexcept { return centroid_; }
  [[nodiscard]] std::size_t faceCount() const noexcept { return faces_.size(); }

  //! Geometry checks alone (used by build and by the mesh loaders).
  [[nodiscard]] static MeshCheck check(std::span<const Vec3> vertices, std::span<const Face> faces);

 private:
  struct FaceData {
    std::int32_t v[3];
    Mat3 dyad;  //!< n n^T
  };
  struct EdgeData {
    std::int32_t v[2];
    Mat3 dyad;  //!< n_A n_A,e^T + n_B n_B,e^T
    double length;
  };
  std::vector<Vec3> vertices_;
  std::vector<FaceData> faces_;
  std::vector<EdgeData> edges_;
  double volume_ = 0.0;
  double gRho_ = 0.0;
  Vec3 centroid_ = Vec3::Zero();
};

}  // namespace srpgnc::gravity
