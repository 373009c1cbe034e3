#!/usr/bin/env python3
"""How much orbital energy SRP can take out per orbit inside the cone, against what each case of a
capture campaign has to lose (docs/capture.md, "Why 15 deg cannot catch them all").

For the initial osculating orbit of each case (about the body centre, two-body, ACH axes), the
best energy removal per orbit is W = integral over one period of min over the cone of
v . a_srp(alpha, beta) dt (each point steered for dE/dt alone, the escape guard's command), and
the excess is dE = E0 - E_ref (E_ref: the energy about the centre of S2's reference periapsis
state without the insertion error, where every case starts). W is taken on a 25 x 72
(alpha, beta) grid at 360 mean anomalies.

    PYTHONPATH=build/python /usr/bin/python3 apps/studies/energy_budget.py runs/capture/cases.csv [alpha_max_deg ...]
"""
import csv
import sys

import numpy as np
import yaml

import srpgnc
from srp_authority import cone_accelerations, orbit_velocities

cases_csv = sys.argv[1]
alpha_maxes = [float(a) for a in sys.argv[2:]] or [15.0]
s2 = srpgnc.data_dir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml"
doc = yaml.safe_load(s2.read_text())
sc = doc["spacecraft"]
controller = srpgnc.OrbitController(s2)
mu = controller.mu
d = controller.sun_state(0.0)["d_m"]
r0_N, v0_N = controller.initial_state()
dcm = controller.sun_state(0.0)["dcm_ACH_N"]
r0 = dcm @ r0_N
v0_nominal = dcm @ v0_N - np.array([0.0, 0.005, 0.0])  # S2's +5 mm/s removed: the reference periapsis speed
e_ref = 0.5 * v0_nominal @ v0_nominal - mu / np.linalg.norm(r0)

with open(cases_csv) as f:
    rows = list(csv.DictReader(f))


def removal_per_orbit(r, v, acc):
    """Orbit-average best dE/dt over the attitudes `acc` (K, 3) times the period, and the period."""
    el = srpgnc.elements_from_cartesian(np.concatenate([r, v]), mu)
    a, e = el[0], el[1]
    if a <= 0 or e >= 1:
        return np.nan, np.nan
    period = 2 * np.pi * np.sqrt(a ** 3 / mu)
    rates = orbit_velocities(a, e, el[2], el[3], el[4], mu) @ acc.T  # (360, K): dE/dt for every attitude
    return rates.min(axis=1).mean() * period, period


print(f"{'alpha_max':>9} {'outcome':>20} {'cases':>6} {'median dE':>10} {'median W/orbit':>15} {'median dE/|W|':>14} "
      f"{'period [d]':>10}")
for alpha_max in alpha_maxes:
    acc = cone_accelerations(sc, d, alpha_max, 25, 72)
    groups = {}
    for row in rows:
        dv = np.array([float(row[k]) for k in ("dv_x_mmps", "dv_y_mmps", "dv_z_mmps")]) * 1e-3
        v = v0_nominal + dv
        e0 = 0.5 * v @ v - mu / np.linalg.norm(r0)
        w, period = removal_per_orbit(r0, v, acc)
        groups.setdefault(row["outcome"], []).append((e0 - e_ref, w, period))
    for outcome, values in sorted(groups.items()):
        de, w, period = np.array(values).T
        print(f"{alpha_max:9.0f} {outcome:>20} {len(de):6d} {np.median(de):10.2e} {np.nanmedian(w):15.2e} "
              f"{np.nanmedian(de / np.abs(w)):14.2f} {np.nanmedian(period) / 86400:10.2f}")
