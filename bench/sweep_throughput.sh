#!/usr/bin/env bash
# Sweep throughput (runs per second) of one spec with --jobs 1,
# --jobs 2 and `mpirun -np 2` (one thread per rank), interleaved in one go so the three
# see the same machine. Each sweep starts from an empty folder, so the time includes
# generating the spec's scenarios (which simulates their candidates) and writing the
# tables; no use-case pages (--worst 0).
#
#   bench/sweep_throughput.sh [BUILD_DIR] [SPEC] [REPEATS]
#
# Defaults: ./build, experiments/quick.toml (20 runs), 7 repeats. Prints every time,
# then per setting the median wall time, runs per second and the ratio to --jobs 1.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build}"
spec="${2:-$root/experiments/quick.toml}"
repeats="${3:-7}"
dvp="$build/cli/dvp"
mpirun_flags=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && mpirun_flags+=(--allow-run-as-root)

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
settings=("jobs1" "jobs2" "mpi2")
command_for() {
  case "$1" in
    jobs1) echo "$dvp sweep $spec -o $work/out --worst 0 --jobs 1" ;;
    jobs2) echo "$dvp sweep $spec -o $work/out --worst 0 --jobs 2" ;;
    mpi2) echo "mpirun -np 2 ${mpirun_flags[*]} $dvp sweep $spec -o $work/out --worst 0 --jobs 1" ;;
  esac
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "spec: $spec"
$dvp sweep "$spec" -o "$work/out" --worst 0 >/dev/null 2>&1  # warm the file cache
runs="$(($(wc -l <"$work/out/results.csv") - 1))"
echo "runs per sweep: $runs"
: >"$work/times.tsv"
for ((r = 1; r <= repeats; ++r)); do
  for s in "${settings[@]}"; do
    rm -rf "$work/out"
    start="$(date +%s.%N)"
    $(command_for "$s") >/dev/null 2>&1
    end="$(date +%s.%N)"
    awk -v s="$s" -v a="$start" -v b="$end" 'BEGIN {printf "%s\t%.3f\n", s, b - a}' | tee -a "$work/times.tsv"
  done
done
for s in "${settings[@]}"; do
  awk -F'\t' -v s="$s" '$1 == s {print $2}' "$work/times.tsv" | sort -g |
    awk -v s="$s" -v n="$runs" '{t[NR] = $1} END {
      m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2
      printf "%s\t%.3f\n", s, m
    }'
done >"$work/medians.tsv"
awk -F'\t' -v n="$runs" '
  {m[$1] = $2}
  END {
    printf "median s per sweep: jobs1 %.2f  jobs2 %.2f  mpirun -np 2: %.2f\n", m["jobs1"], m["jobs2"], m["mpi2"]
    printf "runs per second:    jobs1 %.1f  jobs2 %.1f  mpirun -np 2: %.1f\n", n / m["jobs1"], n / m["jobs2"], n / m["mpi2"]
    printf "speed-up over --jobs 1: jobs2 %.2fx  mpirun -np 2: %.2fx\n", m["jobs1"] / m["jobs2"], m["jobs1"] / m["mpi2"]
  }' "$work/medians.tsv"
