#pragma once
//! CCSDS trajectory files of a run (docs/outputs.md): trajectory.oem, an Orbit Ephemeris
//! Message (CCSDS 502.0, KVN), and attitude.aem, an Attitude Ephemeris Message (CCSDS 504.0,
//! KVN), streamed sample by sample like trajectory.csv. Both are in ICRF axes: N (ecliptic
//! J2000) turned by the IAU 1976 obliquity about x; the ICRF-EME2000 frame bias (< 0.1 arcsec)
//! is neglected, and the files say so.
#include <string>

#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace srpgnc::io {

//! [-] rotation from N (ecliptic J2000) to ICRF (equatorial) components: R_x(-obliquity).
[[nodiscard]] Mat3 dcmIcrfFromEclipticJ2000() noexcept;

//! The CCSDS quaternion (Q1, Q2, Q3, QC: vector part first, scalar last, QC >= 0) of a rotation
//! given by the direction-cosine matrix dcm_B_A (A components to B components): its attitude
//! matrix (QC^2 - |q|^2) I + 2 q q^T - 2 QC [q x] equals dcm_B_A.
[[nodiscard]] Eigen::Vector4d ccsdsQuaternion(const Mat3& dcm_B_A) noexcept;

//! Writes trajectory.oem and/or attitude.aem in `dir` for the samples it observes: under
//! NAME.partial, renamed by close() (OutputError on any failed write).
class CcsdsWriter final : public sim::SimObserver {
 public:
  CcsdsWriter(const Scenario& scenario, const std::string& dir, bool oem, bool aem);
  void onSample(const sim::Sample& sample) override;
  void close();

 private:
  const Scenario& scenario_;
  std::string dir_;
  bool oem_, aem_;
  ephemeris::HeliocentricOrbit orbit_;
  Mat3 dcmIcrfN_;
  std::string oemData_, aemData_;  //!< data lines; the metadata (start and stop times) needs the last sample
  double tFirst_ = 0.0, tLast_ = 0.0;
  long samples_ = 0;
};

}  // namespace srpgnc::io
