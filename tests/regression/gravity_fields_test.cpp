// Regression of the committed coefficient files. Oracles: (1) the project's own tool applied
// to the staged shape models reproduces the committed files; (2) the polyhedron model of the
// same shape (Werner & Scheeres), an independent method, matches the series outside the
// Brillouin sphere with an error that falls with degree; (3) the measured Bennu field
// (Scheeres et al. 2020) is a sanity check for the low degrees: close, not equal (different
// shape, heterogeneous density, different frame).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/shape_field.hpp"
#include "srpgnc/ground/polyhedron_model.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "test_support.hpp"

using namespace srpgnc;
using namespace srpgnc::io;

namespace {
//! The copy shipped in data/ (third_party_notes.md); BennuShapeCopyIsTheStagedFile checks it.
std::string bennuShape() { return (test::sourceDir() / "data/bennu/101955bennu_nolan2013.tab").string(); }
std::string committed(const std::string& rel) { return (test::sourceDir() / rel).string(); }

void expectRegenerates(const std::string& shape, const std::string& file, double mu) {
  const ShFile stored = readShFile(committed(file));
  const ShapeField fresh = computeShapeField(shape, stored.fileDegree, mu, 0.0);
  EXPECT_EQ(fresh.coefficients.radius, stored.coefficients.radius);
  EXPECT_EQ(fresh.header.at("source_sha256"), stored.header.at("source_sha256"));
  double worst = 0.0;
  for (int n = 0; n <= stored.fileDegree; ++n) {
    for (int m = 0; m <= n; ++m) {
      worst = std::max({worst, std::abs(fresh.coefficients.c(n, m) - stored.coefficients.c(n, m)),
                        std::abs(fresh.coefficients.s(n, m) - stored.coefficients.s(n, m))});
    }
  }
  // The file stores 17 significant digits; the computation is deterministic up to compiler
  // contraction choices (1e-15 absolute leaves room for those).
  EXPECT_LT(worst, 1e-15) << file;
}
}  // namespace

TEST(GravityFields, BennuShapeCopyIsTheStagedFile) {
  SRPGNC_REQUIRE_SHARED();
  const auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string copy = read(bennuShape());
  EXPECT_EQ(copy.size(), 161600u);
  EXPECT_EQ(copy,
            read(test::sharedDir() / "data/bennu/radar_nolan2013_EAR_A_I0037_5_BENNUSHAPE_V1_0/data/101955bennu.tab"));
}

TEST(GravityFields, BennuFileRegeneratesFromTheRadarShape) {
  expectRegenerates(bennuShape(), "data/bennu/bennu_radar_16x16.csv", 4.0);
  const ShFile f = readShFile(committed("data/bennu/bennu_radar_16x16.csv"));
  EXPECT_EQ(f.coefficients.radius, 290.0);  // max vertex radius 289.73 m, rounded up
  EXPECT_EQ(f.coefficients.mu, 4.0);
}

TEST(GravityFields, ErosFileRegeneratesFromItsShape) {
  SRPGNC_REQUIRE_SHARED();
  expectRegenerates((test::sharedDir() / "data/eros/EROS856Vert1708Fac.txt").string(), "data/eros/eros_856_16x16.csv",
                    444016.0);
}

TEST(GravityFields, BennuSeriesAgainstPolyhedron) {
  const ShapeField shape = computeShapeField(bennuShape(), 1, 4.0, 0.0);  // mesh and mass only
  ground::PolyhedronModel model;
  ASSERT_EQ(model.build(shape.mesh.vertices, shape.mesh.faces, 4.0).status, Status::kOk);
  const Vec3 com = shape.mass.centroid;
  std::mt19937 rng(test::testSeed());
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Vec3> dirs;
  for (int k = 0; k < 200; ++k) dirs.push_back(test::drawVec3(rng, n01).normalized());
  std::printf("max |a_SH - a_poly| / |a_point_mass| over %zu directions (Bennu radar shape, R_ref = 290 m)\n",
              dirs.size());
  std::printf("degree   r = 1.2 R     r = 2 R       r = 4 R\n");
  using Row = std::array<double, 3>;
  std::array<Row, 17> table{};
  for (int degree : {0, 2, 4, 8, 12, 16}) {
    const ShFile f = readShFile(committed("data/bennu/bennu_radar_16x16.csv"), degree);
    gravity::ShGravity<16> sh;
    ASSERT_TRUE(sh.configure(f.coefficients).ok());
    const double radii[3] = {1.2, 2.0, 4.0};
    for (int j = 0; j < 3; ++j) {
      double worst = 0.0;
      for (const Vec3& d : dirs) {
        const Vec3 r = radii[j] * 290.0 * d;
        Vec3 a;
        ASSERT_EQ(sh.acceleration(r, a), Status::kOk);
        Vec3 ap;
        ASSERT_EQ(model.gravity().acceleration(com + r, ap), Status::kOk);
        worst = std::max(worst, (a - ap).norm() / gravity::pointMassAcceleration(4.0, r).norm());
      }
      table[static_cast<std::size_t>(degree)][static_cast<std::size_t>(j)] = worst;
    }
    std::printf("%6d   %.3e     %.3e     %.3e\n", degree, table[static_cast<std::size_t>(degree)][0],
                table[static_cast<std::size_t>(degree)][1], table[static_cast<std::size_t>(degree)][2]);
  }
  for (int j = 0; j < 3; ++j) {  // the error falls with degree at every radius
    EXPECT_LT(table[16][static_cast<std::size_t>(j)], table[8][static_cast<std::size_t>(j)]);
    EXPECT_LT(table[8][static_cast<std::size_t>(j)], table[2][static_cast<std::size_t>(j)]);
    EXPECT_LT(table[2][static_cast<std::size_t>(j)], table[0][static_cast<std::size_t>(j)]);
  }
  EXPECT_LT(table[16][1], 1e-6);  // the field's stated accuracy at r >= 2 R (docs/gravity.md)
  EXPECT_LT(table[16][2], 1e-6);
}

