#!/usr/bin/env bash
# Builds the `fuzz` preset (clang, libFuzzer, ASan + UBSan) and runs every fuzzer in
# tests/fuzz for a bounded time from its committed corpus (tests/fuzz/corpus/<name>), failing on
# the first crash, leak, sanitizer report, timeout or broken invariant. New inputs go to a
# scratch folder, never into the repository; the compiler fuzzers' new inputs are then checked
# by rcl-fuzz-corpus-check (programs that check clean must compile to Python that CPython
# accepts). Crash reproducers are kept in $RCL_FUZZ_ARTIFACTS (default build-fuzz/artifacts).
#
#   RCL_FUZZ_SECONDS   seconds per fuzzer (default 10; 8 fuzzers, so 80 s in all)
#   RCL_FUZZ_ONLY      run only the fuzzers whose names match this regular expression
#   RCL_FUZZ_NO_BUILD  1: run what build-fuzz already holds
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
SECONDS_EACH="${RCL_FUZZ_SECONDS:-10}"
BUILD_DIR=build-fuzz
ARTIFACTS="${RCL_FUZZ_ARTIFACTS:-$BUILD_DIR/artifacts}"

if [ "${RCL_FUZZ_NO_BUILD:-0}" != 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz --parallel "$(nproc)"
  cmake --build "$BUILD_DIR" --target rcl-fuzz-corpus-check --parallel "$(nproc)" >/dev/null
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
SCRATCH="$(mktemp -d "${TMPDIR:-/tmp}/rcl-fuzz.XXXXXX")"
trap 'rm -rf "$SCRATCH"' EXIT
mkdir -p "$ARTIFACTS"

status=0
for fuzzer in "$BUILD_DIR"/tests/fuzz/rcl-fuzz-*; do
  name="$(basename "$fuzzer")"
  target="${name#rcl-fuzz-}"
  [ "$target" = corpus-check ] && continue
  if [ -n "${RCL_FUZZ_ONLY:-}" ] && ! [[ "$name" =~ $RCL_FUZZ_ONLY ]]; then continue; fi
  corpus="tests/fuzz/corpus/$target"
  if [ ! -d "$corpus" ]; then
    echo "fuzz: $name has no corpus folder $corpus" >&2
    status=1
    continue
  fi
  mkdir -p "$SCRATCH/$target"
  # -max_len: the largest seed, and at least 16 KiB, so mutations can grow programs.
  max_len=$(find "$corpus" -type f -printf '%s\n' | sort -n | tail -1)
  [ "$max_len" -lt 16384 ] && max_len=16384
  if "$fuzzer" "$SCRATCH/$target" "$corpus" -max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 \
      -timeout=10 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$ARTIFACTS/$name-" \
      >"$SCRATCH/$name.log" 2>&1; then
    stats=$(grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added)' \
      "$SCRATCH/$name.log" | sed 's/stat:://' | tr '\n' ' ')
    cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$SCRATCH/$name.log" | tail -1)
    echo "fuzz: $name ok (${SECONDS_EACH} s; $cov; $stats)"
  else
    echo "fuzz: $name FAILED; its log:" >&2
    tail -n 60 "$SCRATCH/$name.log" >&2
    status=1
  fi
done

# The second invariant on what the compiler fuzzers found: programs that check clean compile
# to Python that CPython parses and compiles.
dirs=()
for target in compile mutate; do
  [ -d "$SCRATCH/$target" ] && dirs+=("$SCRATCH/$target")
done
if [ ${#dirs[@]} -gt 0 ]; then
  "$BUILD_DIR/tests/fuzz/rcl-fuzz-corpus-check" --python /usr/bin/python3 "${dirs[@]}" || status=1
fi
exit $status
