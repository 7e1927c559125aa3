#!/usr/bin/env bash
# Builds the `asan` preset (ASan + UBSan, the default compiler) and runs the whole test suite
# under it; then the `tsan` preset (clang, ThreadSanitizer) for the code that uses threads: the
# language server (lsp/: its transport is written from several threads; the tests of lsp/ run
# senders and readers concurrently, and rcl.runtimeVerify runs the verifier on a background
# thread). Any sanitizer report fails the test that caused it
# (-fno-sanitize-recover=all, halt_on_error). Set RCL_SANITIZE_ONLY=asan or tsan to run one.
#
# RCL_SANITIZE_ONLY=quick is the short pass the README's test command runs outside CI: the same
# `asan` preset and build directory, but only the compiler's unit-test binaries (source text,
# support helpers, Python semantics, lexer, parser, analysis, CFG, diagnostics, formatter, code
# generation, grammar tool, prompt), which link the compiler alone and run in seconds. The full
# pass later reuses its objects.
# The sanitizer presets build at -O1 -g1 (CMakePresets.json, sanitizer-base): the usual level for
# ASan, line tables for its stack traces, and a build CI can afford beside the plain one.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
ONLY="${RCL_SANITIZE_ONLY:-}"
QUICK_TARGETS=(rcl_source_tests rcl-support-tests rcl-values-tests rcl-lexer-tests rcl-parser-tests
  rcl-sema-tests rcl-cfg-tests rcl_diagnostics_tests rcl-format-tests rcl-codegen-tests
  rcl-grammar-tests rcl-prompt-tests)

if [ "$ONLY" = quick ]; then
  cmake --preset asan >/dev/null
  cmake --build build-asan --parallel "$(nproc)" --target "${QUICK_TARGETS[@]}"
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  status=0
  for t in "${QUICK_TARGETS[@]}"; do
    bin=$(find build-asan/tests -type f -name "$t" -perm -u+x | head -1)
    echo "sanitize: ASan+UBSan $t"
    "$bin" --gtest_brief=1 || status=1
  done
  exit $status
fi

if [ -z "$ONLY" ] || [ "$ONLY" = asan ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan --parallel "$(nproc)"
  ctest --preset asan --parallel "$(nproc)" --timeout 900
fi

if [ -z "$ONLY" ] || [ "$ONLY" = tsan ]; then
  cmake --preset tsan >/dev/null
  # Only what runs threads: the language server's libraries and their tests.
  targets=$(cmake --build build-tsan --target help | sed -n 's/^\([A-Za-z0-9_.+-]*lsp[A-Za-z0-9_.+-]*_tests\): .*/\1/p; s/^\(rcl-lsp[A-Za-z0-9_.+-]*-tests\): .*/\1/p' | sort -u)
  if [ -z "$targets" ]; then
    echo "sanitize: no lsp test targets found for TSan" >&2
    exit 1
  fi
  # shellcheck disable=SC2086
  cmake --build build-tsan --parallel "$(nproc)" --target $targets
  for t in $targets; do
    bin=$(find build-tsan/tests -type f -name "$t" -perm -u+x | head -1)
    echo "sanitize: TSan $t"
    TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}" "$bin" --gtest_brief=1
  done
fi
