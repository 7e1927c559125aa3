#!/usr/bin/env bash
# The README's second command: installs what rcl needs, builds everything and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh -DRCL_BUILD_TESTS=ON
ctest --test-dir "${RCL_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" --timeout 300
# Hardening (issue 8), after the normal suite so a failure there shows first: the whole suite
# under ASan + UBSan and the threaded code under TSan (.ci/sanitize.sh), then every fuzzer for
# a bounded time from its corpus (.ci/fuzz.sh, 10 s each, 80 s in all). Part of every run; a
# quick local run can skip it with RCL_HARDENING=0. Cost, measured with a cold ccache on the
# 2-core machine: see docs/hardening.md.
if [ "${RCL_HARDENING:-1}" != 0 ]; then
  bash .ci/sanitize.sh
  bash .ci/fuzz.sh
fi
