#include "srpgnc/io/ccsds.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/run_outputs.hpp"
#include "srpgnc/version.hpp"

namespace srpgnc::io {

Mat3 dcmEme2000FromEclipticJ2000() noexcept {
  const double c = std::cos(kObliquityJ2000), s = std::sin(kObliquityJ2000);
  Mat3 m;
  m << 1.0, 0.0, 0.0,  //
      0.0, c, -s,      //
      0.0, s, c;
  return m;
}

Eigen::Vector4d ccsdsQuaternion(const Mat3& dcm_B_A) noexcept {
  // Eigen's quaternion of a matrix M has the active rotation matrix M; the attitude matrix of
  // the same quaternion is its transpose: so the quaternion of dcm_A_B = dcm_B_A^T.
  Eigen::Quaterniond q(Mat3(dcm_B_A.transpose()));
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return {q.x(), q.y(), q.z(), q.w()};
}

namespace {

//! "YYYY-MM-DDTHH:MM:SS.sss" (TDB), the CCSDS ASCII time code A.
std::string ccsdsTime(time::Epoch e) {
  std::string s;
  appendCcsdsTime(s, e);
  return s;
}

//! " (FILE)" for a scenario read from a file; the embedded default's name is already in parentheses.
std::string fileNote(const std::string& file) {
  return file.empty() || file.front() == '(' ? " " + file : " (" + file + ")";
}

std::string creationDateUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &utc);
  return buf;
}

//! Upper case, spaces for anything outside [A-Za-z0-9_-] (a KVN value on one line).
std::string kvnName(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) != 0 || c == '_' || c == '-') ? static_cast<char>(std::toupper(u)) : ' ';
  }
  return out.empty() ? "UNNAMED" : out;
}

}  // namespace

void appendCcsdsNumbers(std::string& line, const double* v, int n) {
  // printf's " % .15e" (a space where the sign would be) through std::to_chars, which formats as
  // printf does in the C locale, without its format parsing: a third of a run's output time.
  // The numbers go to a local buffer first and to the line in one append.
  char buf[8 * 32];
  char* p = buf;
  for (int k = 0; k < n && k < 8; ++k) {
    *p++ = ' ';
    if (!std::signbit(v[k])) *p++ = ' ';
    p = std::to_chars(p, buf + sizeof buf, v[k], std::chars_format::scientific, 15).ptr;
  }
  line.append(buf, p);
  if (n > 8) appendCcsdsNumbers(line, v + 8, n - 8);
}

CcsdsWriter::CcsdsWriter(const Scenario& scenario, const std::string& dir, bool oem, bool aem)
    : scenario_(scenario), dir_(dir), oem_(oem), aem_(aem), dcmEmeN_(dcmEme2000FromEclipticJ2000()) {}

