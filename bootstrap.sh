#!/usr/bin/env bash
# Set-up on a fresh Debian 12 machine: installs missing packages, builds, then
#   ./bootstrap.sh run  [hydrobem curve options]   builds the CLI, prints the default rotor's (DOE RM1) Cp/Ct/Cq table
#   ./bootstrap.sh test [STAGE...]                 the whole test suite (what CI runs), in three stages:
#       normal     builds everything (tests, benchmarks) in build/ and runs the test suite (ctest)
#       sanitize   the same suite built under AddressSanitizer + UBSan in build-asan/ (UBSan halts on an error)
#       fuzz       builds the libFuzzer targets with clang in build-fuzz/, runs each 30 s on its corpus
#     default: all three, in that order; name stages to run only those
#   ./bootstrap.sh build                           only builds (everything, in build/)
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
[ $# -gt 0 ] && shift
stages=()
case "$mode" in
  run|build) ;;
  test)
    for s in "$@"; do
      case "$s" in
        normal|sanitize|fuzz) stages+=("$s") ;;
        *) echo "bootstrap: unknown test stage '$s' (normal, sanitize or fuzz)" >&2; exit 2 ;;
      esac
    done
    [ ${#stages[@]} -eq 0 ] && stages=(normal sanitize fuzz)
    set -- ;;
  *) echo "usage: ./bootstrap.sh [run|test [normal|sanitize|fuzz]...|build] [options]" >&2; exit 2 ;;
esac

# xvfb's recommends, which --no-install-recommends leaves out: XFoil under Xvfb needs xauth (for xvfb-run)
# and the X core fonts of xfonts-base (without them XFoil exits at its first plot, X_OpenFont BadName).
packages=(g++ cmake make libeigen3-dev libnlopt-cxx-dev libcli11-dev nlohmann-json3-dev catch2 xfoil xvfb xauth xfonts-base)
# The fuzz stage's compiler: clang with libFuzzer, and clang's OpenMP runtime.
[[ " ${stages[*]} " == *" fuzz "* ]] && packages+=(clang libfuzzer-14-dev libomp-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq >&2
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# Configure every time (cheap once configured): a configure that failed earlier leaves a cache but no build files.
configure() { cmake -S . -B "$@" >&2; }
stage() {  # name, then the command; prints the stage's wall time
  local name=$1 start=$SECONDS
  shift
  echo "bootstrap: test stage $name" >&2
  "$@"
  echo "bootstrap: test stage $name passed in $((SECONDS - start)) s" >&2
}
normal() {
  configure build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j2 >&2
  ctest --test-dir build --output-on-failure -j2
}
sanitize() {
  # -O1 with line tables: ASan's advice, and GCC compiles it in 0.6 of -O2 -g's time under the sanitizers.
  configure build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DHYDROBEM_SANITIZE=address,undefined -DHYDROBEM_BUILD_BENCH=OFF
  cmake --build build-asan -j2 >&2
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j2
}
fuzz() {
  configure build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DHYDROBEM_FUZZ=ON \
    -DHYDROBEM_BUILD_TESTS=OFF -DHYDROBEM_BUILD_BENCH=OFF
  cmake --build build-fuzz -j2 --target fuzz_targets >&2
  tests/fuzz/run.sh --build build-fuzz --seconds 30 --jobs 2
}

case "$mode" in
  run) configure build -DCMAKE_BUILD_TYPE=Release
       # run builds only the CLI it runs: the test suite is most of the build.
       cmake --build build -j2 --target hydrobem >&2
       exec build/bin/hydrobem curve blades/rm1.json "$@" ;;
  test) for s in "${stages[@]}"; do stage "$s" "$s"; done ;;
  build) configure build -DCMAKE_BUILD_TYPE=Release
         cmake --build build -j2 >&2 ;;
esac
