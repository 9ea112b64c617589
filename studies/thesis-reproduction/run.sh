#!/usr/bin/env bash
# The seed thesis' 3 m ocean-current turbine (Hacker 2013, chapter 4) side by side with hydrobem: the rotor
# fitted to the thesis' Table 5 (fit.json → blades/snmrec-3m.json), then Table 5 / Figure 12, off-axis flow
# (§4.1.1.2), the transients (§4.1.2) and the waves (§4.1.3, Table 6). See README.md.
#
# Uses build/bin/hydrobem (built with ./bootstrap.sh build when missing); HYDROBEM_BUILD=DIR uses
# DIR/bin/hydrobem instead, HYDROBEM_THREADS=N gives each run N threads (default: all cores; the outputs are
# the same for any count).
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
threads=${HYDROBEM_THREADS:-0}
out=studies/thesis-reproduction/results
rm -rf "$out"
mkdir -p "$out/fit" "$out/steady" "$out/yaw" "$out/transients" "$out/waves"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
SECONDS=0

# 1. The rotor: `optimize` with the fit objective against Table 5 (TSR 0.5–9), then the pitch folded into the
#    twist so that blades/snmrec-3m.json runs at pitch 0 (twist + pitch is what the elements see, model.md §1).
"$hb" optimize "$study/fit.json" -o "$scratch/snmrec-3m.json" --summary "$out/fit/summary.json" \
  --history "$out/fit/history.csv" --threads "$threads"
python3 - "$scratch/snmrec-3m.json" "$out/fit/summary.json" blades/snmrec-3m.json <<'PY'
import json, sys
src, summary, dst = sys.argv[1:]
b = json.load(open(src))
s = json.load(open(summary))
pitch = s["best"]["pitch_deg"]
for st in b["stations"]:
    st["twist_deg"] += pitch
b["name"] = "SNMREC 3 m ocean-current turbine (fitted to Hacker 2013, Table 5)"
b["source"] = (f"hydrobem optimize studies/thesis-reproduction/fit.json ({s['nlopt']['algorithm']}, "
               f"{s['nlopt']['evaluations']} evaluations), its pitch {pitch:.6f} deg folded into the twist; "
               "see studies/thesis-reproduction/README.md")
json.dump(b, open(dst, "w"), indent=2)
open(dst, "a").write("\n")
PY
rm -rf blades/snmrec-3m_airfoils
cp -r "$scratch/snmrec-3m_airfoils" blades/snmrec-3m_airfoils
blade=blades/snmrec-3m.json
# The start of the fit, Glauert's optimum rotor at TSR 4.1 with these airfoils (`design`, as the study's design
# block), for the geometry plot: r/R, chord, twist at pitch 0 and local solidity.
P=blades/polars/naca44xx
"$hb" design --tsr 4.1 --blades 3 --tip-radius 1.5 --hub-radius 0.15 \
  --airfoils "0.1:$P/naca4412_re1.0e6.csv,0.4:$P/naca4415_re1.0e6.csv,0.7:$P/naca4418_re1.0e6.csv,1.0:$P/naca4421_re1.0e6.csv" \
  -o "$scratch/schmitz.json"
python3 - "$scratch/schmitz.json" "$out/fit/schmitz_start.csv" <<'PY'
import csv, json, math, sys
b = json.load(open(sys.argv[1]))
B, R = b["rotor"]["blades"], b["rotor"]["tip_radius_m"]
with open(sys.argv[2], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["r_over_R", "chord_m", "twist_deg", "local_solidity"])
    for s in b["stations"]:
        w.writerow([s["r_m"] / R, s["chord_m"], s["twist_deg"], B * s["chord_m"] / (2 * math.pi * s["r_m"])])
PY
echo "thesis-reproduction: fitted the rotor (${SECONDS} s)" >&2

# The thesis' comparisons run without Prandtl's hub loss (its §4.1) and with a Glauert/Spera high-induction
# correction; the same switches as the fit.
steady=(--speed 1.6 --no-hub-loss --high-induction spera)

# 2. Table 5 / Figure 12: the table's TSRs, and a 0.01 grid for the maxima.
tsrs=$(python3 -c "import csv; print(','.join(r['tsr'] for r in csv.DictReader(open('$study/data/table5.csv'))))")
"$hb" curve "$blade" "${steady[@]}" --tsr "$tsrs" -o "$out/steady/table5.csv"
"$hb" curve "$blade" "${steady[@]}" --tsr 0:9:0.01 -o "$out/steady/fine.csv"

# 3. Off-axis flow at 41.76 rpm: steady (curve, 36 blade positions) and unsteady (simulate, mean over the
#    last 5 revolutions of 20 s from the steady wake), each with Pitt–Peters and Glauert's K; the unsteady
#    runs also with the thesis' total-speed momentum balance (README, Model).
for skew in pitt-peters glauert; do
  "$hb" curve "$blade" "${steady[@]}" --rpm 41.76 --yaw 0:30:5 --azimuths 36 --skew "$skew" \
    -o "$out/yaw/steady_$skew.csv"
done
yaw_case() {  # name yaw_deg skew momentum
  python3 - "$study/cases/yaw.json" "$scratch/$1.json" "$2" "$3" "$4" "$root/$blade" <<'PY'
import json, sys
src, dst, yaw, skew, momentum, blade = sys.argv[1:]
c = json.load(open(src))
c.update({"blade": blade, "yaw_deg": float(yaw), "skew": skew, "momentum": momentum})
json.dump(c, open(dst, "w"), indent=1)
PY
  "$hb" simulate "$scratch/$1.json" -o /dev/null --summary "$out/yaw/$1.summary.json" --threads "$threads"
}
for yaw in 0 5 10 15 20 25 30; do
  yaw_case "pitt-peters_normal_yaw$yaw" "$yaw" pitt-peters normal
  yaw_case "glauert_normal_yaw$yaw" "$yaw" glauert normal
  yaw_case "glauert_total_yaw$yaw" "$yaw" glauert total
