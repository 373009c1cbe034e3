# A 1 km orbit in the body's orbital plane, close to Bennu's equator (obliquity 178 deg): unlike
# the terminator orbits of the paper, it passes behind the body once a revolution (27 h), where
# the truth SRP force fades through the penumbra and vanishes in the umbra (truth.shadow: sphere,
# docs/dynamics.md). summary.json's `shadow` block gives the time in the shadow and the number of
# passes; trajectory.csv's `sunlit` column the visible fraction of the solar disc. The orbit's
# plane holds the Sun line, so SRP pumps its eccentricity at the full force (about 0.15 a day
# here) and the Q-law, which plans with full sunlight and holds the orbit's own elements, cannot
# stop it within the 15 deg cone: the run ends with an impact after 3.9 days and 3 passes
# through the shadow (6.0 h in the shadow in all; measured with `srpgnc run` on this file). That
# is why the paper flies terminator orbits, which also never see the shadow.
name: equatorial_1km_shadow
description: "1 km orbit in Bennu's orbital plane through the body's shadow every revolution (umbra and penumbra of a sphere)"
body: ../bodies/bennu.yaml
epoch: "2025-01-01T00:00:00 TDB"
duration_day: 5
spacecraft:                     # Table 2 (OSIRIS-REx-like)
  sigma_m2_per_kg: 0.013513513513513514   # 1/74
  rho: 0.5
  s: 0.6666666666666666
  eps_front: 0.5
  eps_back: 0.5
  alpha_max_deg: 15
gravity:
  model: spherical_harmonics
  file: ../../data/bennu/bennu_radar_16x16.csv
  degree: 16
perturbations:
  solar_tide: true
  srp: true
reference:                      # the orbit itself: stationkeeping
  type: elements
  a_km: 1.0
  e: 0.001
  i_deg: 1
  omega_deg: 0
  raan_deg: 0
initial_state:                  # 1 km, near-circular, 1 deg from the ACH x-y plane (the body's orbital plane)
  type: elements
  orbit:
    type: elements
    a_km: 1.0
    e: 0.001
    i_deg: 1
    omega_deg: 0
    raan_deg: 0
    f_deg: 90
controller:
  stark_rescue: false           # the paper's law (the Stark rescue is on by default: docs/control.md)
  type: qlaw
  wp: 0
  w: [1, 1, 1, 1, 1]
  m: 3
  n: 4
  r: 2
  b: 0.01
  rp_min_km: 0.283
  element_origin: centre
control_period_s: 300
integrator:
  method: dp54
  rtol: 1.0e-10
  atol_position_m: 1.0e-7
  atol_velocity_mps: 1.0e-12
output:
  cadence_s: 300
events:
  escape_radius_km: 10
  escape_on_positive_energy: true
  impact_radius: circumscribing
truth:
  shadow: sphere                # radius: the body's mean radius (truth.shadow_radius_m)