void CcsdsWriter::onSample(const sim::Sample& s) {
  if (!oem_) return;
  if (samples_ == 0) tFirst_ = s.t;
  tLast_ = s.t;
  ++samples_;
  // The ACH axes of the sample are the truth's own at s.t (sim::Sample::dcm_ACH_N).
  const Mat3 dcm_Eme_Ach = dcmEmeN_ * s.dcm_ACH_N.transpose();
  const Vec3 r = dcm_Eme_Ach * s.r_SA_ACH / 1000.0, v = dcm_Eme_Ach * s.v_SA_ACH / 1000.0;  // km, km/s
  const double values[6] = {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
  appendCcsdsTime(oemData_, scenario_.config.epoch.plusSeconds(s.t));
  appendCcsdsNumbers(oemData_, values, 6);
  oemData_ += '\n';
}

Eigen::Vector4d CcsdsWriter::attitudeQuaternion(const sim::AttitudeKnot& k) const {
  control::ControllerOutput frames;
  control::OrbitController::attitudeFrames(k.alpha, k.beta, frames);
  return ccsdsQuaternion(frames.dcm_P_ACH * k.dcm_ACH_N * dcmEmeN_.transpose());
}

void CcsdsWriter::aemRow(double t, const Eigen::Vector4d& q) {
  // q and -q are one attitude; the sign nearest the last row's keeps linear interpolation on
  // the short way.
  const Eigen::Vector4d row = aemRows_ > 0 && q.dot(qLast_) < 0.0 ? Eigen::Vector4d(-q) : q;
  if (aemRows_ == 0) tAemFirst_ = t;
  tAemLast_ = t;
  ++aemRows_;
  qLast_ = row;
  appendCcsdsTime(aemData_, scenario_.config.epoch.plusSeconds(t));
  appendCcsdsNumbers(aemData_, row.data(), 4);
  aemData_ += '\n';
}

void CcsdsWriter::onAttitude(const sim::AttitudeKnot& knot) {
  if (!aem_) return;
  const double t = knot.t;
  const bool beforeUpdate = knot.beforeUpdate;
  const Eigen::Vector4d q = attitudeQuaternion(knot);
  if (pending_) {
    pending_ = false;
    // [-] quaternion difference below which the attitude does not jump at the update (a slew
    // that goes on, or the same command again): one row.
    constexpr double kSameAttitude = 1e-12;
    const bool jump = std::min((q - qPending_).norm(), (q + qPending_).norm()) > kSameAttitude;
    if (!jump) {
      aemRow(t, q);
      return;
    }
    aemRow(tPending_ - kSwitchInterval, qPending_);
  }
  if (beforeUpdate) {
    pending_ = true;
    tPending_ = t;
    qPending_ = q;
    return;
  }
  if (aemRows_ > 0 && !(t > tAemLast_)) return;  // a knot at the time of the last row: nothing new
  aemRow(t, q);
}

void CcsdsWriter::close() {
  if (pending_) {  // the run ended at a tick before its update
    pending_ = false;
    aemRow(tPending_, qPending_);
  }
  // A run that failed before its first sample (a non-finite initial state) has nothing to put
  // in a CCSDS file, which must hold a data line: none is written, and the run still ends with
  // its summary and exit 3 (the numerical failure is the run's outcome, not an output error).
  if ((oem_ && samples_ == 0) || (aem_ && aemRows_ == 0)) return;
  const time::Epoch& epoch0 = scenario_.config.epoch;
  const std::string object = kvnName(scenario_.name), centre = kvnName(scenario_.body.name);
  const std::string header = "CREATION_DATE = " + creationDateUtc() + "\nORIGINATOR = SRPGNC " + kVersionString + "\n";
  const std::string frameNote =
      "COMMENT EME2000: the ecliptic J2000 axes of srpgnc turned about x by the IAU 1976 obliquity\n"
      "COMMENT of J2000, 84381.448 arcsec (the mean equator and equinox of J2000)\n";
  if (oem_) {
    const std::string start = ccsdsTime(epoch0.plusSeconds(tFirst_)), stop = ccsdsTime(epoch0.plusSeconds(tLast_));
    std::string t = "CCSDS_OEM_VERS = 2.0\n";
    t += "COMMENT srpgnc run '" + scenario_.name + "'" + fileNote(scenario_.file) + ": spacecraft relative to " +
         scenario_.body.name + "'s centre of mass\n";
    t += header + "\nMETA_START\n";
    t += "OBJECT_NAME = " + object + "\nOBJECT_ID = " + object + "\nCENTER_NAME = " + centre + "\n";
    t += "REF_FRAME = EME2000\nTIME_SYSTEM = TDB\nSTART_TIME = " + start + "\nSTOP_TIME = " + stop + "\n";
    t += "INTERPOLATION = HERMITE\nINTERPOLATION_DEGREE = 5\nMETA_STOP\n\n";
    t += frameNote + "COMMENT epoch (TDB), position X Y Z [km], velocity X_DOT Y_DOT Z_DOT [km/s]\n";
    writeFileAtomically(dir_ + "/trajectory.oem", {t, oemData_});
  }
  if (aem_) {
    const std::string start = ccsdsTime(epoch0.plusSeconds(tAemFirst_)),
                      stop = ccsdsTime(epoch0.plusSeconds(tAemLast_));
    std::string t = "CCSDS_AEM_VERS = 1.0\n";
    t += "COMMENT srpgnc run '" + scenario_.name + "'" + fileNote(scenario_.file) +
         ": attitude of the SRP panel frame P (z_P = panel normal n, x_P = dn/dalpha, y_P = z_P x x_P)\n";
    t += header + "\nMETA_START\n";
    t += "OBJECT_NAME = " + object + "\nOBJECT_ID = " + object + "\nCENTER_NAME = " + centre + "\n";
    t += "REF_FRAME_A = EME2000\nREF_FRAME_B = SC_BODY_1\nATTITUDE_DIR = A2B\nTIME_SYSTEM = TDB\n";
    t += "START_TIME = " + start + "\nSTOP_TIME = " + stop + "\n";
    t += "ATTITUDE_TYPE = QUATERNION\nQUATERNION_TYPE = LAST\nINTERPOLATION_METHOD = LINEAR\nINTERPOLATION_DEGREE = "
         "1\nMETA_STOP\n\n";
    t += "DATA_START\n" + frameNote +
         "COMMENT SC_BODY_1 is the panel frame P. The rows are the flown attitude: each command from its\n"
         "COMMENT update (a row at the update time) to the next (a row 1 ms before it), and a slew as rows\n"
         "COMMENT at most 1 deg apart; linear interpolation between rows reproduces the panel normal\n"
         "COMMENT epoch (TDB), Q1 Q2 Q3 QC: scalar last, the sign continuous from row to row; the attitude\n"
         "COMMENT matrix (QC^2 - |q|^2) I + 2 q q^T - 2 QC [q x] maps EME2000 components to SC_BODY_1 components\n";
    writeFileAtomically(dir_ + "/attitude.aem", {t, aemData_, "DATA_STOP\n"});
  }
}

}  // namespace srpgnc::io
