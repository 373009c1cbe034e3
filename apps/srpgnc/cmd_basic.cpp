//! `srpgnc version` and `srpgnc ephemeris`.
#include <Eigen/Core>
#include <sundials/sundials_config.h>
#include <cmath>
#include <cstdio>

#include "srpgnc/io/body_file.hpp"
#include "commands.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/version.hpp"

namespace srpgnc::app {

int commandVersion() {
  std::printf("srpgnc %s\n", kVersionString);
  std::printf("Eigen %d.%d.%d\n", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  std::printf("SUNDIALS %s\n", SUNDIALS_VERSION);
  return 0;
}

int commandEphemeris(const EphemerisOptions& o) {
  const BodyDescription body = loadBodyFile(o.body);
  const time::Epoch epoch = parseEpoch(o.epoch, "option --epoch");
  const double sigma = o.sigma_m2PerKg;
  if (!std::isfinite(sigma)) throw InputError("option --sigma-m2-per-kg: value must be finite");

  ephemeris::HeliocentricOrbit orbit;
  if (const ParamStatus st = orbit.configure(body.orbit); !st.ok()) {
    throw InputError(body.file + ": " + paramStatusText("heliocentric_orbit", st));
  }
  ephemeris::HeliocentricState state;
  orbit.evaluate(epoch, state);
  const frames::AchFrame ach = frames::AchFrame::fromHeliocentricState(state);
  frames::BodyFixedFrame spin;
  if (const ParamStatus st = spin.configure(body.rotation); !st.ok()) {
    throw InputError(body.file + ": " + paramStatusText("pole", st));
  }
  const double pressure = srp::solarPressure(state.d);

  std::printf("body              %s (%s)\n", body.name.c_str(), body.file.c_str());
  std::printf("epoch             %s (JD %.6f)\n", formatEpoch(epoch).c_str(), epoch.julianDate());
  std::printf("sun distance      d = %.6e m = %.6f au\n", state.d, metresToAu(state.d));
  std::printf("true anomaly      f_sb = %.6f deg, fdot_sb = %.6e rad/s\n", radToDeg(state.f), state.fdot);
  std::printf("SRP pressure      P(d) = %.6e N/m^2 (Eq. 1)\n", pressure);
  std::printf("g0                %.6e m/s^2 for sigma = %.7g m^2/kg (--sigma-m2-per-kg; default 1/74, paper Table 2)\n",
              sigma * pressure, sigma);
  const char* names[3] = {"x_ACH", "y_ACH", "z_ACH"};
  std::printf("ACH axes in N (ecliptic J2000):\n");
  for (int k = 0; k < 3; ++k) {
    std::printf("  %s = (% .9f, % .9f, % .9f)\n", names[k], ach.dcm_ACH_N(k, 0), ach.dcm_ACH_N(k, 1),
                ach.dcm_ACH_N(k, 2));
  }
  const Vec3 pole_ACH = ach.dcm_ACH_N * spin.pole_N();
  std::printf("pole in ACH       (% .9f, % .9f, % .9f), obliquity %.3f deg\n", pole_ACH.x(), pole_ACH.y(), pole_ACH.z(),
              radToDeg(std::acos(pole_ACH.z())));
  std::printf("spin rate         %.9e rad/s (T = %.5f h)\n", body.rotation.spinRate,
              secondsToHours(body.rotationPeriod));
  return 0;
}

}  // namespace srpgnc::app
