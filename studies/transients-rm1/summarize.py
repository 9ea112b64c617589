"""Tables of the transients-rm1 study (standard library only): reads the summaries and series that run.sh
wrote to results/, writes results/settling.csv and results/convergence.csv and prints both as Markdown.

Usage: summarize.py [SERIES_DIR]   SERIES_DIR holds the convergence variants' series (run.sh's scratch
folder); without it the yaw case's one-revolution-mean settling is left out of the convergence table."""
import bisect
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
ROOT = os.path.dirname(os.path.dirname(HERE))
SERIES = sys.argv[1] if len(sys.argv) > 1 else None

OYE_K, OYE_R = 0.6, 0.7  # Øye's k; the radius fraction that stands for the disc
OYE_C = (1.0 - OYE_K) / (1.0 - (0.39 - 0.26 * OYE_R ** 2))  # slow-mode share of a step, τ2/τ1 = 0.39 − 0.26 (r/R)²
CASES = [  # stem, label, steady-curve file (results/steady), its row selector
    ("a_start_up", "(a) start-up from a zero wake, 13.37 rpm", "tsr7.csv"),
    ("b_rpm_step", "(b) rpm step 13.37 → 6.68 (TSR 7 → 3.5) at 30 s", "tsr3.5.csv"),
    ("c_current_step", "(c) current step 2.0 → 1.75 m/s at 30 s", "speed1.75.csv"),
    ("d_yaw_step", "(d) yaw step 0 → 20° at 30 s", "yaw20.csv"),
    ("e_free_rotor", "(e) free rotor from 1 rpm, k_opt law", "cp_curve.csv"),
]
VARIANTS = [("base", "Δt 0.01 s, 36 azimuths"), ("dt_half", "Δt/2 = 0.005 s"),
            ("azimuths_double", "2× azimuths = 72"), ("dt_0.1", "check: Δt = 0.1 s")]


def load_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def event(summary):
    """The response the study is about: the start-up (a, e) or the one schedule step (b, c, d)."""
    return summary["start_up"] if "start_up" in summary else summary["events"][0]


def steady_curve(stem, name):
    rows = read_csv(os.path.join(RESULTS, "steady", name))
    if stem == "e_free_rotor":  # the optimum of the Cp curve, where k_opt holds the rotor
        return max(rows, key=lambda r: float(r["cp"]))
    assert len(rows) == 1
    return rows[0]


def revolution_mean(t, y, period):
    """The centred running mean of the piecewise-linear signal y(t) over one period, at the samples whose
    window lies inside the series: (times, means)."""
    cum = [0.0]
    for i in range(1, len(t)):
        cum.append(cum[-1] + 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]))

    def integral(x):  # ∫ y from t[0] to x, exact for the piecewise-linear y
        k = min(max(bisect.bisect_right(t, x) - 1, 0), len(t) - 2)
        u = x - t[k]
        slope = (y[k + 1] - y[k]) / (t[k + 1] - t[k])
        return cum[k] + u * (y[k] + 0.5 * slope * u)

    times, means = [], []
    for ti in t:
        if ti - 0.5 * period >= t[0] and ti + 0.5 * period <= t[-1]:
            times.append(ti)
            means.append((integral(ti + 0.5 * period) - integral(ti - 0.5 * period)) / period)
    return times, means


def smoothed(rows, channel, t_event):
    """The channel's one-revolution running mean (the rotor's loads repeat once per revolution in yaw),
    from the first window entirely after t_event."""
    t = [float(r["time_s"]) for r in rows]
    y = [float(r[channel]) for r in rows]
    period = 60.0 / float(rows[-1]["rpm"])
    times, means = revolution_mean(t, y, period)
    keep = [i for i, ti in enumerate(times) if ti - 0.5 * period >= t_event]
    return [times[i] for i in keep], [means[i] for i in keep]


def revolution_settling(path, t_event, target):
    """Settling of the one-revolution running mean of the power within 5 % and 1 % of `target` after
    t_event: (t5, t1) in s after the event, None when never."""
    t, m = smoothed(read_csv(path), "power_W", t_event)
    out = []
    for tol in (0.05, 0.01):
        outside = [i for i in range(len(m)) if abs(m[i] - target) > tol * abs(target)]
        if not outside:
            out.append(t[0] - t_event)  # already inside at the first full window
        elif outside[-1] == len(m) - 1:
            out.append(None)
        else:
            out.append(t[outside[-1] + 1] - t_event)
    return out


