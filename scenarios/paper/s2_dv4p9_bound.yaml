# S2 variant — +4.9 mm/s: away from the stability boundary of docs/design.md §7 the Q-law controller
# keeps the spacecraft bound and converges whatever the two ambiguity options; this file uses the
# exact angle-distance derivative and the shifted origin (the variant that escapes at +5.1 mm/s).
name: s2_dv4p9_bound
description: "S2 variant: +4.9 mm/s, exact angle derivative, shifted origin: stays bound"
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
  dv_ach_mps: [0.0, 0.0049, 0.0]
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
  angle_derivative: exact       # sign(sin(x - x_r))
  element_origin: shifted
control_period_s: 300
integrator:
  method: dp54
  rtol: 1.0e-10
  atol_position_m: 1.0e-7
  atol_velocity_mps: 1.0e-12
output:
  cadence_s: 600
events:
  escape_radius_km: 10
  escape_on_positive_energy: true
  impact_radius: circumscribing
