#!/usr/bin/env python3
"""Tables of the moored-OCT study (run.sh): `series IN OUT` keeps a run's plotted columns; `tables DIR` prints the
README's tables (Markdown) from the results."""
import csv
import json
import math
import os
import sys

KEEP = ["time_s", "rpm", "power_W", "torque_Nm", "thrust_N", "body_x_m", "body_y_m", "body_z_m", "body_roll_deg", "body_pitch_deg",
        "body_yaw_deg", "line_cable_fairlead_tension_N", "line_cable_anchor_tension_N", "surface_elevation_hub_m"]
THESIS = {"power settling (kW)": 7.1, "power peak (kW)": 7.8, "roll peak (deg)": 2.66, "roll peak at (s)": 9.9,
          "tension peak (kN)": 1.118, "tension peak at (s)": 5.5}


def series(src, dst):
    rows = list(csv.DictReader(open(src)))
    with open(dst, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(KEEP)
        for r in rows:
            w.writerow([r[k] for k in KEEP])


def read(path):
    rows = list(csv.DictReader(open(path)))
    return {k: [float(r[k]) if r[k] != "" else math.nan for r in rows] for k in rows[0]}


def stats(d, key, t0, t1):
    v = [y for t, y in zip(d["time_s"], d[key]) if t0 <= t <= t1]
    m = sum(v) / len(v)
    return m, math.sqrt(sum((y - m) ** 2 for y in v) / len(v)), min(v), max(v)


def peak(d, key, after=0.0):
    pairs = [(y, t) for t, y in zip(d["time_s"], d[key]) if t >= after]
    y, t = max(pairs)
    return y, t


def tables(out):
    lines = []
    sysinfo = open(os.path.join(out, "system.txt")).read().strip()
    lines.append("Body (make_cases.py): " + sysinfo + "\n")
    d = read(os.path.join(out, "oct_1p6.csv"))
    P = stats(d, "power_W", 240, 300)
    roll = stats(d, "body_roll_deg", 240, 300)
    T = stats(d, "line_cable_fairlead_tension_N", 240, 300)
    # The start-up's peaks after the first second (t = 0 is the zero wake's unloaded instant).
    p_peak = peak(d, "power_W", 1.0)
    r_peak = peak(d, "body_roll_deg")
    t_peak = peak(d, "line_cable_fairlead_tension_N")
    q = stats(d, "torque_Nm", 240, 300)[0]
    s = json.load(open(os.path.join(out, "oct_1p6.summary.json")))
    lines.append("| §4.2, 1.6 m/s, 41.76 rpm, zero wake | thesis | hydrobem |")
    lines.append("| --- | --- | --- |")
    lines.append("| power settling (kW) | 7.1 | %.3f (mean over 240-300 s, std %.1f W) |" % (P[0] / 1e3, P[1]))
    lines.append("| power peak after start-up (kW) | 7.8 | %.3f at %.1f s |" % (p_peak[0] / 1e3, p_peak[1]))
    lines.append("| roll peak (deg) | 2.66 at 9.9 s | %.2f at %.1f s |" % r_peak)
    lines.append("| roll settled (deg) | - | %.3f |" % roll[0])
    lines.append("| line tension peak (kN) | 1.118 at 5.5 s | %.3f at %.1f s |" % (t_peak[0] / 1e3, t_peak[1]))
    lines.append("| line tension settled (kN) | - | %.3f |" % (T[0] / 1e3))
    lines.append("| body x, z settled (m) | - | %.3f, %.3f |" % (stats(d, "body_x_m", 240, 300)[0], stats(d, "body_z_m", 240, 300)[0]))
    lines.append("| shaft torque settled (N m) | - | %.1f |" % q)
    lines.append("")
    lines.append("Speed (m/s) at TSR 4.1: depth (m), pitch and roll (deg), line tension (kN), power (kW), converged:\n")
    lines.append("| BCMs | " + " | ".join("%.1f m/s" % u for u in (1.0, 1.6, 2.0, 2.5)) + " |")
    lines.append("| --- | --- | --- | --- | --- |")
    for name, label in (("oct_equilibrium", "as the thesis"), ("oct_bcm_aft_0.5", "0.5 m aft"), ("oct_bcm_aft_1.0", "1 m aft"),
                        ("oct_bcm_none", "none")):
        e = read(os.path.join(out, name + ".csv"))
        cells = []
        for u in (1.0, 1.6, 2.0, 2.5):
            k = min(range(len(e["speed_mps"])), key=lambda i: abs(e["speed_mps"][i] - u))
            if e["converged"][k] == 1:
                cells.append("%.2f, %.2f, %.2f, %.2f, %.2f" % (-e["z_m"][k], e["pitch_deg"][k], e["roll_deg"][k],
                                                               e["line_cable_fairlead_tension_N"][k] / 1e3, e["power_W"][k] / 1e3))
            else:
                cells.append("not found")
        lines.append("| %s | %s |" % (label, " | ".join(cells)))
    lines.append("")
    r = read(os.path.join(out, "oct_rpm_step.csv"))
    ev = json.load(open(os.path.join(out, "oct_rpm_step.summary.json")))["events"][0]
    lines.append("rpm step 41.76 -> 20.37 at 20 s: power %.3f -> %.3f kW (the moored equilibrium's %.3f kW; within 1 %% after %.2f s),"
                 " tension %.3f -> %.3f kN, roll %.2f -> %.2f deg, depth %.2f -> %.2f m" % (
                     stats(r, "power_W", 15, 20)[0] / 1e3, stats(r, "power_W", 70, 80)[0] / 1e3, ev["power_W"]["steady"] / 1e3,
                     ev["power_W"]["settling_time_1pct_s"], stats(r, "line_cable_fairlead_tension_N", 15, 20)[0] / 1e3,
                     stats(r, "line_cable_fairlead_tension_N", 70, 80)[0] / 1e3, stats(r, "body_roll_deg", 15, 20)[0],
                     stats(r, "body_roll_deg", 70, 80)[0], -stats(r, "body_z_m", 15, 20)[0], -stats(r, "body_z_m", 70, 80)[0]))
    lines.append("")
    w = read(os.path.join(out, "oct_waves.csv"))
    lines.append("| waves (JONSWAP Hs 2 m, Tp 7 s), 60-660 s | mean | std | min | max |")
    lines.append("| --- | --- | --- | --- | --- |")
    for key, scale, label in (("power_W", 1e3, "power (kW)"), ("line_cable_fairlead_tension_N", 1e3, "line tension (kN)"),
                              ("body_x_m", 1, "surge x (m)"), ("body_z_m", 1, "heave z (m)"), ("body_pitch_deg", 1, "pitch (deg)"),
                              ("body_roll_deg", 1, "roll (deg)"), ("surface_elevation_hub_m", 1, "surface elevation over the hub (m)")):
        m, sd, lo, hi = stats(w, key, 60, 660)
        lines.append("| %s | %.3f | %.3f | %.3f | %.3f |" % (label, m / scale, sd / scale, lo / scale, hi / scale))
    print("\n".join(lines))


if __name__ == "__main__":
    if sys.argv[1] == "series":
        series(sys.argv[2], sys.argv[3])
    else:
        tables(sys.argv[2])