def decay_time(path, channel, t_event, end, smooth=False):
    """Time constant of the final approach: least squares of ln|y − end| against t over the samples after
    the last one more than 5 % from `end` and before the first one within 0.2 % of it (y its
    one-revolution running mean when `smooth`). None when fewer than 10 samples qualify."""
    rows = read_csv(path)
    if smooth:
        t, y = smoothed(rows, channel, t_event)
    else:
        t = [float(r["time_s"]) for r in rows]
        y = [float(r[channel]) for r in rows]
    pts = [(ti, abs(yi - end) / abs(end)) for ti, yi in zip(t, y) if ti > t_event]
    start = max([i for i, (_, e) in enumerate(pts) if e > 0.05], default=-1) + 1
    fit = []
    for ti, e in pts[start:]:
        if e < 0.002:
            break
        fit.append((ti, math.log(e)))
    if len(fit) < 10:
        return None
    n = len(fit)
    mt, me = sum(p[0] for p in fit) / n, sum(p[1] for p in fit) / n
    slope = sum((p[0] - mt) * (p[1] - me) for p in fit) / sum((p[0] - mt) ** 2 for p in fit)
    return -1.0 / slope if slope < 0.0 else None


def fmt(v, digits=2, none="never"):
    return none if v is None else f"{v:.{digits}f}"


def pct(a, b):
    return 100.0 * (a / b - 1.0)


# ---- settling table ------------------------------------------------------------------------------
settling = []
for stem, label, curve_file in CASES:
    s = load_json(os.path.join(RESULTS, stem + ".summary.json"))
    e = event(s)
    ref = steady_curve(stem, curve_file)
    tau1 = s["channels"]["tau1_s"]["mean"]
    abar = s["channels"]["mean_axial_induction"]["mean"]
    for ch in ("power_W", "thrust_N") + (("rpm",) if "rpm" in e else ()):
        r = e[ch]
        curve_value = float(ref["rpm" if ch == "rpm" else ch])
        end = s["channels"][ch]["mean"]
        t5, t1 = r["settling_time_5pct_s"], r["settling_time_1pct_s"]
        tau_eff = decay_time(os.path.join(RESULTS, stem + ".csv"), "rpm" if ch == "rpm" else ch, e["time_s"], end,
                             smooth=stem == "d_yaw_step")
        # Øye's filter for a step in W_qs held constant (model.md §7 item 5): after the τ2 part has died,
        # the error decays as C e^(-t/τ), C = (1 − k)/(1 − τ2/τ1) at r/R = 0.7; with the jump ε0 of the
        # frozen-wake value, the signal is within x of the new value from t = τ ln(C ε0 / x) on.
        eps0 = abs(r["value_after"] - r["steady"]) / abs(r["steady"])
        pred = {}
        for name, tau in (("tau1", tau1), ("fit", tau_eff)):
            for x in (0.05, 0.01):
                key = f"predicted_settle_{round(100 * x)}pct_{name}_s"
                pred[key] = max(tau * math.log(OYE_C * eps0 / x), 0.0) if tau and stem != "d_yaw_step" else None
        settling.append({
            "case": stem, "channel": ch, "tau1_end_s": tau1, "abar_end": abar,
            "steady_summary": r["steady"], "steady_curve": curve_value,
            "summary_vs_curve_pct": pct(r["steady"], curve_value), "end_mean": end,
            "end_vs_steady_pct": pct(end, r["steady"]), "before": r["before"], "value_after": r["value_after"],
            "settle_5pct_s": t5, "settle_1pct_s": t1,
            "overshoot_fraction": r["peak_overshoot_fraction_of_change"], "tau_eff_s": tau_eff,
            "frozen_wake_jump": eps0, **pred})

# The yaw case's power ripples once per blade passage: its one-revolution mean against its own end value.
d = load_json(os.path.join(RESULTS, "d_yaw_step.summary.json"))
d_end = d["channels"]["power_W"]["mean"]
d_own = revolution_settling(os.path.join(RESULTS, "d_yaw_step.csv"), event(d)["time_s"], d_end)
d_qs = load_json(os.path.join(RESULTS, "checks", "d_yaw_step_quasi_steady.summary.json"))

