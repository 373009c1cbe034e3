# capture_8mmps with the Stark rescue on (docs/control.md; the paper's S2 file, the base, turns
# it off): the same 1000 insertion errors, so the two campaigns differ by the rescue alone.
# docs/capture.md compares them.
name: capture_8mmps_rescue
base: ../paper/s2_stationkeeping_qlaw.yaml
cases: 1000
seed: 1
keep_trajectories: none
overrides:
  controller: {stark_rescue: true}
dispersions:
  insertion:
    dv_magnitude_mmps: {distribution: fixed, value: 8}
    direction: isotropic
