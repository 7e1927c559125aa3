#!/usr/bin/env bash
# The README's first command: installs what rcl needs, builds it, and runs the main job on the
# bundled example: check an LLM-written program and print its diagnostics.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
bash .ci/build.sh -DRCL_BUILD_TESTS=OFF -DRCL_BUILD_BENCHMARKS=OFF
RCLC="${RCL_BUILD_DIR:-build}/compiler/rclc"
PROGRAM=examples/programs/fetch_bottle_llm.rcl

echo "== rclc check $PROGRAM"
"$RCLC" check "$PROGRAM" || true
echo
echo "== rclc check --format llm $PROGRAM  (the feedback an LLM gets)"
"$RCLC" check --format llm "$PROGRAM" || true
