"""The tidal-site study's figure: a month of the hub current (speed by direction) and RM1's power curve."""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("tidal-site: plot skipped: no matplotlib; install it with `apt-get install python3-matplotlib`")

out = sys.argv[1]


def columns(name):
    with open(os.path.join(out, name)) as f:
        rows = list(csv.DictReader(f))
    return rows


tide = columns("tide_month.csv")
days = [float(r["time_s"]) / 86400 for r in tide]
signed = [float(r["speed_mps"]) * (1 if r["phase"] == "flood" else -1) for r in tide]
curve = columns("power_curve_uniform.csv")
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
a.plot(days, signed, lw=0.6)
a.axhline(0, color="k", lw=0.5)
a.set_xlabel("time (days)")
a.set_ylabel("hub speed (m/s), + flood, - ebb")
a.set_title("a month of the site's current")
b.plot([float(r["speed_mps"]) for r in curve], [float(r["power_W"]) / 1e3 for r in curve])
b.set_xlabel("hub speed (m/s)")
b.set_ylabel("power (kW)")
b.set_title("RM1, variable-speed pitch, 500 kW")
fig.tight_layout()
fig.savefig(os.path.join(out, "tidal_site.png"), dpi=110)
