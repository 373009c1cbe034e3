#pragma once
//! Small-body description files (scenarios/bodies/*.yaml): gravitational parameter, radii,
//! rotation and heliocentric orbit, each with its provenance in the file.
#include <string>

#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"

namespace srpgnc::io {

struct BodyDescription {
  std::string name;
  std::string file;                       //!< the file it was read from
  double mu = 0.0;                        //!< [m^3/s^2]
  double radiusMean = 0.0;                //!< [m] mean (volume-equivalent) radius
  double radiusCircumscribing = 0.0;      //!< [m] radius of the sphere enclosing the body
  double rotationPeriod = 0.0;            //!< [s] sidereal rotation period (> 0; sense from the pole)
  frames::BodyRotationParams rotation;    //!< pole model; spinRate = 2 pi / period
  ephemeris::HeliocentricElements orbit;  //!< heliocentric elements (N = ecliptic J2000)
};

//! Read and validate a body file; every defect is an InputError naming file, key and value.
[[nodiscard]] BodyDescription loadBodyFile(const std::string& file);

}  // namespace srpgnc::io
