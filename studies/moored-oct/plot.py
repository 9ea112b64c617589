#!/usr/bin/env python3
"""Figures of the moored-OCT study from results/ (run.sh)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from summarize import read  # noqa: E402

out = sys.argv[1]
d = read(os.path.join(out, "oct_1p6.csv"))
fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
ax[0].plot(d["time_s"], [p / 1e3 for p in d["power_W"]], label="hydrobem")
ax[0].axhline(7.1, ls="--", c="k", label="thesis: settling 7.1 kW")
ax[0].axhline(7.8, ls=":", c="k", label="thesis: peak 7.8 kW")
ax[0].set_ylabel("power (kW)")
ax[0].set_ylim(0, 12)
ax[1].plot(d["time_s"], d["body_roll_deg"])
ax[1].plot([9.9], [2.66], "ko", label="thesis: peak 2.66° at 9.9 s")
ax[1].set_ylabel("roll (deg)")
ax[2].plot(d["time_s"], [t / 1e3 for t in d["line_cable_fairlead_tension_N"]])
ax[2].plot([5.5], [1.118], "ko", label="thesis: peak 1.118 kN at 5.5 s")
ax[2].set_ylabel("line tension (kN)")
ax[2].set_xlabel("time (s)")
ax[2].set_xlim(0, 60)  # settled by 30 s; the run goes on to 300 s unchanged
for a in ax:
    a.legend(loc="lower right")
    a.grid(alpha=0.3)
fig.suptitle("Moored OCT, 1.6 m/s, 41.76 rpm, from a zero wake (first 60 s of 300)")
fig.tight_layout()
fig.savefig(os.path.join(out, "oct_1p6.png"), dpi=110)

fig, ax = plt.subplots(2, 2, figsize=(10, 7))
for name, label in (("oct_equilibrium", "BCMs as the thesis"), ("oct_bcm_aft_0.5", "BCMs 0.5 m aft"), ("oct_bcm_aft_1.0", "BCMs 1 m aft")):
    e = read(os.path.join(out, name + ".csv"))
    ok = [i for i, c in enumerate(e["converged"]) if c == 1]
    u = [e["speed_mps"][i] for i in ok]
    ax[0, 0].plot(u, [-e["z_m"][i] for i in ok], "o-", label=label)
    ax[0, 1].plot(u, [e["pitch_deg"][i] for i in ok], "o-", label=label)
    ax[1, 0].plot(u, [e["roll_deg"][i] for i in ok], "o-", label=label)
    ax[1, 1].plot(u, [e["line_cable_fairlead_tension_N"][i] / 1e3 for i in ok], "o-", label=label)
for a, y in zip(ax.flat, ("depth (m)", "pitch (deg)", "roll (deg)", "line tension (kN)")):
    a.set_xlabel("current speed (m/s)")
    a.set_ylabel(y)
    a.grid(alpha=0.3)
ax[0, 0].invert_yaxis()
ax[0, 0].legend()
fig.suptitle("Moored OCT at rest, TSR 4.1 (hydrobem equilibrium)")
fig.tight_layout()
fig.savefig(os.path.join(out, "equilibrium.png"), dpi=110)

for name, title in (("oct_rpm_step", "rpm step 41.76 → 20.37 at 20 s"), ("oct_waves", "JONSWAP Hs 2 m, Tp 7 s")):
    r = read(os.path.join(out, name + ".csv"))
    keep = [i for i, t in enumerate(r["time_s"]) if name != "oct_waves" or 60 <= t <= 180]
    t = [r["time_s"][i] for i in keep]
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(t, [r["power_W"][i] / 1e3 for i in keep])
    ax[0].set_ylabel("power (kW)")
    ax[1].plot(t, [r["line_cable_fairlead_tension_N"][i] / 1e3 for i in keep])
    ax[1].set_ylabel("line tension (kN)")
    ax[2].plot(t, [r["body_roll_deg"][i] for i in keep], label="roll")
    ax[2].plot(t, [r["body_pitch_deg"][i] for i in keep], label="pitch")
    ax[2].set_ylabel("deg")
    ax[2].legend()
    ax[3].plot(t, [r["body_x_m"][i] for i in keep], label="x")
    ax[3].plot(t, [r["body_z_m"][i] + 20 for i in keep], label="z + 20")
    ax[3].set_ylabel("m")
    ax[3].legend()
    ax[3].set_xlabel("time (s)")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Moored OCT: " + title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=110)
