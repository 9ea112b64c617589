#!/usr/bin/env bash
# DOE RM1 max-cp optimisation (issue 8's example study): chord and twist at 6 control points, pitch and TSR
# free, Ct <= 0.85 at 2 m/s, cavitation-free at 3 m/s (hub 20 m deep), shape limits, LD_SLSQP; then the
# best blade re-checked with curve and loads. See README.md.
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
out=studies/rm1-optimize/results
mkdir -p "$out/compare"

# 1. The optimisation (2 threads, as the README's timing).
"$hb" optimize studies/rm1-optimize/study.json -o "$out/best.json" --history "$out/history.csv" \
  --summary "$out/summary.json" --threads 2

# 2. best.json re-checked: Cp and Ct at 2 m/s, cavitation margin at 3 m/s (curve, and loads with the blade up).
# The best design's TSR and pitch at full precision from the summary's "best" object.
best() { awk -v key="\"$1\":" '/"best": \{/ { b = 1 } b && $1 == key { sub(/,$/, "", $2); print $2; exit }' "$out/summary.json"; }
tsr=$(best tsr)
pitch=$(best pitch_deg)
"$hb" curve "$out/best.json" --speed 2,3 --tsr "$tsr" --pitch "$pitch" -o "$out/best_check.csv"
"$hb" loads "$out/best.json" --speed 3 --tsr "$tsr" --pitch "$pitch" --azimuth 0 -o "$out/best_loads_3mps.csv"

# 3. The same limits with RM1's own chord and twist (pitch and TSR free), and both without the cavitation
# limit: what the blade shape itself gains.
for s in rm1-operating no-cavitation rm1-operating-no-cavitation; do
  # The summaries are the result; their blades (RM1 with a pitch, and one more design) go to compare/, not kept.
  "$hb" optimize "studies/rm1-optimize/$s.json" -o "$out/compare/$s-best.json" --summary "$out/$s-summary.json" --threads 2
done

# 4. The reference: RM1 itself at pitch 0 (Cp at 2 m/s, cavitation margin at 3 m/s) on a TSR grid.
"$hb" curve blades/rm1.json --speed 2 --tsr 3:12:0.05 --columns tsr,cp,ct -o "$out/rm1_cp_2mps.csv"
"$hb" curve blades/rm1.json --speed 3 --tsr 3:12:0.05 --columns tsr,min_cavitation_margin -o "$out/rm1_cavitation_3mps.csv"
