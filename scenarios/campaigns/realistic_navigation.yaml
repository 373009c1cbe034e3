# realistic.yaml with the controller flying the onboard filter's estimate (docs/navigation.md)
# instead of the injected 1 m / 0.1 mm/s white navigation error: the base is S2 with the filter
# (scenarios/examples/s2_navigation.yaml; each case its own navigation seed: initial estimate
# error and measurement noise). The same insertion, SRP and pointing errors and the measured
# 10x10 truth field, while the filter, like the controller, knows the shape-derived field.
name: realistic_navigation
base: ../examples/s2_navigation.yaml
cases: 1000
seed: 2
dispersions:
  insertion:
    direction: per_axis
    dv_sigma_mmps: [1.6666666666666667, 1.6666666666666667, 1.6666666666666667]
  truth:
    sigma_scale: {distribution: normal, mean: 1.0, sigma: 0.016666666666666666}
    gravity: {model: spherical_harmonics, file: ../../data/bennu/bennu_measured_10x10.csv, degree: 10}
  pointing:
    sigma_deg: 0.5
