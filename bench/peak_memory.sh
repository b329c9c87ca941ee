#!/usr/bin/env bash
# Peak resident memory of each command against the size of what it reads, to check the
# bounds docs/scenarios.md#memory states. Every figure is the maximum RSS that GNU time
# reports (KB -> MB); the bound's constant is the command on the smallest input, its
# slope the growth per megabyte of record (or of TOML) between the two largest inputs.
#
#   bench/peak_memory.sh [BUILD_DIR]
#
# Inputs, written to a scratch folder:
# - run records of Fig. 1 at dt 1 ms for 2.5, 5 and 10 s (about 23, 45 and 90 MB), the
#   full-precision numbers of a moving scene, and of one MEV standing still for the same
#   times, whose short numbers ("0.0") give the most values per byte a valid record has;
# - a scenario with a 1, 4 and 8 MiB array (refused as an unknown key after parsing).
# The readers (`export`, `render`, `video`) run on every record; `run` writes them; the
# video encodes 50 frames at 1280x480 and at 4096x1536 (frames in flight scale with
# pixels). Takes about two minutes.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build}"
dvp="$build/cli/dvp"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

peak_mb() {  # peak RSS in MB of one command; its exit code does not matter here
  /usr/bin/time -f "%M" -o "$work/rss" "$@" >/dev/null 2>&1 || true
  tail -1 "$work/rss" | awk '{printf "%.0f", $1 / 1024}'
}
size_mb() { awk -v b="$(stat -c %s "$1")" 'BEGIN { printf "%.1f", b / 1048576 }'; }

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
cat >"$work/still.toml" <<'EOF'
name = "still"
duration_s = 1.0
seed = 1
[road]
lanes = 1
lane_width_m = 4.0
[[vehicles]]
id = "M1"
kind = "mev"
lane = 0
x = 0.0
speed = 0.0
EOF

printf "\n%-8s %-10s %9s %8s %8s %8s\n" scene duration record run export render
for scene in fig1 still; do
  case "$scene" in
    fig1) file="$root/scenarios/fig1_two_mevs.toml" ;;
    still) file="$work/still.toml" ;;
  esac
  for d in 2.5 5 10; do
    rec="$work/$scene-$d.json"
    run=$(peak_mb "$dvp" run "$file" --set duration_s="$d" --set dt_s=0.001 -o "$rec")
    export=$(peak_mb "$dvp" export "$rec" -o "$work/s.csv")
    render=$(peak_mb "$dvp" render "$rec" --step 100 -o "$work/a.png")
    printf '%-8s %-10s %7s MB %5s MB %5s MB %5s MB\n' "$scene" "${d} s" "$(size_mb "$rec")" \
      "$run" "$export" "$render"
  done
done

echo
echo "video of 50 frames (Fig. 1 at dt 0.04 s, 2 s), by frame size:"
"$dvp" run "$root/scenarios/fig1_two_mevs.toml" --set duration_s=2 -o "$work/short.json" >/dev/null
for size in 640x240 1280x480 4096x1536 8192x3072; do
  printf '  %-10s %5s MB (1 encoder thread) %5s MB (x264 default threads)\n' "$size" \
    "$(peak_mb "$dvp" video "$work/short.json" --camera fit --size "$size" --threads 1 -o "$work/v.mp4")" \
    "$(peak_mb "$dvp" video "$work/short.json" --camera fit --size "$size" -o "$work/v.mp4")"
done

echo
echo "a scenario holding an array of zeros under an unknown key (refused after parsing):"
for mib in 1 4 8 15; do
  {
    grep -v '^\[\[expect\]\]' "$root/scenarios/fig1_two_mevs.toml" | sed '/^\[road\]/,$d'
    printf 'junk = ['
    head -c $((mib * 1048576 / 2)) /dev/zero | tr '\0' '0' | sed 's/0/0,/g'
    printf '0]\n'
  } >"$work/big.toml"
  printf '  %-8s %5s MB\n' "$(size_mb "$work/big.toml") MB" "$(peak_mb "$dvp" run "$work/big.toml" -o "$work/x.json")"
done

echo
echo "video of the same 51 frames at the largest frame (2^25 pixels), by x264 preset:"
for preset in ultrafast veryfast medium; do
  printf '  %-10s %5s MB\n' "$preset" \
    "$(peak_mb "$dvp" video "$work/short.json" --camera fit --size 8192x4096 --preset "$preset" -o "$work/v.mp4")"
done
echo "one frame of 2^25 pixels: cairo $(peak_mb "$dvp" render "$work/short.json" --size 8192x4096 --step 3 -o "$work/a.png") MB, gl $(peak_mb "$dvp" render "$work/short.json" --backend gl --size 8192x4096 --step 3 -o "$work/a.png") MB"

echo
echo "whole commands on the shipped inputs, by --jobs:"
for jobs in 1 2; do
  printf '  --jobs %s: report %5s MB, sweep experiments/quick.toml %5s MB\n' "$jobs" \
    "$(peak_mb "$dvp" report -o "$work/report" --jobs "$jobs")" \
    "$(peak_mb "$dvp" sweep "$root/experiments/quick.toml" -o "$work/sweep" --worst 0 --jobs "$jobs")"
  rm -rf "$work/report" "$work/sweep"
done

echo
echo "sweep.json of empty objects on --resume (refused in one line; values counted first):"
printf 'name = "one"\nscenarios = ["%s"]\n[variants.dvp]\nprofile = "paper"\n' \
  "$root/scenarios/fig1_two_mevs.toml" >"$work/one.toml"
"$dvp" sweep "$work/one.toml" -o "$work/one" --worst 0 --jobs 1 >/dev/null 2>&1
for objects in 1000000 4194303 22369620; do
  python3 -c "import sys; n = int(sys.argv[1]); open(sys.argv[2], 'w').write('[' + '{},' * (n - 1) + '{}]')" \
    "$objects" "$work/one/sweep.json"
  printf '  %9s values, %5s MB: %5s MB\n' "$objects" "$(size_mb "$work/one/sweep.json")" \
    "$(peak_mb "$dvp" sweep "$work/one.toml" -o "$work/one" --resume --worst 0 --jobs 1)"
done

echo
echo "golden diff of two 8192x8192 images (the PNG limit, 2^26 pixels), every pixel differing:"
for grey in 10 200; do
  python3 - "$grey" "$work/g$grey.png" <<'PY'
import struct, sys, zlib
grey, out = int(sys.argv[1]), sys.argv[2]
side = 8192
row = b"\0" + bytes([grey, grey, grey, 255]) * side
z = zlib.compressobj(9)
data = b"".join(z.compress(row) for _ in range(side)) + z.flush()
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
ihdr = struct.pack(">IIBBBBB", side, side, 8, 6, 0, 0, 0)
open(out, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", data) + chunk(b"IEND", b""))
PY
done
echo "  $(peak_mb "$dvp" golden diff "$work/g10.png" "$work/g200.png" -o "$work/diff.png") MB"