done
echo "thesis-reproduction: off-axis flow done (${SECONDS} s)" >&2

# 4. Transients from a zero wake (the thesis' start), with the thesis' momentum form.
for c in startup_rpm_step current_step; do
  "$hb" simulate "$study/cases/$c.json" -o "$out/transients/$c.csv" --summary "$out/transients/$c.summary.json" \
    --threads "$threads"
done
"$hb" curve "$blade" "${steady[@]}" --rpm 41.76,20.37 -o "$out/transients/steady_rpm.csv"
"$hb" curve "$blade" --speed 1.4 --no-hub-loss --high-induction spera --rpm 41.76 -o "$out/transients/steady_1.4.csv"

# 5. Waves (Table 6): JONSWAP Hs 2 m, Tp 7 s, 40 frequencies × 10 directions, spreading exponent 24, axial and
#    90° waves, sampled at the hub (the thesis' OrcaFlex tool) and over the disc (its Matlab reference).
wave_case() {  # name direction_deg sampling [spectrum doppler]
  python3 - "$study/cases/waves.json" "$scratch/$1.json" "$2" "$3" "${4:-jonswap}" "${5:-false}" "$root/$blade" <<'PY'
import json, sys
src, dst, direction, sampling, spectrum, doppler, blade = sys.argv[1:]
c = json.load(open(src))
c["blade"] = blade
c["waves"].update({"direction_deg": float(direction), "sampling": sampling, "spectrum": spectrum})
if spectrum != "jonswap":
    del c["waves"]["gamma"]
if doppler == "true":
    c["waves"]["doppler"] = True
json.dump(c, open(dst, "w"), indent=1)
PY
  "$hb" simulate "$scratch/$1.json" -o "$scratch/$1.csv" --summary "$out/waves/$1.summary.json" --threads "$threads"
}
for d in 0 90; do
  for s in hub distributed; do wave_case "dir${d}_$s" "$d" "$s"; done
  # The Matlab model's Pierson–Moskowitz spectrum with the same Hs and Tp.
  wave_case "dir${d}_distributed_pm" "$d" distributed pierson-moskowitz
done
# The Doppler shift by the current (model.md §8's option), for waves along it (across it, the components
# spread against the current are blocked at the spectrum's high frequencies).
wave_case dir0_hub_doppler 0 hub jonswap true
# The slopes dP/dU at 41.76 rpm that bound the wave response (README): steady (curve at 1.6 ± 0.05 m/s) and
# with the wake frozen (the first sample after a ±0.05 m/s current step from the steady wake).
"$hb" curve "$blade" --speed 1.55,1.65 --no-hub-loss --high-induction spera --rpm 41.76 -o "$scratch/slope.csv"
for du in -0.05 0.05; do
  python3 - "$study/cases/current_step.json" "$scratch/frozen$du.json" "$du" "$root/$blade" <<'PY'
import json, sys
src, dst, du, blade = sys.argv[1:]
c = json.load(open(src))
c.update({"blade": blade, "initial_wake": "steady", "time": {"step_s": 0.01, "duration_s": 0.2, "output_every": 1},
          "current_speed_mps": {"table": [[0, 1.6], [0.1, 1.6 + float(du)]], "interpolation": "step"},
          "summary": {"window_s": [0.0, 0.2]}})
json.dump(c, open(dst, "w"), indent=1)
PY
  "$hb" simulate "$scratch/frozen$du.json" -o /dev/null --summary "$scratch/frozen$du.summary.json" --threads "$threads"
done
python3 - "$scratch" "$out/waves/slopes.json" <<'PY'
import csv, json, sys
scratch, dst = sys.argv[1:]
p = [float(r["power_W"]) for r in csv.DictReader(open(f"{scratch}/slope.csv"))]
f = [json.load(open(f"{scratch}/frozen{du}.summary.json"))["events"][0]["power_W"]["value_after"] for du in ("-0.05", "0.05")]
json.dump({"steady_W_per_mps": (p[1] - p[0]) / 0.1, "frozen_W_per_mps": (f[1] - f[0]) / 0.1}, open(dst, "w"), indent=1)
PY
# 100 s of power for the plot.
python3 - "$scratch" "$out/waves/power_100s.csv" <<'PY'
import csv, sys
scratch, dst = sys.argv[1:]
names = ["dir0_hub", "dir0_distributed", "dir90_hub", "dir90_distributed"]
cols = [[r for r in csv.DictReader(open(f"{scratch}/{n}.csv")) if 100.0 <= float(r["time_s"]) <= 200.0] for n in names]
with open(dst, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time_s"] + [f"{n}_power_W" for n in names])
    for k in range(len(cols[0])):
        w.writerow([cols[0][k]["time_s"]] + [c[k]["power_W"] for c in cols])
PY
echo "thesis-reproduction: waves done (${SECONDS} s)" >&2

# 6. Tables (results/*.csv, Markdown on stdout) and plots.
python3 "$study/summarize.py" > "$out/tables.md"
"$py" "$study/plot.py"
echo "thesis-reproduction: done in ${SECONDS} s; tables in $out/tables.md" >&2
