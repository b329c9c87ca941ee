#!/usr/bin/env bash
# Whole-process `dvp run` of the 128-vehicle dense road (2 s; bench/dense_road.cpp's
# scenario) at --threads 1 and --threads 2, interleaved so both see the same machine;
# with a second dvp (BASELINE, e.g. an older build), that one too, on the same scenario.
# Checks that every record is byte-identical, prints each time, the medians, the ratio
# of --threads 1 to --threads 2 and whether it meets the target (1.7x), and, with a
# baseline, the ratio of its medians to this build's.
#
#   bench/run_threads.sh [BUILD_DIR] [REPEATS] [BASELINE_DVP]
#
# Defaults: ./build, 7 repeats, no baseline.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build}"
repeats="${2:-7}"
baseline="${3:-}"
dvp="$build/cli/dvp"
target=1.7

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/bench/dvp_bench_dense" --duration 2 --repeat 1 --write "$work" 128 >/dev/null
scenario="$work/dense_road_128.toml"

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "scenario: 128 MEVs and 2 obstacles on six lanes, 2 s (bench/dense_road.cpp)"
builds=("this")
[ -n "$baseline" ] && builds+=("baseline")
: >"$work/times.tsv"
for ((r = 1; r <= repeats; ++r)); do
  for b in "${builds[@]}"; do
    bin="$dvp"
    [ "$b" = baseline ] && bin="$baseline"
    for t in 1 2; do
      start=$(date +%s.%N)
      "$bin" run "$scenario" -o "$work/$b.t$t.json" --threads "$t" >/dev/null
      end=$(date +%s.%N)
      awk -v b="$b" -v t="$t" -v s="$start" -v e="$end" 'BEGIN {printf "%s\t%s\t%.3f\n", b, t, e - s}' |
        tee -a "$work/times.tsv"
      cmp -s "$work/this.t1.json" "$work/$b.t$t.json" || {
        echo "run_threads: the $b record at --threads $t differs from this build's at --threads 1" >&2
        exit 1
      }
    done
  done
done
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
for b in "${builds[@]}"; do
  for t in 1 2; do
    awk -F'\t' -v b="$b" -v t="$t" '$1 == b && $2 == t {print $3}' "$work/times.tsv" | median >"$work/$b.$t.median"
  done
  awk -v b="$b" -v t1="$(cat "$work/$b.1.median")" -v t2="$(cat "$work/$b.2.median")" -v target="$target" \
    'BEGIN {r = t1 / t2; printf "%s build: median %.3f s at --threads 1, %.3f s at --threads 2: %.2fx (target %sx: %s)\n", b, t1, t2, r, target, ((r >= target) ? "met" : "not met")}'
done
if [ -n "$baseline" ]; then
  for t in 1 2; do
    awk -v t="$t" -v a="$(cat "$work/baseline.$t.median")" -v b="$(cat "$work/this.$t.median")" \
      'BEGIN {printf "baseline / this build at --threads %s: %.2fx\n", t, a / b}'
  done
fi
echo "records: byte-identical at every thread count and build"
