"""Figure of the rm1-power-curve study: reads results/*.csv and *.json written by run.sh, writes
results/rm1_power_curve.png and prints the README's headline numbers."""
import csv
import json
import math
import os
import sys

try:
    import matplotlib
except ImportError:  # one clear line instead of a traceback; run.sh then exits non-zero
    sys.exit("rm1-power-curve: plot skipped: matplotlib is not installed for " + sys.executable
             + "; install it with `apt-get install python3-matplotlib`")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
RATED_W = 500e3


def read(name):
    with open(os.path.join(RESULTS, name), newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if r[k] != "" else math.nan for r in rows] for k in rows[0]}


def summary(name):
    with open(os.path.join(RESULTS, name)) as f:
        return json.load(f)


pitch, stall = read("power_curve_pitch.csv"), read("power_curve_stall.csv")
knee = read("rated_knee.csv")
e_pitch, e_stall = summary("energy_pitch.json"), summary("energy_stall.json")
e_cut = summary("energy_pitch_grid_to_cutout.json")
e_fine = summary("energy_pitch_fine_grid.json")
e_3001 = summary("energy_pitch_cutout_3001.json")
u = pitch["speed_mps"]
assert u == stall["speed_mps"]

fig, ax = plt.subplots(2, 2, figsize=(11, 8))
kw_p = dict(color="C0", marker="o", ms=3, label="variable-speed pitch (default)")
kw_s = dict(color="C3", marker="s", ms=3, ls="--", label="variable-speed stall")

# (a) power, with the resource density behind it.
a = ax[0, 0]
c = 2.0 * 1.5 / math.sqrt(math.pi)  # Rayleigh of mean 1.5 m/s as a Weibull k = 2, c
uf = [3.5 * i / 350 for i in range(351)]
pdf = [2.0 / c * (x / c) * math.exp(-((x / c) ** 2)) for x in uf]
b = a.twinx()
b.fill_between(uf, pdf, color="0.85", zorder=0, label="Rayleigh resource, mean 1.5 m/s")
b.set_ylabel("resource probability density (1/(m/s))", color="0.4")
b.set_ylim(0, 1.6)
b.tick_params(axis="y", colors="0.4")
a.set_zorder(b.get_zorder() + 1)
a.patch.set_visible(False)
a.plot(u, [p / 1e3 for p in pitch["power_W"]], **kw_p)
a.plot(u, [p / 1e3 for p in stall["power_W"]], **kw_s)
a.set_ylabel("electrical power (kW)")
a.set_ylim(0, 650)
a.set_title("(a) power (the two laws coincide)")
h1, l1 = a.get_legend_handles_labels()
h2, l2 = b.get_legend_handles_labels()
a.legend(h1 + h2, l1 + l2, loc="upper left", fontsize=8.5)

# (b) rotor speed and pitch.
a = ax[0, 1]
a.plot(u, pitch["rpm"], color="C0", marker="o", ms=3, label="rotor speed, pitch control")
a.plot(u, stall["rpm"], color="C3", marker="s", ms=3, ls="--", label="rotor speed, stall control")
a.set_ylabel("rotor speed (rpm)")
a.set_ylim(0, 16)
b = a.twinx()
b.plot(u, pitch["pitch_deg"], color="C2", lw=1.5, ls="-.", label="blade pitch, pitch control")
b.set_ylabel("blade pitch (deg, toward feather > 0)", color="C2")
b.tick_params(axis="y", colors="C2")
b.set_ylim(0, 16)
h1, l1 = a.get_legend_handles_labels()
h2, l2 = b.get_legend_handles_labels()
a.legend(h1 + h2, l1 + l2, loc="upper left", fontsize=8.5)
a.set_title("(b) control: rotor speed and pitch")

# (c) thrust.
a = ax[1, 0]
a.plot(u, [t / 1e3 for t in pitch["thrust_N"]], **kw_p)
a.plot(u, [t / 1e3 for t in stall["thrust_N"]], **kw_s)
a.set_ylabel("rotor thrust (kN)")
a.set_ylim(0, 500)
a.set_title("(c) thrust")
i_max = max(range(len(u)), key=lambda k: pitch["thrust_N"][k])
a.annotate(f"max {pitch['thrust_N'][i_max] / 1e3:.0f} kN at {u[i_max]:.2f} m/s\n(both laws)",
           (u[i_max], pitch["thrust_N"][i_max] / 1e3), xytext=(2.2, 415), fontsize=8.5,
           arrowprops=dict(arrowstyle="->", color="0.3"))
