# S4 — orbit transfer A (1.5 km) -> B (1.0 km) with sigma = 1/31 m^2/kg (Hayabusa-like), other
# parameters as Table 2, Q-law gain. Reproduces Oguri & McMahon, "Orbit transfer", Figs. 11 and 12
# (right): completes in about 5 days; propagated for 20 days as Fig. 11.
name: s4_transfer_hayabusa
description: "Paper S4: transfer from frozen orbit A (1.5 km) to B (1.0 km), sigma = 1/31 (Figs. 11, 12 right)"
body: ../bodies/bennu.yaml
epoch: "2025-01-01T00:00:00 TDB"
duration_day: 20
spacecraft:                     # Table 2 (OSIRIS-REx-like)
  sigma_m2_per_kg: 0.03225806451612903    # 1/31 (Hayabusa-like)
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
reference:                      # Table 4, orbit B (target), Hayabusa parameters
  type: frozen_terminator
  a_km: 1.0
  e: 0.0419
initial_state:
  type: frozen_periapsis_plus_dv   # periapsis of orbit A, no impulse
  orbit:                        # Table 4, orbit A
    type: frozen_terminator
    a_km: 1.5
    e: 0.0342
  dv_ach_mps: [0.0, 0.0, 0.0]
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
  angle_derivative: paper       # literal Eq. 15 (d/dx of the angle distance = 1)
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