TEST(GravityFields, LowDegreesAgainstTheMeasuredBennuField) {
  SRPGNC_REQUIRE_SHARED();
  std::ifstream in(test::sharedDir() / "data/bennu/bennu_grav_20_particles_deg10_normalized.csv");
  ASSERT_TRUE(in.good());
  std::map<std::pair<int, int>, std::pair<double, double>> measured;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string n, m, c, s;
    std::getline(ss, n, ',');
    std::getline(ss, m, ',');
    std::getline(ss, c, ',');
    std::getline(ss, s, ',');
    measured[{std::stoi(n), std::stoi(m)}] = {std::stod(c), std::stod(s)};
  }
  const ShFile f = readShFile(committed("data/bennu/bennu_radar_16x16.csv"));
  const auto& k = f.coefficients;
  std::printf("term   shape (radar, constant density)   measured (Scheeres et al. 2020)   both R = 290 m\n");
  for (auto [n, m] : std::vector<std::pair<int, int>>{{2, 0}, {2, 2}, {3, 0}, {4, 0}, {4, 4}}) {
    const double mag = std::hypot(k.c(n, m), k.s(n, m));
    const double mMag = std::hypot(measured[{n, m}].first, measured[{n, m}].second);
    std::printf("C%d%d   %+.5f (|C,S| %.5f)              %+.5f (|C,S| %.5f)\n", n, m, k.c(n, m), mag,
                measured[{n, m}].first, mMag);
  }
  // Same sign and the same order of magnitude for the dominant terms; not equal.
  EXPECT_LT(k.c(2, 0), 0.0);
  const auto m20 = measured[std::make_pair(2, 0)];
  const auto m22 = measured[std::make_pair(2, 2)];
  EXPECT_LT(m20.first, 0.0);
  const double ratio20 = k.c(2, 0) / m20.first;
  const double ratio22 = std::hypot(k.c(2, 2), k.s(2, 2)) / std::hypot(m22.first, m22.second);
  EXPECT_GT(ratio20, 0.5);
  EXPECT_LT(ratio20, 1.5);
  EXPECT_GT(ratio22, 0.5);
  EXPECT_LT(ratio22, 2.0);
}

TEST(GravityFields, ToolReportsBadInput) {
  EXPECT_THROW((void)computeShapeField("/nonexistent.obj", 16, 4.0, 0.0), InputError);
  EXPECT_THROW((void)computeShapeField(bennuShape(), 17, 4.0, 0.0), InputError);
  EXPECT_THROW((void)computeShapeField(bennuShape(), 4, -1.0, 0.0), InputError);
}

TEST(GravityFields, BennuSeriesAgainstBasilisk) {
  // Oracle: an external tool. Basilisk 2.12.1's SphericalHarmonicsGravityModel (Pines'
  // formulation, PyPI wheel bsk) evaluated the committed 16x16 Bennu file at 63 points from
  // 1.05 R to 20 R and on the poles; tools/external/basilisk_sh_reference.py wrote
  // tests/regression/external/bennu_radar_16x16_basilisk.csv with that provenance. Measured
  // agreement: 1.3e-15 relative at worst.
  const ShFile f = readShFile(committed("data/bennu/bennu_radar_16x16.csv"));
  gravity::ShGravity<16> g;
  ASSERT_TRUE(g.configure(f.coefficients).ok());
  std::ifstream in(committed("tests/regression/external/bennu_radar_16x16_basilisk.csv"));
  ASSERT_TRUE(in) << "the committed Basilisk reference is missing";
  std::string line;
  int points = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    std::stringstream ss(line);
    std::array<double, 6> v{};
    for (double& x : v) {
      std::string cell;
      std::getline(ss, cell, ',');
      x = std::stod(cell);
    }
    const Vec3 r(v[0], v[1], v[2]), basilisk(v[3], v[4], v[5]);
    Vec3 a;
    ASSERT_EQ(g.acceleration(r, a), Status::kOk) << r.transpose();
    const double rel = (a - basilisk).norm() / basilisk.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-13) << "r = " << r.transpose();
    ++points;
  }
  EXPECT_EQ(points, 63);
  std::printf("degree 16 against Basilisk 2.12.1 at %d points: %.2e relative at worst\n", points, worst);
}
