#!/usr/bin/env python3
"""Plots of a campaign folder (srpgnc campaign ... --out DIR): the capture map over the insertion
direction (azimuth / elevation in ACH, coloured by outcome), the convergence-time histogram and
CDF, and the outcome against each dispersed parameter. Writes DIR/capture_map.png,
DIR/convergence_time.png and DIR/outcome_vs_parameters.png.

usage: /usr/bin/python3 tools/plot_campaign.py DIR
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
from plot_common import BadInput, exit_on_bad_input, save  # noqa: E402

COLOURS = {"converged": "tab:green", "bound_not_converged": "tab:orange", "escape": "tab:red",
           "impact": "tab:purple", "numerical_failure": "black", "invalid_draw": "tab:gray"}
def number(text):
    """A cases.csv value as a float (NaN when empty or not a number)."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def varies(values):
    """True when the numbers differ by more than rounding (cases.csv writes the shortest form that
    reads back, so one fixed value can appear as 8 and 7.9999999999999991)."""
    finite = [v for v in values if math.isfinite(v)]
    if len(finite) < 2:
        return False
    lo, hi = min(finite), max(finite)
    return hi - lo > 1e-9 * max(1.0, abs(lo), abs(hi))


def read_cases(folder):
    """FOLDER/cases.csv, checked: at least one case, every row whole, the plotted numbers finite."""
    path = os.path.join(folder, "cases.csv")
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as ex:
        raise BadInput(f"{path}: {ex}") from None
    if not rows:
        raise BadInput(f"{path}: no cases")
    for line, r in enumerate(rows, start=2):
        if "outcome" not in r or None in r.values() or None in r:
            raise BadInput(f"{path}:{line}: a truncated row (not the header's columns)")
        for key in ("dv_azimuth_deg", "dv_elevation_deg", "t_converged_day"):
            text = r.get(key) or ""
            try:
                ok = text == "" or math.isfinite(float(text))
            except ValueError:
                ok = False
            if not ok:
                raise BadInput(f"{path}:{line}: {key} '{text}' is not a finite number")
    return rows


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder = sys.argv[1]
    rows = read_cases(folder)
    outcomes = [r["outcome"] for r in rows]
    # 1. Capture map.
    if "dv_azimuth_deg" in rows[0]:
        fig, ax = plt.subplots(figsize=(8, 4.2), constrained_layout=True)
        for name, colour in COLOURS.items():
            pts = [r for r in rows if r["outcome"] == name]
            if pts:
                ax.scatter([float(r["dv_azimuth_deg"]) for r in pts], [float(r["dv_elevation_deg"]) for r in pts], s=10,
                           c=colour, label=f"{name} ({len(pts)})")
        ax.set_xlabel("insertion error azimuth in ACH [deg] (0: +x, anti-Sun)")
        ax.set_ylabel("elevation [deg]")
        ax.set_xlim(-180, 180)
        ax.set_ylim(-90, 90)
        ax.legend(fontsize=8, loc="lower left")
        ax.set_title(f"{os.path.basename(os.path.normpath(folder))}: outcome by insertion direction")
        save(fig, os.path.join(folder, "capture_map.png"))
    # 2. Convergence time.
    times = sorted(float(r["t_converged_day"]) for r in rows if r["t_converged_day"])
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    if times:
        axes[0].hist(times, bins=30, color="tab:green")
        axes[1].plot(times, [(k + 1) / len(rows) for k in range(len(times))], color="tab:green")
    axes[0].set_xlabel("convergence time (window start) [d]")
    axes[0].set_ylabel("cases")
    axes[1].set_xlabel("convergence time [d]")
    axes[1].set_ylabel("fraction of all cases converged")
    axes[1].set_ylim(0, 1)
    axes[1].grid(alpha=0.3)
    fig.suptitle(f"{os.path.basename(os.path.normpath(folder))}: convergence time of the {len(times)} converged of {len(rows)} cases")
    save(fig, os.path.join(folder, "convergence_time.png"))
    # 3. Outcome against each dispersed parameter.
    # The drawn values are the columns between `case` and `outcome` (docs/campaigns.md).
    keys = list(rows[0].keys())
    drawn = keys[keys.index("case") + 1:keys.index("outcome")]
    params = [k for k in drawn if not k.startswith("dv_") or k == "dv_mmps"]
    params = [p for p in params if varies([number(r[p]) for r in rows])]
    if params:
        cols = min(3, len(params))
        nrow = math.ceil(len(params) / cols)
        fig, axes = plt.subplots(nrow, cols, figsize=(4 * cols, 2.8 * nrow), constrained_layout=True, squeeze=False)
        for ax, p in zip(axes.flat, params):
            for name, colour in COLOURS.items():
                xs = [number(r[p]) for r in rows if r["outcome"] == name and math.isfinite(number(r[p]))]
                if xs:
                    ax.scatter(xs, [list(COLOURS).index(name)] * len(xs), s=6, c=colour)
            ax.set_yticks(range(len(COLOURS)))
            ax.set_yticklabels(list(COLOURS), fontsize=7)
            ax.set_xlabel(p, fontsize=8)
            ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
            ax.tick_params(axis="x", labelsize=7)
        for ax in list(axes.flat)[len(params):]:
            ax.axis("off")
        fig.suptitle(f"{os.path.basename(os.path.normpath(folder))}: outcome against each dispersed parameter")
        save(fig, os.path.join(folder, "outcome_vs_parameters.png"))
    print(f"wrote the plots of {len(rows)} cases ({outcomes.count('converged')} converged) to {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(exit_on_bad_input(main))
