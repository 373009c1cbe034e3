#!/usr/bin/python3
"""The navigation filter's estimation error of a run with `navigation` (docs/navigation.md).

    /usr/bin/python3 tools/plot_navigation.py runs/s2_navigation

writes RUN/navigation_error.png: the position and velocity errors in ACH axes (estimate - truth)
with the filter's +-3 sigma bounds, the SRP scale estimate with its bounds, and the NEES of the
six position and velocity states against its 95 % chi-square(6) band of one run.
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_common import BadInput, exit_on_bad_input, read_trajectory, save  # noqa: E402


def main(run_dir):
    run = Path(run_dir)
    data = read_trajectory(str(run))
    if "nav_dx_ACH_m" not in data.dtype.names:
        raise BadInput(f"{run}/trajectory.csv has no navigation columns (a run without `navigation`)")
    col = {k: list(data[k]) for k in data.dtype.names if k.startswith("nav_") or k == "t_day"}
    t = col["t_day"]
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    for ax, kind, unit, scale in ((axes[0], "", "m", 1.0), (axes[1], "v", "mm/s", 1e3)):
        for axis, colour in zip("xyz", ("C0", "C1", "C2")):
            err = [scale * v for v in col[f"nav_d{kind}{axis}_ACH_{'mps' if kind else 'm'}"]]
            bound = [scale * v for v in col[f"nav_3sigma_{kind}{axis}_ACH_{'mps' if kind else 'm'}"]]
            ax.plot(t, err, colour, lw=0.7, label=f"{axis}")
            ax.plot(t, bound, colour, lw=0.5, ls="--")
            ax.plot(t, [-b for b in bound], colour, lw=0.5, ls="--")
        ax.set_ylabel(f"{'velocity' if kind else 'position'} error [{unit}]")
        ax.legend(loc="upper right", ncol=3, fontsize=8, title="ACH axis (dashed: +-3 sigma)", title_fontsize=8)
        bounds = sorted(abs(v) for v in col[f"nav_3sigma_{kind}x_ACH_{'mps' if kind else 'm'}"])
        ax.set_ylim(-3 * scale * bounds[len(bounds) // 2], 3 * scale * bounds[len(bounds) // 2])
    k, k3 = col["nav_srp_scale"], col["nav_3sigma_srp_scale"]
    axes[2].plot(t, k, "k", lw=0.8)
    axes[2].fill_between(t, [a - b for a, b in zip(k, k3)], [a + b for a, b in zip(k, k3)], color="0.8")
    axes[2].set_ylabel("SRP scale estimate [-]")
    axes[3].semilogy(t, [max(v, 1e-3) for v in col["nav_nees"]], "k", lw=0.5)
    for level in (1.24, 14.45):  # chi-square(6) 2.5 % and 97.5 % points
        axes[3].axhline(level, color="C3", lw=0.8, ls="--")
    axes[3].set_ylabel("NEES (6 states)")
    axes[3].set_xlabel("time [day]")
    fig.suptitle(f"{run.name}: navigation error against the filter's 3 sigma")
    fig.tight_layout()
    out = run / "navigation_error.png"
    save(fig, str(out))
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(exit_on_bad_input(lambda: main(sys.argv[1])))
