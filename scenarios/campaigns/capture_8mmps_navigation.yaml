# capture_8mmps.yaml flown on the onboard navigation filter's estimate (docs/navigation.md): the
# base is S2 with the filter (scenarios/examples/s2_navigation.yaml); each case draws its own
# 8 mm/s isotropic insertion error, its navigation seed (its initial estimate error from the
# initial sigmas, its measurement noise), and a bearing noise between 0.5e-4 and 2e-4 rad.
name: capture_8mmps_navigation
base: ../examples/s2_navigation.yaml
cases: 1000
seed: 1
keep_trajectories: none
dispersions:
  insertion:
    dv_magnitude_mmps: {distribution: fixed, value: 8}
    direction: isotropic
  navigation_filter:
    bearing_sigma_rad: {distribution: uniform, lo: 0.5e-4, hi: 2.0e-4}
