// CCSDS OEM and AEM files of a run. Oracles: an independent KVN reader (below) that round-trips
// every value to its printed precision; the ICRF rotation against the obliquity written in
// degrees, minutes and seconds and against the IAU 2006 value; the quaternion against closed
// forms and, through the file, against the panel normal written from (alpha, beta) by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "srpgnc/core/units.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/io/ccsds.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/scenario.hpp"
#include "test_support.hpp"

using namespace srpgnc;

namespace {

//! A KVN file: the key = value lines (first occurrence) and the data lines (epoch, numbers).
struct Kvn {
  std::map<std::string, std::string> keys;
  std::vector<std::string> order;  //!< keys in file order
  std::vector<std::pair<std::string, std::vector<double>>> rows;
  std::vector<std::string> comments;
};

Kvn readKvn(const std::filesystem::path& path) {
  Kvn k;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line == "META_START" || line == "META_STOP" || line == "DATA_START" || line == "DATA_STOP") {
      if (!line.empty()) k.order.push_back(line);
      continue;
    }
    if (line.rfind("COMMENT", 0) == 0) {
      k.comments.push_back(line);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) {
      const std::string key = line.substr(0, eq);
      k.keys.emplace(key, line.substr(eq + 3));
      k.order.push_back(key);
      continue;
    }
    std::istringstream fields(line);
    std::string epoch;
    fields >> epoch;
    std::vector<double> values;
    for (double v; fields >> v;) values.push_back(v);
    k.rows.emplace_back(epoch, values);
  }
  return k;
}

//! "YYYY-MM-DDTHH:MM:SS.sss" -> seconds after `epoch0`, by the project's epoch parser.
double secondsAfter(const std::string& text, time::Epoch epoch0) {
  return time::secondsBetween(epoch0, io::parseEpoch(text + " TDB", "test"));
}

//! Obliquity of J2000 (IAU 1976) written as 23 deg 26' 21.448".
const double kEpsDms = (23.0 + 26.0 / 60.0 + 21.448 / 3600.0) * kDegToRad;

Vec3 eclipticToIcrf(const Vec3& v) {
  const double c = std::cos(kEpsDms), s = std::sin(kEpsDms);
  return {v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z()};
}

//! Half a unit of the last digit of "% .15e" (16 significant digits).
double halfDigit(double x) { return x == 0.0 ? 0.0 : 0.5e-15 * std::pow(10.0, std::floor(std::log10(std::abs(x)))); }
constexpr double kUlp = 2.220446049250313e-16;

Mat3 attitudeMatrix(double q1, double q2, double q3, double qc) {
  const Vec3 q(q1, q2, q3);
  Mat3 cross;
  cross << 0.0, -q3, q2, q3, 0.0, -q1, -q2, q1, 0.0;
  return (qc * qc - q.squaredNorm()) * Mat3::Identity() + 2.0 * q * q.transpose() - 2.0 * qc * cross;
}

}  // namespace

TEST(Ccsds, IcrfRotationAgainstIndependentObliquities) {
  const Mat3 m = io::dcmEme2000FromEclipticJ2000();
  // The ecliptic pole is at RA 270 deg, Dec 90 deg - obliquity in ICRF.
  const Vec3 pole = m * Vec3::UnitZ();
  EXPECT_NEAR(pole.x(), 0.0, 1e-16);
  EXPECT_NEAR(pole.y(), -std::sin(kEpsDms), 1e-15);
  EXPECT_NEAR(pole.z(), std::cos(kEpsDms), 1e-15);
  EXPECT_EQ(m * Vec3::UnitX(), Vec3::UnitX());  // the equinox is on both x axes
  // IAU 2006 obliquity 84381.406": 0.042" = 2.0e-7 rad away; the angle of the rotation shows it.
  const double angle = std::acos((m.trace() - 1.0) / 2.0);
  EXPECT_NEAR(angle, 84381.406 / 3600.0 * kDegToRad, 2.1e-7);
  EXPECT_NEAR(angle, kEpsDms, 1e-12);
}

