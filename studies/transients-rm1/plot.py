"""Figure of the transients-rm1 study: reads results/*.csv and *.summary.json written by run.sh, writes
results/transients_rm1.png (power and thrust against time for each case, the steady values dashed)."""
import csv
import json
import os
import sys

try:
    import matplotlib
except ImportError:  # one clear line instead of a traceback; run.sh then exits non-zero
    sys.exit("transients-rm1: plot skipped: matplotlib is not installed for " + sys.executable
             + "; install it with `apt-get install python3-matplotlib`")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

CASES = [
    ("a_start_up", "(a) start-up from a zero wake, 13.37 rpm (TSR 7)"),
    ("b_rpm_step", "(b) rpm step 13.37 → 6.68 rpm (TSR 7 → 3.5) at 30 s"),
    ("c_current_step", "(c) current step 2.0 → 1.75 m/s at 30 s"),
    ("d_yaw_step", "(d) yaw step 0 → 20° at 30 s"),
    ("e_free_rotor", "(e) free rotor from 1 rpm, Q_gen = k_opt Ω²"),
]


def series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in ("time_s", "power_W", "thrust_N", "rpm", "tau1_s")}


def summary(path):
    with open(path) as f:
        s = json.load(f)
    return s, (s["start_up"] if "start_up" in s else s["events"][0])


_, initial = summary(os.path.join(RESULTS, "a_start_up.summary.json"))  # steady at TSR 7, 2 m/s, axial
fig, ax = plt.subplots(len(CASES), 2, figsize=(12, 15))
for row, (stem, title) in enumerate(CASES):
    d = series(os.path.join(RESULTS, stem + ".csv"))
    s, e = summary(os.path.join(RESULTS, stem + ".summary.json"))
    for col, (ch, unit, name) in enumerate((("power_W", "kW", "power P"), ("thrust_N", "kN", "thrust T"))):
        a = ax[row, col]
        r = e[ch]
        a.plot(d["time_s"], [v / 1e3 for v in d[ch]], color="C0", lw=1.2, label="simulate (dynamic wake)")
        if stem == "d_yaw_step":
            q = series(os.path.join(RESULTS, "checks", "d_yaw_step_momentum_total.csv"))
            a.plot(q["time_s"], [v / 1e3 for v in q[ch]], color="0.55", lw=0.9, label='check: "momentum": "total"')
        t_event = e["time_s"]
        if t_event > 0.0:  # the steady value before the step
            a.plot([0.0, t_event], [initial[ch]["steady"] / 1e3] * 2, color="C3", ls="--", lw=1.2)
        steady = r["steady"] / 1e3
        a.plot([t_event, d["time_s"][-1]], [steady] * 2, color="C3", ls="--", lw=1.2, label="steady, curve --high-induction spera")
        a.fill_between([t_event, d["time_s"][-1]], 0.99 * steady, 1.01 * steady, color="C3", alpha=0.15, lw=0,
                       label="±1 % of steady")
        t1 = r["settling_time_1pct_s"]
        if t1 is not None:
            a.axvline(t_event + t1, color="0.3", ls=":", lw=1.0, label=f"within 1 % after {t1:.1f} s")
        else:
            a.plot([], [], color="0.3", ls=":", label="never within 1 %")
        a.set_ylabel(f"{name} ({unit})")
        a.set_title(title if col == 0 else f"τ1 at the end {s['channels']['tau1_s']['mean']:.1f} s", fontsize=10)
        a.set_xlim(0.0, d["time_s"][-1])
        a.grid(alpha=0.3)
        if stem == "e_free_rotor" and col == 0:
            b = a.twinx()
            b.plot(d["time_s"], d["rpm"], color="C2", lw=1.0, label="rotor speed (right axis)")
            b.axhline(e["rpm"]["steady"], color="C2", ls="--", lw=0.9)
            b.set_ylabel("rotor speed (rpm)", color="C2")
            b.legend(loc="lower right", fontsize=8)
        a.legend(loc="center right" if stem == "e_free_rotor" else "upper right", fontsize=8)
    ax[row, 0].set_xlabel("time (s)")
    ax[row, 1].set_xlabel("time (s)")
fig.suptitle("DOE RM1, U = 2 m/s, TSR 7, Øye dynamic wake, Δt 0.01 s, 36 azimuths, Spera, Pitt–Peters", fontsize=12)
fig.tight_layout()
png = os.path.join(RESULTS, "transients_rm1.png")
fig.savefig(png, dpi=90, pil_kwargs={"optimize": True})
print(f"wrote {png}")
