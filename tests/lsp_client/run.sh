#!/usr/bin/env bash
# Runs the Node LSP client test against a built rcl-lsp.
#   run.sh RCL_LSP RCLC WORK_DIR [WORLD.yaml]   (with a world, rcl.runtimeVerify is tested too)
# Installs the locked npm packages into WORK_DIR (not the source tree) with `npm ci`, only when
# package-lock.json changed since the last install, so repeated runs are offline and fast.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
lsp="$1"; rclc="$2"; work="$3"; world="${4:-}"
mkdir -p "$work"
stamp="$work/node_modules/.rcl-lock-stamp"
if ! cmp -s "$here/package-lock.json" "$stamp" 2>/dev/null; then
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$here/package-lock.json" "$stamp"
fi
NODE_PATH="$work/node_modules" exec node "$here/client_test.js" "$lsp" "$rclc" ${world:+"$world"}