TEST(Ccsds, QuaternionClosedForms) {
  // A frame B turned by theta about z_A: dcm_B_A = R3(theta); q = (0, 0, sin(theta/2), cos(theta/2)).
  for (const double theta : {0.3, -1.2, 3.0}) {
    Mat3 r3;
    r3 << std::cos(theta), std::sin(theta), 0.0, -std::sin(theta), std::cos(theta), 0.0, 0.0, 0.0, 1.0;
    const Eigen::Vector4d q = io::ccsdsQuaternion(r3);
    EXPECT_NEAR(q(0), 0.0, 1e-15);  // |theta| < pi: cos(theta/2) > 0 is already the QC >= 0 sign
    EXPECT_NEAR(q(1), 0.0, 1e-15);
    EXPECT_NEAR(q(2), std::sin(theta / 2.0), 1e-15);
    EXPECT_NEAR(q(3), std::cos(theta / 2.0), 1e-15);
    EXPECT_LT((attitudeMatrix(q(0), q(1), q(2), q(3)) - r3).norm(), 1e-15);
  }
}

TEST(Ccsds, S2FilesRoundTripToThePrintedPrecision) {
  io::Scenario sc = io::loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  ASSERT_TRUE(sc.writeOem && sc.writeAem) << "S2 asks for both files (output.oem, output.aem)";
  sc.config.duration = daysToSeconds(2.0);
  const auto dir = std::filesystem::temp_directory_path() / "srpgnc_ccsds_test";
  std::filesystem::create_directories(dir);
  io::CcsdsWriter writer(sc, dir.string(), true, true);
  const sim::SimResult result = sim::simulate(sc.config, writer);
  writer.close();
  ASSERT_EQ(result.samples.size(), 289u);

  const Kvn oem = readKvn(dir / "trajectory.oem");
  EXPECT_EQ(oem.order.front(), "CCSDS_OEM_VERS");
  EXPECT_EQ(oem.keys.at("CCSDS_OEM_VERS"), "2.0");
  EXPECT_EQ(oem.keys.at("REF_FRAME"), "EME2000");
  EXPECT_EQ(oem.keys.at("TIME_SYSTEM"), "TDB");
  EXPECT_EQ(oem.keys.at("CENTER_NAME"), "BENNU");
  EXPECT_EQ(oem.keys.at("INTERPOLATION"), "HERMITE");
  EXPECT_EQ(oem.keys.at("START_TIME"), "2025-01-01T00:00:00.000");
  EXPECT_EQ(oem.keys.at("STOP_TIME"), "2025-01-03T00:00:00.000");
  const Kvn aem = readKvn(dir / "attitude.aem");
  EXPECT_EQ(aem.keys.at("CCSDS_AEM_VERS"), "1.0");  // 504.0-B-1: ATTITUDE_DIR and QUATERNION_TYPE are its keywords
  EXPECT_EQ(aem.keys.at("REF_FRAME_A"), "EME2000");
  EXPECT_EQ(aem.keys.at("ATTITUDE_DIR"), "A2B");
  EXPECT_EQ(aem.keys.at("QUATERNION_TYPE"), "LAST");
  EXPECT_EQ(aem.order.back(), "DATA_STOP");
  ASSERT_EQ(oem.rows.size(), result.samples.size());

  ephemeris::HeliocentricOrbit orbit;
  ASSERT_TRUE(orbit.configure(sc.config.body.orbit).ok());
  double worstPos = 0.0;
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    const sim::Sample& s = result.samples[k];
    EXPECT_NEAR(secondsAfter(oem.rows[k].first, sc.config.epoch), s.t, 5e-4) << oem.rows[k].first;
    ephemeris::HeliocentricState sun;
    orbit.evaluate(sc.config.epoch.plusSeconds(s.t), sun);
    const Mat3 dcm_N_ACH = frames::AchFrame::fromHeliocentricState(sun).dcm_ACH_N.transpose();
    // Position and velocity: half a unit of the 16th printed digit, plus 4 ulp of the vector for
    // the two ways of rotating it (the writer multiplies the matrices first).
    const Vec3 r = eclipticToIcrf(dcm_N_ACH * s.r_SA_ACH) / 1000.0, v = eclipticToIcrf(dcm_N_ACH * s.v_SA_ACH) / 1000.0;
    const std::vector<double>& row = oem.rows[k].second;
    ASSERT_EQ(row.size(), 6u);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(row[static_cast<std::size_t>(j)], r(j), halfDigit(r(j)) + 4.0 * kUlp * r.norm());
      EXPECT_NEAR(row[static_cast<std::size_t>(j) + 3], v(j), halfDigit(v(j)) + 4.0 * kUlp * v.norm());
      worstPos = std::max(worstPos, std::abs(row[static_cast<std::size_t>(j)] - r(j)) / r.norm());
    }
  }
  RecordProperty("worst_position_relative", std::to_string(worstPos));
  std::filesystem::remove_all(dir);
}

