#!/usr/bin/env bash
# Installs code-server 4.100.3 (VS Code 1.100.3, the newest that runs on Node 20) from npm into
# $RCL_CODE_SERVER_DIR (default /opt/rcl/code-server-4.100.3) for the VS Code end-to-end test.
# Idempotent: does nothing when that version is already there. Needs node 20, npm, libkrb5-dev,
# pkg-config, g++ and ripgrep (.ci/install-deps.sh installs them). Takes a few minutes.
#
# code-server's postinstall runs `npm install` in lib/vscode, where the @vscode/ripgrep
# postinstall downloads a binary from GitHub, which is not reachable here. So this does the
# postinstall's steps itself: rebuild argon2, install lib/vscode's packages without scripts, give
# @vscode/ripgrep a bin/ holding Debian's rg (its postinstall exits when bin/ exists), rebuild
# the native modules, then the symlinks and the built-in extensions' packages.
set -euo pipefail
VERSION=4.100.3
DIR="${RCL_CODE_SERVER_DIR:-/opt/rcl/code-server-$VERSION}"
STAMP="$DIR/.rcl-installed-$VERSION"
BIN="$DIR/node_modules/.bin/code-server"
[ -f "$STAMP" ] && [ -x "$BIN" ] && exit 0

echo "install-code-server: installing code-server $VERSION into $DIR"
export npm_config_unsafe_perm=true npm_config_nodedir=/usr npm_config_yes=true
export npm_config_audit=false npm_config_fund=false npm_config_loglevel=error
mkdir -p "$DIR"
cd "$DIR"
[ -f package.json ] || echo '{"private": true}' > package.json
npm install --ignore-scripts "code-server@$VERSION"
# The one other package with an install script: argon2 (its prebuilt download fails, so it builds).
npm rebuild argon2

cd node_modules/code-server/lib/vscode
npm install --omit=dev --ignore-scripts
mkdir -p node_modules/@vscode/ripgrep/bin
ln -sf "$(command -v rg)" node_modules/@vscode/ripgrep/bin/rg
npm rebuild
ln -sfn node_modules node_modules.asar
(cd bin/remote-cli && ln -sf code-linux.sh code-server)
(cd bin/helpers && ln -sf browser-linux.sh browser.sh)
(cd extensions && npm install --omit=dev)

# code-server writes a config file under $HOME on its first start: keep that out of the user's.
home="$(mktemp -d)"
HOME="$home" "$BIN" --version
rm -rf "$home"
touch "$STAMP"
