#!/usr/bin/env python3
"""Plots of one srpgnc run in the style of the paper's figures.

usage: /usr/bin/python3 tools/plot_run.py RUN_DIR

Reads RUN_DIR/trajectory.csv and RUN_DIR/summary.json (written by `srpgnc run`) and writes
  trajectory_ach.png   trajectory in ACH: three projections and 3-D, the body to scale (Figs. 5-7, 10-11)
  elements.png         osculating a, e, i, omega, raan with the reference values (Fig. 8)
  attitude.png         pitch alpha and clock beta in degrees (Fig. 9)
  a_e_contours.png     the a-e path over contours of V (Fig. 12)
Uses only Debian's python3-matplotlib and python3-numpy.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import BadInput, exit_on_bad_input, read_trajectory, save  # noqa: E402


def load(run_dir):
    data = read_trajectory(run_dir)
    with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    return data, summary


def sphere(ax, radius_km):
    u, v = np.mgrid[0:2 * np.pi:30j, 0:np.pi:15j]
    ax.plot_surface(radius_km * np.cos(u) * np.sin(v), radius_km * np.sin(u) * np.sin(v), radius_km * np.cos(v),
                    color="0.5", alpha=0.6, linewidth=0)


def plot_trajectory(data, summary, out):
    x, y, z = data["x_ACH_m"] / 1e3, data["y_ACH_m"] / 1e3, data["z_ACH_m"] / 1e3
    radius = summary["impact_radius_m"] / 1e3
    fig = plt.figure(figsize=(12, 10))
    for k, (u, v, lu, lv) in enumerate([(x, y, "x", "y"), (x, z, "x", "z"), (y, z, "y", "z")]):
        ax = fig.add_subplot(2, 2, k + 1)
        ax.plot(u, v, lw=0.6)
        ax.plot(u[0], v[0], "go", label="start")
        ax.plot(u[-1], v[-1], "rs", label="end")
        ax.add_patch(plt.Circle((0, 0), radius, color="0.5"))
        ax.set_xlabel(f"{lu}_ACH [km]")
        ax.set_ylabel(f"{lv}_ACH [km]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        if k == 0:
            ax.legend(loc="best", fontsize=8)
    ax = fig.add_subplot(2, 2, 4, projection="3d")
    ax.plot(x, y, z, lw=0.6)
    sphere(ax, radius)
    # Equal scales on a cube: the orbit's true shape, and the x axis (often the narrowest extent)
    # as long as the others, so that its tick labels do not overlap; few ticks per axis.
    span = max(np.ptp(x), np.ptp(y), np.ptp(z), 2 * radius)
    for set_lim, v in ((ax.set_xlim, x), (ax.set_ylim, y), (ax.set_zlim, z)):
        mid = 0.5 * (np.max(v) + np.min(v))
        set_lim(mid - 0.5 * span, mid + 0.5 * span)
    ax.set_box_aspect((1, 1, 1))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    ax.tick_params(labelsize=8)
    ax.set_xlabel("x_ACH [km] (anti-Sun)", labelpad=6)
    ax.set_ylabel("y_ACH [km]", labelpad=6)
    ax.set_zlabel("z_ACH [km]", labelpad=6)
    fig.suptitle(f"{summary['scenario']}: trajectory in ACH (Sun along -x), body sphere r = {radius:.3f} km")
    fig.tight_layout()
    save(fig, out)


def plot_elements(data, summary, out):
    t = data["t_day"]
    ref = summary["reference"]
    rows = [("a_m", "a [km]", ref["a_m"] / 1e3, 1e-3), ("e", "e [-]", ref["e"], 1.0),
            ("i_rad", "i [rad]", ref["i_rad"], 1.0), ("omega_rad", "omega [rad]", ref["omega_rad"], 1.0),
            ("raan_rad", "raan [rad]", ref["raan_rad"], 1.0)]
    fig, axes = plt.subplots(len(rows), 1, figsize=(10, 11), sharex=True)
    for ax, (col, label, refval, scale) in zip(axes, rows):
        ax.plot(t, data[col] * scale, lw=0.6, label="osculating")
        ax.axhline(refval, color="r", ls="--", lw=1, label="reference")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [day]")
    conv = summary.get("t_converged_day")
    if conv is not None:
        for ax in axes:
            ax.axvline(conv, color="g", ls=":", lw=1, label=f"convergence window start ({conv:.2f} d)")
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle(f"{summary['scenario']}: osculating elements about the controller origin (Fig. 8 style)")
    fig.tight_layout()
    save(fig, out)


def plot_attitude(data, summary, out):
    t = data["t_day"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    axes[0].plot(t, np.degrees(data["alpha_rad"]), lw=0.6, label="alpha (command in force at the row)")
    axes[0].axhline(summary["config"]["alpha_max_deg"], color="r", ls="--", lw=1, label="alpha_max")
    axes[0].set_ylabel("alpha [deg]")
    axes[0].legend(loc="best", fontsize=8)
    axes[1].plot(t, np.degrees(data["beta_rad"]), ".", ms=1.5, label="beta")
    axes[1].set_ylabel("beta [deg]")
    axes[1].set_ylim(-180, 180)
    axes[1].set_yticks([-180, -90, 0, 90, 180])
    axes[1].set_xlabel("time [day]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"{summary['scenario']}: attitude command (Fig. 9 style)")
    fig.tight_layout()
    save(fig, out)


def qlaw_v_ae(a, e, summary, mu):
    """V of Eqs. 10-11 over (a, e) with i, omega, raan at the reference (their terms vanish),
    Table 3 weights, g0 at the epoch: an independent evaluation for the contour background."""
    ref = summary["reference"]
    g0 = summary["g0_epoch_mps2"]
    ar, er = ref["a_m"], ref["e"]
    adot = 2 * g0 * np.sqrt(a ** 3 * (1 + e) / (mu * (1 - e)))
    edot = 2 * g0 * np.sqrt(a * (1 - e ** 2) / mu)
    sa = (1 + ((a - ar) / (3 * ar)) ** 4) ** 0.5
    return 0.5 * (sa * ((a - ar) / adot) ** 2 + ((e - er) / edot) ** 2)


def plot_ae(data, summary, out):
    mu = summary.get("mu_m3ps2", 4.0)
    a = data["a_m"]
    e = data["e"]
    ref = summary["reference"]
    amin, amax = min(a.min(), ref["a_m"]) * 0.95, max(a.max(), ref["a_m"]) * 1.05
    emin, emax = max(0.001, min(e.min(), ref["e"]) * 0.9), min(0.95, max(e.max(), ref["e"]) * 1.1)
    A, E = np.meshgrid(np.linspace(amin, amax, 200), np.linspace(emin, emax, 200))
    fig, ax = plt.subplots(figsize=(9, 7))
    if summary["config"]["controller"] == "constant":
        V = 0.5 * (((A - ref["a_m"]) / 1e3) ** 2 + (E - ref["e"]) ** 2)
        label = "log10 V [-] (K = I5, a in km; i, omega, raan at reference)"
    else:
        V = qlaw_v_ae(A, E, summary, mu)
        label = "log10 V, V in s^2 (Q-law, Table 3; i, omega, raan at reference)"
    cs = ax.contourf(A / 1e3, E, np.log10(np.maximum(V, 1e-30)), levels=30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label=label)
    ax.plot(a / 1e3, e, "w-", lw=0.5)
    ax.plot(a[0] / 1e3, e[0], "go", label="start")
    ax.plot(ref["a_m"] / 1e3, ref["e"], "r*", ms=12, label="target")
    ax.set_xlabel("a [km]")
    ax.set_ylabel("e [-]")
    ax.legend(loc="best")
    ax.set_title(f"{summary['scenario']}: a-e path over contours of V (Fig. 12 style)")
    fig.tight_layout()
    save(fig, out)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run_dir = argv[1]
    try:
        data, summary = load(run_dir)
    except (OSError, ValueError) as ex:
        raise BadInput(f"cannot read {run_dir}: {ex}") from None
    outputs = {
        "trajectory_ach.png": plot_trajectory,
        "elements.png": plot_elements,
        "attitude.png": plot_attitude,
        "a_e_contours.png": plot_ae,
    }
    for name, fn in outputs.items():
        fn(data, summary, os.path.join(run_dir, name))
        print(f"wrote {os.path.join(run_dir, name)}")
    return 0


if __name__ == "__main__":
    sys.exit(exit_on_bad_input(lambda: main(sys.argv)))