namespace {
//! The control updates of a run: (t, alpha, beta) of each new command.
struct UpdateLog final : sim::SimObserver {
  std::vector<std::array<double, 3>> updates;
  io::CcsdsWriter* writer = nullptr;
  void onControlUpdate(double t, const control::ControllerOutput& out) override {
    updates.push_back({t, out.alpha, out.beta});
  }
  void onAttitude(const sim::AttitudeKnot& knot) override { writer->onAttitude(knot); }
};

//! The panel normal in EME2000 at t [s] from the AEM's rows with the file's own LINEAR
//! interpolation (of the quaternion components, then normalised), as a reader of the file would.
Vec3 aemNormal(const Kvn& aem, const std::vector<double>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t j =
      it == times.end() ? times.size() - 1 : static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - times.begin()));
  const double t0 = times[j - 1], t1 = times[j], w = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
  const std::vector<double>& a = aem.rows[j - 1].second;
  const std::vector<double>& b = aem.rows[j].second;
  Eigen::Vector4d q;
  for (int k = 0; k < 4; ++k) q(k) = (1.0 - w) * a[static_cast<std::size_t>(k)] + w * b[static_cast<std::size_t>(k)];
  q.normalize();
  return attitudeMatrix(q(0), q(1), q(2), q(3)).transpose() * Vec3::UnitZ();
}

