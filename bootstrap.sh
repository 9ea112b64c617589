#!/usr/bin/env bash
# Set-up on a fresh Debian 12 machine: installs missing packages, builds, then
#   ./bootstrap.sh run  [hydrobem curve options]   builds the CLI, prints the default rotor's (DOE RM1) Cp/Ct/Cq table
#   ./bootstrap.sh test                            builds everything, runs the whole test suite
#   ./bootstrap.sh build                           only builds (everything)
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
[ $# -gt 0 ] && shift
case "$mode" in
  run|test|build) ;;
  *) echo "usage: ./bootstrap.sh [run|test|build] [options]" >&2; exit 2 ;;
esac

# xvfb's recommends, which --no-install-recommends leaves out: XFoil under Xvfb needs xauth (for xvfb-run)
# and the X core fonts of xfonts-base (without them XFoil exits at its first plot, X_OpenFont BadName).
packages=(g++ cmake make libeigen3-dev libnlopt-cxx-dev libcli11-dev nlohmann-json3-dev catch2 xfoil xvfb xauth xfonts-base)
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
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >&2
# run builds only the CLI it runs: the test suite is most of the build.
case "$mode" in
  run) cmake --build build -j2 --target hydrobem >&2
       exec build/bin/hydrobem curve blades/rm1.json "$@" ;;
  test) cmake --build build -j2 >&2
        exec ctest --test-dir build --output-on-failure -j2 "$@" ;;
  build) cmake --build build -j2 >&2 ;;
esac
