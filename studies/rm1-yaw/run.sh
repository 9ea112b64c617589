#!/usr/bin/env bash
# DOE RM1 in a yawed current: Cp, thrust and the restoring yaw moment against yaw at 2 m/s and the
# design TSR, with the Pitt–Peters skewed-wake correction (default) and without it. See README.md.
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
out=studies/rm1-yaw/results
mkdir -p "$out"

# 1. Design TSR: maximum Cp at 2 m/s, pitch 0, on a 0.01 TSR grid.
"$hb" curve blades/rm1.json --speed 2 --tsr 4:9:0.01 --pitch 0 -o "$out/tsr_sweep.csv"
tsr=$(awk -F, 'NR == 2 || (NR > 2 && $6 > best) { best = $6; t = $2 } END { print t }' "$out/tsr_sweep.csv")
echo "rm1-yaw: design TSR at 2 m/s = $tsr" >&2

# 2. Yaw sweep 0-30 deg at that TSR (constant rpm), with and without the skewed-wake correction.
"$hb" curve blades/rm1.json --speed 2 --tsr "$tsr" --pitch 0 --yaw 0:30:2.5 --skew pitt-peters -o "$out/yaw_pitt_peters.csv"
"$hb" curve blades/rm1.json --speed 2 --tsr "$tsr" --pitch 0 --yaw 0:30:2.5 --skew none -o "$out/yaw_no_skew.csv"

# 3. Check (README, caveats): the TSR of maximum Cp at 30 deg yaw, to see what re-optimising the rpm recovers.
"$hb" curve blades/rm1.json --speed 2 --tsr 6:8:0.02 --pitch 0 --yaw 30 -o "$out/tsr_sweep_yaw30.csv"

# 4. Figure (matplotlib lives in the system Python).
need_python "plot"
"$py" "$study/plot.py"  # without matplotlib: one line saying what to install, exit 1