//! Run S2 for 2 days with 60 s samples (five per control period), write the AEM, and return the
//! largest angle [rad] between the file's interpolated panel normal and the flown one (the
//! samples' actual attitude), outside the 1 ms before each update; and the largest angle at the
//! update instants between the file and the new command.
std::pair<double, double> aemAgainstTheFlownAttitude(double maxSlewRate) {
  io::Scenario sc = io::loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  sc.config.duration = daysToSeconds(2.0);
  sc.config.outputCadence = 60.0;
  sc.config.truth.maxSlewRate = maxSlewRate;
  sc.config.keepSamples = true;
  // One folder per case and process: ctest runs the gtest cases of this file in parallel.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("srpgnc_aem_test_" + std::to_string(getpid()) + (maxSlewRate > 0.0 ? "_slew" : ""));
  std::filesystem::create_directories(dir);
  io::CcsdsWriter writer(sc, dir.string(), false, true);
  UpdateLog log;
  log.writer = &writer;
  const sim::SimResult result = sim::simulate(sc.config, log);
  writer.close();
  const Kvn aem = readKvn(dir / "attitude.aem");
  EXPECT_EQ(aem.keys.at("INTERPOLATION_METHOD"), "LINEAR");
  std::vector<double> times;
  for (const auto& row : aem.rows) times.push_back(secondsAfter(row.first, sc.config.epoch));
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  EXPECT_EQ(std::adjacent_find(times.begin(), times.end()), times.end()) << "two rows at one epoch";
  ephemeris::HeliocentricOrbit orbit;
  EXPECT_TRUE(orbit.configure(sc.config.body.orbit).ok());
  const auto normalAt = [&](double t, double alpha, double beta) {
    ephemeris::HeliocentricState sun;
    orbit.evaluate(sc.config.epoch.plusSeconds(t), sun);
    const Mat3 dcm_N_ACH = frames::AchFrame::fromHeliocentricState(sun).dcm_ACH_N.transpose();
    const Vec3 n_ACH(-std::cos(alpha), std::sin(alpha) * std::sin(beta), std::sin(alpha) * std::cos(beta));
    return eclipticToIcrf(dcm_N_ACH * n_ACH);
  };
  const auto angle = [](const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };
  double worstFlown = 0.0, worstCommand = 0.0;
  for (const sim::Sample& s : result.samples) {
    // A sample at an update shows the attitude up to it: the file's just before its switch.
    const bool atUpdate = std::fmod(s.t, sc.config.controlPeriod) == 0.0 && s.t > 0.0 && s.t < sc.config.duration;
    const double tFile = atUpdate ? s.t - 1.5 * io::CcsdsWriter::kSwitchInterval : s.t;
    worstFlown = std::max(worstFlown, angle(aemNormal(aem, times, tFile), normalAt(s.t, s.alphaActual, s.betaActual)));
  }
  if (maxSlewRate == 0.0) {
    for (const auto& [t, alpha, beta] : log.updates)
      worstCommand = std::max(worstCommand, angle(aemNormal(aem, times, t), normalAt(t, alpha, beta)));
  }
  std::filesystem::remove_all(dir);
  std::printf(
      "slew rate %g rad/s: %zu rows for %zu updates; worst angle to the flown normal %.3e deg, to the command %.3e "
      "deg\n",
      maxSlewRate, aem.rows.size(), log.updates.size(), worstFlown / kDegToRad, worstCommand / kDegToRad);
  return {worstFlown, worstCommand};
}
}  // namespace

// Oracle: the flown attitude of the run itself (each sample's actual panel normal) and the
// commands of every control update, against the AEM read back with its own LINEAR
// interpolation. With 300 s updates and samples on the cadence, a file written from the samples
// (the former writer) showed half the commands and was > 45 deg off 10 % of the time.
TEST(Ccsds, AemReproducesEveryCommandAndTheFlownAttitude) {
  constexpr double kTolerance = 0.1 * kDegToRad;  // [rad] the file's promise (docs/outputs.md)
  const auto [flown, command] = aemAgainstTheFlownAttitude(0.0);
  EXPECT_LT(flown, kTolerance);
  EXPECT_LT(command, 1e-9) << "every command is a row at its update time";
}

TEST(Ccsds, AemFollowsASlewAtTheRateLimit) {
  constexpr double kTolerance = 0.1 * kDegToRad;
  EXPECT_LT(aemAgainstTheFlownAttitude(0.01 * kDegToRad).first, kTolerance);
}

TEST(Ccsds, DataNumbersAreWhatPrintfWrites) {
  // Oracle: printf's " % .15e" itself, over magnitudes from 1e-300 to 1e300, both signs, the
  // zeros, and values that round up to the next power of ten.
  std::mt19937_64 rng(test::testSeed());
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0), exponent(-300.0, 300.0);
  std::vector<double> values = {
      0.0, -0.0, 1.0, -1.0, 9.9999999999999999, 0.99999999999999995, 1e300, -1e-300, 123456.78901234567, 5e-324};
  for (int k = 0; k < 20000; ++k) values.push_back(mantissa(rng) * std::pow(10.0, std::round(exponent(rng))));
  for (const double v : values) {
    std::string line;
    io::appendCcsdsNumbers(line, &v, 1);
    char buf[48];
    std::snprintf(buf, sizeof buf, " % .15e", v);
    ASSERT_EQ(line, buf) << v;
  }
}