fields = list(settling[0].keys())
with open(os.path.join(RESULTS, "settling.csv"), "w", newline="") as f:  # tau_eff_s: decay_time()
    w = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    for row in settling:
        w.writerow({k: ("" if v is None else v) for k, v in row.items()})

units = {"power_W": ("kW", 1e-3), "thrust_N": ("kN", 1e-3), "rpm": ("rpm", 1.0)}
print("| case | channel | steady (`curve`) | end value (last 30 s) | end − steady | within 5 % after | within 1 % after | decay time | τ1 at the end |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for row in settling:
    u, k = units[row["channel"]]
    label = next(l for s_, l, _ in CASES if s_ == row["case"])
    dig = 3 if u == "rpm" else 1
    print(f"| {label} | {row['channel'].split('_')[0]} | {row['steady_curve'] * k:.{dig}f} {u} | {row['end_mean'] * k:.{dig}f} {u} | "
          f"{row['end_vs_steady_pct']:+.2f} % | {fmt(row['settle_5pct_s'])} s | {fmt(row['settle_1pct_s'])} s | "
          f"{fmt(row['tau_eff_s'], 1, '—')} s | {row['tau1_end_s']:.2f} s |")
print()
print(f"Øye filter: slow-mode share C = {OYE_C:.3f}; predicted settling t = τ ln(C ε0 / x), ε0 the frozen-wake jump")
print("| case | channel | ε0 | 5 %: τ1 / fit / simulated | 1 %: τ1 / fit / simulated |")
print("| --- | --- | --- | --- | --- |")
for row in settling:
    if row["predicted_settle_5pct_tau1_s"] is None:
        continue
    print(f"| {row['case']} | {row['channel'].split('_')[0]} | {row['frozen_wake_jump']:.3f} | "
          f"{fmt(row['predicted_settle_5pct_tau1_s'], 1)} / {fmt(row['predicted_settle_5pct_fit_s'], 1)} / {fmt(row['settle_5pct_s'], 1)} s | "
          f"{fmt(row['predicted_settle_1pct_tau1_s'], 1)} / {fmt(row['predicted_settle_1pct_fit_s'], 1)} / {fmt(row['settle_1pct_s'], 1)} s |")
print()
print(f"summary steady values against `curve`: largest difference "
      f"{max(abs(r['summary_vs_curve_pct']) for r in settling):.2g} %")
print(f"(d) one-revolution mean power within 5 % / 1 % of its own end value {d_end / 1e3:.1f} kW after "
      f"{fmt(d_own[0])} / {fmt(d_own[1])} s; power ripple (std over the window) {d['channels']['power_W']['std'] / 1e3:.2f} kW, "
      f"min {d['channels']['power_W']['min'] / 1e3:.1f}, max {d['channels']['power_W']['max'] / 1e3:.1f} kW")
d_tot = load_json(os.path.join(RESULTS, "checks", "d_yaw_step_momentum_total.summary.json"))
print(f"(d) momentum \"total\" (model.md §7 item 4's |V0' + f_g n(n·W)|): end power "
      f"{d_tot['channels']['power_W']['mean'] / 1e3:.1f} kW ({pct(d_tot['channels']['power_W']['mean'], event(d_tot)['power_W']['steady']):+.2f} %), "
      f"thrust {pct(d_tot['channels']['thrust_N']['mean'], event(d_tot)['thrust_N']['steady']):+.2f} %, yaw moment "
      f"{d_tot['channels']['yaw_moment_Nm']['mean'] / 1e3:.1f} kN m")
print(f"(d) quasi-steady mode (dynamic_wake false): end power {d_qs['channels']['power_W']['mean'] / 1e3:.2f} kW "
      f"({pct(d_qs['channels']['power_W']['mean'], event(d_qs)['power_W']['steady']):+.3f} % against steady), thrust "
      f"{pct(d_qs['channels']['thrust_N']['mean'], event(d_qs)['thrust_N']['steady']):+.3f} %; yaw moment "
      f"{d['channels']['yaw_moment_Nm']['mean'] / 1e3:.1f} kN m (dynamic wake), "
      f"{d_qs['channels']['yaw_moment_Nm']['mean'] / 1e3:.1f} kN m (quasi-steady), "
      f"{float(steady_curve('d_yaw_step', 'yaw20.csv')['yaw_moment_Nm']) / 1e3:.1f} kN m (`curve`)")
for f_ in ("0.5", "2"):
    x = event(load_json(os.path.join(RESULTS, "checks", f"e_free_rotor.inertia_x{f_}.summary.json")))
    print(f"(e) inertia ×{f_}: power within 5 % / 1 % after {fmt(x['power_W']['settling_time_5pct_s'])} / "
          f"{fmt(x['power_W']['settling_time_1pct_s'])} s, rpm after {fmt(x['rpm']['settling_time_5pct_s'])} / "
          f"{fmt(x['rpm']['settling_time_1pct_s'])} s, rpm overshoot {x['rpm']['peak_overshoot']:.2f} rpm")
print()

# ---- convergence table ---------------------------------------------------------------------------
def figures(stem, variant):
    path = os.path.join(RESULTS, stem + ".summary.json") if variant == "base" else \
        os.path.join(RESULTS, "convergence", f"{stem}.{variant}.summary.json")
    s = load_json(path)
    e = event(s)
    x = {"mean_power_W": s["channels"]["power_W"]["mean"], "step_s": s["step_s"]}
    for ch in ("power_W", "thrust_N") + (("rpm",) if "rpm" in e else ()):
        x[f"{ch}_settle_5pct_s"] = e[ch]["settling_time_5pct_s"]
        x[f"{ch}_settle_1pct_s"] = e[ch]["settling_time_1pct_s"]
    if stem == "d_yaw_step":
        series = os.path.join(RESULTS, "d_yaw_step.csv") if variant == "base" else \
            (os.path.join(SERIES, f"d_yaw_step.{variant}.csv") if SERIES else None)
        if series and os.path.exists(series):
            own = revolution_settling(series, e["time_s"], x["mean_power_W"])
            x["revolution_mean_power_settle_5pct_s"], x["revolution_mean_power_settle_1pct_s"] = own
    return x


def change(v, b):
    if v is None or b is None:
        return math.inf if (v is None) != (b is None) else None  # settled in one run only: flagged
    if b == 0.0:
        return 0.0 if v == 0.0 else math.inf
    return 100.0 * (v / b - 1.0)


conv = []
for stem, label, _ in CASES:
    base = figures(stem, "base")
    for variant, vlabel in VARIANTS:
        x = figures(stem, variant)
        row = {"case": stem, "variant": variant, "step_s": x["step_s"]}
        for k, v in x.items():
            if k == "step_s":
                continue
            row[k] = v
            row[k + "_change_pct"] = change(v, base.get(k))
        settle = [abs(row[k]) for k in row if k.endswith("_s_change_pct") and row[k] is not None]
        row["max_settle_change_pct"] = max(settle) if settle else None
        conv.append(row)

keys = []
for row in conv:
    keys += [k for k in row if k not in keys]
with open(os.path.join(RESULTS, "convergence.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=keys, lineterminator="\n")
    w.writeheader()
    for row in conv:
        w.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in keys})

print("| case | " + " | ".join(l for _, l in VARIANTS) + " |")
print("| --- |" + " --- |" * len(VARIANTS))
for stem, label, _ in CASES:
    cells = []
    for variant, _ in VARIANTS:
        row = next(r for r in conv if r["case"] == stem and r["variant"] == variant)
        if variant == "base":
            t = [f"{row[k]:.2f}" if row[k] is not None else "never" for k in
                 ("power_W_settle_5pct_s", "power_W_settle_1pct_s")]
            cells.append(f"P̄ {row['mean_power_W'] / 1e3:.2f} kW; power settles {t[0]} / {t[1]} s")
        else:
            ms = row["max_settle_change_pct"]
            cells.append(f"P̄ {row['mean_power_W_change_pct']:+.1e} %; settling ≤ {fmt(ms, 2) if ms is not None else '—'} %")
    print(f"| {label} | " + " | ".join(cells) + " |")
worst = {v: (max(abs(r["mean_power_W_change_pct"]) for r in conv if r["variant"] == v),
             max((r["max_settle_change_pct"] for r in conv if r["variant"] == v and r["max_settle_change_pct"] is not None),
                 default=None)) for v, _ in VARIANTS if v != "base"}
for v, (p, st) in worst.items():
    print(f"{v}: largest change of a mean power {p:.1e} %, of a settling time {fmt(st)} %")
