"""Tables of the thesis-reproduction study (standard library only): reads what run.sh wrote to results/,
writes results/{table5,maxima,geometry,yaw,transients,waves}.csv and prints them as Markdown, the thesis'
value beside hydrobem's. The thesis' numbers below are transcribed from ../../../shared/seed (Hacker 2013,
chapter 4); Table 5 is read from data/table5.csv (see data/PROVENANCE.md)."""
import csv
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
ROOT = os.path.dirname(os.path.dirname(HERE))

# Thesis §4.1.1.1: the maxima of Cp, Ct, Cq and their TSRs (its text; the values were lost in extraction).
THESIS_MAX_TSR = {"cp": 4.10, "ct": 3.50, "cq": 2.00}
MATLAB_MAX_TSR = {"cp": 3.97, "ct": 3.65, "cq": 2.05}
WTPERF_MAX_TSR = {"cp": 4.05, "ct": 3.65, "cq": 2.08}
# §4.1.1.2: power lost at 30° yaw (OrcaFlex, Matlab), restoring moment at 30°.
THESIS_YAW_LOSS = {"OrcaFlex": 0.21, "Matlab": 0.23}
THESIS_YAW_MOMENT_NM = 240.0
# §4.1.2: steady power (W) and time to within 1 % (s) after each event, OrcaFlex and Matlab.
THESIS_TRANSIENTS = {
    "start_up": {"OrcaFlex": (6870.0, 2.35), "Matlab": (6980.0, 2.60)},
    "rpm_step": {"OrcaFlex": (5290.0, 1.05), "Matlab": (5330.0, 0.75)},
    "current_step": {"OrcaFlex": (4340.0, 1.6), "Matlab": (4570.0, 1.8)},
}
# §4.1.3, Table 6: standard deviations (W, N, N m), OrcaFlex (hub sampling) and Matlab (over the disc).
# The thesis' X, Y, Z are the rotor's axis (downstream), lateral and vertical: its moment about X is the
# shaft torque, about Y the tilt moment, about Z the yaw moment.
THESIS_TABLE6 = {
    0: {"power_W": (1594.50, 543.22), "thrust_N": (1037.20, 341.74), "fy_N": (10.72, 6.11),
        "fz_N": (33.25, 10.94), "torque_Nm": (363.70, 124.21), "tilt_moment_Nm": (21.28, 16.46),
        "yaw_moment_Nm": (15.58, 6.85)},
    90: {"power_W": (448.55, 539.39), "thrust_N": (270.07, 338.95), "fy_N": (32.13, 5.88),
         "fz_N": (32.24, 10.82), "torque_Nm": (102.32, 123.34), "tilt_moment_Nm": (24.58, 16.22),
         "yaw_moment_Nm": (23.14, 6.86)},
}
THESIS_WAVE_MEANS = {"power_W": 6870.0, "thrust_N": 6370.0}  # OrcaFlex's means with axial waves
CHANNEL_LABEL = {"power_W": "power (W)", "thrust_N": "force X, thrust (N)", "fy_N": "force Y (N)",
                 "fz_N": "force Z (N)", "torque_Nm": "moment X, torque (N m)",
                 "tilt_moment_Nm": "moment Y, tilt (N m)", "yaw_moment_Nm": "moment Z, yaw (N m)"}
YAWS = [0, 5, 10, 15, 20, 25, 30]
YAW_RUNS = [("steady", "pitt-peters"), ("steady", "glauert"), ("simulate", "pitt-peters_normal"),
            ("simulate", "glauert_normal"), ("simulate", "glauert_total")]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_json(path):
    with open(path) as f:
        return json.load(f)


