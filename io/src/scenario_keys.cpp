#include "srpgnc/io/scenario_keys.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "srpgnc/core/capacity.hpp"
#include "srpgnc/core/constants.hpp"
#include "srpgnc/core/units.hpp"
#include "srpgnc/io/bounds.hpp"

namespace srpgnc::io {

namespace {

constexpr double kKm = kMetresPerKilometre;

const Range kUnitRange = bounds::kUnit;
const Range kAngle = Range::closed(-360.0, 360.0);
const Range kOpenUnit{0.0, 1.0, true, true};

// clang-format off
const std::array kKeys = {
    KeySpec{"name", "-", 1.0, {}, {}, "required", "run name: 1-100 characters of A-Z a-z 0-9 . _ -, not starting with . or - (the output folder runs/<name>)"},
    KeySpec{"description", "-", 1.0, {}, {}, "\"\"", "free text, copied to summary.json"},
    KeySpec{"body", "path", 1.0, {}, {}, "required", "body file (below)"},
    KeySpec{"epoch", "TDB", 1.0, {}, {}, "required", "`YYYY-MM-DDTHH:MM:SS[.sss] TDB`, t = 0 of the run"},
    KeySpec{"duration_day", "day", kSecondsPerDay, bounds::kDuration_day, {}, "required", "length of the run", "duration"},
    KeySpec{"control_period_s", "s", 1.0, Range::closed(1.0, 86400.0), {}, "required", "controller update period; the command is held in between (zero-order hold)", "controlPeriod"},

    KeySpec{"spacecraft", "map", 1.0, {}, {}, "required", "the spacecraft: optics of its flat panel (Eqs. 1-3) and attitude limits"},
    KeySpec{"spacecraft.sigma_m2_per_kg", "m^2/kg", 1.0, bounds::kSigma_m2PerKg, {}, "required unless `area_m2` + `mass_kg`", "area-to-mass ratio sigma"},
    KeySpec{"spacecraft.area_m2", "m^2", 1.0, bounds::kArea_m2, {}, "with `mass_kg`, instead of sigma", "panel area (sigma = area / mass)"},
    KeySpec{"spacecraft.mass_kg", "kg", 1.0, bounds::kMass_kg, {}, "with `area_m2`, instead of sigma", "spacecraft mass"},
    KeySpec{"spacecraft.rho", "-", 1.0, kUnitRange, {}, "required", "total reflectivity (Eq. 2)"},
    KeySpec{"spacecraft.s", "-", 1.0, kUnitRange, {}, "required", "specular fraction (Eq. 2)"},
    KeySpec{"spacecraft.eps_front", "-", 1.0, kUnitRange, {}, "required; not both 0 with eps_back", "front emissivity (Eq. 2)"},
    KeySpec{"spacecraft.eps_back", "-", 1.0, kUnitRange, {}, "required", "back emissivity (Eq. 2)"},
    KeySpec{"spacecraft.lambertian", "-", 1.0, kUnitRange, kLambertianCoefficient, "2/3", "diffuse coefficient B_L"},
    KeySpec{"spacecraft.alpha_max_deg", "deg", kDegToRad, bounds::kAlphaMax_deg, {}, "required", "maximum pitch of the panel normal from the Sun line", "controller.alpha_max"},
    KeySpec{"spacecraft.max_slew_rate_deg_s", "deg/s", kDegToRad, Range::closed(0.0, 180.0), 0.0, "0 (at once)", "the panel normal turns to each new command along the great circle at this rate, and the truth SRP force follows it (docs/control.md); 0 or at least 1.16e-5 (1 deg a day)", "truth.maxSlewRate"},

    KeySpec{"gravity", "map", 1.0, {}, {}, "required", "the body's gravity field"},
    KeySpec{"gravity.model", "choice", 1.0, {}, {}, "required", "`point_mass`, `spherical_harmonics` or `polyhedron`"},
    KeySpec{"gravity.file", "path", 1.0, {}, {}, "required for spherical_harmonics", "coefficient file (docs/gravity_file_format.md); its mu must equal the body's"},
    KeySpec{"gravity.degree", "-", 1.0, Range::closed(0.0, kMaxGravityDegree), {}, "required for spherical_harmonics", "degree and order used (an integer)", "truth.field.degree"},
    KeySpec{"gravity.shape_file", "path", 1.0, {}, {}, "required for polyhedron", "shape model in km (OBJ, PDS .tab, count-header)"},
    KeySpec{"perturbations", "map", 1.0, {}, {}, "required", "which perturbations act (both keys required)"},
    KeySpec{"perturbations.solar_tide", "bool", 1.0, {}, {}, "required", "solar tidal acceleration"},
    KeySpec{"perturbations.srp", "bool", 1.0, {}, {}, "required", "optical SRP of the commanded attitude"},

    KeySpec{"reference", "map", 1.0, {}, {}, "required", "the reference (target) orbit"},
    KeySpec{"reference.type", "choice", 1.0, {}, {}, "required", "`frozen_terminator` (Eqs. 21-22) or `elements`"},
    KeySpec{"reference.a_km", "km", kKm, bounds::kOrbitA_km, {}, "required", "semi-major axis about the orbit's origin"},
    KeySpec{"reference.e", "-", 1.0, kOpenUnit, {}, "frozen: Eq. 21 if absent; elements: required", "eccentricity (the paper's tabulated values are used in paper/)"},
    KeySpec{"reference.eq21_form", "choice", 1.0, {}, {}, "`paper_matching`", "`paper_matching` (without 1 - e_sb^2, Table 4) or `printed` (docs/design.md §5)"},
    KeySpec{"reference.i_deg", "deg", kDegToRad, Range{0.0, 180.0, true, true}, {}, "elements: required", "inclination in ACH axes"},
    KeySpec{"reference.omega_deg", "deg", kDegToRad, kAngle, {}, "elements: required", "argument of periapsis in ACH axes"},
    KeySpec{"reference.raan_deg", "deg", kDegToRad, kAngle, {}, "elements: required", "right ascension of the node in ACH axes"},
    KeySpec{"reference.f_deg", "deg", kDegToRad, kAngle, 0.0, "elements: 0", "true anomaly (of an initial state; the reference ignores it)"},
    KeySpec{"reference.x_offset_m", "m", 1.0, bounds::kPosition_m, 0.0, "elements: 0", "origin offset along +x_ACH (frozen: Eq. 22)"},

    KeySpec{"initial_state", "map", 1.0, {}, {}, "required", "where the spacecraft starts"},
    KeySpec{"initial_state.type", "choice", 1.0, {}, {}, "required", "`frozen_periapsis_plus_dv`, `elements` or `cartesian`"},
    KeySpec{"initial_state.orbit", "map", 1.0, {}, {}, "frozen: the reference; elements: required", "an orbit map with the keys of `reference`"},
    KeySpec{"initial_state.dv_ach_mps", "m/s", 1.0, bounds::kVelocity_mps, {}, "[0, 0, 0]", "impulse added at the initial point (ACH axes)"},
    KeySpec{"initial_state.dr_ach_m", "m", 1.0, bounds::kPosition_m, {}, "[0, 0, 0]", "displacement added to the initial point (ACH axes)"},
    KeySpec{"initial_state.r_ach_m", "m", 1.0, bounds::kPosition_m, {}, "cartesian: required", "position about the centre, ACH axes at the epoch"},
    KeySpec{"initial_state.v_ach_mps", "m/s", 1.0, bounds::kVelocity_mps, {}, "cartesian: required", "inertial velocity, ACH axes at the epoch"},

    KeySpec{"controller", "map", 1.0, {}, {}, "required", "the control law and its options"},
    KeySpec{"controller.type", "choice", 1.0, {}, {}, "required", "`none` (Sun-facing; V reported with the Q-law gain), `constant`, `qlaw`"},
    KeySpec{"controller.element_origin", "choice", 1.0, {}, {}, "`centre`", "controller elements about the body `centre` or the `shifted` origin of the reference (docs/design.md §7)"},
    KeySpec{"controller.k", "list", 1.0, bounds::kGain, {}, "constant: [1, 1, 1, 1, 1]", "diagonal of K (5 numbers)"},
    KeySpec{"controller.a_unit", "choice", 1.0, {}, {}, "constant: `km`", "unit of da in dx (`km` or `m`)"},
    KeySpec{"controller.wp", "-", 1.0, bounds::kGain, 0.0, "qlaw: 0", "penalty weight W_p (Table 3)", "controller.wp"},
    KeySpec{"controller.w", "list", 1.0, bounds::kGain, {}, "qlaw: [1, 1, 1, 1, 1]", "weights W_1..W_5 (Table 3; 5 numbers)"},
    KeySpec{"controller.m", "-", 1.0, Range::closed(0.01, 1e3), 3.0, "qlaw: 3", "S_a scale (Table 3)", "controller.m"},
    KeySpec{"controller.n", "-", 1.0, Range::closed(2.0, 64.0), 4.0, "qlaw: 4", "S_a exponent (Table 3), an even number", "controller.n"},
    KeySpec{"controller.r", "-", 1.0, Range::closed(1.0, 1e3), 2.0, "qlaw: 2", "S_a root (Table 3)", "controller.r"},
    KeySpec{"controller.b", "-", 1.0, bounds::kBlend, 0.01, "qlaw: 0.01", "omega blending of the best-case rates (Table 3)", "controller.b"},
    KeySpec{"controller.rp_min_km", "km", kKm, bounds::kOrbitA_km, 0.283, "qlaw: 0.283", "minimum periapsis radius of the penalty (Table 3)", "controller.rp_min"},
    KeySpec{"controller.penalty_k", "-", 1.0, Range::closed(0.0, 300.0), 100.0, "qlaw: 100", "penalty steepness (no effect at wp = 0)", "controller.k"},
    KeySpec{"controller.angle_derivative", "choice", 1.0, {}, {}, "qlaw: `exact`", "`paper` (literal Eq. 15: 1) or `exact` (sign(sin(x - x_r))); the default is the capture study's choice (docs/control.md)"},
    KeySpec{"controller.best_rates", "choice", 1.0, {}, {}, "qlaw: `petropoulos`", "`petropoulos` (Eq. 19, the paper) or `srp_aware` (the best rate the SRP cone gives towards the target, maximised over the orbit; docs/control.md)"},
    KeySpec{"controller.escape_guard_apoapsis_km", "km", kKm, Range::closed(0.0, 1e4), 0.0, "0 (off)", "escape guard (docs/control.md): while the osculating orbit about the centre is unbound or its apoapsis radius exceeds this, command the attitude that removes orbital energy fastest; above the reference apoapsis, and only with a controller", "controller.escapeGuardApoapsis"},
    KeySpec{"controller.stark_rescue", "bool", 1.0, {}, {}, "true (type none: off)", "Stark rescue (docs/control.md): while the confinement margin of the state (docs/capture.md) is below `stark_rescue_margin_m2ps2`, command the attitude that raises it fastest; after the escape guard; false: the paper's law"},
    KeySpec{"controller.stark_rescue_margin_m2ps2", "m^2/s^2", 1.0, Range::closed(0.0, 1e-2), 0.0, "0", "the margin below which the Stark rescue steers", "controller.starkRescueMargin"},
    KeySpec{"controller.deadband", "map", 1.0, {}, {}, "absent (off)", "fly Sun-facing while the one-orbit mean errors about the reference origin are within `a_m` and `e` (docs/control.md)", "controller.deadband"},
    KeySpec{"controller.deadband.a_m", "m", 1.0, Range::positive(), {}, "required in the map", "band of the mean a error"},
    KeySpec{"controller.deadband.e", "-", 1.0, Range::positive(), {}, "required in the map", "band of the mean e error"},

    KeySpec{"truth", "map", 1.0, {}, {}, "absent: the truth is the knowledge", "truth that differs from what the controller knows"},
    KeySpec{"truth.sigma_m2_per_kg", "m^2/kg", 1.0, bounds::kSigma_m2PerKg, {}, "the spacecraft's", "the true sigma where it differs from the controller's knowledge (campaigns)"},
    KeySpec{"truth.rho", "-", 1.0, kUnitRange, {}, "the spacecraft's", "true total reflectivity"},
    KeySpec{"truth.s", "-", 1.0, kUnitRange, {}, "the spacecraft's", "true specular fraction"},
    KeySpec{"truth.eps_front", "-", 1.0, kUnitRange, {}, "the spacecraft's", "true front emissivity"},
    KeySpec{"truth.eps_back", "-", 1.0, kUnitRange, {}, "the spacecraft's", "true back emissivity"},
    KeySpec{"truth.gravity", "map", 1.0, {}, {}, "the scenario's", "a true gravity block with the keys of `gravity`"},
    KeySpec{"truth.mu_m3_per_s2", "m^3/s^2", 1.0, bounds::kMu_m3ps2, {}, "the body's", "true mu (the field keeps its normalized coefficients)"},
    KeySpec{"truth.c20_scale", "-", 1.0, Range::closed(0.0, 10.0), 1.0, "1", "factor on the true C20 (spherical-harmonic truth only)"},
    KeySpec{"truth.c22_scale", "-", 1.0, Range::closed(0.0, 10.0), 1.0, "1", "factor on the true C22 and S22 (spherical-harmonic truth only)"},
    KeySpec{"truth.facets", "list", 1.0, {}, {}, "absent: the flat plate", "the spacecraft as 1 to 32 flat facets for the truth SRP force, each a map of the keys below (srp/facet_srp.hpp; docs/dynamics.md); the controller keeps its flat-plate knowledge"},
    KeySpec{"truth.facets.area_m2", "m^2", 1.0, bounds::kArea_m2, {}, "required", "area of the facet", "truth.facets.area"},
    KeySpec{"truth.facets.normal", "list", 1.0, {}, {}, "required", "outward normal of its front side in the panel frame (x: dn/dalpha, z: the panel normal; normalised)", "truth.facets.normal"},
    KeySpec{"truth.facets.rho", "-", 1.0, kUnitRange, {}, "required", "total reflectivity"},
    KeySpec{"truth.facets.s", "-", 1.0, kUnitRange, {}, "required", "specular fraction"},
    KeySpec{"truth.facets.eps_front", "-", 1.0, kUnitRange, {}, "required", "front emissivity"},
    KeySpec{"truth.facets.eps_back", "-", 1.0, kUnitRange, {}, "required", "back emissivity; eps_front + eps_back > 0"},
    KeySpec{"truth.facets.b_front", "-", 1.0, kUnitRange, 2.0 / 3.0, "2/3", "Lambertian coefficient of the front"},
    KeySpec{"truth.facets.b_back", "-", 1.0, kUnitRange, 2.0 / 3.0, "2/3", "Lambertian coefficient of the back"},
    KeySpec{"truth.facets.two_sided", "bool", 1.0, {}, {}, "false", "lit from behind too (the back's emissivity and B then face the Sun)"},
    KeySpec{"truth.mass_kg", "kg", 1.0, bounds::kMass_kg, {}, "required with facets", "spacecraft mass (the facets' force over it)", "truth.mass"},
    KeySpec{"truth.shadow", "choice", 1.0, {}, {}, "`none`", "the body's shadow on the SRP force: `none` (full sunlight everywhere, as the paper) or `sphere` (umbra and penumbra of a sphere with the Sun's finite disc; docs/dynamics.md) or `shape` (the polyhedron of a `polyhedron` truth gravity, the solar disc sampled by 256 rays)", "truth.shadow"},
    KeySpec{"truth.shadow_radius_m", "m", 1.0, Range::positive(), {}, "sphere: the body's mean radius", "radius of the shadowing sphere", "truth.shadowRadius"},
    KeySpec{"truth.body_light", "choice", 1.0, {}, {}, "`none`", "light from the body on the spacecraft (reflected sunlight and thermal emission; docs/dynamics.md): `none` (as the paper) or `point` (a sphere of the body's mean radius seen as a point source at its centre, closed forms) or `shape` (summed over the faces of the polyhedron of a `polyhedron` truth gravity)", "truth.bodyLight"},
    KeySpec{"truth.bond_albedo", "-", 1.0, kUnitRange, {}, "required with `body_light`", "Bond albedo A of the body (Bennu: 0.016)", "truth.bodyLightParams.bondAlbedo"},
    KeySpec{"truth.phase_law", "choice", 1.0, {}, {}, "`lambert`", "phase law of the reflected light of `point`: `lambert` (a Lambertian sphere) or `linear` (10^(-0.4 beta phase), scaled by its phase integral to the Bond albedo)"},
    KeySpec{"truth.phase_slope_mag_per_deg", "mag/deg", 180.0 / kPi, Range::closed(0.0, 0.1), {}, "required with `linear`", "beta of the linear phase law (asteroids: about 0.04)", "truth.bodyLightParams.phaseSlope"},
    KeySpec{"truth.thermal", "choice", 1.0, {}, {}, "`equilibrium`", "the body's thermal emission: `none`, `equilibrium` (each element re-emits at once what it absorbs, day side only: zero thermal inertia) or `isothermal` (one temperature over the whole surface: a fast rotator)"},

    KeySpec{"errors", "map", 1.0, {}, {}, "absent: none", "navigation and pointing errors the controller and the panel suffer"},
    KeySpec{"errors.seed", "-", 1.0, {}, {}, "0", "seed of the error draws (a non-negative 64-bit integer)"},
    KeySpec{"errors.navigation_position_sigma_m", "m", 1.0, Range::closed(0.0, 1e4), 0.0, "0", "white position error the controller sees, per axis and update"},
    KeySpec{"errors.navigation_velocity_sigma_mps", "m/s", 1.0, Range::closed(0.0, 10.0), 0.0, "0", "white velocity error, per axis and update"},
    KeySpec{"errors.navigation_position_bias_m", "m", 1.0, Range::closed(-1e4, 1e4), {}, "[0, 0, 0]", "constant position error (ACH axes)"},
    KeySpec{"errors.navigation_velocity_bias_mps", "m/s", 1.0, Range::closed(-10.0, 10.0), {}, "[0, 0, 0]", "constant velocity error (ACH axes)"},
    KeySpec{"errors.pointing_sigma_deg", "deg", kDegToRad, Range::closed(0.0, 90.0), 0.0, "0", "white pointing error of the flown panel normal, per axis and update"},
    KeySpec{"errors.pointing_bias_deg", "deg", kDegToRad, Range::closed(-90.0, 90.0), {}, "[0, 0, 0]", "constant small rotation of the flown panel normal (ACH axes)"},

    KeySpec{"navigation", "map", 1.0, {}, {}, "absent: none (the controller sees the truth, or `errors`)", "the onboard navigation filter the controller flies on: an EKF of position, velocity, SRP scale and an optional Gauss-Markov acceleration on optical landmark bearings and altimeter ranges (docs/navigation.md); excludes the navigation keys of `errors`"},
    KeySpec{"navigation.shape_file", "path", 1.0, {}, {}, "required", "shape model (km; OBJ, PDS .tab, count-header) the landmarks lie on and the altimeter ranges to, centred on its centroid"},
    KeySpec{"navigation.landmark_count", "-", 1.0, Range::closed(1.0, 100000.0), 50.0, "50", "landmarks: vertices spread evenly over the mesh's list (an integer, at most its vertices)", "navigation.landmarkCount"},
    KeySpec{"navigation.landmark_sigma_m", "m", 1.0, Range::closed(0.0, 100.0), 0.0, "0", "error of each catalogued landmark position, per body-fixed axis (knowledge)", "navigation.landmarkSigma"},
    KeySpec{"navigation.gravity_degree", "-", 1.0, Range::closed(0.0, kMaxGravityDegree), 0.0, "0 (point mass)", "degree of the filter's field: the `gravity` block's spherical-harmonic field to this degree, whatever `truth.gravity` says (an integer)", "navigation.gravityDegree"},
    KeySpec{"navigation.image_period_s", "s", 1.0, Range::closed(1.0, 864000.0), 3600.0, "3600", "one camera image at the first control tick at or after each multiple", "navigation.camera.imagePeriod"},
    KeySpec{"navigation.half_field_of_view_deg", "deg", kDegToRad, Range::closed(0.01, 89.9), 15.0, "15", "half-angle of the camera's field of view about the boresight (pointed at the body centre)", "navigation.camera.halfFieldOfView"},
    KeySpec{"navigation.max_landmarks_per_image", "-", 1.0, Range::closed(1.0, 1000.0), 20.0, "20", "at most this many bearings per image: the first visible ones of the catalogue (an integer)", "navigation.camera.maxLandmarksPerImage"},
    KeySpec{"navigation.bearing_sigma_rad", "rad", 1.0, Range{1e-9, 0.1, false, true}, 1e-4, "1e-4", "angular noise of a landmark bearing, per axis", "navigation.camera.bearingSigma"},
    KeySpec{"navigation.altimeter_period_s", "s", 1.0, Range::closed(0.0, 864000.0), 0.0, "0 (no altimeter)", "one laser range along the boresight at the first tick at or after each multiple", "navigation.altimeter.period"},
    KeySpec{"navigation.altimeter_sigma_m", "m", 1.0, Range{1e-6, 1000.0, false, true}, 1.0, "1", "range noise", "navigation.altimeter.sigma"},
    KeySpec{"navigation.acceleration_psd_m2ps3", "m^2/s^3", 1.0, Range::closed(0.0, 1e-6), 0.0, "0", "process noise: PSD of a white acceleration on the velocity, per axis", "navigation.accelerationPsd"},
    KeySpec{"navigation.srp_scale_psd_per_s", "1/s", 1.0, Range::closed(0.0, 1e-3), 0.0, "0", "process noise: PSD of the SRP scale's random walk", "navigation.srpScalePsd"},
    KeySpec{"navigation.gauss_markov_sigma_mps2", "m/s^2", 1.0, Range::closed(0.0, 1e-3), 0.0, "0 (no such state)", "stationary sigma per axis of the first-order Gauss-Markov unmodelled acceleration", "navigation.gaussMarkovSigma"},
    KeySpec{"navigation.gauss_markov_tau_s", "s", 1.0, Range::closed(1.0, 1e8), 0.0, "required with gauss_markov_sigma_mps2", "its correlation time", "navigation.gaussMarkovTau"},
    KeySpec{"navigation.gate_sigma", "-", 1.0, Range{1.0, 1e3, false, true}, 5.0, "5", "innovation gate: a measurement whose normalised innovation sqrt(y^T S^-1 y) exceeds it is rejected (counted)", "navigation.gate"},
    KeySpec{"navigation.divergence_position_sigma_m", "m", 1.0, Range::positive(), 1e4, "1e4", "the filter reports divergence when its position sigma (root of the trace) exceeds it", "navigation.divergencePositionSigma"},
    KeySpec{"navigation.step_s", "s", 1.0, Range::closed(1.0, 3600.0), 60.0, "60", "largest RK4 step of the filter's propagation", "navigation.maxStep"},
    KeySpec{"navigation.initial_position_sigma_m", "m", 1.0, Range::closed(0.0, 1e4), 100.0, "100", "initial sigma of the position estimate, per ACH axis", "navigation.initialSigma"},
    KeySpec{"navigation.initial_velocity_sigma_mps", "m/s", 1.0, Range::closed(0.0, 1.0), 1e-3, "1e-3", "initial sigma of the velocity estimate, per ACH axis"},
    KeySpec{"navigation.initial_srp_scale_sigma", "-", 1.0, Range::closed(0.0, 10.0), 0.2, "0.2", "initial sigma of the SRP scale estimate"},
    KeySpec{"navigation.initial_error", "choice", 1.0, {}, {}, "`draw`", "`draw` (the initial estimate error drawn from the initial sigmas with `seed`) or `given` (the three keys below)"},
    KeySpec{"navigation.initial_position_error_ach_m", "m", 1.0, Range::closed(-1e4, 1e4), {}, "given: [0, 0, 0]", "initial estimate minus truth, ACH axes"},
    KeySpec{"navigation.initial_velocity_error_ach_mps", "m/s", 1.0, Range::closed(-1.0, 1.0), {}, "given: [0, 0, 0]", "initial velocity estimate minus truth, ACH axes"},
    KeySpec{"navigation.initial_srp_scale", "-", 1.0, Range::closed(0.0, 10.0), 1.0, "given: 1", "initial SRP scale estimate (the truth's is the true sigma over the spacecraft's)"},
    KeySpec{"navigation.settle_day", "day", kSecondsPerDay, Range::closed(0.0, 1e4), 2.0, "2", "the summary's error statistics count from this time on", "navigation.settleTime"},
    KeySpec{"navigation.seed", "-", 1.0, {}, {}, "1", "seed of the measurement noise, the catalogue errors and the drawn initial error (a non-negative 64-bit integer)"},

    KeySpec{"integrator", "map", 1.0, {}, {}, "absent: the defaults below", "the integrator of the truth dynamics"},
    KeySpec{"integrator.method", "choice", 1.0, {}, {}, "`dp54`", "`dp54` (Dormand-Prince 5(4) written in srpgnc, no SUNDIALS), `erk_dp54` (the same pair through ARKODE ERKStep), `erk_verner65`, `erk_fehlberg78`, `cvode_adams` (CVODE Adams-Moulton, fixed point), `cvode_bdf` (CVODE BDF, Newton, dense), `rk4` (classical, fixed step); docs/runner.md's work-precision study chose the default"},
    KeySpec{"integrator.rtol", "-", 1.0, Range::closed(1e-14, 1e-3), 1e-10, "1e-10", "relative tolerance"},
    KeySpec{"integrator.atol_position_m", "m", 1.0, bounds::kAtol, 1e-7, "1e-7", "absolute tolerance of each position component"},
    KeySpec{"integrator.atol_velocity_mps", "m/s", 1.0, bounds::kAtol, 1e-12, "1e-12", "absolute tolerance of each velocity component"},
    KeySpec{"integrator.fixed_step_s", "s", 1.0, Range{1e-3, 86400.0, true, true}, {}, "rk4: required", "fixed step for `rk4`, `dp54` or an `erk_*` method (no error control); an error for CVODE", "integrator.fixedStep"},
    KeySpec{"integrator.max_steps", "-", 1.0, Range::closed(1.0, 1e8), 100000.0, "100000", "solver steps per output interval before a too-much-work failure (exit 3; an integer)"},
    KeySpec{"output", "map", 1.0, {}, {}, "absent: the defaults below", "what is written"},
    KeySpec{"output.cadence_s", "s", 1.0, Range::closed(1.0, 1e7), 600.0, "600", "trajectory.csv row spacing (plus the final state); at most 1e7 rows", "outputCadence"},
    KeySpec{"output.oem", "bool", 1.0, {}, {}, "false", "also write `trajectory.oem`, a CCSDS Orbit Ephemeris Message in EME2000, km and km/s (docs/outputs.md)"},
    KeySpec{"output.aem", "bool", 1.0, {}, {}, "false", "also write `attitude.aem`, a CCSDS Attitude Ephemeris Message of the flown panel frame relative to EME2000 (docs/outputs.md)"},
    KeySpec{"events", "map", 1.0, {}, {}, "absent: the defaults below", "when the run stops early"},
    KeySpec{"events.escape_radius_km", "km", kKm, bounds::kEscape_km, 10.0, "10", "escape when r exceeds it; above the initial radius", "events.escapeRadius"},
    KeySpec{"events.escape_on_positive_energy", "bool", 1.0, {}, {}, "true", "escape when the osculating two-body energy about the centre turns positive"},
    KeySpec{"events.impact_radius", "choice", 1.0, {}, {}, "`circumscribing`", "impact below the body's `circumscribing` radius or its `mean` radius; not below a spherical-harmonic field's reference radius", "events.impactRadius"},
};
// clang-format on

std::string markdownRange(const KeySpec& k) {
  if (!k.range) return "";
  const std::string text = k.range->describe();
  return ", " + text.substr(text.rfind("in ", 0) == 0 ? 3 : 0);
}

}  // namespace

std::span<const KeySpec> scenarioKeys() noexcept { return kKeys; }

const KeySpec& scenarioKey(std::string_view path) {
  for (const KeySpec& k : kKeys) {
    if (k.path == path) return k;
  }
  throw std::logic_error("scenario key '" + std::string(path) + "' is not in the key table (io/src/scenario_keys.cpp)");
}

const KeySpec* scenarioKeyOfMember(std::string_view field) noexcept {
  for (const KeySpec& k : kKeys) {
    if (!k.member.empty() && k.member == field) return &k;
  }
  return nullptr;
}

std::string_view leafKey(const KeySpec& spec) noexcept {
  const std::size_t dot = spec.path.rfind('.');
  return dot == std::string_view::npos ? spec.path : spec.path.substr(dot + 1);
}

double readNumber(YamlMap& map, const KeySpec& spec) {
  const std::string key(leafKey(spec));
  const Range range = spec.range.value_or(Range::any());
  const double v = spec.fallback ? map.optionalDouble(key, *spec.fallback, range) : map.requireDouble(key, range);
  return spec.toSi * v;
}

double readNumberOr(YamlMap& map, const KeySpec& spec, double current) {
  const std::string key(leafKey(spec));
  if (!map.has(key)) return current;
  return spec.toSi * map.requireDouble(key, spec.range.value_or(Range::any()));
}

int readInteger(YamlMap& map, const KeySpec& spec) {
  const std::string key(leafKey(spec));
  const Range range =
      spec.range.value_or(Range::closed(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
  const int lo = static_cast<int>(std::ceil(range.lo)), hi = static_cast<int>(std::floor(range.hi));
  if (!map.has(key) && spec.fallback) return static_cast<int>(*spec.fallback);
  return map.requireInt(key, lo, hi);
}

std::vector<double> readNumbers(YamlMap& map, const KeySpec& spec, std::size_t n) {
  std::vector<double> v = map.requireVector(std::string(leafKey(spec)), n, spec.range.value_or(Range::any()));
  for (double& x : v) x *= spec.toSi;
  return v;
}

std::string keyReferenceMarkdown() {
  std::string out = "| key | unit | required / default | meaning |\n| --- | --- | --- | --- |\n";
  for (const KeySpec& k : kKeys) {
    out += "| `" + std::string(k.path) + "` | " + std::string(k.unit) + " | " + std::string(k.presence) +
           markdownRange(k) + " | " + std::string(k.doc) + " |\n";
  }
  return out;
}

}  // namespace srpgnc::io
