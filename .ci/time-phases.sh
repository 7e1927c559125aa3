#!/usr/bin/env bash
# Times each phase of the test command (docs/hardening.md): wall and CPU time (user + sys of all
# children) per phase, appended to $RCL_TIMES (default phase-times.txt). Run it in a clean clone;
# RCL_COLD_CCACHE=DIR uses DIR, emptied first, as the ccache, to measure a machine without one.
# RCL_PHASES="deps build ctest asan-quick" runs only those phases: these four are the README's
# test command outside CI; asan, tsan and fuzz are what CI adds.
set -uo pipefail
cd "$(dirname "$0")/.."
TIMES="${RCL_TIMES:-$PWD/phase-times.txt}"
if [ -n "${RCL_COLD_CCACHE:-}" ]; then
  export CCACHE_DIR="$RCL_COLD_CCACHE"
  rm -rf "$CCACHE_DIR" && mkdir -p "$CCACHE_DIR"
fi
PHASES=" ${RCL_PHASES:-deps build ctest asan-quick asan tsan fuzz} "
phase() {
  local name=$1
  shift
  [[ $PHASES == *" $name "* ]] || return 0
  /usr/bin/time -f "$name rc=%x wall=%e s cpu=%U+%S s" -a -o "$TIMES" "$@" >"phase-$name.log" 2>&1
  echo "  load average after $name: $(cut -d' ' -f1-3 /proc/loadavg)" >>"$TIMES"
}
: >"$TIMES"
phase deps bash .ci/install-deps.sh build main tests editors hardening
phase build bash .ci/build.sh -DRCL_BUILD_TESTS=ON
phase ctest ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 300
# The test command's default hardening (outside CI), then what CI adds (RCL_HARDENING=full).
phase asan-quick env RCL_SANITIZE_ONLY=quick bash .ci/sanitize.sh
phase asan env RCL_SANITIZE_ONLY=asan bash .ci/sanitize.sh
phase tsan env RCL_SANITIZE_ONLY=tsan bash .ci/sanitize.sh
phase fuzz bash .ci/fuzz.sh
cat "$TIMES"
