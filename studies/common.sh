# Sourced by every study's run.sh once it has set `study` (its own folder), after `set -euo pipefail`:
# makes the repository root the working directory and sets
#   root  the repository root;
#   hb    the CLI: build/bin/hydrobem (built with ./bootstrap.sh build when missing), or DIR/bin/hydrobem with
#         HYDROBEM_BUILD=DIR (relative to the root, or absolute; never built here);
#   py    the Python for tables and plots: the system one, where Debian's python3-matplotlib lives (another
#         python3 may come first in PATH).
# need_python WHAT exits with one line saying what to install when there is no Python (WHAT: what is skipped).
root="$(cd "$study/../.." && pwd)"
cd "$root"
build=${HYDROBEM_BUILD:-build}
if [ "$build" = build ]; then
  [ -x build/bin/hydrobem ] || ./bootstrap.sh build
elif [ ! -x "$build/bin/hydrobem" ]; then
  echo "$(basename "$study"): no $build/bin/hydrobem; build it first (cmake --build $build)" >&2
  exit 1
fi
hb="$build/bin/hydrobem"
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
need_python() {
  command -v "$py" >/dev/null && return 0
  echo "$(basename "$study"): $1 skipped: no python3; install it with \`apt-get install python3 python3-matplotlib\`" >&2
  exit 1
}
