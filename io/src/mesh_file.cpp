#include "srpgnc/io/mesh_file.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/input_file.hpp"

namespace srpgnc::io {

namespace {

struct RawFace {
  long idx[3];
  std::size_t line;
};

[[nodiscard]] std::string trim(const std::string& s) {
  // Every character std::isspace accepts, so that a line of only \v or \f is empty too.
  constexpr const char* kBlanks = " \t\r\n\v\f";
  const auto b = s.find_first_not_of(kBlanks);
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(kBlanks);
  return s.substr(b, e - b + 1);
}

[[nodiscard]] double parseNumber(const std::string& token, const std::string& where) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != token.size()) throw InputError(where + ": '" + token + "' is not a number");
  return v;
}

[[nodiscard]] long parseIndex(const std::string& token, const std::string& where) {
  const std::string first = token.substr(0, token.find('/'));  // OBJ "v/vt/vn"
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(first, &used);  // out of long's range: std::out_of_range, reported below
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != first.size() || first.empty()) throw InputError(where + ": '" + token + "' is not a vertex index");
  return v;
}

}  // namespace

Mesh loadMesh(const std::string& file, double unitMetres) {
  std::istringstream in(readInputFile(file, kMaxMeshFileBytes));
  return parseMesh(in, file, unitMetres);
}

