#!/usr/bin/env bash
# A tidal site for RM1 (model.md §11; issue 20, in progress): a semi-diurnal channel's constituents, its year of
# flood and ebb at the hub, and RM1's energy from it — at the hub speed and against IEC TS 62600-200's
# power-weighted speed under a 1/7 power law, with an ebb as strong as the flood and one 10 % weaker.
# The fixed-yaw rotor (the ebb from behind) and blockage are still to come. See README.md.
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
out=studies/tidal-site/results
rm -rf "$out"
mkdir -p "$out"
site=studies/tidal-site/constituents.csv

# 1. The year at 10 minutes (the CSV of a month is kept for the plot; the year's summary is on stderr).
"$hb" tide "$site" -o "$out/tide_month.csv" --duration 2592000 2> "$out/tide_month.txt"
"$hb" tide "$site" -o /dev/null 2> "$out/tide_year.txt"

# 2. RM1's power curve (500 kW at 11.5 rpm, variable-speed pitch) over the tide, per direction.
rm1=(blades/rm1.json --rated-power 500000 --rpm-range 0:11.5 --cut-in 0.5 --cut-out 4.0 --speeds 0:4:0.05)
"$hb" power-curve "${rm1[@]}" --resource "tide:$site" --summary "$out/energy_uniform.json" -o "$out/power_curve_uniform.csv"
"$hb" power-curve "${rm1[@]}" --resource "tide:$site" --ebb-speed-factor 0.9 --summary "$out/energy_weak_ebb.json" -o /dev/null
"$hb" power-curve "${rm1[@]}" --resource "tide:$site" --shear power:7 --summary "$out/energy_shear_hub.json" \
  -o "$out/power_curve_shear_hub.csv"
"$hb" power-curve "${rm1[@]}" --resource "tide:$site" --shear power:7 --reference pwa --summary "$out/energy_shear_pwa.json" \
  -o "$out/power_curve_shear_pwa.csv"

need_python "the summary and the plot"
"$py" "$study/summarize.py" "$out" > "$out/summary.md"
"$py" "$study/plot.py" "$out"
