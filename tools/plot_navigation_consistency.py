#!/usr/bin/python3
"""Monte Carlo consistency of the navigation filter (docs/navigation.md): N one-day runs of
scenarios/examples/s2_navigation.yaml differing in the navigation seed (initial estimate error,
measurement noise), through the Python package; the run-mean NEES of each sampled step against
the 95 % band of chi-square(6N)/N, and the NIS of the step summed over the runs, per degree of
freedom, against the band of its degrees of freedom.

    PYTHONPATH=build/python /usr/bin/python3 tools/plot_navigation_consistency.py [N] [OUT.png]

(default 100 runs, docs/navigation_consistency.png). The bands use the Wilson-Hilferty form of
the chi-square quantiles.
"""
import pathlib
import sys

import matplotlib
import numpy as np
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import srpgnc  # noqa: E402

SOURCE = pathlib.Path(__file__).resolve().parents[1]
SCENARIO = SOURCE / "scenarios/examples/s2_navigation.yaml"


def chi2_mean_band(k):
    """The 2.5 % and 97.5 % points of chi-square(k)/k."""
    c = 2.0 / (9.0 * np.asarray(k, dtype=float))
    return [(1.0 - c + z * np.sqrt(c)) ** 3 for z in (-1.96, 1.96)]


def main(runs, out):
    base = yaml.safe_load(SCENARIO.read_text())
    base["duration_day"] = 1.0
    base["navigation"]["settle_day"] = 0.5
    nees, nis, dof, t = [], [], [], None
    for k in range(runs):
        base["navigation"]["seed"] = 1000 + k
        r = srpgnc.run(base, base_dir=SCENARIO.parent)
        traj = r.trajectory
        keep = traj["t_s"] >= 0.5 * 86400.0
        t = traj["t_s"][keep] / 86400.0
        nees.append(traj["nav_nees"][keep])
        nis.append(traj["nav_nis"][keep])
        dof.append(traj["nav_nis_dof"][keep])
    nees, nis, dof = np.array(nees), np.array(nis), np.array(dof)
    mean_nees = nees.mean(axis=0)
    lo, hi = (6.0 * b for b in chi2_mean_band(6 * runs))
    nis_per_dof = nis.sum(axis=0) / dof.sum(axis=0)
    nlo, nhi = chi2_mean_band(dof.sum(axis=0))
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    ax[0].plot(t, mean_nees, "k.-", lw=0.7, label=f"mean NEES of {runs} runs")
    ax[0].axhline(lo, color="C3", ls="--", lw=0.8, label="95 % band of chi-square(6N)/N")
    ax[0].axhline(hi, color="C3", ls="--", lw=0.8)
    ax[0].set_ylabel("NEES (6 states)")
    ax[0].legend(fontsize=8)
    ax[1].plot(t, nis_per_dof, "k.-", lw=0.7, label="NIS per degree of freedom, summed over the runs")
    ax[1].plot(t, nlo, "C3--", lw=0.8, label="95 % band of its degrees of freedom")
    ax[1].plot(t, nhi, "C3--", lw=0.8)
    ax[1].set_ylabel("NIS / dof")
    ax[1].set_xlabel("time [day]")
    ax[1].legend(fontsize=8)
    inside = np.mean((mean_nees >= lo) & (mean_nees <= hi))
    inside_nis = np.mean((nis_per_dof >= nlo) & (nis_per_dof <= nhi))
    fig.suptitle(f"navigation filter consistency, S2, {runs} runs: NEES in band at {100 * inside:.0f} % of steps, "
                 f"NIS at {100 * inside_nis:.0f} %", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}: mean NEES {mean_nees.mean():.3f} (band [{lo:.3f}, {hi:.3f}]), in band at "
          f"{100 * inside:.1f} % of {len(t)} steps; NIS in band at {100 * inside_nis:.1f} %")


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    main(n, sys.argv[2] if len(sys.argv) > 2 else str(SOURCE / "docs/navigation_consistency.png"))
