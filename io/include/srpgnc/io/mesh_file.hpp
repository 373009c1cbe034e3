#pragma once
//! Triangle-mesh input: Wavefront OBJ (with "f a/b/c" forms), the PDS vertex/facet .tab form of
//! the Nolan et al. 2013 radar model ("v x y z" / "f i j k"), and the count-header form of the
//! Basilisk Eros file ("NV NF", then NV vertex rows and NF face rows). Units of the file are
//! km unless told otherwise. Duplicated seam vertices are merged; faces are checked.
#include <istream>
#include <string>
#include <vector>

#include "srpgnc/gravity/polyhedron_gravity.hpp"

namespace srpgnc::io {

//! Most vertices or faces a mesh file may hold (the largest shape models have a few million faces).
inline constexpr double kMaxMeshElements = 2.0e7;

struct Mesh {
  std::vector<Vec3> vertices;        //!< [m]
  std::vector<gravity::Face> faces;  //!< 0-based
  std::string file;
  std::string format;              //!< "obj", "tab" or "counts"
  std::size_t mergedVertices = 0;  //!< duplicates merged by coordinate
  std::size_t unusedVertices = 0;  //!< vertices no face refers to (dropped)
};

//! Read, merge seam duplicates, drop unused vertices, check (closed, consistently oriented,
//! outward, no degenerate face, finite). Any defect is an InputError naming the file and the
//! first bad line or face. `unitMetres` converts file units to metres (1000 for km).
[[nodiscard]] Mesh loadMesh(const std::string& file, double unitMetres = 1000.0);
//! The same from a stream; `file` names it in messages (and its ending tells the .tab form).
[[nodiscard]] Mesh parseMesh(std::istream& in, const std::string& file, double unitMetres = 1000.0);

}  // namespace srpgnc::io
