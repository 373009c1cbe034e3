#pragma once
//! CCSDS trajectory files of a run (docs/outputs.md): trajectory.oem, an Orbit Ephemeris
//! Message (CCSDS 502.0, KVN), and attitude.aem, an Attitude Ephemeris Message (CCSDS 504.0,
//! KVN, version 1.0 of 504.0-B-1), streamed as the run goes. Both are in EME2000 axes (the
//! mean equator and equinox of J2000): N (ecliptic J2000) turned by the IAU 1976 obliquity
//! about x. The AEM records the flown attitude (every command, and the slews) as knots of a
//! piecewise-linear history, so that its LINEAR interpolation reproduces the panel normal.
#include <string>

#include "srpgnc/io/scenario.hpp"
#include "srpgnc/sim/simulate.hpp"

namespace srpgnc::io {

//! [-] rotation from N (ecliptic J2000) to EME2000 (equatorial) components: R_x(-obliquity).
[[nodiscard]] Mat3 dcmEme2000FromEclipticJ2000() noexcept;

//! The CCSDS quaternion (Q1, Q2, Q3, QC: vector part first, scalar last, QC >= 0) of a rotation
//! given by the direction-cosine matrix dcm_B_A (A components to B components): its attitude
//! matrix (QC^2 - |q|^2) I + 2 q q^T - 2 QC [q x] equals dcm_B_A.
[[nodiscard]] Eigen::Vector4d ccsdsQuaternion(const Mat3& dcm_B_A) noexcept;

//! Append n numbers to a data line as printf's " % .15e" writes them (a space, then a space or
//! the minus sign, 16 significant digits).
void appendCcsdsNumbers(std::string& line, const double* v, int n);

//! Writes trajectory.oem (from the samples) and/or attitude.aem (from the attitude knots) in
//! `dir`: under a unique temporary, renamed by close() (io/output_file.hpp) (OutputError on any failed write).
class CcsdsWriter final : public sim::SimObserver {
 public:
  CcsdsWriter(const Scenario& scenario, const std::string& dir, bool oem, bool aem);
  void onSample(const sim::Sample& sample) override;
  void onAttitude(const sim::AttitudeKnot& knot) override;
  void close();

  //! [s] how long before a control update the AEM's row of the command that ends is dated: the
  //! jump to the new command lies inside this interval (the epochs are printed to 1 ms).
  static constexpr double kSwitchInterval = 1e-3;

 private:
  const Scenario& scenario_;
  std::string dir_;
  bool oem_, aem_;
  Mat3 dcmEmeN_;
  std::string oemData_, aemData_;      //!< data lines; the metadata (start and stop times) needs the last row
  double tFirst_ = 0.0, tLast_ = 0.0;  //!< [s] first and last sample (OEM)
  long samples_ = 0;
  //! The AEM's rows: the quaternion of the last row (its sign kept continuous), and a knot held
  //! until the next tells whether the attitude jumps at that update.
  Eigen::Vector4d qLast_ = Eigen::Vector4d::Zero();
  double tAemFirst_ = 0.0, tAemLast_ = 0.0;
  long aemRows_ = 0;
  bool pending_ = false;
  double tPending_ = 0.0;
  Eigen::Vector4d qPending_ = Eigen::Vector4d::Zero();
  [[nodiscard]] Eigen::Vector4d attitudeQuaternion(const sim::AttitudeKnot& knot) const;
  void aemRow(double t, const Eigen::Vector4d& q);
};

}  // namespace srpgnc::io
