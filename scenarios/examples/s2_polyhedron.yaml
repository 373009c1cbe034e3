# S2 with the polyhedron gravity of the Bennu radar shape shipped in data/ (Nolan et al. 2013):
# the exact constant-density field, valid down to the surface, of which bennu_radar_16x16.csv is
# the degree-16 series. About 100x slower than the series (2692 faces and 4038 edges per
# evaluation: 9.2 s against 0.08 s for S2, with the same verdict: converged at 21.34 d).
name: s2_polyhedron
description: "S2 with the constant-density polyhedron of the Bennu radar shape (Werner & Scheeres) as the gravity model instead of its 16x16 series"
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
gravity:
  model: polyhedron
  shape_file: ../../data/bennu/101955bennu_nolan2013.tab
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
events:
  escape_radius_km: 10
  escape_on_positive_energy: true
  impact_radius: circumscribing
