#!/usr/bin/env bash
# hydrobem's OpenMP regions under ThreadSanitizer (issue 18), once by hand, not in CI:
#   tests/tsan/run.sh [BUILD_DIR]        (default build-tsan; needs clang and libomp-14-dev)
# clang's libomp with its Archer tool (OMP_TOOL_LIBRARIES) tells TSan about OpenMP's barriers and tasks, so
# only real races are reported. First a planted race must be reported, then the parallel paths must be clean:
# curve (axial and yawed chunks), simulate (the mesh sweep and the blades each step; the moored OCT's body and
# lumped line advancing beside it) and optimize (finite differences, with the transient check), each on 2 threads.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-tsan}
archer=/usr/lib/llvm-14/lib/libarcher.so
[ -f "$archer" ] || { echo "tsan: $archer missing (apt-get install libomp-14-dev)" >&2; exit 2; }
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DHYDROBEM_SANITIZE=thread \
  -DHYDROBEM_BUILD_TESTS=OFF -DHYDROBEM_BUILD_BENCH=OFF >&2
cmake --build "$build" -j2 --target hydrobem >&2
export OMP_TOOL_LIBRARIES=$archer TSAN_OPTIONS="halt_on_error=1 exitcode=66 ignore_noninstrumented_modules=1"
clang++ -fopenmp -fsanitize=thread -g -O1 tests/tsan/planted_race.cpp -o "$build/planted_race"
if "$build/planted_race" >/dev/null 2>"$build/planted_race.log"; then
  echo "tsan: the planted race was not reported: this setup cannot see races" >&2; exit 1
fi
grep -q "WARNING: ThreadSanitizer: data race" "$build/planted_race.log"
echo "tsan: the planted race is reported" >&2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat >"$out/case.json" <<JSON
{ "schema_version": 1, "blade": "$PWD/blades/rm1.json", "time": { "step_s": 0.01, "duration_s": 3 },
  "rotor_speed_rpm": 13.369, "current_speed_mps": 2.0, "yaw_deg": 10 }
JSON
cli="$build/bin/hydrobem"
run() { echo "tsan: $*" >&2; "$@" >/dev/null; }
# 44 889 points, axial and yawed: many chunks, one thread writing while the other solves.
run "$cli" curve blades/rm1.json --tsr 0.5:12:0.01 --pitch -4:8:1 --yaw 0:30:15 --threads 2 -o "$out/curve.csv"
run "$cli" simulate "$out/case.json" --threads 2 -o "$out/series.csv"
sed -e "s|\"\.\./\.\./\.\./blades/|\"$PWD/blades/|" -e 's|"model": "catenary"|"model": "lumped-mass", "segments": 20|' \
  -e 's|"duration_s": 60.0|"duration_s": 1.0|' tests/moored/cases/oct_catenary.json >"$out/moored.json"
grep -q lumped-mass "$out/moored.json"
run "$cli" simulate "$out/moored.json" --threads 2 -o "$out/moored.csv"
run "$cli" optimize studies/rm1-optimize/study.json --threads 2 -o "$out/best.json"
echo "tsan: no data race in curve, simulate (fixed and moored) or optimize on 2 threads" >&2
