#include "srpgnc/ground/polyhedron_model.hpp"

#include "srpgnc/ground/shape_harmonics.hpp"

#include <algorithm>
#include <cmath>

#include <vector>

namespace srpgnc::ground {

namespace {

struct DirectedEdge {
  std::int32_t from, to;
  std::int64_t face;
  int slot;  //!< edge k of the face goes from vertex k to vertex k + 1
};

//! Directed edges sorted by their undirected key (min, max), then direction.
std::vector<DirectedEdge> sortedEdges(std::span<const Face> faces) {
  std::vector<DirectedEdge> edges;
  edges.reserve(faces.size() * 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      edges.push_back({faces[f][static_cast<std::size_t>(k)], faces[f][static_cast<std::size_t>((k + 1) % 3)],
                       static_cast<std::int64_t>(f), k});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const DirectedEdge& a, const DirectedEdge& b) {
    const auto ka = std::minmax(a.from, a.to), kb = std::minmax(b.from, b.to);
    if (ka != kb) return ka < kb;
    return a.from < b.from;
  });
  return edges;
}

Vec3 faceNormalArea(std::span<const Vec3> v, const Face& f) {
  const Vec3& a = v[static_cast<std::size_t>(f[0])];
  const Vec3& b = v[static_cast<std::size_t>(f[1])];
  const Vec3& c = v[static_cast<std::size_t>(f[2])];
  return 0.5 * (b - a).cross(c - a);
}

}  // namespace

MeshCheck PolyhedronModel::check(std::span<const Vec3> vertices, std::span<const Face> faces) {
  if (vertices.size() < 4 || faces.size() < 4) return {Status::kInvalidParameter, "fewer than 4 vertices or faces", -1};
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      // Name the first face that uses the vertex.
      for (std::size_t f = 0; f < faces.size(); ++f) {
        for (std::int32_t idx : faces[f]) {
          if (static_cast<std::size_t>(idx) == i)
            return {Status::kNonFinite, "non-finite vertex", static_cast<std::int64_t>(f)};
        }
      }
      return {Status::kNonFinite, "non-finite vertex", -1};
    }
  }
  // The geometric tests run on the mesh moved to its vertex mean and scaled to unit size, so
  // that they do not depend on where the mesh is or on its unit (a valid mesh 1e7 km away or
  // scaled by 1e150 passes, as it should).
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : vertices) mean += p / static_cast<double>(vertices.size());
  double size = 0.0;
  for (const Vec3& p : vertices) size = std::max(size, (p - mean).cwiseAbs().maxCoeff());
  if (!(size > 0.0) || !std::isfinite(size)) return {Status::kInvalidParameter, "all vertices coincide", -1};
  std::vector<Vec3> unit(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) unit[i] = (vertices[i] - mean) / size;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (std::int32_t idx : faces[f]) {
      if (idx < 0 || static_cast<std::size_t>(idx) >= vertices.size()) {
        return {Status::kInvalidParameter, "vertex index out of range", static_cast<std::int64_t>(f)};
      }
    }
    // Degenerate: a repeated vertex, or an area below 1e-12 of the square of its longest edge
    // (a sliver whose normal is noise).
    const Vec3& a = unit[static_cast<std::size_t>(faces[f][0])];
    const Vec3& b = unit[static_cast<std::size_t>(faces[f][1])];
    const Vec3& c = unit[static_cast<std::size_t>(faces[f][2])];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (faces[f][0] == faces[f][1] || faces[f][1] == faces[f][2] || faces[f][0] == faces[f][2] ||
        !(faceNormalArea(unit, faces[f]).norm() > 1e-12 * longest)) {
      return {Status::kInvalidParameter, "degenerate face (zero area)", static_cast<std::int64_t>(f)};
    }
  }
  const std::vector<DirectedEdge> edges = sortedEdges(faces);
  // Orientation conflicts are counted per face: a flipped face conflicts on all three edges, its
  // neighbours on one each, so the face with the most conflicts is named.
  std::vector<int> conflicts(faces.size(), 0);
  bool anyConflict = false;
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t j = k;
    const auto key = std::minmax(edges[k].from, edges[k].to);
    while (j < edges.size() && std::minmax(edges[j].from, edges[j].to) == key) ++j;
    if (j - k != 2)
      return {Status::kInvalidParameter, "open or non-manifold (an edge without exactly 2 faces)", edges[k].face};
    if (edges[k].from == edges[k + 1].from) {
      ++conflicts[static_cast<std::size_t>(edges[k].face)];
      ++conflicts[static_cast<std::size_t>(edges[k + 1].face)];
      anyConflict = true;
    }
    k = j;
  }
  if (anyConflict) {
    const auto worst = std::max_element(conflicts.begin(), conflicts.end());
    return {Status::kInvalidParameter, "inconsistent orientation (an edge used twice in one direction)",
            static_cast<std::int64_t>(worst - conflicts.begin())};
  }
  double signedVolume = 0.0;
  for (const Face& f : faces) {
    signedVolume +=
        gravity::signedTetrahedronVolume(unit[static_cast<std::size_t>(f[0])], unit[static_cast<std::size_t>(f[1])],
                                         unit[static_cast<std::size_t>(f[2])]);
  }
  if (!(signedVolume > 0.0)) return {Status::kInvalidParameter, "faces point inward (negative volume)", 0};
  return {};
}

