#!/usr/bin/env bash
# `make fuzz`: seeds every libFuzzer target of fuzz/ from the shipped files and runs each
# for SECONDS. Usage: fuzz/run.sh FUZZ_BUILD_DIR DVP_BINARY SECONDS
#
# Seeds: scenarios/*.toml, scenarios/weights.toml, golden/manifest.toml, the CSVs of
# tests/fuzz_regressions/states_csv/, the CommonRoad files of tests/data/commonroad/, the run files of a small sweep, a few golden
# baselines plus small PNGs of every colour type (png_seeds.py), and run records written
# by `DVP_BINARY run`, all regenerated under FUZZ_BUILD_DIR/seeds/;
# tests/fuzz_regressions/<target>/ is read as well. What a run adds stays in
# FUZZ_BUILD_DIR/corpus/<target>/ for the next run. The run records are Fig. 1 cut to 3
# steps and Fig. 4 to 1 step (31 and 35 kB): the whole Fig. 1 record is 800 kB, and
# inputs that size run at a few per second under ASan instead of thousands.
#
# A crash, uncaught exception (anything but dvp::InputError), sanitizer report, leak,
# timeout (10 s) or out-of-memory (2 GB) fails the run; the input is left in
# FUZZ_BUILD_DIR/artifacts/<target>/. Once the bug is fixed, add that input to
# tests/fuzz_regressions/<target>/ so `make test` replays it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -eq 3 ] || { echo "usage: fuzz/run.sh FUZZ_BUILD_DIR DVP_BINARY SECONDS" >&2; exit 2; }
out=$1 dvp=$2 seconds=$3

seeds=$out/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{scenario_toml,weights_toml,run_json,png_decode,golden_manifest,states_csv,commonroad_xml,sweep_run} "$out/logs"
cp "$root"/scenarios/*.toml "$seeds/scenario_toml/"
cp "$root/scenarios/weights.toml" "$seeds/weights_toml/"
cp "$root/golden/manifest.toml" "$seeds/golden_manifest/"
cp "$root"/tests/fuzz_regressions/states_csv/*.csv "$seeds/states_csv/"
cp "$root"/tests/data/commonroad/*.xml "$seeds/commonroad_xml/"
for b in cairo/fig1_two_mevs/step-0000 gl/fig1_two_mevs/step-0040 cairo/fig4_five_mevs/step-0060; do
  cp "$root/golden/baselines/$b.png" "$seeds/png_decode/${b//\//-}.png"
done
python3 "$root/fuzz/png_seeds.py" "$seeds/png_decode"
for cut in fig1_two_mevs:0.12 fig4_five_mevs:0.04; do
  sed "s/^duration_s = .*/duration_s = ${cut#*:}/" "$root/scenarios/${cut%%:*}.toml" >"$seeds/${cut%%:*}.toml"
  "$dvp" run "$seeds/${cut%%:*}.toml" -o "$seeds/run_json/${cut%%:*}.json" >/dev/null
done
# A [v2v] table and a record with lost broadcasts (lost_by), which no shipped
# scenario has.
{ cat "$seeds/fig1_two_mevs.toml"; printf '\n[v2v]\nlatency_steps = 2\nloss = 0.3\ntimeout_steps = 4\n'; } \
  >"$seeds/scenario_toml/fig1_v2v_faults.toml"
"$dvp" run "$seeds/scenario_toml/fig1_v2v_faults.toml" -o "$seeds/run_json/fig1_v2v_faults.json" >/dev/null

# A sweep's run files, from a sweep of Fig. 1 cut as above in two variants.
# The spec names its scenario relative to its own folder, as sweep specs do.
printf 'scenarios = ["fig1_two_mevs.toml"]\n[variants.a]\n[variants.b]\n"vehicles.*.mode" = "non_cooperative"\n' \
  >"$seeds/sweep.toml"
"$dvp" sweep "$seeds/sweep.toml" -o "$seeds/sweep" --worst 0 >/dev/null 2>&1
cp "$seeds"/sweep/runs/*.json "$seeds/sweep_run/"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
# target:max_len (text 64 kB, PNGs 256 kB, CommonRoad files 1 MB: the public ones are 0.2-0.8 MB)
for spec in scenario_toml:65536 weights_toml:65536 run_json:65536 png_decode:262144 golden_manifest:65536 states_csv:65536 \
            commonroad_xml:1048576 sweep_run:65536; do
  t=${spec%%:*} max_len=${spec#*:}
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
  dirs=("$out/corpus/$t" "$seeds/$t")
  [ -d "$root/tests/fuzz_regressions/$t" ] && dirs+=("$root/tests/fuzz_regressions/$t")
  log=$out/logs/$t.log
  if "$out/fuzz/dvp_fuzz_$t" -max_total_time="$seconds" -max_len="$max_len" -rss_limit_mb=2048 -timeout=10 \
       -artifact_prefix="$out/artifacts/$t/" -print_final_stats=1 "${dirs[@]}" >"$log" 2>&1; then
    echo "fuzz $t: ok ($(grep -aoE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$') inputs" \
         "in ${seconds} s, corpus $(ls "$out/corpus/$t" | wc -l) files)"
  else
    status=1
    echo "fuzz $t: FAILED (full log: $log; input in $out/artifacts/$t/)" >&2
    # From the first report line (ASan, UBSan, LSan, libFuzzer's own) to the end.
    report=$(awk '/==ERROR|ERROR: libFuzzer|runtime error|terminate called|deadly signal|ALARM/{p=1} p' "$log")
    if [ -n "$report" ]; then printf '%s\n' "$report" | head -150 >&2 || true; else tail -40 "$log" >&2; fi
  fi
done
exit $status
