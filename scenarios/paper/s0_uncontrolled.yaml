# S0 — no control: the spacecraft flies Sun-facing (alpha = 0).
# Reproduces Oguri & McMahon, "Stationkeeping control", Fig. 5: with the +5 mm/s insertion error
# the spacecraft escapes in about 8 days (docs/design.md §7: osculating energy turns positive at
# about 8.1 d). V is still computed (Q-law, Table 3) for the record.
name: s0_uncontrolled
description: "Paper S0: uncontrolled (Sun-facing), +5 mm/s insertion error: escapes in about 8 days (Fig. 5)"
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
controller:
  type: none                    # Sun-facing; V and chi reported with the Table 3 Q-law gain
  element_origin: centre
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
