#!/usr/bin/env bash
# DOE RM1 transients with the unsteady BEM and Øye's dynamic wake (`hydrobem simulate`, model.md §7) at
# 2 m/s and TSR 7: start-up from a zero wake, rpm step, current step, yaw step and the start-up of a free
# rotor with a k_opt generator law; settling times against the steady `curve --high-induction spera`
# values, and the convergence in time step and azimuthal mesh. See README.md.
#
# Uses build/bin/hydrobem (built with ./bootstrap.sh build when missing); HYDROBEM_BUILD=DIR uses
# DIR/bin/hydrobem instead (DIR relative to the repository root, or absolute), and HYDROBEM_THREADS=N gives
# each simulation N threads (default 1), e.g.
#   HYDROBEM_BUILD=build-release studies/transients-rm1/run.sh
set -euo pipefail
study="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$study/../common.sh"  # root (the working directory), hb (HYDROBEM_BUILD=DIR), py, need_python
# One thread per run by default (the outputs are the same for any count): the convergence runs go side by
# side instead, which keeps the cores busy without OpenMP's spinning threads competing on a loaded machine.
threads=${HYDROBEM_THREADS:-1}
cases=studies/transients-rm1/cases
out=studies/transients-rm1/results
rm -rf "$out"
mkdir -p "$out/steady" "$out/convergence" "$out/checks"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# 1. Steady reference (model.md §3 with the Spera correction, as in the simulations): the Cp curve at
#    2 m/s on a 0.05 TSR grid, and the steady point at each case's new conditions.
"$hb" curve blades/rm1.json --speed 2 --tsr 2:12:0.05 --high-induction spera -o "$out/steady/cp_curve.csv"
"$hb" curve blades/rm1.json --speed 2 --tsr 7 --high-induction spera -o "$out/steady/tsr7.csv"
"$hb" curve blades/rm1.json --speed 2 --tsr 3.5 --high-induction spera -o "$out/steady/tsr3.5.csv"
"$hb" curve blades/rm1.json --speed 1.75 --rpm 13.3690152 --high-induction spera -o "$out/steady/speed1.75.csv"
"$hb" curve blades/rm1.json --speed 2 --tsr 7 --yaw 20 --azimuths 36 --skew pitt-peters --high-induction spera \
  -o "$out/steady/yaw20.csv"

