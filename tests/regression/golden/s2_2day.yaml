# Golden run: the paper's S2 for 2 days with hourly output. Regenerate the golden CSV only with
# tools/regen_golden.sh and read the diff.
name: golden_s2_2day
description: "Golden-file run: S2 for 2 days, hourly output"
body: ../../../scenarios/bodies/bennu.yaml
epoch: "2025-01-01T00:00:00 TDB"
duration_day: 2
spacecraft:
  sigma_m2_per_kg: 0.013513513513513514
  rho: 0.5
  s: 0.6666666666666666
  eps_front: 0.5
  eps_back: 0.5
  alpha_max_deg: 15
gravity:
  model: spherical_harmonics
  file: ../../../data/bennu/bennu_radar_16x16.csv
  degree: 16
perturbations:
  solar_tide: true
  srp: true
reference:
  type: frozen_terminator
  a_km: 2.0
  e: 0.0707
initial_state:
  type: frozen_periapsis_plus_dv
  dv_ach_mps: [0.0, 0.005, 0.0]
controller:
  type: qlaw
  stark_rescue: false           # the paper's law
control_period_s: 300
output:
  cadence_s: 3600
