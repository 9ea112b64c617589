"""Figure of the rm1-yaw study: reads results/*.csv written by run.sh, writes results/rm1_yaw.png."""
import csv
import math
import os
import sys

try:
    import matplotlib
except ImportError:  # one clear line instead of a traceback; run.sh then exits non-zero
    sys.exit("rm1-yaw: plot skipped: matplotlib is not installed for " + sys.executable
             + "; install it with `apt-get install python3-matplotlib`")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")


def read(name):
    with open(os.path.join(RESULTS, name), newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in ("yaw_deg", "tsr", "rpm", "cp", "thrust_N", "yaw_moment_Nm", "tilt_moment_Nm")}


pp = read("yaw_pitt_peters.csv")
ns = read("yaw_no_skew.csv")
yaw = pp["yaw_deg"]
cp0, t0 = pp["cp"][0], pp["thrust_N"][0]
assert yaw[0] == 0.0 and ns["cp"][0] == cp0
fine = [30.0 * i / 300 for i in range(301)]
cos2 = [100.0 * (1.0 - math.cos(math.radians(g)) ** 2) for g in fine]
cos3 = [100.0 * (1.0 - math.cos(math.radians(g)) ** 3) for g in fine]


def loss(d):
    return [100.0 * (1.0 - c / cp0) for c in d["cp"]]


fig, ax = plt.subplots(2, 2, figsize=(11, 8))
kw_pp = dict(color="C0", marker="o", ms=4, label="Pitt–Peters skew correction (default)")
kw_ns = dict(color="C1", marker="s", ms=4, ls="--", label="no skew correction (--skew none)")

a = ax[0, 0]
a.plot(yaw, pp["cp"], **kw_pp)
a.plot(yaw, ns["cp"], **kw_ns)
a.set_ylabel("power coefficient Cp (–)")
a.set_title("(a) power coefficient")
a.legend(loc="lower left", fontsize=9)

a = ax[0, 1]
a.plot(yaw, loss(pp), **kw_pp)
a.plot(yaw, loss(ns), **kw_ns)
a.plot(fine, cos2, color="0.4", ls=":", label="1 − cos²γ")
a.plot(fine, cos3, color="0.2", ls="-.", label="1 − cos³γ")
a.set_ylabel("power loss relative to axial flow (%)")
a.set_title("(b) power loss at constant rpm")
a.legend(loc="upper left", fontsize=9)

a = ax[1, 0]
a.plot(yaw, [t / 1e3 for t in pp["thrust_N"]], **kw_pp)
a.plot(yaw, [t / 1e3 for t in ns["thrust_N"]], **kw_ns)
a.plot(fine, [t0 / 1e3 * math.cos(math.radians(g)) ** 2 for g in fine], color="0.4", ls=":", label="T(0°)·cos²γ")
a.set_ylabel("thrust along the rotor axis T (kN)")
a.set_title("(c) thrust")
a.legend(loc="lower left", fontsize=9)

a = ax[1, 1]
a.plot(yaw, [m / 1e3 for m in pp["yaw_moment_Nm"]], color="C0", marker="o", ms=4, label="yaw moment M_z, Pitt–Peters")
a.plot(yaw, [m / 1e3 for m in ns["yaw_moment_Nm"]], color="C1", marker="s", ms=4, ls="--", label="yaw moment M_z, no skew correction")
tilt_diff = max(abs(p - n) for p, n in zip(pp["tilt_moment_Nm"], ns["tilt_moment_Nm"])) / max(abs(n) for n in ns["tilt_moment_Nm"])
a.plot(yaw, [m / 1e3 for m in pp["tilt_moment_Nm"]], color="0.35", lw=1.2, ls=":",
       label=f"tilt moment M_y (both models, ±{100 * tilt_diff:.0f} %)")
a.set_ylabel("hub moment (kN·m)")
a.set_title("(d) hub moments (M_z > 0: restoring)")
a.legend(loc="upper left", fontsize=9)

for a in ax.flat:
    a.set_xlabel("yaw angle γ (deg)")
    a.set_xlim(0, 30)
    a.grid(alpha=0.3)
fig.suptitle(f"DOE RM1, U = 2 m/s, TSR {pp['tsr'][0]:g} ({pp['rpm'][0]:.2f} rpm), pitch 0°", fontsize=12)
fig.tight_layout()
png = os.path.join(RESULTS, "rm1_yaw.png")
fig.savefig(png, dpi=100, pil_kwargs={"optimize": True})
print(f"wrote {png}")

# Headline numbers (README) at the largest yaw.
rho, U, R = 1025.0, 2.0, 10.0
for name, d in (("pitt-peters", pp), ("none", ns)):
    print(f"skew {name:11s} at {d['yaw_deg'][-1]:g} deg: power loss {loss(d)[-1]:.2f} %, "
          f"thrust change {100.0 * (d['thrust_N'][-1] / t0 - 1.0):+.2f} %, "
          f"yaw moment {d['yaw_moment_Nm'][-1] / 1e3:.1f} kN m (M_z/(rho U^2 R^3) = {d['yaw_moment_Nm'][-1] / (rho * U**2 * R**3):.4f}), "
          f"tilt moment {d['tilt_moment_Nm'][-1] / 1e3:.1f} kN m")

with open(os.path.join(RESULTS, "tsr_sweep_yaw30.csv"), newline="") as f:
    best = max(csv.DictReader(f), key=lambda r: float(r["cp"]))
print(f"at 30 deg yaw (Pitt-Peters) the best TSR is {best['tsr']} with Cp {float(best['cp']):.4f}: "
      f"loss {100.0 * (1.0 - float(best['cp']) / cp0):.2f} % of the axial Cp")
