# S2 flown by the paper's flat-plate controller while the truth is a box-wing spacecraft
# modelled on OSIRIS-REx (docs/dynamics.md, "A box-wing OSIRIS-REx"): a bus and two solar arrays
# as facets fixed in the panel frame (z: the panel normal, towards the Sun; x: dn/dalpha).
# Dimensions: bus 2.44 x 2.44 x 3.15 m (NASA press kit; spaceflight101), the 3.15 m side along
# the Sun line (the high-gain antenna on the Sun-facing side, NASA SVS); span 6.2 m with the
# arrays deployed (NASA SVS), so each wing reaches 1.9 m beyond the bus; the wings' width is
# taken equal to the bus's, 2.4 m (assumed: no published figure), 9.12 m^2 for the two. Mass:
# chosen within the published dry (880 kg) to launch (2110 kg) range so that the Sun-facing
# area (9.12 + 5.95 m^2) over the mass is the paper's sigma = 1/74: the study then measures the
# facets' force directions and optics, not a plain area error. Optics: assumed, typical of the
# materials (no published values): arrays rho 0.25, s 0.8 (cover glass), emissivities 0.85 / 0.8;
# bus multilayer insulation rho 0.6, s 0.3, emissivity 0.6 outside and 0 inside (it re-emits
# from the outer face only).
name: s2_box_wing
description: "S2 with a box-wing OSIRIS-REx-like truth spacecraft (bus + two arrays), flown by the flat-plate controller"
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
events:
  escape_radius_km: 10
  escape_on_positive_energy: true
  impact_radius: circumscribing
truth:
  mass_kg: 1115.4464            # (9.12 + 5.9536) m^2 * 74 kg/m^2
  facets:
    - {area_m2: 9.12, normal: [0, 0, 1], rho: 0.25, s: 0.8, eps_front: 0.85, eps_back: 0.8, two_sided: true}  # arrays
    - {area_m2: 5.9536, normal: [0, 0, 1], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}    # bus, Sun side
    - {area_m2: 5.9536, normal: [0, 0, -1], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}   # bus, anti-Sun side
    - {area_m2: 7.686, normal: [1, 0, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}     # bus sides, 2.44 x 3.15
    - {area_m2: 7.686, normal: [-1, 0, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}
    - {area_m2: 7.686, normal: [0, 1, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}
    - {area_m2: 7.686, normal: [0, -1, 0], rho: 0.6, s: 0.3, eps_front: 0.6, eps_back: 0.0}
