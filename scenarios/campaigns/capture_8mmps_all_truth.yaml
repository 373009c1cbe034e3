# capture_8mmps with every truth model of docs/dynamics.md on: the box-wing spacecraft of
# capture_8mmps_box_wing.yaml, the body's shadow (a sphere of the mean radius) and the light from
# the body (a point source, Bennu's Bond albedo 0.016, day-side equilibrium emission), flown by
# the flat-plate controller; the same 1000 insertion errors as capture_8mmps. docs/capture.md.
name: capture_8mmps_all_truth
base: ../paper/s2_stationkeeping_qlaw.yaml
cases: 1000
seed: 1
keep_trajectories: none
overrides:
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
    shadow: sphere
    body_light: point
    bond_albedo: 0.016            # Bennu (docs/dynamics.md)
dispersions:
  insertion:
    dv_magnitude_mmps: {distribution: fixed, value: 8}
    direction: isotropic
