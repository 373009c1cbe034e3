# The capture region of the stationkeeping controller: S2's base (16x16 field, tide, optical SRP,
# Q-law, 35 days) with its +5 mm/s insertion error replaced by 8 mm/s in isotropic directions.
# docs/capture.md reports the results; `srpgnc campaign` runs it (about a minute on 2 cores).
name: capture_8mmps
base: ../paper/s2_stationkeeping_qlaw.yaml
cases: 1000
seed: 1
keep_trajectories: none
dispersions:
  insertion:
    dv_magnitude_mmps: {distribution: fixed, value: 8}
    direction: isotropic
