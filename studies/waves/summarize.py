"""Tables of the waves study (standard library only): reads results/*.summary.json that run.sh wrote and
writes results/table6.csv, results/tp_sweep.csv and both as Markdown to results/tables.md (and stdout)."""
import csv
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
G, DEPTH, HUB, R = 9.81, 50.0, 20.0, 10.0  # RM1's site (blades/rm1.json) and radius

QUANTITIES = [  # channel, label, scale to the table's unit
    ("power_W", "power (kW)", 1e-3), ("thrust_N", "thrust F_x (kN)", 1e-3), ("fy_N", "F_y (kN)", 1e-3),
    ("fz_N", "F_z (kN)", 1e-3), ("torque_Nm", "torque M_x (kN·m)", 1e-3), ("tilt_moment_Nm", "tilt M_y (kN·m)", 1e-3),
    ("yaw_moment_Nm", "yaw M_z (kN·m)", 1e-3)]


def summary(name):
    with open(os.path.join(RESULTS, name + ".summary.json")) as f:
        return json.load(f)["channels"]


def wavenumber(omega):
    """ω² = g k tanh(k h) by Newton's method (independent of the code under study)."""
    k = omega * omega / G
    for _ in range(60):
        f = G * k * math.tanh(k * DEPTH) - omega * omega
        k -= f / (G * math.tanh(k * DEPTH) + G * k * DEPTH / math.cosh(k * DEPTH) ** 2)
    return k


def fmt(v, digits=4):
    return f"{v:.{digits}g}"


def table6():
    rows = []
    for ch, label, scale in QUANTITIES:
        row = [label]
        for d in (0, 90):
            dist, hub = summary(f"dir{d}_distributed_tp7")[ch], summary(f"dir{d}_hub_tp7")[ch]
            row += [dist["mean"] * scale, dist["std"] * scale, hub["mean"] * scale, hub["std"] * scale,
                    hub["std"] / dist["std"] if dist["std"] > 0 else float("nan")]
        rows.append(row)
    row = ["min cavitation margin"]
    for d in (0, 90):
        dist, hub = summary(f"dir{d}_distributed_tp7")["min_cavitation_margin"], summary(f"dir{d}_hub_tp7")["min_cavitation_margin"]
        row += [dist["min"], float("nan"), hub["min"], float("nan"), float("nan")]
    rows.append(row)
    return rows


def disc_average_ratio(k):
    """Hub over disc-averaged orbital speed for axial waves: their phase is the same over the disc (it lies
    in the y-z plane), so only the depth decay cosh(k(z+h)) differs; area-weighted average over the disc."""
    n_r, n_psi, total, area = 200, 200, 0.0, 0.0
    for i in range(n_r):
        r = R * (i + 0.5) / n_r
        for j in range(n_psi):
            z = -HUB + r * math.cos(2 * math.pi * (j + 0.5) / n_psi)
            total += r * math.cosh(k * (z + DEPTH))
            area += r
    return math.cosh(k * (DEPTH - HUB)) / (total / area)


def tp_sweep():
    rows = []
    for tp in (5, 7, 10, 14):
        k = wavenumber(2 * math.pi / tp)
        # Orbital speed amplitude at the top of the disc (z = −10 m) over that at its bottom (z = −30 m).
        decay = math.cosh(k * (DEPTH - HUB + R)) / math.cosh(k * (DEPTH - HUB - R))
        dist, hub = summary(f"dir0_distributed_tp{tp}"), summary(f"dir0_hub_tp{tp}")
        rows.append([tp, 2 * math.pi / k, k * 2 * R, decay,
                     dist["power_W"]["std"] * 1e-3, hub["power_W"]["std"] * 1e-3, hub["power_W"]["std"] / dist["power_W"]["std"],
                     dist["thrust_N"]["std"] * 1e-3, hub["thrust_N"]["std"] * 1e-3, hub["thrust_N"]["std"] / dist["thrust_N"]["std"],
                     dist["tilt_moment_Nm"]["std"] * 1e-3, hub["tilt_moment_Nm"]["std"] * 1e-3, disc_average_ratio(k)])
    return rows


def main():
    t6, sweep = table6(), tp_sweep()
    head6 = ["quantity"] + [f"{d}° {s}" for d in (0, 90) for s in ("distributed mean", "distributed std", "hub mean", "hub std", "hub/distributed std")]
    heads = ["Tp (s)", "λ_p (m)", "k_p D", "top/bottom orbital speed", "power std dist (kW)", "power std hub (kW)", "ratio",
             "thrust std dist (kN)", "thrust std hub (kN)", "ratio", "tilt std dist (kN·m)", "tilt std hub (kN·m)",
             "hub/disc-average orbital speed"]
    with open(os.path.join(RESULTS, "table6.csv"), "w", newline="") as f:
        csv.writer(f).writerows([head6] + t6)
    with open(os.path.join(RESULTS, "tp_sweep.csv"), "w", newline="") as f:
        csv.writer(f).writerows([heads] + sweep)
    md = []
    md.append("| quantity | 0° dist. mean | 0° dist. std | 0° hub mean | 0° hub std | 0° hub/dist. std | 90° dist. mean | 90° dist. std | 90° hub mean | 90° hub std | 90° hub/dist. std |")
    md.append("|" + " --- |" * 11)
    for r in t6:
        md.append("| " + " | ".join([r[0]] + ["" if isinstance(v, float) and math.isnan(v) else fmt(v) for v in r[1:]]) + " |")
    md.append("")
    md.append("| " + " | ".join(heads) + " |")
    md.append("|" + " --- |" * len(heads))
    for r in sweep:
        md.append("| " + " | ".join(fmt(v) for v in r) + " |")
    text = "\n".join(md) + "\n"
    with open(os.path.join(RESULTS, "tables.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
