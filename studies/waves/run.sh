#!/usr/bin/env bash
# Waves over DOE RM1's disc (issue 9, model.md §8): the seed thesis' sea state (JONSWAP Hs 2 m, Tp 7 s,
# 40 frequencies x 10 directions, spreading exponent 24) on RM1 (D = 20 m, hub 20 m deep in 50 m of water,
# 2 m/s, TSR 7 at a fixed 13.37 rpm), waves along the current (0 deg) and across it (90 deg), with the wave
# kinematics at every node and element ("distributed") and at the hub only ("hub", the thesis' OrcaFlex
# coupling); then the axial case at Tp 5, 10 and 14 s. 1800 s after a 60 s start-up each (long enough at
# Tp 7 s for every pair of the 400 wave components to beat at least once, model.md §8). See README.md.
#
# Uses build/bin/hydrobem (built with ./bootstrap.sh build when missing); HYDROBEM_THREADS=N (default 2).
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
threads=${HYDROBEM_THREADS:-2}
out=studies/waves/results
rm -rf "$out"
mkdir -p "$out"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# Each variant of cases/base.json: direction, sampling and peak period (the same seed: the same sea).
variant() {  # name direction_deg sampling tp_s
  python3 - "$study/cases/base.json" "$scratch/$1.json" "$2" "$3" "$4" "$root/blades/rm1.json" <<'PY'
import json, sys
src, dst, direction, sampling, tp, blade = sys.argv[1:]
c = json.load(open(src))
c["blade"] = blade
c["waves"].update({"direction_deg": float(direction), "sampling": sampling, "tp_s": float(tp)})
json.dump(c, open(dst, "w"), indent=1)
PY
  "$hb" simulate "$scratch/$1.json" -o "$scratch/$1.csv" --summary "$out/$1.summary.json" --threads "$threads"
}
for d in 0 90; do
  for s in distributed hub; do variant "dir${d}_${s}_tp7" "$d" "$s" 7; done
done
for tp in 5 10 14; do
  for s in distributed hub; do variant "dir0_${s}_tp${tp}" 0 "$s" "$tp"; done
done
# The sea state at the hub and at the top of the disc, without a rotor (realised Hs and Tp on stderr).
"$hb" waves "$scratch/dir0_distributed_tp7.json" --point 0,0,-20 --point 0,0,-10 --duration 1860 --step 0.1 \
  -o "$scratch/kinematics.csv" 2> "$out/realised_sea_state.txt"
# Power over 100 s of the window, for the plot.
python3 - "$scratch" "$out" <<'PY'
import csv, sys
scratch, out = sys.argv[1:]
with open(f"{out}/power_100s.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time_s", "dir0_distributed", "dir0_hub", "dir90_distributed", "dir90_hub"])
    cols = []
    for name in ["dir0_distributed_tp7", "dir0_hub_tp7", "dir90_distributed_tp7", "dir90_hub_tp7"]:
        rows = [r for r in csv.DictReader(open(f"{scratch}/{name}.csv")) if 100.0 <= float(r["time_s"]) <= 200.0]
        cols.append(rows)
    for k in range(len(cols[0])):
        w.writerow([cols[0][k]["time_s"]] + [c[k]["power_W"] for c in cols])
PY
python3 studies/waves/summarize.py
"$py" studies/waves/plot.py
