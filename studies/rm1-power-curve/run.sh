#!/usr/bin/env bash
# DOE RM1 power curve, 500 kW rated at 11.5 rpm, variable-speed pitch control (default) and variable-speed
# stall control, annual energy over a Rayleigh resource of mean 1.5 m/s, cavitation margin at 20 m hub depth.
# See README.md.
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
out=studies/rm1-power-curve/results
mkdir -p "$out"

site=(blades/rm1.json --rated-power 500000 --rpm-range 0:11.5 --cut-in 0.5 --resource rayleigh:1.5)
common=("${site[@]}" --cut-out 3.0)

# 1. The two control laws on the study's speed grid (hub depth 20 m comes from the blade file).
"$hb" power-curve "${common[@]}" --speeds 0:3.5:0.05 --control variable-speed-pitch \
  --summary "$out/energy_pitch.json" -o "$out/power_curve_pitch.csv"
"$hb" power-curve "${common[@]}" --speeds 0:3.5:0.05 --control variable-speed-stall \
  --summary "$out/energy_stall.json" -o "$out/power_curve_stall.csv"

# 2. Checks of the energy integration (README, caveats), summaries only (the curves go to a scratch folder):
#    the pitch curve on a grid that ends at the cut-out speed, so that no interval holds the cut-out step;
#    the study's grid with the cut-out 1 mm/s above the listed 3.0 m/s (the energy is continuous in it);
#    and a fine grid from cut-in to cut-out, for the grid-converged energy and hours at rated.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$hb" power-curve "${common[@]}" --speeds 0:3.0:0.05 --control variable-speed-pitch \
  --summary "$out/energy_pitch_grid_to_cutout.json" -o "$scratch/grid_to_cutout.csv"
"$hb" power-curve "${site[@]}" --cut-out 3.001 --speeds 0:3.5:0.05 --control variable-speed-pitch \
  --summary "$out/energy_pitch_cutout_3001.json" -o "$scratch/cutout_3001.csv"
"$hb" power-curve "${common[@]}" --speeds 0.5:3.0:0.005 --control variable-speed-pitch \
  --summary "$out/energy_pitch_fine_grid.json" -o "$scratch/fine_grid.csv"

# 3. The knee of the curve on a fine grid: rated rpm, pitch 0, around the rated current speed, where
#    thrust peaks and the cavitation margin is smallest.
"$hb" curve blades/rm1.json --rpm 11.5 --pitch 0 --speed 1.9:1.92:0.0005 -o "$out/rated_knee.csv"

# 4. Figure (matplotlib lives in the system Python).
need_python "plot"
"$py" "$study/plot.py"  # without matplotlib: one line saying what to install, exit 1
