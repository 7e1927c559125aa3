#!/usr/bin/env bash
# The README's second command: installs what rcl needs, builds everything and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh -DRCL_BUILD_TESTS=ON
ctest --test-dir "${RCL_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" --timeout 300
