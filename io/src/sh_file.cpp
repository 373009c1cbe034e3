#include "srpgnc/io/sh_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/input_file.hpp"
#include "srpgnc/io/run_outputs.hpp"

namespace srpgnc::io {

namespace {
constexpr const char* kFormat = "srpgnc-sh-csv-1";
constexpr const char* kNormalization = "fully-normalized-4pi-no-condon-shortley";

double headerNumber(const ShFile& f, const std::string& key, const std::string& path) {
  const auto it = f.header.find(key);
  if (it == f.header.end()) throw InputError(path + ": missing header entry '# " + key + " = ...'");
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(v)) {
    throw InputError(path + ": header '" + key + "': value '" + it->second + "' is not a number");
  }
  return v;
}
}  // namespace

void writeShFile(const std::string& path, const ShCoefficients16& c, const std::map<std::string, std::string>& header) {
  std::string out;
  char buf[160];
  out += "# srpgnc spherical-harmonic gravity field (see docs/gravity_file_format.md)\n";
  out += std::string("# format = ") + kFormat + "\n";
  std::snprintf(buf, sizeof buf, "%.17g", c.mu);
  out += std::string("# mu_m3_per_s2 = ") + buf + "\n";
  std::snprintf(buf, sizeof buf, "%.17g", c.radius);
  out += std::string("# reference_radius_m = ") + buf + "\n";
  out += std::string("# normalization = ") + kNormalization + "\n";
  out += "# degree = " + std::to_string(c.degree) + "\n";
  for (const auto& [k, v] : header) out += "# " + k + " = " + v + "\n";
  out += "n,m,C,S\n";
  for (int n = 0; n <= c.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      std::snprintf(buf, sizeof buf, "%d,%d,%.17e,%.17e\n", n, m, c.c(n, m), c.s(n, m));
      out += buf;
    }
  }
  writeFileAtomically(path, out);  // OutputError (exit 5) on a failed write, nothing half-written
}

ShFile readShFile(const std::string& path, int degree) {
  std::istringstream in(readInputFile(path, kMaxCoefficientFileBytes));
  ShFile f;
  std::string line;
  std::size_t lineNo = 0;
  bool columns = false;
  std::vector<std::pair<int, int>> seen;
  std::vector<std::array<double, 4>> rows;
  std::vector<std::size_t> rowLines;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto eq = line.find(" = ");
      if (eq != std::string::npos) f.header[line.substr(2, eq - 2)] = line.substr(eq + 3);
      continue;
    }
    if (!columns) {
      if (line != "n,m,C,S")
        throw InputError(path + ":" + std::to_string(lineNo) + ": expected the column line 'n,m,C,S'");
      columns = true;
      continue;
    }
    std::array<double, 4> v{};
    std::istringstream ss(line);
    std::string cell;
    int k = 0;
    for (; k < 4 && std::getline(ss, cell, ','); ++k) {
      std::size_t used = 0;
      try {
        v[static_cast<std::size_t>(k)] = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cell.size() || !std::isfinite(v[static_cast<std::size_t>(k)])) {
        throw InputError(path + ":" + std::to_string(lineNo) + ": '" + cell + "' is not a finite number");
      }
    }
    if (k != 4 || std::getline(ss, cell, ','))
      throw InputError(path + ":" + std::to_string(lineNo) + ": expected 4 columns n,m,C,S");
    rows.push_back(v);
    rowLines.push_back(lineNo);
  }
  const auto fmt = f.header.find("format");
  if (fmt == f.header.end() || fmt->second != kFormat) {
    throw InputError(path + ": not an srpgnc coefficient file (missing '# format = " + std::string(kFormat) + "')");
  }
  if (f.header["normalization"] != kNormalization) {
    throw InputError(path + ": header 'normalization': value '" + f.header["normalization"] + "' is not " +
                     kNormalization);
  }
  // The header's degree sizes a table below: an integer within the largest degree a file of
  // this format may hold, checked before anything is allocated.
  const double degreeValue = headerNumber(f, "degree", path);
  if (degreeValue != std::floor(degreeValue) || degreeValue < 0.0 || degreeValue > kMaxFileDegree) {
    throw InputError(path + ": header 'degree': value '" + f.header["degree"] + "' must be an integer in [0, " +
                     std::to_string(kMaxFileDegree) + "]");
  }
  f.fileDegree = static_cast<int>(degreeValue);
  const int want = degree < 0 ? f.fileDegree : degree;
  if (want > kMaxGravityDegree) {
    throw InputError(path + ": degree " + std::to_string(want) + " exceeds the capacity " +
                     std::to_string(kMaxGravityDegree));
  }
  if (want > f.fileDegree) {
    throw InputError(path + ": degree " + std::to_string(want) + " requested, the file has degree " +
                     std::to_string(f.fileDegree));
  }
  ShCoefficients16& c = f.coefficients;
  c.mu = headerNumber(f, "mu_m3_per_s2", path);
  c.radius = headerNumber(f, "reference_radius_m", path);
  c.degree = want;
  if (!(c.mu > 0.0)) throw InputError(path + ": header 'mu_m3_per_s2' must be > 0");
  if (!(c.radius >= kMinReferenceRadius && c.radius <= kMaxReferenceRadius)) {
    throw InputError(path + ": header 'reference_radius_m': value '" + f.header["reference_radius_m"] +
                     "' must be in [" + std::to_string(kMinReferenceRadius) + ", " +
                     std::to_string(kMaxReferenceRadius) + "] m");
  }
  std::vector<int> count(static_cast<std::size_t>((f.fileDegree + 1) * (f.fileDegree + 1)), 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    // Range first: a double outside int's range must not reach the cast.
    const double nv = rows[r][0], mv = rows[r][1];
    if (!(nv >= 0.0 && nv <= f.fileDegree && mv >= 0.0 && mv <= nv) || nv != std::floor(nv) || mv != std::floor(mv)) {
      char text[96];
      std::snprintf(text, sizeof text, "(%.17g, %.17g)", nv, mv);
      throw InputError(path + ":" + std::to_string(rowLines[r]) + ": bad degree/order " + text + " for a degree-" +
                       std::to_string(f.fileDegree) + " file");
    }
    const int n = static_cast<int>(nv), m = static_cast<int>(mv);
    if (++count[static_cast<std::size_t>(n * (f.fileDegree + 1) + m)] > 1) {
      throw InputError(path + ":" + std::to_string(rowLines[r]) + ": duplicate row for (" + std::to_string(n) + ", " +
                       std::to_string(m) + ")");
    }
    if (n <= want) {
      c.c(n, m) = rows[r][2];
      c.s(n, m) = rows[r][3];
    }
  }
  for (int n = 0; n <= f.fileDegree; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (count[static_cast<std::size_t>(n * (f.fileDegree + 1) + m)] == 0) {
        throw InputError(path + ": missing row for (" + std::to_string(n) + ", " + std::to_string(m) + ")");
      }
    }
  }
  return f;
}

}  // namespace srpgnc::io
