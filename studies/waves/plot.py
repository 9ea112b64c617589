"""Plot of the waves study (matplotlib): power over 100 s with distributed and hub sampling, waves along and
across the current, and the hub/distributed ratio of the standard deviations against the peak period.
Writes results/waves_rm1.png."""
import csv
import os
import sys

try:
    import matplotlib
except ImportError:  # one clear line instead of a traceback; run.sh then exits non-zero
    sys.exit("waves: plot skipped: no matplotlib; install it with `apt-get install python3-matplotlib`")

matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

rows = list(csv.DictReader(open(os.path.join(RESULTS, "power_100s.csv"))))
t = [float(r["time_s"]) for r in rows]
sweep = list(csv.reader(open(os.path.join(RESULTS, "tp_sweep.csv"))))[1:]

fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
for a, d, title in ((ax[0], "dir0", "waves along the current (0°)"), (ax[1], "dir90", "waves across the current (90°)")):
    a.plot(t, [float(r[d + "_distributed"]) / 1e3 for r in rows], label="distributed (every node and element)", lw=1.0)
    a.plot(t, [float(r[d + "_hub"]) / 1e3 for r in rows], label="hub (one point for the disc)", lw=1.0, ls="--")
    a.set_xlabel("time (s)")
    a.set_ylabel("power (kW)")
    a.set_title(f"RM1, JONSWAP Hs 2 m, Tp 7 s, {title}", fontsize=9)
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
tp = [float(r[0]) for r in sweep]
ax[2].plot(tp, [float(r[6]) for r in sweep], "o-", label="power")
ax[2].plot(tp, [float(r[9]) for r in sweep], "s--", label="thrust")
ax[2].axhline(1.0, color="k", lw=0.5)
ax[2].set_xlabel("peak period Tp (s)")
ax[2].set_ylabel("std hub / std distributed")
ax[2].set_title("axial waves: hub against distributed sampling", fontsize=9)
ax[2].legend(fontsize=8)
ax[2].grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(RESULTS, "waves_rm1.png"), dpi=120)
