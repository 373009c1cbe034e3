# The number a mission team would quote: S2's stationkeeping with realistic errors. Insertion
# error 5 mm/s 3-sigma per axis, navigation 1 m / 0.1 mm/s 1-sigma at each update, truth
# area-to-mass ratio +-5 % 3-sigma, pointing 0.5 deg 1-sigma at each update, and the truth field
# the measured 10x10 one (Scheeres et al. 2020) while the controller knows the shape-derived 16x16.
name: realistic
base: ../paper/s2_stationkeeping_qlaw.yaml
cases: 1000
seed: 2
dispersions:
  insertion:
    direction: per_axis
    dv_sigma_mmps: [1.6666666666666667, 1.6666666666666667, 1.6666666666666667]
  truth:
    sigma_scale: {distribution: normal, mean: 1.0, sigma: 0.016666666666666666}
    gravity: {model: spherical_harmonics, file: ../../data/bennu/bennu_measured_10x10.csv, degree: 10}
  navigation:
    position_sigma_m: 1.0
    velocity_sigma_mps: 1.0e-4
  pointing:
    sigma_deg: 0.5
