"""srpgnc's flight controller inside a propagator of one's own (as one would inside Basilisk).

The user's dynamics: two-body gravity of Bennu plus the SRP acceleration of the commanded
attitude, held in ACH between control updates (zero-order hold, 300 s), integrated in the
inertial frame N with scipy's DOP853 when scipy is installed, else a fixed-step RK4 in numpy.
The same scenario (point-mass gravity, no solar tide) run by srpgnc.run is the check: the two
trajectories must agree to well under a metre after a day.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/controller_in_own_propagator.py [--rk4]
"""
import sys

import numpy as np
import yaml

import srpgnc

path = srpgnc.data_dir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml"
scenario = yaml.safe_load(path.read_text())
scenario.update(duration_day=1.0, gravity={"model": "point_mass"}, perturbations={"solar_tide": False, "srp": True})
controller = srpgnc.OrbitController(scenario, base_dir=path.parent)
mu, period = controller.mu, float(scenario["control_period_s"])


def srp_N(t, a_srp_ACH):
    return controller.sun_state(t)["dcm_ACH_N"].T @ a_srp_ACH  # held in ACH, which turns with the Sun line


def rhs(t, y, a_srp_ACH):
    r = y[:3]
    return np.concatenate([y[3:], -mu * r / np.linalg.norm(r) ** 3 + srp_N(t, a_srp_ACH)])


try:
    if "--rk4" in sys.argv:
        raise ImportError
    from scipy.integrate import solve_ivp

    def propagate(t0, y0, a_srp_ACH):
        sol = solve_ivp(rhs, (t0, t0 + period), y0, method="DOP853", rtol=1e-12, atol=1e-10, args=(a_srp_ACH,))
        return sol.y[:, -1]
    method = "scipy DOP853"
except ImportError:
    def propagate(t0, y0, a_srp_ACH, steps=10):
        h, y, t = period / steps, y0.copy(), t0
        for _ in range(steps):
            k1 = rhs(t, y, a_srp_ACH)
            k2 = rhs(t + h / 2, y + h / 2 * k1, a_srp_ACH)
            k3 = rhs(t + h / 2, y + h / 2 * k2, a_srp_ACH)
            k4 = rhs(t + h, y + h * k3, a_srp_ACH)
            y, t = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), t + h
        return y
    method = "numpy RK4, 30 s steps"

r0, v0 = controller.initial_state()
y, t = np.concatenate([r0, v0]), 0.0
duration = scenario["duration_day"] * 86400.0
while t < duration - 1e-6:
    command = controller.step(t, y[:3], y[3:])  # the flight software's call, once per control period
    y, t = propagate(t, y, command["a_srp_ACH_mps2"]), t + period

reference = srpgnc.run(scenario, base_dir=path.parent).trajectory
r_ACH = controller.sun_state(t)["dcm_ACH_N"] @ y[:3]
r_ref = np.array([reference[k][-1] for k in ("x_ACH_m", "y_ACH_m", "z_ACH_m")])
error = np.linalg.norm(r_ACH - r_ref)
print(f"{method}: after {t / 86400:.2f} d, |r - r_srpgnc| = {error:.3e} m (alpha = {np.degrees(command['alpha_rad']):.2f} deg, "
      f"V = {command['V']:.4f})")
sys.exit(0 if error < 0.1 else 1)
