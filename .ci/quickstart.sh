#!/usr/bin/env bash
# The README's first command: installs what rcl needs, builds it, and runs the main job on the
# bundled example: check an LLM-written program and print its diagnostics, then verify and run
# the corrected one against the example world. It installs only what the main job needs (the
# `build` and `main` groups of install-deps.sh: no editors, no test or hardening tools) and
# builds only rclc (with its parts, which hold the verifier). The language server is a fifth of
# the build again (docs/hardening.md, "Cost"), and an editor needs its client set up anyway: the
# last line says how to build it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh build main
# Release at -O2 (the optimisation the tests run at) but without debug information: on a machine
# without a ccache this cuts about a fifth of the build's CPU (docs/hardening.md, "Cost"). The test
# command builds RelWithDebInfo, so it reconfigures the same build directory and rebuilds.
RCL_BUILD_TYPE="${RCL_BUILD_TYPE:-Release}" RCL_BUILD_TARGETS="${RCL_BUILD_TARGETS:-rclc}" bash .ci/build.sh \
  -DRCL_BUILD_TESTS=OFF -DRCL_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG"
RCLC="${RCL_BUILD_DIR:-build}/bin/rclc"
PROGRAM=examples/programs/fetch_bottle_llm.rcl

echo "== rclc check $PROGRAM"
"$RCLC" check "$PROGRAM" || true
echo
echo "== rclc feedback $PROGRAM  (the text an LLM gets to repair it)"
"$RCLC" feedback "$PROGRAM" || true
echo
echo "== rclc check examples/programs/fetch_bottle.rcl  (the corrected program)"
"$RCLC" check examples/programs/fetch_bottle.rcl && echo "no errors"
echo
echo "== rclc cfg --format dot examples/programs/fetch_bottle.rcl | head"
"$RCLC" cfg examples/programs/fetch_bottle.rcl | head -n 12
echo
WORLD=examples/world/rcl-world.yaml
echo "== rclc verify examples/programs/fetch_bottle.rcl --world $WORLD  (one pass of Algorithm 1)"
"$RCLC" verify examples/programs/fetch_bottle.rcl --world "$WORLD"
echo
echo "== rclc run examples/programs/fetch_bottle.rcl --world $WORLD  (the loop on the simulated robot)"
"$RCLC" run examples/programs/fetch_bottle.rcl --world "$WORLD" --svg "${RCL_BUILD_DIR:-build}/fetch_bottle_run.svg"
echo "(picture: ${RCL_BUILD_DIR:-build}/fetch_bottle_run.svg)"
echo
echo "The language server: cmake --build ${RCL_BUILD_DIR:-build} --target rcl-lsp  (then README, \"Editors\")"