# 2. The generator law of the free rotor: Q_gen = k_opt Ω², with k_opt = ½ρπR⁵ Cp_max/λ_opt³ from the curve's
#    best row. Since Cp_max ½ρπR²U³ = P_max and λ_opt = Ω_opt R/U, this is k_opt = P_max/Ω_opt³: the torque
#    law that holds the rotor at λ_opt in any current. Read from the curve's columns by name.
read -r tsr_opt cp_max k_opt < <(awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  best == "" || $col["cp"] > best { best = $col["cp"]; t = $col["tsr"]; p = $col["power_W"]; w = $col["rpm"] * 3.14159265358979324 / 30 }
  END { printf "%s %s %.9g\n", t, best, p / (w * w * w) }' "$out/steady/cp_curve.csv")
echo "transients-rm1: Cp_max = $cp_max at TSR $tsr_opt; k_opt = $k_opt N m s^2" >&2

# Inertia about the shaft: OpenFAST's RM1 model (r-test MHK_RM1_Fixed): rotor 92,170 kg m² (two 2,467 kg
# blades and the hub) plus the generator's 139.5 kg m² seen through the 53:1 gearbox, 139.5 · 53² =
# 391,856 kg m²: 4.84e5 kg m² in all (README, "Case e").
inertia=4.84e5
free_rotor() {  # $1: the case file to write, $2: inertia (kg m²)
  sed -e '/"rotor_speed_rpm"/d' \
      -e "s|\"pitch_deg\": 0,|\"rotor\": { \"initial_rpm\": 1, \"inertia_kgm2\": $2, \"generator\": { \"k_opt\": $k_opt } },\n  \"pitch_deg\": 0,|" \
      "$cases/a_start_up.json" > "$1"
}
free_rotor "$out/e_free_rotor.case.json" "$inertia"

# 3. The five cases (series every 0.2 s, summary over the last 30 s), and two checks of the yawed steady
#    state of case (d): the quasi-steady mode (dynamic_wake false) and item 4's total-speed momentum balance.
run() {  # $1: case file, $2: output stem
  "$hb" simulate "$1" -o "$2.csv" --summary "$2.summary.json" --threads "$threads"
}
for c in a_start_up b_rpm_step c_current_step d_yaw_step; do
  run "$cases/$c.json" "$out/$c"
done
run "$out/e_free_rotor.case.json" "$out/e_free_rotor"
sed -e 's/"dynamic_wake": true/"dynamic_wake": false/' -e "s|\"\.\./\.\./\.\./blades/rm1\.json\"|\"$root/blades/rm1.json\"|" \
  "$cases/d_yaw_step.json" > "$scratch/d_quasi_steady.json"
run "$scratch/d_quasi_steady.json" "$scratch/d_yaw_step_quasi_steady"
mv "$scratch/d_yaw_step_quasi_steady.summary.json" "$out/checks/"
sed -e 's/"momentum": "normal"/"momentum": "total"/' -e "s|\"\.\./\.\./\.\./blades/rm1\.json\"|\"$root/blades/rm1.json\"|" \
  "$cases/d_yaw_step.json" > "$scratch/d_momentum_total.json"
run "$scratch/d_momentum_total.json" "$out/checks/d_yaw_step_momentum_total"

# 4. Convergence (issue 7, acceptance 3): every case with Δt halved (0.005 s) and with the azimuthal mesh
#    doubled (72), plus Δt = 0.1 s as a check of how coarse a step the study could take. Series (every
#    0.2 s as in the base runs) go to a scratch folder, summaries to results/convergence.
variant() {  # $1: case file, $2: stem, $3...: sed expressions
  local file=$1 stem=$2
  shift 2
  local args=(-e "s|\"\.\./\.\./\.\./blades/rm1\.json\"|\"$root/blades/rm1.json\"|")
  for e in "$@"; do args+=(-e "$e"); done
  sed "${args[@]}" "$file" > "$scratch/$stem.json"
  sed "${args[0]}" "${args[1]}" "$file" | cmp -s - "$scratch/$stem.json" && { echo "transients-rm1: $stem: no change" >&2; exit 1; }
  "$hb" simulate "$scratch/$stem.json" -o "$scratch/$stem.csv" --summary "$out/convergence/$stem.summary.json" \
    --threads "$threads" &
  pids+=($!)
}
pids=()
for c in a_start_up b_rpm_step c_current_step d_yaw_step e_free_rotor; do
  file="$cases/$c.json"
  [ "$c" = e_free_rotor ] && file="$out/e_free_rotor.case.json"
  variant "$file" "$c.dt_half" 's/"step_s": 0.01,/"step_s": 0.005,/' 's/"output_every": 20 /"output_every": 40 /'
  variant "$file" "$c.azimuths_double" 's/"azimuths": 36 /"azimuths": 72 /'
  variant "$file" "$c.dt_0.1" 's/"step_s": 0.01,/"step_s": 0.1,/' 's/"output_every": 20 /"output_every": 2 /'
done
for p in "${pids[@]}"; do wait "$p"; done  # each run's exit status: set -e stops at the first failure

# 5. Sensitivity of case (e) to the assumed inertia (README): half and twice 4.84e5 kg m².
for f in 0.5 2; do
  free_rotor "$scratch/e_inertia_x$f.json" "$(awk -v i="$inertia" -v f="$f" 'BEGIN { printf "%.6g", i * f }')"
  sed -i "s|\"\.\./\.\./\.\./blades/rm1\.json\"|\"$root/blades/rm1.json\"|" "$scratch/e_inertia_x$f.json"
  "$hb" simulate "$scratch/e_inertia_x$f.json" -o /dev/null --summary "$out/checks/e_free_rotor.inertia_x$f.summary.json" \
    --threads "$threads"
done

# 6. Tables (standard library only) and figure (matplotlib lives in the system Python).
need_python "tables and plot"
"$py" "$study/summarize.py" "$scratch"  # writes results/settling.csv and results/convergence.csv, prints both
"$py" "$study/plot.py"  # without matplotlib: one line saying what to install, exit 1
