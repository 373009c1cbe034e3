# S2 — stationkeeping with the state-dependent (Q-law) gain.
# Reproduces Oguri & McMahon, "Stationkeeping control", Figs. 7, 8 (right) and 9 (right):
# +5 mm/s along +y_ACH at the reference periapsis, 35 days, Q-law gain of Table 3.
# docs/design.md §7: this case sits on a stability boundary. With the 16x16 field it converges with the
# exact angle derivative and the controller's elements about the body centre (the YAML default,
# chosen by the capture study in docs/control.md) and with the literal Eq. 15 derivative about the
# centre (s2_paper_centre.yaml); the literal derivative with the shifted origin converges only
# with point-mass gravity (s2_point_mass.yaml), not with the 16x16 field (s2_paper_shifted.yaml);
# see the other s2_* variants for the robust neighbours.
name: s2_stationkeeping_qlaw
description: "Paper S2: Q-law stationkeeping on the 2 km frozen terminator orbit, +5 mm/s insertion error (Figs. 7-9)"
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
