#!/usr/bin/env bash
# The seed thesis' moored ocean-current turbine (Hacker 2013, §3.4 and §4.2) in hydrobem (model.md §10): the OCT
# of Tables 3-4 on one cable at 1.6 m/s and 41.76 rpm from a zero wake, its equilibrium over 0.5-2.5 m/s with the
# BCMs where the thesis has them, moved aft and removed, an rpm step and the thesis' wave case on the moored
# turbine. See README.md.
#
# Uses build/bin/hydrobem (built with ./bootstrap.sh build when missing); HYDROBEM_BUILD=DIR uses DIR/bin/hydrobem,
# HYDROBEM_THREADS=N gives each run N threads (default: all cores; the outputs are the same for any count).
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb, py, need_python
need_python "the cases, tables and plots"
threads=${HYDROBEM_THREADS:-0}
out=studies/moored-oct/results
rm -rf "$out"
mkdir -p "$out"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
SECONDS=0
"$py" "$study/make_cases.py" > "$out/system.txt"
cases=studies/moored-oct/cases

# 1. The thesis' §4.2 run, long enough to settle; 2. an rpm step; 3. the thesis' waves (§4.1.3) on the mooring.
for c in oct_1p6 oct_rpm_step oct_waves; do
  "$hb" simulate "$cases/$c.json" -o "$scratch/$c.csv" --summary "$out/$c.summary.json" --threads "$threads"
  "$py" "$study/summarize.py" series "$scratch/$c.csv" "$out/$c.csv"
done
# 4. The equilibrium table at the rotor's design TSR over 0.5-2.5 m/s: the BCMs as the thesis has them, moved
#    0.5 and 1 m aft, and removed.
for c in oct_equilibrium oct_bcm_aft_0.5 oct_bcm_aft_1.0 oct_bcm_none; do
  "$hb" equilibrium "$cases/$c.json" --speeds 0.5:2.5:0.1 --tsr 4.1 -o "$out/$c.csv" --threads "$threads" 2> "$out/$c.notes.txt"
done
"$py" "$study/summarize.py" tables "$out" > "$out/summary.md"
"$py" "$study/plot.py" "$out"
echo "moored-oct: done in ${SECONDS} s; results in $out" >&2
