"""Plots of the thesis-reproduction study (matplotlib), from the CSV files summarize.py and run.sh wrote:
results/table5.png (Table 5 / Figure 12), geometry.png (the fitted blade), yaw.png (§4.1.1.2),
transients.png (§4.1.2) and waves.png (§4.1.3, Table 6)."""
import csv
import json
import os
import sys

try:
    import matplotlib
except ImportError:  # one clear line instead of a traceback; run.sh then exits non-zero
    sys.exit("thesis-reproduction: plot skipped: no matplotlib; install it with `apt-get install python3-matplotlib`")

matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")


def read(*path):
    with open(os.path.join(RESULTS, *path), newline="") as f:
        return list(csv.DictReader(f))


def col(rows, name):
    return [float(r[name]) for r in rows]


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, name), dpi=110)
    plt.close(fig)


# Table 5 / Figure 12: the thesis' rows against hydrobem's curve on the fitted rotor.
t5 = read("table5.csv")
fine = read("steady", "fine.csv")
fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for ax, k, label in zip(axes, ("cp", "ct", "cq"), ("Cp", "Ct", "Cq = Q/(½ρAU²R)")):
    ax.plot(col(fine, "tsr"), col(fine, k), "-", label="hydrobem, blades/snmrec-3m.json")
    ax.plot(col(t5, "tsr"), col(t5, f"{k}_thesis"), "o", ms=4, mfc="none", label="thesis Table 5")
    ax.set_xlabel("TSR")
    ax.set_ylabel(label)
    ax.grid(alpha=0.3)
axes[0].set_ylim(-0.05, 0.5)
axes[0].legend(fontsize=8)
fig.suptitle("3 m rotor at 1.6 m/s: Table 5 of the thesis and the fitted rotor")
save(fig, "table5.png")

# The fitted blade.
g = read("geometry.csv")
start = read("fit", "schmitz_start.csv")
r, r0 = col(g, "r_over_R"), col(start, "r_over_R")
fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
axes[0].plot(r, col(g, "chord_m"), "o-", ms=3, label="fitted (blades/snmrec-3m.json)")
axes[0].plot(r0, col(start, "chord_m"), "--", label="Glauert's optimum at TSR 4.1 (the fit's start)")
axes[0].set_ylabel("chord (m)")
axes[0].legend(fontsize=7)
axes[1].plot(r, col(g, "twist_deg"), "o-", ms=3)
axes[1].plot(r0, col(start, "twist_deg"), "--")
axes[1].set_ylabel("twist (deg), at pitch 0")
axes[2].plot(r, col(g, "local_solidity"), "o-", ms=3)
axes[2].plot(r0, col(start, "local_solidity"), "--")
axes[2].set_ylabel("local solidity B c / (2π r)")
for ax in axes:
    ax.set_xlabel("r/R")
    ax.grid(alpha=0.3)
fig.suptitle("blades/snmrec-3m.json: fitted to Table 5 (NACA 4412 → 4421 from root to tip)")
save(fig, "geometry.png")

# Off-axis flow.
y = read("yaw.csv")
yaw = col(y, "yaw_deg")
runs = [("steady_pitt-peters", "steady, Pitt–Peters", "C0-"), ("steady_glauert", "steady, Glauert K = 1", "C1-"),
        ("simulate_pitt-peters_normal", "simulate, Pitt–Peters", "C0o"),
        ("simulate_glauert_normal", "simulate, Glauert", "C1o"),
        ("simulate_glauert_total", "simulate, Glauert, total-speed momentum (thesis)", "C2s-")]
fig, axes = plt.subplots(1, 2, figsize=(11, 4))
for key, label, style in runs:
    axes[0].plot(yaw, [100 * v for v in col(y, f"{key}_power_loss")], style, ms=4, mfc="none", label=label)
    axes[1].plot(yaw, col(y, f"{key}_yaw_moment_Nm"), style, ms=4, mfc="none", label=label)
axes[0].plot([30, 30], [21, 23], "k^", label="thesis at 30°: OrcaFlex 21 %, Matlab 23 %")
axes[1].plot([30], [240], "k^", label="thesis at 30°: ≈ 240 N m")
axes[0].set_ylabel("power lost (%)")
axes[1].set_ylabel("yaw (restoring) moment (N m)")
for ax in axes:
    ax.set_xlabel("yaw (deg)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
fig.suptitle("Off-axis flow at 41.76 rpm, 1.6 m/s")
save(fig, "yaw.png")

# Transients.
tr = read("transients.csv")
steady = {row["event"]: float(row["hydrobem_steady_W"]) for row in tr}
thesis = {row["event"]: float(row["thesis_orcaflex_steady_W"]) for row in tr}
fig, axes = plt.subplots(1, 2, figsize=(11, 4))
for ax, stem, events, title in ((axes[0], "startup_rpm_step", ("start_up", "rpm_step"),
                                 "start-up from a zero wake, rpm 41.76 → 20.37 at 9 s"),
                                (axes[1], "current_step", ("start_up", "current_step"),
                                 "start-up, current 1.6 → 1.4 m/s at 9 s")):
    s = read("transients", f"{stem}.csv")
    ax.plot(col(s, "time_s"), [p / 1e3 for p in col(s, "power_W")], label="hydrobem simulate")
    for e, (t0, t1) in zip(events, ((0, 9), (9, 20))):
        ax.hlines(steady[e] / 1e3, t0, t1, colors="C0", linestyles=":", label="hydrobem steady" if t0 == 0 else None)
        ax.hlines(thesis[e] / 1e3, t0, t1, colors="k", linestyles="--", label="thesis OrcaFlex steady" if t0 == 0 else None)
    ax.set_ylim(0, 10)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("power (kW)")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
save(fig, "transients.png")

# Waves: 100 s of power, and Table 6 side by side (std relative to the thesis' OrcaFlex value).
pw = read("waves", "power_100s.csv")
w6 = read("waves.csv")
fig, axes = plt.subplots(1, 2, figsize=(13, 4))
t = col(pw, "time_s")
for name, label in (("dir0_hub", "axial, hub"), ("dir0_distributed", "axial, distributed"),
                    ("dir90_hub", "90°, hub"), ("dir90_distributed", "90°, distributed")):
    axes[0].plot(t, [p / 1e3 for p in col(pw, f"{name}_power_W")], lw=0.8, label=label)
axes[0].set_xlabel("time (s)")
axes[0].set_ylabel("power (kW)")
axes[0].legend(fontsize=7)
axes[0].grid(alpha=0.3)
labels = [f"{r['channel'].split('_')[0]} {r['direction_deg']}°" for r in w6]
x = range(len(w6))
width = 0.2
for k, (key, label) in enumerate((("thesis_orcaflex_std", "thesis OrcaFlex (hub)"),
                                  ("thesis_matlab_std", "thesis Matlab (disc)"),
                                  ("hydrobem_hub_std", "hydrobem hub"),
                                  ("hydrobem_distributed_std", "hydrobem distributed"))):
    axes[1].bar([i + (k - 1.5) * width for i in x], col(w6, key), width, label=label)
axes[1].set_yscale("log")
axes[1].set_xticks(list(x))
axes[1].set_xticklabels(labels, rotation=60, fontsize=7)
axes[1].set_ylabel("standard deviation (W, N, N m)")
axes[1].legend(fontsize=7)
fig.suptitle("JONSWAP Hs 2 m, Tp 7 s, 40 × 10 components, rotor 20 m deep, 41.76 rpm")
save(fig, "waves.png")
