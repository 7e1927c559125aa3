#!/usr/bin/env bash
# Configures and builds rcl into build/ (or $RCL_BUILD_DIR). Used by quickstart.sh and test.sh.
# RCL_BUILD_TARGETS (space-separated) builds only those targets and what they need; default all.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
# Debug info names the build directory; leaving it out of the hash lets build directories (and
# fresh checkouts) share objects. Only the DW_AT_comp_dir of a cached object may then differ.
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
BUILD_DIR="${RCL_BUILD_DIR:-build}"
# A unity build (CMakeLists.txt) halves a cold build's CPU; RCL_UNITY_BUILD=OFF builds file by
# file, which recompiles less after an edit of one file (docs/hardening.md, "Cost").
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="${RCL_BUILD_TYPE:-RelWithDebInfo}" \
  -DCMAKE_UNITY_BUILD="${RCL_UNITY_BUILD:-ON}" "$@" >/dev/null
targets=()
for t in ${RCL_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$BUILD_DIR" --parallel "$(nproc)" "${targets[@]}"
