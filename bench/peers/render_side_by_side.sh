#!/usr/bin/env bash
# Frame drawing benchmark: one frame of the Fig. 4 run at 1600x600, drawn by dvp (Cairo and
# GL backends) and by matplotlib (Agg) from the same run.json, in one go.
#
#   bench/peers/render_side_by_side.sh [BUILD_DIR] [SCENARIO]
#
# BUILD_DIR defaults to ./build and must hold cli/dvp and bench/dvp_bench_render;
# SCENARIO defaults to scenarios/fig4_five_mevs.toml. Needs Debian's python3-matplotlib
# (scripts/install-deps.sh bench).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
scenario="${2:-$root/scenarios/fig4_five_mevs.toml}"
repeat_dvp="${REPEAT_DVP:-30}"
repeat_mpl="${REPEAT_MPL:-10}"
python=/usr/bin/python3   # Debian's interpreter, where python3-matplotlib lives

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/cli/dvp" run "$scenario" -o "$work/run.json" >/dev/null

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "scenario: $scenario"
"$build/bench/dvp_bench_render" "$work/run.json" --repeat "$repeat_dvp" | tee "$work/dvp.txt"
view="$(sed -n 's/^view //p' "$work/dvp.txt")"
step="$(sed -n 's/^step //p' "$work/dvp.txt")"
"$python" "$here/render_matplotlib.py" "$work/run.json" --step "$step" --view="$view" --repeat "$repeat_mpl" \
  | tee "$work/mpl.txt"

cairo="$(awk -F'\t' '$1=="dvp-cairo"{print $3}' "$work/dvp.txt")"
gl="$(awk -F'\t' '$1=="dvp-gl"{print $3}' "$work/dvp.txt")"
mpl="$(awk -F'\t' '$2=="compose+draw"{print $3}' "$work/mpl.txt")"
awk -v c="$cairo" -v g="$gl" -v m="$mpl" 'BEGIN {
  printf "median ms per frame: cairo %.2f  gl %.2f  matplotlib %.2f\n", c, g, m
  printf "ratio matplotlib/cairo: %.1fx   matplotlib/gl: %.1fx   (target: cairo >= 10x)\n", m / c, m / g
}'
