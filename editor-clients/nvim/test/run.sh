#!/usr/bin/env bash
# Runs the Neovim test headlessly: run.sh RCL_LSP RCLC SOURCE_DIR
# A fresh HOME and XDG_* keep the user's configuration out; timeout because a Lua error can
# leave headless Neovim waiting; the trailing cquit turns an uncaught error into a failure.
set -euo pipefail
export RCL_LSP="$1" RCLC="$2" RCL_SOURCE_DIR="$3"
for bin in "$RCL_LSP" "$RCLC"; do
  [ -x "$bin" ] || { echo "nvim test: $bin is not built"; exit 1; }
done
command -v nvim >/dev/null || { echo "nvim test: nvim is not installed (run .ci/install-deps.sh)"; exit 1; }
RCL_TEST_DIR="$(mktemp -d)"
export RCL_TEST_DIR
trap 'rm -rf "$RCL_TEST_DIR"' EXIT
export HOME="$RCL_TEST_DIR/home" XDG_CONFIG_HOME="$RCL_TEST_DIR/config" XDG_DATA_HOME="$RCL_TEST_DIR/data"
export XDG_STATE_HOME="$RCL_TEST_DIR/state" XDG_CACHE_HOME="$RCL_TEST_DIR/cache"
mkdir -p "$HOME"
nvim --version | head -n1
timeout 120 nvim --headless -u NONE -i NONE -n \
  -c "luafile $RCL_SOURCE_DIR/editor-clients/nvim/test/lsp_test.lua" -c 'cquit 3' </dev/null
