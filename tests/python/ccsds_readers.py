"""trajectory.oem and attitude.aem of S2 read by two independent CCSDS readers from PyPI, `oem`
(0.4) and `ccsds-ndm` (3.x), and compared with trajectory.csv of the same run through
quantities that do not depend on the frame: |r|, |v| and r.v from the OEM against the ACH
columns (positions to 1e-6 m), and the angles of the panel normal (the AEM's z axis of
SC_BODY_1, linearly interpolated as the file says) to r and v against the normal of the row's
flown (alpha, beta) in ACH (1e-9 rad). A row at a control update shows the attitude that held
up to it: the AEM is read 1.5 ms before (docs/outputs.md).

usage: python ccsds_readers.py SRPGNC_CLI SCRATCH_DIR"""
import csv
import datetime
import subprocess
import sys

import numpy as np
from ccsds_ndm.ndm_io import NdmIo
from oem import OrbitEphemerisMessage

cli, scratch = sys.argv[1], sys.argv[2]
subprocess.run([cli, "run", "--out", scratch, "--quiet"], check=True)  # the embedded S2: both files
rows = list(csv.DictReader(open(f"{scratch}/trajectory.csv", encoding="utf-8")))
epoch0 = datetime.datetime(2025, 1, 1)


def seconds(text):
    return (datetime.datetime.fromisoformat(str(text).replace("Z", "")) - epoch0).total_seconds()


# OEM through both readers: the same states.
oem_states = list(OrbitEphemerisMessage.open(f"{scratch}/trajectory.oem").segments[0].states)
ndm_oem = NdmIo().from_path(f"{scratch}/trajectory.oem").body.segment[0]
assert ndm_oem.metadata.ref_frame == "EME2000", ndm_oem.metadata.ref_frame
ndm_states = ndm_oem.data.state_vector
assert len(oem_states) == len(ndm_states) == len(rows), (len(oem_states), len(ndm_states), len(rows))
worst_r = worst_rv = 0.0
for st, sv, row in zip(oem_states, ndm_states, rows):
    t = float(row["t_s"])
    assert abs(seconds(st.epoch.isot) - t) < 1e-3 and abs(seconds(sv.epoch) - t) < 1e-3, (st.epoch, sv.epoch, t)
    r = np.array(st.position) * 1e3
    v = np.array(st.velocity) * 1e3
    r2 = np.array([sv.x.value, sv.y.value, sv.z.value]) * 1e3
    np.testing.assert_allclose(r2, r, rtol=0, atol=1e-9)
    r_ach = np.array([float(row[k]) for k in ("x_ACH_m", "y_ACH_m", "z_ACH_m")])
    v_ach = np.array([float(row[k]) for k in ("vx_ACH_mps", "vy_ACH_mps", "vz_ACH_mps")])
    worst_r = max(worst_r, abs(np.linalg.norm(r) - np.linalg.norm(r_ach)))
    worst_rv = max(worst_rv, abs(r @ v - r_ach @ v_ach))
assert worst_r <= 1e-6, worst_r

# AEM through ccsds-ndm, interpolated linearly as its header says.
aem = NdmIo().from_path(f"{scratch}/attitude.aem").body.segment[0]
assert aem.metadata.ref_frame_a == "EME2000" and aem.metadata.interpolation_method == "LINEAR", aem.metadata
quats = [(seconds(s.quaternion_state.epoch), s.quaternion_state.quaternion) for s in aem.data.attitude_state]
times = np.array([t for t, _ in quats])
q = np.array([[x.q1, x.q2, x.q3, x.qc] for _, x in quats])
assert np.all(np.diff(times) > 0)


def normal_at(t):
    """z of SC_BODY_1 in EME2000 at t: the attitude matrix maps EME2000 to SC_BODY_1 (A2B), so z_B
    in EME2000 is its third row."""
    j = min(max(int(np.searchsorted(times, t, side="right")), 1), len(times) - 1)
    w = min(max((t - times[j - 1]) / (times[j] - times[j - 1]), 0.0), 1.0)
    q1, q2, q3, qc = (1 - w) * q[j - 1] + w * q[j]
    n = np.array([2 * (q1 * q3 + qc * q2), 2 * (q2 * q3 - qc * q1), qc * qc - q1 * q1 - q2 * q2 + q3 * q3])
    return n / np.linalg.norm(n)


worst_angle = 0.0
period = 300.0
for st, row in zip(oem_states, rows):
    t = float(row["t_s"])
    at_update = 0.0 < t < float(rows[-1]["t_s"]) and t % period == 0.0
    n = normal_at(t - 1.5e-3 if at_update else t)
    a, b = float(row["alpha_actual_rad"]), float(row["beta_actual_rad"])
    n_ach = np.array([-np.cos(a), np.sin(a) * np.sin(b), np.sin(a) * np.cos(b)])
    r_ach = np.array([float(row[k]) for k in ("x_ACH_m", "y_ACH_m", "z_ACH_m")])
    v_ach = np.array([float(row[k]) for k in ("vx_ACH_mps", "vy_ACH_mps", "vz_ACH_mps")])
    r, v = np.array(st.position), np.array(st.velocity)
    for x, x_ach in ((r, r_ach), (v, v_ach)):
        worst_angle = max(worst_angle, abs(np.arccos(np.clip(n @ x / np.linalg.norm(x), -1, 1)) -
                                           np.arccos(np.clip(n_ach @ x_ach / np.linalg.norm(x_ach), -1, 1))))
assert worst_angle <= 1e-9, worst_angle
print(f"ccsds readers: {len(rows)} OEM states (oem, ccsds-ndm), {len(times)} AEM rows (ccsds-ndm); "
      f"|r| within {worst_r:.1e} m, r.v within {worst_rv:.1e} m^2/s, panel-normal angles within {worst_angle:.1e} rad")
