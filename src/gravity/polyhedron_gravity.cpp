#include "srpgnc/gravity/polyhedron_gravity.hpp"

#include <cmath>

namespace srpgnc::gravity {

ParamStatus PolyhedronGravity::configure(const PolyhedronTables& t) noexcept {
  configured_ = false;
  if (t.faces.size() < 4 || t.vertices.size() < 4)
    return {Status::kInvalidParameter, "faces", "must hold at least 4 faces and 4 vertices"};
  if (2 * t.edges.size() != 3 * t.faces.size())
    return {Status::kInvalidParameter, "edges", "must number 3/2 of the faces (closed mesh)"};
  if (!std::isfinite(t.gRho) || !(t.gRho > 0.0)) return {Status::kInvalidParameter, "gRho", "must be finite and > 0"};
  const auto inRange = [&t](std::int32_t k) { return k >= 0 && static_cast<std::size_t>(k) < t.vertices.size(); };
  for (const PolyhedronFace& f : t.faces) {
    if (!inRange(f.v[0]) || !inRange(f.v[1]) || !inRange(f.v[2]))
      return {Status::kInvalidParameter, "faces", "vertex index out of range"};
  }
  for (const PolyhedronEdge& e : t.edges) {
    if (!inRange(e.v[0]) || !inRange(e.v[1])) return {Status::kInvalidParameter, "edges", "vertex index out of range"};
  }
  tables_ = t;
  configured_ = true;
  return {};
}

Status PolyhedronGravity::evaluate(const Vec3& r, PolyhedronEvaluation& out) const noexcept {
  out = PolyhedronEvaluation{};
  if (!configured_) return Status::kNotConfigured;
  if (!r.allFinite()) return Status::kNonFinite;
  const std::span<const Vec3> vertices = tables_.vertices;
  const double gRho = tables_.gRho;
  // Werner & Scheeres (1997) Eqs. 15-16 in the sign convention U_WS > 0, a = grad U_WS.
  double uEdges = 0.0, uFaces = 0.0, omegaSum = 0.0;
  Vec3 aEdges = Vec3::Zero(), aFaces = Vec3::Zero();
  Mat3 gEdges = Mat3::Zero(), gFaces = Mat3::Zero();
  for (const PolyhedronEdge& e : tables_.edges) {
    const Vec3 ri = vertices[static_cast<std::size_t>(e.v[0])] - r;
    const Vec3 rj = vertices[static_cast<std::size_t>(e.v[1])] - r;
    const double si = ri.norm(), sj = rj.norm();
    const double le = std::log((si + sj + e.length) / (si + sj - e.length));
    const Vec3 er = e.dyad * ri;
    uEdges += ri.dot(er) * le;
    aEdges += er * le;
    gEdges += e.dyad * le;
  }
  for (const PolyhedronFace& f : tables_.faces) {
    const Vec3 r1 = vertices[static_cast<std::size_t>(f.v[0])] - r;
    const Vec3 r2 = vertices[static_cast<std::size_t>(f.v[1])] - r;
    const Vec3 r3 = vertices[static_cast<std::size_t>(f.v[2])] - r;
    const double l1 = r1.norm(), l2 = r2.norm(), l3 = r3.norm();
    const double omega =
        2.0 * std::atan2(r1.dot(r2.cross(r3)), l1 * l2 * l3 + l1 * r2.dot(r3) + l2 * r3.dot(r1) + l3 * r1.dot(r2));
    const Vec3 fr = f.dyad * r1;
    uFaces += r1.dot(fr) * omega;
    aFaces += fr * omega;
    gFaces += f.dyad * omega;
    omegaSum += omega;
  }
  out.potential = -0.5 * gRho * (uEdges - uFaces);
  out.acceleration = gRho * (-aEdges + aFaces);
  out.gradient = gRho * (gEdges - gFaces);
  out.solidAngle = omegaSum;
  out.laplacian = -gRho * omegaSum;
  return Status::kOk;
}

Status PolyhedronGravity::acceleration(const Vec3& r, Vec3& a) const noexcept {
  PolyhedronEvaluation e;
  const Status st = evaluate(r, e);
  a = e.acceleration;
  return st;
}

}  // namespace srpgnc::gravity
