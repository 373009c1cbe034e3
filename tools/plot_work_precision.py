#!/usr/bin/env python3
"""Work-precision plot of the integrators (docs/runner.md) from the CSV that
`build/bin/work_precision --csv FILE` writes: final-position error of S2's open-loop replay
against right-hand-side evaluations and against wall time, one line per method.

usage: /usr/bin/python3 tools/plot_work_precision.py docs/work_precision.csv docs/work_precision.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    rows = list(csv.DictReader(open(sys.argv[1], encoding="utf-8")))
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    for m in methods:
        pts = [r for r in rows if r["method"] == m]
        evals = [float(r["rhs_evals"]) for r in pts]
        wall = [float(r["wall_s"]) for r in pts]
        err = [max(float(r["error_m"]), 1e-10) for r in pts]
        axes[0].loglog(evals, err, "o-", label=m)
        axes[1].loglog(wall, err, "o-", label=m)
    for ax, xlabel in zip(axes, ["right-hand-side evaluations", "wall time [s]"]):
        ax.set_xlabel(xlabel)
        ax.set_ylabel("final position error [m]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_title("S2, 35 d, open-loop replay of its commands")
    axes[1].legend(fontsize=8)
    fig.savefig(sys.argv[2], dpi=110)
    print(f"wrote {sys.argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
