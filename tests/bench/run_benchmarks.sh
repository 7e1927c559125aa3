#!/bin/sh
# The performance table of docs/performance.md: tests/bench/run_benchmarks.sh [BUILD_DIR] [options]
# (default build dir: build; --help for the options). Builds nothing: build the benches first,
#   ninja -C build rcl-bench-frontend rcl-bench-motion rcl-bench-verify rcl-lsp rcl-lsp-keystroke-bench
# The work is in run_benchmarks.py beside this script (Python 3, standard library only).
exec python3 "$(dirname "$0")/run_benchmarks.py" "$@"
