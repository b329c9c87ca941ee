#!/usr/bin/env bash
# Tuning throughput of `dvp tune` with --jobs 1, --jobs 2 and
# `mpirun -np 2` (one thread per rank), interleaved in one go so the three see the same
# machine. Throughput is timed between the first and the last row of progress.csv, so it
# counts training runs only: not the scenario generation before them, nor the validation
# after. Every tune starts from an empty folder.
#
#   bench/tune_throughput.sh [BUILD_DIR] [SPEC] [REPEATS]
#
# Defaults: ./build, bench/tune_throughput.toml (8 of experiments/tune.toml's training
# scenarios at their full 6 s, 24 weight sets, the last two batches timed), 3 repeats. Prints every
# time, then per setting the median runs and weight sets per second and the ratio to
# --jobs 1.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build}"
spec="${2:-$here/tune_throughput.toml}"
repeats="${3:-3}"
dvp="$build/cli/dvp"
mpirun_flags=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && mpirun_flags+=(--allow-run-as-root)

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
settings=("jobs1" "jobs2" "mpi2")
command_for() {
  case "$1" in
    jobs1) echo "$dvp tune $spec -o $work/out --jobs 1" ;;
    jobs2) echo "$dvp tune $spec -o $work/out --jobs 2" ;;
    mpi2) echo "mpirun -np 2 ${mpirun_flags[*]} $dvp tune $spec -o $work/out --jobs 1" ;;
  esac
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "spec: $spec"
: >"$work/rates.tsv"
for ((r = 1; r <= repeats; ++r)); do
  for s in "${settings[@]}"; do
    rm -rf "$work/out"
    start="$(date +%s.%N)"
    $(command_for "$s") >/dev/null 2>&1
    end="$(date +%s.%N)"
    # progress.csv: batch,evaluations,runs,sample,batch_best,batch_mean,best,validation,wall_s
    awk -F, -v s="$s" -v a="$start" -v b="$end" 'NR == 2 {e0 = $2; r0 = $3; w0 = $9}
      NR > 2 {e1 = $2; r1 = $3; w1 = $9}
      END {printf "%s\t%.3f\t%.3f\t%d\t%.2f\t%.3f\n", s, (r1 - r0) / (w1 - w0), (e1 - e0) / (w1 - w0), r1 - r0, w1 - w0, b - a}' \
      "$work/out/progress.csv" | tee -a "$work/rates.tsv"
  done
done
echo "(setting, runs/s, weight sets/s, runs timed, s timed, s in all)"
for s in "${settings[@]}"; do
  awk -F'\t' -v s="$s" '$1 == s {print $2 "\t" $3}' "$work/rates.tsv" | sort -g |
    awk -v s="$s" '{r[NR] = $1; e[NR] = $2} END {
      m = (NR % 2) ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
      n = (NR % 2) ? e[(NR + 1) / 2] : (e[NR / 2] + e[NR / 2 + 1]) / 2
      printf "%s\t%.3f\t%.3f\n", s, m, n
    }'
done >"$work/medians.tsv"
awk -F'\t' '
  {m[$1] = $2; e[$1] = $3}
  END {
    printf "median runs per second:        jobs1 %.2f  jobs2 %.2f  mpirun -np 2: %.2f\n", m["jobs1"], m["jobs2"], m["mpi2"]
    printf "median weight sets per second: jobs1 %.3f  jobs2 %.3f  mpirun -np 2: %.3f\n", e["jobs1"], e["jobs2"], e["mpi2"]
    printf "speed-up over --jobs 1: jobs2 %.2fx  mpirun -np 2: %.2fx\n", m["jobs2"] / m["jobs1"], m["mpi2"] / m["jobs1"]
  }' "$work/medians.tsv"
