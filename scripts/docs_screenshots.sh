#!/usr/bin/env bash
# Regenerates the report screenshots in docs/ from the current build: a fresh `dvp report`
# of the built-in suite, then scripts/docs_screenshots.js in headless Chromium at
# 1440x900. Needs `make build` and `make deps-test` (Chromium and playwright-core).
#
#   scripts/docs_screenshots.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/cli/dvp" report -o "$work/report" >/dev/null 2>&1
node "$root/scripts/docs_screenshots.js" "$work/report" "$root/docs"
echo "docs/report-index.png, docs/report-use-case.png"