a.legend(loc="upper left", fontsize=8.5)

# (d) cavitation margin.
a = ax[1, 1]
a.plot(u, pitch["min_cavitation_margin"], **kw_p)
a.plot(u, stall["min_cavitation_margin"], **kw_s)
a.axhline(0.0, color="k", lw=1.0, label="cavitation inception (margin 0)")
a.set_ylim(-0.5, 6)
a.set_ylabel("min. cavitation margin σ + cp_min (–)")
a.set_title("(d) cavitation margin, hub 20 m deep, blade up")
a.legend(loc="upper right", fontsize=8.5)
a.text(0.03, 0.12, "parked, and below 1 m/s: margin > 6 (off scale)", transform=a.transAxes, fontsize=8.5, color="0.3")

for a in ax.flat:
    a.set_xlabel("current speed U (m/s)")
    a.set_xlim(0, 3.5)
    a.grid(alpha=0.3)
    for x in (0.5, 3.0):
        a.axvline(x, color="0.6", lw=0.8, ls=":")
fig.suptitle("DOE RM1, 500 kW rated, 11.5 rpm rated speed, cut-in 0.5 m/s, cut-out 3.0 m/s", fontsize=12)
fig.tight_layout()
png = os.path.join(RESULTS, "rm1_power_curve.png")
fig.savefig(png, dpi=100, pil_kwargs={"optimize": True})
print(f"wrote {png}")

# Headline numbers (README).
for name, e in (("pitch", e_pitch), ("stall", e_stall), ("pitch, grid ending at cut-out", e_cut),
                  ("pitch, cut-out 3.001 m/s", e_3001),
                ("pitch, fine grid 0.5:3.0:0.005", e_fine)):
    print(f"energy {name}: {e['annual_energy_MWh']:.2f} MWh, capacity factor {e['capacity_factor']:.4f}, "
          f"{e['hours_at_rated']:.1f} h at rated, TSR {e['tsr_design']:.4f}, rated rpm {e.get('rated_rpm', '(not reported)')}")
for name, d in (("pitch", pitch), ("stall", stall)):
    i = max(range(len(u)), key=lambda k: d["thrust_N"][k])
    ops = [k for k in range(len(u)) if d["region"][k] in (2.0, 3.0)]
    j = min(ops, key=lambda k: d["min_cavitation_margin"][k])
    first_rated = min(k for k in ops if d["region"][k] == 3.0)
    print(f"{name}: max thrust {d['thrust_N'][i] / 1e3:.1f} kN at {u[i]:g} m/s; thrust at 3.0 m/s "
          f"{d['thrust_N'][u.index(3.0)] / 1e3:.1f} kN; min cavitation margin {d['min_cavitation_margin'][j]:.4f} at {u[j]:g} m/s; "
          f"first rated point {u[first_rated]:g} m/s; all limits held: {all(x == 1.0 for x in d['limits_held'])}")
k = next(k for k in range(len(knee["speed_mps"])) if knee["power_W"][k] >= RATED_W)
f = (RATED_W - knee["power_W"][k - 1]) / (knee["power_W"][k] - knee["power_W"][k - 1])
lerp = lambda key: knee[key][k - 1] + f * (knee[key][k] - knee[key][k - 1])  # noqa: E731
print(f"rated current speed {lerp('speed_mps'):.4f} m/s, thrust there {lerp('thrust_N') / 1e3:.1f} kN, "
      f"cavitation margin there {lerp('min_cavitation_margin'):.4f}")
above = [k for k in range(len(u)) if u[k] > 1.95 - 1e-9 and u[k] < 3.0 + 1e-9]
ratio = [stall["thrust_N"][k] / pitch["thrust_N"][k] for k in above]
print(f"stall / pitch thrust above rated: {min(ratio):.3f} at {u[above[ratio.index(min(ratio))]]:g} m/s "
      f"to {max(ratio):.3f} at {u[above[ratio.index(max(ratio))]]:g} m/s")
