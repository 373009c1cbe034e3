#include "srpgnc/io/body_file.hpp"

#include "srpgnc/io/bounds.hpp"
#include "srpgnc/io/epoch_parse.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/io/yaml_reader.hpp"

namespace srpgnc::io {

BodyDescription loadBodyFile(const std::string& file) {
  YamlMap root = YamlMap::loadFile(file);
  BodyDescription body;
  body.file = file;
  body.name = root.requireString("name");
  body.mu = root.requireDouble("mu_m3_per_s2", bounds::kMu_m3ps2);
  body.radiusMean = root.requireDouble("radius_mean_m", Range::closed(0.1, 1e7));
  body.radiusCircumscribing = root.requireDouble("radius_circumscribing_m", Range::closed(0.1, 1e7));
  if (body.radiusCircumscribing < body.radiusMean) {
    root.fail("radius_circumscribing_m", "must be >= radius_mean_m");
  }
  body.rotationPeriod = hoursToSeconds(root.requireDouble("rotation_period_h", Range::closed(1e-3, 1e5)));

  YamlMap orbit = root.requireMap("heliocentric_orbit");
  ephemeris::HeliocentricElements& el = body.orbit;
  el.epoch = parseEpoch(orbit.requireString("epoch"), orbit.where("epoch"));
  el.a = auToMetres(orbit.requireDouble("a_au", Range::closed(0.05, 1e3)));
  el.e = orbit.requireDouble("e", Range{0.0, 0.99, false, false});
  el.i = degToRad(orbit.requireDouble("i_deg", Range::closed(0.0, 180.0)));
  el.raan = degToRad(orbit.requireDouble("raan_deg", Range::closed(-360.0, 360.0)));
  el.omega = degToRad(orbit.requireDouble("omega_deg", Range::closed(-360.0, 360.0)));
  el.meanAnomaly = degToRad(orbit.requireDouble("mean_anomaly_deg", Range::closed(-360.0, 360.0)));
  el.muSun = kMuSun;
  orbit.finish();
  ephemeris::HeliocentricOrbit helio;
  if (const ParamStatus st = helio.configure(el); !st.ok()) {
    throw InputError(file + ": " + paramStatusText("heliocentric_orbit", st));
  }

  YamlMap pole = root.requireMap("pole");
  frames::BodyRotationParams& rot = body.rotation;
  rot.pole = pole.requireEnum("model", frames::kPoleModelNames);
  rot.primeMeridianAngle = degToRad(pole.requireDouble("prime_meridian_deg", Range::closed(-360.0, 360.0)));
  rot.referenceEpoch = parseEpoch(pole.requireString("prime_meridian_epoch"), pole.where("prime_meridian_epoch"));
  rot.spinRate = kTwoPi / body.rotationPeriod;
  if (rot.pole == frames::PoleModel::kIauRaDec) {
    rot.poleRa = degToRad(pole.requireDouble("ra_deg", Range::closed(-360.0, 360.0)));
    rot.poleDec = degToRad(pole.requireDouble("dec_deg", Range::closed(-90.0, 90.0)));
  } else {
    ephemeris::HeliocentricState state;
    helio.evaluate(rot.referenceEpoch, state);
    rot.dcm_ACH_N_reference = frames::AchFrame::fromHeliocentricState(state).dcm_ACH_N;
  }
  pole.finish();
  frames::BodyFixedFrame frame;
  if (const ParamStatus st = frame.configure(rot); !st.ok()) {
    throw InputError(file + ": " + paramStatusText("pole", st));
  }
  root.allow("provenance");
  root.finish();
  return body;
}

}  // namespace srpgnc::io
