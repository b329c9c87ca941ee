#!/usr/bin/env bash
# Whole-process times, side by side in one run with hyperfine: `dvp --help`,
# and `dvp golden diff` on a 1600x600 pair (identical and 1 %-different, the pairs of
# bench/golden_compare.cpp) against the pixelmatch CLI (node) and ImageMagick's
# `compare -metric AE` on the same files. Prints medians and dvp's speed-up over each.
#
# Usage: bench/peers/startup_side_by_side.sh [BUILD_DIR] [RUNS]
# Needs hyperfine, node + npm and ImageMagick (scripts/install-deps.sh bench).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
runs="${2:-40}"
dvp="$build/cli/dvp"
for tool in hyperfine node npm compare python3; do
  command -v "$tool" >/dev/null || { echo "startup_side_by_side.sh: '$tool' not found (scripts/install-deps.sh bench)" >&2; exit 2; }
done
[ -x "$dvp" ] || { echo "startup_side_by_side.sh: $dvp not built" >&2; exit 2; }
if [ ! -x "$here/node_modules/.bin/pixelmatch" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error >&2)
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/dvp-startup-bench.XXXXXX")"
trap 'rm -rf "$work"' EXIT
"$build/bench/dvp_bench_golden" --generate "$work" >/dev/null

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "dvp loads $(ldd "$dvp" | wc -l) shared libraries at start"
pm="$here/node_modules/.bin/pixelmatch"
for kind in same diff; do
  a="$work/1600x600-base.png" b="$work/1600x600-$kind.png"
  # -i: a comparison of different images exits 1 (dvp, pixelmatch and compare alike).
  hyperfine -N -i --warmup 3 --runs "$runs" --export-json "$work/$kind.json" \
    -n "dvp --help" "$dvp --help" \
    -n "dvp golden diff" "$dvp golden diff $a $b" \
    -n "pixelmatch (node)" "$pm $a $b" \
    -n "imagemagick compare" "compare -metric AE $a $b null:" >/dev/null 2>&1
  echo "load after the $kind pair: $(cut -d' ' -f1-3 /proc/loadavg)"
  python3 - "$work/$kind.json" "$kind" <<'PY'
import json, sys
res = {r["command"]: r for r in json.load(open(sys.argv[1]))["results"]}
med = {k: r["median"] * 1000 for k, r in res.items()}
d = med["dvp golden diff"]
# The targets: golden diff >= 8x pixelmatch and >= 4x ImageMagick, --help <= 10 ms.
target = {"pixelmatch (node)": 8.0, "imagemagick compare": 4.0}
print(f"1600x600 {sys.argv[2]} pair, median ms (whole process):")
for k, v in med.items():
    if k == "dvp --help":
        note = f"  (target <= 10 ms: {'met' if v <= 10 else 'not met'})"
    elif k in target:
        note = (f"  dvp golden diff is {v / d:.1f}x faster (target >= {target[k]:.0f}x: "
                f"{'met' if v / d >= target[k] else 'not met'})")
    else:
        note = ""
    print(f"  {k:22s} {v:8.1f}{note}")
PY
done
