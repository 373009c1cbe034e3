// Compiled with -fno-exceptions -fno-rtti (see CMakeLists.txt): every public header of the flight
// core must build without exceptions.
#include "srpgnc/control/attitude_law.hpp"
#include "srpgnc/control/constant_gain.hpp"
#include "srpgnc/control/frozen_terminator_orbit.hpp"
#include "srpgnc/control/gain.hpp"
#include "srpgnc/control/orbit_controller.hpp"
#include "srpgnc/control/qlaw_gain.hpp"
#include "srpgnc/core/capacity.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/math.hpp"
#include "srpgnc/core/status.hpp"
#include "srpgnc/core/types.hpp"
#include "srpgnc/ephemeris/heliocentric_orbit.hpp"
#include "srpgnc/ephemeris/kepler.hpp"
#include "srpgnc/frames/ach_frame.hpp"
#include "srpgnc/frames/body_fixed_frame.hpp"
#include "srpgnc/frames/rotations.hpp"
#include "srpgnc/gravity/point_mass.hpp"
#include "srpgnc/gravity/polyhedron_gravity.hpp"
#include "srpgnc/gravity/sh_gravity.hpp"
#include "srpgnc/gravity/solar_tide.hpp"
#include "srpgnc/orbit/elements.hpp"
#include "srpgnc/orbit/gauss_equations.hpp"
#include "srpgnc/srp/optical_srp.hpp"
#include "srpgnc/time/epoch.hpp"

// Instantiate the template so that its body is compiled without exceptions too.
template class srpgnc::gravity::ShGravity<16>;
