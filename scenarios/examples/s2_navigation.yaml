# S2 (scenarios/paper/s2_stationkeeping_qlaw.yaml) with the controller fed the estimate of the
# onboard navigation filter (docs/navigation.md) instead of the true state: an EKF of position,
# velocity and SRP scale on bearings to 100 landmarks of the radar shape (lit, facing the camera,
# not hidden; at most 20 an image, 1e-4 rad) and laser-altimeter ranges (0.5 m), from a 100 m /
# 1 mm/s / 20 % initial error drawn with the seed.
name: s2_navigation
description: "Paper S2 flown on the estimate of the onboard navigation filter (landmark bearings and altimeter ranges) instead of the true state"
body: ../bodies/bennu.yaml
epoch: "2025-01-01T00:00:00 TDB"
duration_day: 35
spacecraft:                     # Table 2 (OSIRIS-REx-like)
  sigma_m2_per_kg: 0.013513513513513514   # 1/74
  rho: 0.5
  s: 0.6666666666666666
  eps_front: 0.5                # Table 2 fixes only eps_f = eps_b (their ratio enters Eq. 2)
  eps_back: 0.5
  alpha_max_deg: 15
gravity:                        # Table 1: degree-16 field (computed from the radar shape)
  model: spherical_harmonics
  file: ../../data/bennu/bennu_radar_16x16.csv
  degree: 16
perturbations:
  solar_tide: true
  srp: true
reference:                      # Fig. 4: {2.0 km, 0.0707, pi/2, -pi/2, pi/2} about the shifted origin
  type: frozen_terminator
  a_km: 2.0
  e: 0.0707                     # the paper's tabulated value (Eq. 21 paper-matching form gives 0.07066)
initial_state:
  type: frozen_periapsis_plus_dv   # reference periapsis, then the insertion error
  dv_ach_mps: [0.0, 0.005, 0.0]
controller:                     # Table 3
  stark_rescue: false           # the paper's law (the Stark rescue is on by default: docs/control.md)
  type: qlaw
  wp: 0
  w: [1, 1, 1, 1, 1]
  m: 3
  n: 4
  r: 2
  b: 0.01
  rp_min_km: 0.283
  angle_derivative: exact       # sign(sin(x - x_r)): the exact gradient of the angle distance
  element_origin: centre        # elements about the body centre (docs/design.md §7 option)
control_period_s: 300
integrator:
  method: dp54
  rtol: 1.0e-10
  atol_position_m: 1.0e-7
  atol_velocity_mps: 1.0e-12
output:
  cadence_s: 600
  oem: true                     # trajectory.oem, CCSDS OEM in ICRF (docs/outputs.md)
  aem: true                     # attitude.aem, CCSDS AEM of the panel frame
events:
  escape_radius_km: 10
  escape_on_positive_energy: true
  impact_radius: circumscribing
navigation:                     # docs/navigation.md
  shape_file: ../../data/bennu/101955bennu_nolan2013.tab   # the radar shape the 16x16 field was computed from
  landmark_count: 100
  gravity_degree: 8             # the filter's field: the truth's to degree 8
  image_period_s: 1800          # an image every other control tick
  half_field_of_view_deg: 15
  max_landmarks_per_image: 20
  bearing_sigma_rad: 1.0e-4
  altimeter_period_s: 600
  altimeter_sigma_m: 0.5
  acceleration_psd_m2ps3: 1.0e-20
  step_s: 300                   # one RK4 step of the filter per control tick
  srp_scale_psd_per_s: 0
  initial_position_sigma_m: 100
  initial_velocity_sigma_mps: 1.0e-3
  initial_srp_scale_sigma: 0.2
  seed: 1
