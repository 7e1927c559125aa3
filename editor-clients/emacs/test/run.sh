#!/usr/bin/env bash
# Runs the Emacs test in batch mode: run.sh RCL_LSP RCLC SOURCE_DIR
set -euo pipefail
export RCL_LSP="$1" RCLC="$2" RCL_SOURCE_DIR="$3"
for bin in "$RCL_LSP" "$RCLC"; do
  [ -x "$bin" ] || { echo "emacs test: $bin is not built"; exit 1; }
done
command -v emacs >/dev/null || { echo "emacs test: emacs is not installed (run .ci/install-deps.sh)"; exit 1; }
RCL_TEST_DIR="$(mktemp -d)"
export RCL_TEST_DIR
trap 'rm -rf "$RCL_TEST_DIR"' EXIT
export HOME="$RCL_TEST_DIR/home"
mkdir -p "$HOME"
emacs --version | head -n1
timeout 120 emacs --batch -l "$RCL_SOURCE_DIR/editor-clients/emacs/test/eglot-test.el" </dev/null
