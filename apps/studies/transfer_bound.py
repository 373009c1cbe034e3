#!/usr/bin/env python3
"""The fastest an SRP transfer between two frozen terminator orbits can lower (or raise) the
energy, as a bound on the transfer time (docs/capture.md, "Transfer times").

Along a family of terminator orbits between a_start and a_end (e interpolated, the frozen
orientation i = 90 deg, omega = -90 deg, raan = 90 deg in ACH), the best dE/dt at each point is
min (or max) over the cone of v . a_srp(alpha, beta); its orbit average is the fastest the
energy can move there. The time to go from E(a_start) to E(a_end) at that rate is a lower bound
on any SRP transfer (it ignores that the other elements must be steered too).

    PYTHONPATH=build/python /usr/bin/python3 apps/studies/transfer_bound.py SCENARIO.yaml A_START_KM E_START
"""
import sys

import numpy as np
import yaml

import srpgnc
from srp_authority import cone_accelerations, orbit_velocities

path, a_start, e_start = sys.argv[1], float(sys.argv[2]) * 1e3, float(sys.argv[3])
doc = yaml.safe_load(open(path))
sc = doc["spacecraft"]
controller = srpgnc.OrbitController(path)
mu, d = controller.mu, controller.sun_state(0.0)["d_m"]
ref = controller.reference
a_end, e_end = ref["a_m"], ref["e"]
acc = cone_accelerations(sc, d, sc["alpha_max_deg"], 31, 96)
sign = 1.0 if a_end > a_start else -1.0  # raise or lower the energy
# To within the convergence criterion's 50 m of the target (the window can open there).
a_stop = a_end - sign * 50.0
time, n = 0.0, 200
a_grid = np.linspace(a_start, a_stop, n + 1)
for k in range(n):
    a = 0.5 * (a_grid[k] + a_grid[k + 1])
    e = e_start + (e_end - e_start) * (a - a_start) / (a_end - a_start)
    v = orbit_velocities(a, e, np.pi / 2, -np.pi / 2, np.pi / 2, mu)  # the frozen terminator orientation
    rate = (sign * (v @ acc.T)).max(axis=1).mean()  # the best orbit-average dE/dt in the wanted direction
    dE = abs(-mu / (2 * a_grid[k + 1]) + mu / (2 * a_grid[k]))
    time += dE / rate
print(f"{path}: a {a_start / 1e3:.3f} -> {a_stop / 1e3:.3f} km (50 m from the target): the energy cannot get there "
      f"in less than {time / 86400:.2f} d")
