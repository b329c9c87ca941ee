#!/usr/bin/env bash
# `dvp report` of the built-in suite into one folder: made from nothing, then again with
# nothing changed (every use-case reused), then after one scenario's text changed (that
# use-case redone alone), each REPEATS times in turn; prints each time, the medians and
# whether the second report meets its target (1 s).
#
#   bench/report_reuse.sh [BUILD_DIR] [REPEATS]
#
# Defaults: ./build, 5 repeats. Works on a copy of scenarios/ in a temporary folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build}"
repeats="${2:-5}"
dvp="$build/cli/dvp"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$root/scenarios" "$work/scenarios"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
timed() {  # LABEL ARGS...: runs dvp report, appends "LABEL seconds" to times.tsv
  local label=$1
  shift
  local start end
  start=$(date +%s.%N)
  "$dvp" report "$work"/scenarios/fig*.toml -o "$work/out" "$@" >/dev/null 2>"$work/stderr"
  end=$(date +%s.%N)
  awk -v l="$label" -v s="$start" -v e="$end" 'BEGIN {printf "%s\t%.3f\n", l, e - s}' | tee -a "$work/times.tsv"
}
: >"$work/times.tsv"
for ((r = 1; r <= repeats; ++r)); do
  timed first --fresh
  timed unchanged
  grep -q "reused" "$work/stderr" || { echo "report_reuse: the second report reused nothing" >&2; exit 1; }
  # One scenario's text changes (its duration by 0.04 s each round): only it is redone.
  awk -v r="$r" '/^duration_s = / {$3 = $3 + 0.04 * r} {print}' "$root/scenarios/fig1_two_mevs.toml" \
    >"$work/scenarios/fig1_two_mevs.toml"
  timed one_changed
  [ "$(grep -c reused "$work/stderr")" -eq 6 ] || { echo "report_reuse: expected 6 use-cases reused" >&2; exit 1; }
done
for label in first unchanged one_changed; do
  awk -F'\t' -v l="$label" '$1 == l {print $2}' "$work/times.tsv" | sort -n |
    awk -v l="$label" '{v[NR] = $1} END {m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%s: median %.3f s\n", l, m; if (l == "unchanged") printf "second report with nothing changed: target 1 s: %s\n", (m <= 1.0) ? "met" : "not met"}'
done