def write_csv(name, header, rows):
    with open(os.path.join(RESULTS, name), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def markdown(header, rows):
    def cell(v):
        return f"{v:.4g}" if isinstance(v, float) else str(v)
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(cell(v) for v in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def table5():
    thesis = read_csv(os.path.join(HERE, "data", "table5.csv"))
    ours = read_csv(os.path.join(RESULTS, "steady", "table5.csv"))
    assert [float(t["tsr"]) for t in thesis] == [float(o["tsr"]) for o in ours]
    rows = []
    for t, o in zip(thesis, ours):
        row = [float(t["tsr"])]
        for k in ("cp", "ct", "cq"):
            row += [float(t[k]), float(o[k]), float(o[k]) - float(t[k])]
        rows.append(row)
    header = ["tsr", "cp_thesis", "cp", "cp_diff", "ct_thesis", "ct", "ct_diff", "cq_thesis", "cq", "cq_diff"]
    write_csv("table5.csv", header, rows)
    inside = [r for r in rows if 1.0 <= r[0] <= 8.5]
    worst = {k: max(inside, key=lambda r: abs(r[i])) for k, i in (("cp", 3), ("ct", 6), ("cq", 9))}
    out = "### Table 5 / Figure 12 (1.6 m/s)\n\n" + markdown(header, [[f"{v:+.4f}" if i % 3 == 0 and i else v
                                                                       for i, v in enumerate(r)] for r in rows])
    out += "\nWorst over TSR 1–8.5: " + ", ".join(
        f"{k} {r[{'cp': 3, 'ct': 6, 'cq': 9}[k]]:+.4f} at TSR {r[0]:g}" for k, r in worst.items()) + "\n"
    return out


def maxima():
    thesis = read_csv(os.path.join(HERE, "data", "table5.csv"))
    fine = read_csv(os.path.join(RESULTS, "steady", "fine.csv"))
    rows = []
    for k in ("cp", "ct", "cq"):
        t = max(thesis, key=lambda r: float(r[k]))
        o = max(fine, key=lambda r: float(r[k]))
        rows.append([k, float(t[k]), float(t["tsr"]), THESIS_MAX_TSR[k], MATLAB_MAX_TSR[k], WTPERF_MAX_TSR[k],
                     float(o[k]), float(o["tsr"])])
    header = ["coefficient", "table5_max", "table5_tsr", "thesis_text_tsr", "matlab_tsr", "wt_perf_tsr",
              "hydrobem_max", "hydrobem_tsr"]
    write_csv("maxima.csv", header, rows)
    return "### Maxima (Table 5's rows; hydrobem on a 0.01 TSR grid)\n\n" + markdown(header, rows)


def geometry():
    b = load_json(os.path.join(ROOT, "blades", "snmrec-3m.json"))
    B, R, hub = b["rotor"]["blades"], b["rotor"]["tip_radius_m"], b["rotor"]["hub_radius_m"]
    st = b["stations"]
    rows = [[s["r_m"] / R, s["chord_m"], s["twist_deg"], B * s["chord_m"] / (2 * math.pi * s["r_m"]), s["airfoil"]]
            for s in st]
    write_csv("geometry.csv", ["r_over_R", "chord_m", "twist_deg", "local_solidity", "airfoil"], rows)
    area = sum(0.5 * (a["chord_m"] + c["chord_m"]) * (c["r_m"] - a["r_m"]) for a, c in zip(st, st[1:]))
    solidity = B * area / (math.pi * R * R)
    peak = max(rows, key=lambda r: r[1])
    start = read_csv(os.path.join(RESULTS, "fit", "schmitz_start.csv"))
    s_area = sum(0.5 * (float(a["chord_m"]) + float(c["chord_m"])) * (float(c["r_over_R"]) - float(a["r_over_R"])) * R
                 for a, c in zip(start, start[1:]))
    return ("### Geometry of blades/snmrec-3m.json\n\n"
            f"R {R} m, hub {hub} m, {B} blades; chord {rows[0][1]:.3f} m at the hub, at most {peak[1]:.3f} m "
            f"(r/R {peak[0]:.3f}), {rows[-1][1]:.3f} m at the tip; twist {rows[0][2]:.2f}° → {rows[-1][2]:.2f}°; "
            f"local solidity B c/(2πr) at most {max(r[3] for r in rows):.3f}; rotor solidity B∫c dr/(πR²) "
            f"{solidity:.4f} (Glauert's optimum at TSR 4.1, the fit's start: {B * s_area / (math.pi * R * R):.4f}, "
            f"local solidity at the hub {float(start[0]['local_solidity']):.3f}).\n")


def yaw():
    series = {}
    for kind, name in YAW_RUNS:
        if kind == "steady":
            rows = read_csv(os.path.join(RESULTS, "yaw", f"steady_{name}.csv"))
            series[(kind, name)] = [(float(r["power_W"]), float(r["yaw_moment_Nm"])) for r in rows]
        else:
            vals = []
            for y in YAWS:
                c = load_json(os.path.join(RESULTS, "yaw", f"{name}_yaw{y}.summary.json"))["channels"]
                vals.append((c["power_W"]["mean"], c["yaw_moment_Nm"]["mean"]))
            series[(kind, name)] = vals
    header = ["yaw_deg"]
    for kind, name in YAW_RUNS:
        header += [f"{kind}_{name}_power_W", f"{kind}_{name}_power_loss", f"{kind}_{name}_yaw_moment_Nm"]
    rows = []
    for i, y in enumerate(YAWS):
        row = [y]
        for key in YAW_RUNS:
            p, m = series[key][i]
            row += [p, 1.0 - p / series[key][0][0], m]
        rows.append(row)
    write_csv("yaw.csv", header, rows)
    table = [[f"{kind} {name}", f"{series[(kind, name)][0][0]:.0f}",
              f"{100 * (1 - series[(kind, name)][-1][0] / series[(kind, name)][0][0]):.1f} %",
              f"{series[(kind, name)][-1][1]:.1f}"] for kind, name in YAW_RUNS]
    table.append(["thesis OrcaFlex / Matlab", "", f"{100 * THESIS_YAW_LOSS['OrcaFlex']:.0f} % / "
                  f"{100 * THESIS_YAW_LOSS['Matlab']:.0f} %", f"≈ {THESIS_YAW_MOMENT_NM:.0f}"])
    return ("### Off-axis flow at 41.76 rpm, 1.6 m/s\n\n"
            + markdown(["model", "power at 0° (W)", "power lost at 30°", "yaw moment at 30° (N m)"], table))


def transients():
    rows = []
    cases = [("start_up", "startup_rpm_step", lambda s: s["start_up"]),
             ("rpm_step", "startup_rpm_step", lambda s: s["events"][0]),
             ("current_step", "current_step", lambda s: s["events"][0])]
    for name, stem, pick in cases:
        s = load_json(os.path.join(RESULTS, "transients", f"{stem}.summary.json"))
        e = pick(s)["power_W"]
        th = THESIS_TRANSIENTS[name]
        rows.append([name, th["OrcaFlex"][0], th["Matlab"][0], e["steady"], th["OrcaFlex"][1], th["Matlab"][1],
                     e["settling_time_1pct_s"], e["settling_time_5pct_s"]])
    s = load_json(os.path.join(RESULTS, "transients", "startup_rpm_step.summary.json"))
    header = ["event", "thesis_orcaflex_steady_W", "thesis_matlab_steady_W", "hydrobem_steady_W",
              "thesis_orcaflex_1pct_s", "thesis_matlab_1pct_s", "hydrobem_1pct_s", "hydrobem_5pct_s"]
    write_csv("transients.csv", header, rows)
    tau = s["channels"]["tau1_s"]["mean"]
    return ("### Transients (power; settling to within 1 % of the new steady value)\n\n" + markdown(header, rows)
            + f"\nØye's τ1 at 41.76 rpm, 1.6 m/s (steady wake, 15–20 s): {tau:.3f} s.\n")


def waves():
    rows = []
    runs = {}
    for d in (0, 90):
        for s in ("hub", "distributed"):
            runs[(d, s)] = load_json(os.path.join(RESULTS, "waves", f"dir{d}_{s}.summary.json"))["channels"]
        for ch, (orca, matlab) in THESIS_TABLE6[d].items():
            hub, dist = runs[(d, "hub")][ch]["std"], runs[(d, "distributed")][ch]["std"]
            rows.append([d, ch, orca, matlab, hub, dist, hub / orca, dist / matlab])
    header = ["direction_deg", "channel", "thesis_orcaflex_std", "thesis_matlab_std", "hydrobem_hub_std",
              "hydrobem_distributed_std", "hub_over_orcaflex", "distributed_over_matlab"]
    write_csv("waves.csv", header, rows)
    hub0 = runs[(0, "hub")]
    t0, t1 = load_json(os.path.join(HERE, "cases", "waves.json"))["summary"]["window_s"]
    md = (f"### Waves (Table 6): standard deviations over {t0:g}–{t1:g} s\n\n"
          + markdown(header, [[r[0], CHANNEL_LABEL[r[1]]] + r[2:] for r in rows]))
    variants = []
    for d in (0, 90):
        for stem, label in (("hub", "JONSWAP, hub"), ("distributed", "JONSWAP, distributed"),
                            ("hub_doppler", "JONSWAP with Doppler, hub"),
                            ("distributed_pm", "Pierson–Moskowitz, distributed")):
            if d == 90 and stem == "hub_doppler":
                continue
            c = load_json(os.path.join(RESULTS, "waves", f"dir{d}_{stem}.summary.json"))["channels"]
            variants.append([d, label, c["power_W"]["std"], c["thrust_N"]["std"], c["wave_u_hub_mps"]["std"],
                             4 * c["surface_elevation_hub_m"]["std"], c["power_W"]["mean"]])
    vheader = ["direction_deg", "sea and sampling", "power_std_W", "thrust_std_N", "u_hub_std_mps",
               "realised_hs_m", "power_mean_W"]
    write_csv("waves_variants.csv", vheader, variants)
    md += "\n" + markdown(vheader, variants)
    # Two independent bounds on σ(P) from σ(u): the steady slope dP/dU at 41.76 rpm (the wake keeps up) and
    # the frozen-wake slope (the wake does not move); wave periods of ≈ 7 s against τ1 ≈ 1.5 s put the rotor
    # between them, nearer the steady one.
    slopes = load_json(os.path.join(RESULTS, "waves", "slopes.json"))
    su = hub0["wave_u_hub_mps"]["std"]
    lo, hi = slopes["steady_W_per_mps"], slopes["frozen_W_per_mps"]
    md += (f"\nAxial waves, hub sampling: mean power {hub0['power_W']['mean']:.0f} W, mean thrust "
           f"{hub0['thrust_N']['mean']:.0f} N (thesis OrcaFlex {THESIS_WAVE_MEANS['power_W']:.0f} W, "
           f"{THESIS_WAVE_MEANS['thrust_N']:.0f} N).\n\n"
           f"Linear theory for the sea (JONSWAP, deep water, no Doppler): σ(u) at 20 m = {sigma_u_theory():.4f} m/s; "
           f"realised at the hub {su:.4f} m/s.\n\n"
           f"Slopes dP/dU at 41.76 rpm: steady {lo:.0f} W/(m/s), frozen wake {hi:.0f} W/(m/s): σ(P) between "
           f"{lo * su:.0f} and {hi * su:.0f} W for this record. The thesis' OrcaFlex σ(P) "
           f"{THESIS_TABLE6[0]['power_W'][0]:.0f} W would need σ(u) {THESIS_TABLE6[0]['power_W'][0] / hi:.3f}–"
           f"{THESIS_TABLE6[0]['power_W'][0] / lo:.3f} m/s, its Matlab {THESIS_TABLE6[0]['power_W'][1]:.0f} W "
           f"{THESIS_TABLE6[0]['power_W'][1] / hi:.3f}–{THESIS_TABLE6[0]['power_W'][1] / lo:.3f} m/s.\n")
    return md


def sigma_u_theory(hs=2.0, tp=7.0, gamma=3.3, depth=20.0, n=24, g=9.81):
    """σ of the axial orbital velocity at the depth: √(∫ ω² S(ω) e^(−2kd) dω · ∫ cos²β D(β) dβ), deep water
    (k = ω²/g), model.md §8's JONSWAP scaled to Hs and D ∝ cosⁿβ on |β| ≤ π/2; midpoint sums."""
    wp = 2 * math.pi / tp
    ws = [0.05 + 0.001 * (i + 0.5) for i in range(6000)]
    def shape(w):
        sig = 0.07 if w <= wp else 0.09
        return w ** -5 * math.exp(-1.25 * (wp / w) ** 4) * gamma ** math.exp(-((w - wp) ** 2) / (2 * sig ** 2 * wp ** 2))
    m0 = sum(shape(w) for w in ws) * 0.001
    scale = hs * hs / 16 / m0
    mu = sum(w * w * shape(w) * scale * math.exp(-2 * w * w / g * depth) for w in ws) * 0.001
    bs = [-math.pi / 2 + math.pi * (j + 0.5) / 4000 for j in range(4000)]
    d = [math.cos(b) ** n for b in bs]
    c2 = sum(di * math.cos(b) ** 2 for di, b in zip(d, bs)) / sum(d)
    return math.sqrt(mu * c2)


def main():
    print("# thesis-reproduction: generated tables (summarize.py)\n")
    for part in (table5, maxima, geometry, yaw, transients, waves):
        print(part())


if __name__ == "__main__":
    main()
