#!/usr/bin/env bash
# The TextMate grammar test: run-tmgrammar.sh STAGE_DIR (where build-vsix.sh generated the
# grammar and installed vscode-tmgrammar-test).
set -euo pipefail
STAGE="$1"
cd "$(dirname "$0")"
exec "$STAGE/node_modules/.bin/vscode-tmgrammar-test" -g "$STAGE/syntaxes/rcl.tmLanguage.json" 'grammar/*.test.rcl'
