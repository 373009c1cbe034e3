# capture_8mmps with the Stark rescue and the Q-law's eccentricity weight doubled,
# w = [1, 2, 1, 1, 1]: the best recovery after the rescue measured (docs/capture.md, "Stark
# rescue"); the same 1000 insertion errors as capture_8mmps.
name: capture_8mmps_rescue_weighted
base: ../paper/s2_stationkeeping_qlaw.yaml
cases: 1000
seed: 1
keep_trajectories: none
overrides:
  controller: {stark_rescue: true, w: [1, 2, 1, 1, 1]}
dispersions:
  insertion:
    dv_magnitude_mmps: {distribution: fixed, value: 8}
    direction: isotropic
