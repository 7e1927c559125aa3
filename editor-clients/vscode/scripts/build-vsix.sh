#!/usr/bin/env bash
# Builds the RCL extension into a .vsix, offline once npm's packages are installed:
#   build-vsix.sh STAGE_DIR OUT.vsix [RCL_LSP [RCLC_WORLD]]
# STAGE_DIR gets a copy of the extension's sources and its node_modules (npm ci, run again only
# when package-lock.json changes), the TextMate grammar generated from grammar/, the esbuild
# bundle, and, when RCL_LSP is given, that server as server/rcl-lsp (the bundled server) with
# the verifier's part RCLC_WORLD as libexec/rcl/rclc-world: the server runs rcl.runtimeVerify in
# it and finds it at ../libexec/rcl from its own directory, as rclc finds its parts
# (tools/rclc/part.h).
set -euo pipefail
HERE="$(cd "$(dirname "$0")/.." && pwd)"
STAGE="$1"
OUT="$2"
SERVER="${3:-}"
PART="${4:-}"
PYTHON=/usr/bin/python3
[ -x "$PYTHON" ] || PYTHON=python3

mkdir -p "$STAGE"
for f in package.json package-lock.json tsconfig.json language-configuration.json README.md .vscodeignore; do
  cp "$HERE/$f" "$STAGE/$f"
done
rm -rf "$STAGE/src" "$STAGE/snippets" "$STAGE/dist" "$STAGE/server" "$STAGE/libexec"
cp -r "$HERE/src" "$HERE/snippets" "$STAGE/"

lock_sum="$(sha256sum "$HERE/package-lock.json" | cut -d' ' -f1)"
if [ "$(cat "$STAGE/node_modules/.rcl-lock-sum" 2>/dev/null)" != "$lock_sum" ]; then
  (cd "$STAGE" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > "$STAGE/node_modules/.rcl-lock-sum"
fi

"$PYTHON" "$HERE/../tools/gen_grammars.py" tmlanguage "$STAGE/syntaxes/rcl.tmLanguage.json"
cd "$STAGE"
node_modules/.bin/tsc --noEmit -p .
node_modules/.bin/esbuild src/extension.ts --bundle --platform=node --target=node18 --format=cjs \
  --external:vscode --outfile=dist/extension.js --log-level=warning
if [ -n "$SERVER" ]; then
  mkdir -p server
  cp "$SERVER" server/rcl-lsp
  chmod +x server/rcl-lsp
  # The build's debug information is most of its size; the extension does not need it.
  if command -v strip >/dev/null; then strip --strip-debug server/rcl-lsp 2>/dev/null || true; fi
  if [ -n "$PART" ]; then
    mkdir -p libexec/rcl
    cp "$PART" libexec/rcl/rclc-world
    chmod +x libexec/rcl/rclc-world
    if command -v strip >/dev/null; then strip --strip-debug libexec/rcl/rclc-world 2>/dev/null || true; fi
  fi
fi
node_modules/.bin/vsce package --skip-license --allow-missing-repository --no-dependencies \
  --allow-star-activation -o "$OUT" >/dev/null
echo "build-vsix: wrote $OUT$([ -n "$SERVER" ] && echo " (bundles $SERVER)")"
