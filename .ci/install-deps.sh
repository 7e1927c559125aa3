#!/usr/bin/env bash
# Installs everything rcl needs on Debian 12. The one list of packages: README, CI and people
# all use this script. Idempotent: it does nothing when everything is already there.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config python3 git
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev re2c
  libeigen3-dev libfcl-dev libompl-dev liboctomap-dev liburdfdom-dev libpng-dev
  graphviz ccache
  # rclc repair's HTTP client (verifier/repair/chat_client.cpp)
  libcurl4-openssl-dev
  # renders the verification pictures to PNG in their test (tests/unit/verifier_picture)
  librsvg2-bin
  # hardening (tests/fuzz, .ci/fuzz.sh, .ci/sanitize.sh): clang 14, libFuzzer, llvm-symbolizer
  clang libclang-rt-14-dev llvm
  # editor clients (editor-clients/): the editors their tests drive, Chromium for code-server,
  # node for the VS Code extension, what code-server's native modules build with
  neovim emacs-nox elpa-eglot chromium nodejs python3-yaml libkrb5-dev ripgrep
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# code-server 4.100.3 from npm, for the VS Code end-to-end test (idempotent; its own script).
# A failure leaves that test failing with a clear message instead of stopping everything else.
bash "$(dirname "$0")/../editor-clients/vscode/test/install-code-server.sh" ||
  echo "install-deps: code-server was not installed; the editors/vscode/code-server test will fail"