MeshCheck PolyhedronModel::build(std::span<const Vec3> vertices, std::span<const Face> faces, double mu) {
  const MeshCheck ok = check(vertices, faces);
  if (ok.status != Status::kOk) return ok;
  if (!std::isfinite(mu) || !(mu > 0.0)) return {Status::kInvalidParameter, "mu must be > 0", -1};
  vertices_.assign(vertices.begin(), vertices.end());
  maxVertexRadius_ = 0.0;
  for (const Vec3& v : vertices_) maxVertexRadius_ = std::max(maxVertexRadius_, v.norm());
  faces_.clear();
  edges_.clear();
  const MassProperties mass = massProperties(vertices_, faces);  // about a point of the mesh
  volume_ = mass.volume;
  centroid_ = mass.centroid;
  std::vector<Vec3> normals;
  normals.reserve(faces.size());
  for (const Face& f : faces) {
    const Vec3& a = vertices_[static_cast<std::size_t>(f[0])];
    const Vec3& b = vertices_[static_cast<std::size_t>(f[1])];
    const Vec3& c = vertices_[static_cast<std::size_t>(f[2])];
    const Vec3 n = (b - a).cross(c - a).normalized();
    normals.push_back(n);
    faces_.push_back({{f[0], f[1], f[2]}, n * n.transpose()});
  }
  const std::vector<DirectedEdge> edges = sortedEdges(faces);
  for (std::size_t k = 0; k < edges.size(); k += 2) {
    gravity::PolyhedronEdge e{};
    e.v[0] = edges[k].from;
    e.v[1] = edges[k].to;
    const Vec3 p = vertices_[static_cast<std::size_t>(e.v[0])], q = vertices_[static_cast<std::size_t>(e.v[1])];
    e.length = (q - p).norm();
    e.dyad.setZero();
    for (int side = 0; side < 2; ++side) {
      const DirectedEdge& d = edges[k + static_cast<std::size_t>(side)];
      const Vec3& n = normals[static_cast<std::size_t>(d.face)];
      const Vec3 along = vertices_[static_cast<std::size_t>(d.to)] - vertices_[static_cast<std::size_t>(d.from)];
      const Vec3 edgeNormal = along.cross(n).normalized();  // in the face plane, pointing out of the face
      e.dyad += n * edgeNormal.transpose();
    }
    edges_.push_back(e);
  }
  const gravity::PolyhedronTables tables{vertices_, faces_, edges_, mu / volume_};
  if (const ParamStatus st = gravity_.configure(tables); !st.ok()) return {st.status, st.rule, -1};
  return {};
}

}  // namespace srpgnc::ground
