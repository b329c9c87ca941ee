#!/usr/bin/env bash
# Golden comparator against its peers, side by side in one run:
#   dvp::golden::compare (bench/golden_compare.cpp), the pixelmatch npm package and
#   ImageMagick's `compare -metric AE`, on the same identical and 1 %-different PNG pairs
#   at 1600x600 and 4096x2160.
#
# Usage: bench/peers/compare_peers.sh [BUILD_DIR] [REPEAT]
#   BUILD_DIR holds bench/dvp_bench_golden (default: build). Needs node + npm and
#   ImageMagick (scripts/install-deps.sh bench); pixelmatch and pngjs are installed here
#   with `npm ci` from package-lock.json into bench/peers/node_modules (git-ignored).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
repeat="${2:-21}"
bench="$build/bench/dvp_bench_golden"

for tool in node npm compare; do
  command -v "$tool" >/dev/null || { echo "compare_peers.sh: '$tool' not found (scripts/install-deps.sh bench; node and npm)" >&2; exit 2; }
done
[ -x "$bench" ] || { echo "compare_peers.sh: $bench not built (cmake --build $build --target dvp_bench_golden)" >&2; exit 2; }
if [ ! -f "$here/node_modules/pixelmatch/package.json" ] || [ ! -f "$here/node_modules/pngjs/package.json" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error >&2)
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/dvp-golden-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
"$bench" --generate "$work"

results="$work/results.tsv"
"$bench" "$work" --repeat "$repeat" | tee "$results"
node "$here/pixelmatch_bench.mjs" "$work" "$repeat" | tee -a "$results"

# ImageMagick: one process per comparison (decode + compare), as it is used from scripts.
median_ms() {  # command... -> median wall time in ms over $runs runs
  local runs=$1; shift
  local t=()
  for ((i = 0; i < runs; i++)); do
    local t0 t1
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1 || true   # compare exits 1 when the images differ
    t1=$(date +%s%N)
    t+=($(( (t1 - t0) / 1000 )))
  done
  printf '%s\n' "${t[@]}" | sort -n | awk -v n="$runs" 'NR == int(n / 2) + 1 { printf "%.3f", $1 / 1000 }'
}
im_runs=$(( repeat / 4 > 3 ? repeat / 4 : 3 ))
for size in 1600x600 4096x2160; do
  px=$(( ${size%x*} * ${size#*x} ))
  for kind in same diff; do
    count=$(compare -metric AE "$work/$size-base.png" "$work/$size-$kind.png" null: 2>&1 >/dev/null || true)
    ms=$(median_ms "$im_runs" compare -metric AE "$work/$size-base.png" "$work/$size-$kind.png" null:)
    printf 'imagemagick\t%s-%s\tfiles\t%s\t%s\t%s\n' "$size" "$kind" "$ms" \
      "$(awk -v p="$px" -v ms="$ms" 'BEGIN { printf "%.1f", p / ms / 1000 }')" "$count" | tee -a "$results"
  done
done

echo
echo "Summary (Mpx/s; ratio = dvp / peer, higher is better for dvp)"
awk -F'\t' '
  $1 != "tool" { key = $2 "\t" $3; rate[$1, key] = $5; count[$1, key] = $6; if (!(key in seen)) { seen[key] = 1; order[++n] = key } }
  END {
    printf "%-16s %-18s %10s %12s %12s %10s %10s\n", "pair", "mode", "dvp", "pixelmatch", "imagemagick", "x pm", "x im"
    for (i = 1; i <= n; i++) {
      k = order[i]; split(k, parts, "\t")
      d = rate["dvp", k]; p = rate["pixelmatch", k]; m = rate["imagemagick", k]
      printf "%-16s %-18s %10s %12s %12s %10s %10s\n", parts[1], parts[2], d, (p == "" ? "-" : p), (m == "" ? "-" : m),
             (p == "" || d == "" ? "-" : sprintf("%.1f", d / p)), (m == "" || d == "" ? "-" : sprintf("%.1f", d / m))
      if (p != "" && count["dvp", k] != count["pixelmatch", k]) {
        printf "  MISMATCH: dvp counts %s, pixelmatch %s on %s\n", count["dvp", k], count["pixelmatch", k], parts[1]
        bad = 1
      }
    }
    exit bad
  }' "$results"
