#!/usr/bin/env bash
# Installs what rcl needs on Debian 12: the one list of packages, grouped by what needs them.
# README, CI and people all use this script:
#
#   install-deps.sh [GROUP...]    (no group: every group)
#
#   build      the compiler, CMake, Ninja, ccache: what builds anything
#   main       the libraries rclc, rcl-lsp and rcl-mcp link (the quickstart needs build + main)
#   tests      what the plain test suite needs beyond that (GoogleTest, Node for the LSP client
#              test, the picture renderer, graphviz, the benchmarks' libraries)
#   editors    the real editors the editor tests drive, Chromium and code-server for VS Code
#   hardening  clang 14, libFuzzer and llvm-symbolizer for TSan and the fuzzers (CI only; the
#              short ASan pass of the test command uses g++)
#
# Idempotent: apt-get runs only for the packages that are missing, and not at all when none is;
# code-server's installer does nothing when it is already there.
set -euo pipefail

declare -A GROUP
GROUP[build]="build-essential cmake ninja-build pkg-config python3 git ccache"
# compiler/ and lsp/: JSON, YAML, CLI11; verifier/: Eigen, FCL, OMPL, OctoMap, urdfdom, libpng;
# rclc repair's HTTP client (verifier/repair/chat_client.cpp): libcurl.
GROUP[main]="nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  libeigen3-dev libfcl-dev libompl-dev liboctomap-dev liburdfdom-dev libpng-dev
  libcurl4-openssl-dev"
# librsvg2-bin renders the verification pictures to PNG in their test (tests/unit/verifier_picture);
# nodejs runs the LSP client test (tests/lsp_client); re2c the lexer benchmark's comparison scanner.
# zsh loads the packaged zsh completion in its test (tests/install/zsh_completion.py).
GROUP[tests]="libgtest-dev libgmock-dev libbenchmark-dev re2c graphviz librsvg2-bin nodejs zsh"
# editor clients (editor-clients/): the editors their tests drive, Chromium for code-server, what
# the grammar generator reads YAML with, what code-server's native modules build with.
GROUP[editors]="neovim emacs-nox elpa-eglot chromium nodejs python3-yaml libkrb5-dev ripgrep"
GROUP[hardening]="clang libclang-rt-14-dev llvm"
ORDER=(build main tests editors hardening)

groups=("$@")
[ ${#groups[@]} -eq 0 ] && groups=("${ORDER[@]}")

packages=()
for g in "${groups[@]}"; do
  if [ -z "${GROUP[$g]+set}" ]; then
    echo "install-deps: unknown group '$g' (groups: ${ORDER[*]})" >&2
    exit 2
  fi
  # shellcheck disable=SC2206
  packages+=(${GROUP[$g]})
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Each package once, in order.
mapfile -t missing < <(printf '%s\n' "${missing[@]}" | awk 'NF && !seen[$0]++')

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  # dpkg syncs every file it unpacks; the quickstart's 140 packages are tens of thousands of
  # header files, and on a VM disk the syncs were two thirds of the install (150 s against 45 s
  # without them: docs/hardening.md, "Cost"). A crash in the middle leaves dpkg to be repaired
  # either way (`dpkg --configure -a`, then this script again); RCL_APT_SAFE_IO=1 keeps the syncs.
  unsafe_io=(-o Dpkg::Options::=--force-unsafe-io)
  [ "${RCL_APT_SAFE_IO:-0}" = 1 ] && unsafe_io=()
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${unsafe_io[@]}" "${missing[@]}"
fi

for g in "${groups[@]}"; do
  if [ "$g" = editors ]; then
    # code-server 4.100.3 from npm, for the VS Code end-to-end test (idempotent; its own
    # script). A failure leaves that test failing with a clear message instead of stopping
    # everything else. The extension's own npm packages are installed by `npm ci` when the
    # .vsix is built (editor-clients/vscode/scripts/build-vsix.sh), only when the lock changed.
    bash "$(dirname "$0")/../editor-clients/vscode/test/install-code-server.sh" ||
      echo "install-deps: code-server was not installed; the editors/vscode/code-server test will fail"
  fi
done
