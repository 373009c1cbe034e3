"""The paper's Fig. 8 for S2 from Python: the element errors of Q-law stationkeeping on the
2 km frozen terminator orbit, about the reference orbit's own origin.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig8_s2.py [OUT.png]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import srpgnc

result = srpgnc.run(srpgnc.data_dir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml")
tr, s = result.trajectory, result.summary
t, ref = tr["t_day"], s["reference"]  # *_ref columns: osculating elements about the reference origin
wrap = lambda x: np.angle(np.exp(1j * x))  # angle errors in (-pi, pi]
panels = [("a - a_r [m]", tr["a_ref_m"] - ref["a_m"]), ("e - e_r", tr["e_ref"] - ref["e"]),
          ("i - i_r [deg]", np.degrees(wrap(tr["i_ref_rad"] - ref["i_rad"]))),
          ("omega - omega_r [deg]", np.degrees(wrap(tr["omega_ref_rad"] - ref["omega_rad"]))),
          ("raan - raan_r [deg]", np.degrees(wrap(tr["raan_ref_rad"] - ref["raan_rad"])))]
fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(6.5, 8))
for ax, (label, y) in zip(axes, panels):
    ax.plot(t, y, lw=0.8)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_ylabel(label, fontsize=8)
    if s["converged"]:
        ax.axvline(s["t_converged_day"], color="tab:green", ls="--", lw=0.8)
axes[-1].set_xlabel("time [day]")
axes[0].set_title(f"S2 (Fig. 8): converged {s['converged']} at {s['t_converged_day']:.2f} d", fontsize=9)
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "fig8_s2.png"
fig.savefig(out, dpi=120)
print(f"wrote {out}: converged={s['converged']}, t_converged_day={s['t_converged_day']:.2f}")
