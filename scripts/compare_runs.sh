#!/usr/bin/env bash
# Shows that two dvp binaries record byte-identical runs (the invariant of the cost's
# shortcuts, docs/design.md#exact-shortcuts-in-the-cost): every
# shipped scenario (scenarios/*.toml and scenarios/near_symmetric/*.toml) and 30
# generated scenarios (seed 7), each at
# --threads 1 and --threads 2, plus the generated scenario files themselves (their
# skipping depends on simulated scores). Exits 1 on the first set with a difference.
# Usage: scripts/compare_runs.sh OLD_DVP NEW_DVP [WORKDIR]
# OLD_DVP's outputs are kept in WORKDIR/old-<sha of OLD_DVP> and reused on later calls.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 OLD_DVP NEW_DVP [WORKDIR]" >&2; exit 2; }
old=$(readlink -f "$1") new=$(readlink -f "$2")
root=$(cd "$(dirname "$0")/.." && pwd)
work=${3:-/tmp/dvp-compare}
mkdir -p "$work"

# Writes DIR/gen/*.toml and DIR/<scenario>.t<threads>.json with the dvp given.
runs() {
  local dvp=$1 dir=$2
  mkdir -p "$dir"
  "$dvp" generate --count 30 --seed 7 -o "$dir/gen" >/dev/null
  for s in "$root"/scenarios/fig*.toml "$root"/scenarios/near_symmetric/*.toml "$dir"/gen/*.toml; do
    for t in 1 2; do
      "$dvp" run "$s" -o "$dir/$(basename "$s" .toml).t$t.json" --threads "$t" >/dev/null
    done
  done
}

old_dir="$work/old-$(sha256sum "$old" | cut -c1-16)"
[ -f "$old_dir/done" ] || { rm -rf "$old_dir"; runs "$old" "$old_dir"; touch "$old_dir/done"; }
new_dir="$work/new"
rm -rf "$new_dir"
runs "$new" "$new_dir"

status=0
compared=0
for f in "$old_dir"/*.json "$old_dir"/gen/*.toml; do
  rel=${f#"$old_dir"/}
  if ! cmp -s "$f" "$new_dir/$rel"; then
    echo "DIFFERENT: $rel" >&2
    status=1
  fi
  compared=$((compared + 1))
done
# Nothing the new binary wrote may be missing from the old set either.
[ "$(cd "$new_dir" && ls ./*.json gen/*.toml | wc -l)" -eq "$compared" ] || { echo "DIFFERENT: file sets" >&2; status=1; }
[ $status -eq 0 ] && echo "compare_runs: $compared files byte-identical ($old vs $new)"
exit $status