Mesh parseMesh(std::istream& in, const std::string& file, double unitMetres) {
  Mesh mesh;
  mesh.file = file;
  std::vector<Vec3> rawVertices;
  std::vector<std::size_t> vertexLines;
  std::vector<RawFace> rawFaces;
  std::string line;
  std::size_t lineNo = 0;
  long countVertices = -1, countFaces = -1;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::istringstream ss(t);
    std::vector<std::string> tok;
    for (std::string w; ss >> w;) tok.push_back(w);
    const std::string where = file + ":" + std::to_string(lineNo);
    if (mesh.format.empty()) {
      if (tok[0] == "v" || tok[0] == "f" || tok[0] == "vt" || tok[0] == "vn" || tok[0] == "o" || tok[0] == "g" ||
          tok[0] == "s" || tok[0] == "mtllib" || tok[0] == "usemtl") {
        mesh.format = file.size() > 4 && file.substr(file.size() - 4) == ".tab" ? "tab" : "obj";
      } else if (tok.size() == 2 && tok[0].find_first_not_of("0123456789") == std::string::npos &&
                 tok[1].find_first_not_of("0123456789") == std::string::npos) {
        mesh.format = "counts";
        const double nvCount = parseNumber(tok[0], where), nfCount = parseNumber(tok[1], where);
        // Range before the cast (a 20-digit count is not a long).
        if (!(nvCount >= 4.0 && nvCount <= kMaxMeshElements && nfCount >= 4.0 && nfCount <= kMaxMeshElements)) {
          throw InputError(where + ": bad vertex/face counts '" + t + "' (each in [4, " +
                           std::to_string(static_cast<long>(kMaxMeshElements)) + "])");
        }
        countVertices = static_cast<long>(nvCount);
        countFaces = static_cast<long>(nfCount);
        continue;
      } else {
        throw InputError(file +
                         ": unknown mesh format (expected OBJ/PDS 'v'/'f' lines or an 'NV NF' count header) at line " +
                         std::to_string(lineNo) + ": '" + t + "'");
      }
    }
    if (mesh.format == "counts") {
      if (tok.size() != 3) throw InputError(where + ": expected 3 numbers, found '" + t + "'");
      if (static_cast<long>(rawVertices.size()) < countVertices) {
        rawVertices.emplace_back(parseNumber(tok[0], where), parseNumber(tok[1], where), parseNumber(tok[2], where));
        vertexLines.push_back(lineNo);
      } else {
        rawFaces.push_back({{parseIndex(tok[0], where), parseIndex(tok[1], where), parseIndex(tok[2], where)}, lineNo});
      }
      continue;
    }
    if (rawVertices.size() >= static_cast<std::size_t>(kMaxMeshElements) ||
        rawFaces.size() >= static_cast<std::size_t>(kMaxMeshElements)) {
      throw InputError(where + ": more than " + std::to_string(static_cast<long>(kMaxMeshElements)) +
                       " vertices or faces");
    }
    if (tok[0] == "v") {
      if (tok.size() < 4) throw InputError(where + ": vertex needs 3 coordinates: '" + t + "'");
      rawVertices.emplace_back(parseNumber(tok[1], where), parseNumber(tok[2], where), parseNumber(tok[3], where));
      vertexLines.push_back(lineNo);
    } else if (tok[0] == "f") {
      if (tok.size() != 4) throw InputError(where + ": only triangular faces are supported: '" + t + "'");
      rawFaces.push_back({{parseIndex(tok[1], where), parseIndex(tok[2], where), parseIndex(tok[3], where)}, lineNo});
    }
    // vt, vn, o, g, s, usemtl, mtllib: ignored.
  }
  if (mesh.format.empty()) throw InputError(file + ": empty mesh file");
  if (mesh.format == "counts" &&
      (static_cast<long>(rawVertices.size()) != countVertices || static_cast<long>(rawFaces.size()) != countFaces)) {
    throw InputError(file + ": header announces " + std::to_string(countVertices) + " vertices and " +
                     std::to_string(countFaces) + " faces, found " + std::to_string(rawVertices.size()) + " and " +
                     std::to_string(rawFaces.size()));
  }
  for (std::size_t i = 0; i < rawVertices.size(); ++i) {
    if (!rawVertices[i].allFinite()) {
      throw InputError(file + ":" + std::to_string(vertexLines[i]) + ": non-finite vertex coordinate");
    }
  }
  // Index base: 0-based files use index 0, 1-based files use index NV.
  long lo = std::numeric_limits<long>::max(), hi = std::numeric_limits<long>::min();
  for (const RawFace& f : rawFaces) {
    for (long k : f.idx) {
      lo = std::min(lo, k);
      hi = std::max(hi, k);
    }
  }
  const long nv = static_cast<long>(rawVertices.size());
  long base = 1;
  if (lo == 0 && hi <= nv - 1) base = 0;
  for (const RawFace& f : rawFaces) {
    for (long k : f.idx) {
      if (k < base || k >= nv + base) {  // compared, not subtracted: k may be LONG_MIN
        throw InputError(file + ":" + std::to_string(f.line) + ": vertex index " + std::to_string(k) +
                         " out of range (" + std::to_string(nv) + " vertices, " + (base == 0 ? "0" : "1") + "-based)");
      }
    }
  }
  // Merge duplicated (seam) vertices by exact coordinates, then drop unused ones.
  std::map<std::array<double, 3>, std::int32_t> unique;
  std::vector<std::int32_t> remap(rawVertices.size());
  std::vector<Vec3> merged;
  for (std::size_t i = 0; i < rawVertices.size(); ++i) {
    const std::array<double, 3> key = {rawVertices[i].x(), rawVertices[i].y(), rawVertices[i].z()};
    const auto [it, inserted] = unique.emplace(key, static_cast<std::int32_t>(merged.size()));
    if (inserted) merged.push_back(rawVertices[i]);
    remap[i] = it->second;
  }
  mesh.mergedVertices = rawVertices.size() - merged.size();
  std::vector<std::int32_t> used(merged.size(), -1);
  for (const RawFace& f : rawFaces) {
    gravity::Face face{};
    for (std::size_t k = 0; k < 3; ++k) face[k] = remap[static_cast<std::size_t>(f.idx[k] - base)];
    for (std::int32_t& v : face) {
      if (used[static_cast<std::size_t>(v)] < 0) {
        used[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(mesh.vertices.size());
        mesh.vertices.push_back(merged[static_cast<std::size_t>(v)] * unitMetres);
      }
      v = used[static_cast<std::size_t>(v)];
    }
    mesh.faces.push_back(face);
  }
  mesh.unusedVertices = merged.size() - mesh.vertices.size();
  const ground::MeshCheck check = ground::PolyhedronModel::check(mesh.vertices, mesh.faces);
  if (check.status != Status::kOk) {
    std::string message = file + ": mesh " + check.problem;
    if (check.face >= 0) {
      const RawFace& f = rawFaces[static_cast<std::size_t>(check.face)];
      message += " at face " + std::to_string(check.face + 1) + " (line " + std::to_string(f.line) + ")";
    }
    throw InputError(message);
  }
  return mesh;
}

}  // namespace srpgnc::io
