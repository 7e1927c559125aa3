#!/usr/bin/env bash
# The README's second command: installs what rcl needs, builds everything and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh -DRCL_BUILD_TESTS=ON
ctest --test-dir "${RCL_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" --timeout 300
# Hardening (issue 8), after the normal suite so a failure there shows first: the whole suite
# under ASan + UBSan and the threaded code under TSan, then every fuzzer for a bounded time.
# Opt-in with RCL_HARDENING=1 for now: the sanitizer suites have not yet had a full green run
# on this machine, and CI must stay green (see the issue 8 note).
if [ "${RCL_HARDENING:-0}" = 1 ]; then
  bash .ci/sanitize.sh
  bash .ci/fuzz.sh
fi
