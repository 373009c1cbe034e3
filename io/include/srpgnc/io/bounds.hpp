#pragma once
//! The physical bounds of the scenario, body and campaign keys, in one place: the YAML reader
//! range-checks with them and the Python module checks its arguments with the same ones.
#include "srpgnc/io/yaml_reader.hpp"

namespace srpgnc::io {

//! Physical bounds of the scenario keys (scenarios/README.md lists them): values outside are
//! not small-body orbit control and would only reach the models as overflow or underflow.
namespace bounds {
inline const Range kOrbitA_km = Range::closed(1e-3, 1e5);            // 1 m .. 100,000 km
inline const Range kDuration_day = Range{0.0, 3650.0, true, false};  // up to 10 years
inline const Range kSigma_m2PerKg = Range::closed(1e-6, 1e2);        // a dense probe .. a solar sail
inline const Range kArea_m2 = Range::closed(1e-6, 1e6);
inline const Range kMass_kg = Range::closed(1e-3, 1e7);
inline const Range kAlphaMax_deg = Range{0.01, 90.0, false, false};
inline const Range kGain = Range::closed(0.0, 1e12);
inline const Range kBlend = Range::closed(0.0, 1e3);
inline const Range kAtol = Range::closed(1e-15, 1e3);
inline const Range kEscape_km = Range{0.0, 1e6, true, false};
inline const Range kPosition_m = Range::closed(-1e9, 1e9);
inline const Range kVelocity_mps = Range::closed(-1e4, 1e4);
inline constexpr double kMaxSamples = 1e7;  // trajectory.csv rows (~3 GB)
// Body files (body_file.cpp) and the Python entry points that take the same quantities.
inline const Range kMu_m3ps2 = Range::closed(1e-9, 1e13);
inline const Range kUnit = Range::closed(0.0, 1.0);                // rho, s, eps_front, eps_back, lambertian
inline const Range kSunDistance_m = Range::closed(7.5e9, 1.5e14);  // 0.05 au (a_au's floor) .. 1000 au
}  // namespace bounds

}  // namespace srpgnc::io
