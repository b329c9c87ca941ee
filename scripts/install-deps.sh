#!/usr/bin/env bash
# Installs the Debian 12 packages dvpsim needs. Idempotent: when every package is
# already present it runs neither `apt-get update` nor `apt-get install`.
# Usage: scripts/install-deps.sh [build|test|bench|fuzz|format]
# build ⊂ test ⊂ bench; fuzz is test plus clang, whose compiler-rt package holds libFuzzer
# and the sanitizer runtimes, and llvm for llvm-symbolizer (readable fuzzer stacks);
# format is clang-format 14 alone (make format, make format-check).
set -euo pipefail

build=(cmake g++ make pkg-config
       libeigen3-dev libfmt-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
       libgtest-dev libbenchmark-dev
       libcairo2-dev libfreetype-dev libpng-dev fonts-dejavu-core
       libegl-dev libegl-mesa0 libopengl-dev libosmesa6-dev
       libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
       libopenmpi-dev openmpi-bin
       pybind11-dev python3-dev
       libpugixml-dev)
# numpy for the dvpsim module's arrays, pandas and matplotlib for its tests and the
# notebook example of docs/python.md, jsonschema for the run record's schema test, pip for
# `python3 -m pip install .` of the module.
test=(ffmpeg chromium nodejs python3 libxml2-utils python3-numpy python3-pandas python3-matplotlib
      python3-jsonschema python3-pip)
bench=(imagemagick hyperfine python3-cmaes time)
fuzz=(clang libclang-rt-14-dev llvm)
format=(clang-format-14)

want=("${build[@]}")
case "${1:-build}" in
  build) ;;
  test) want+=("${test[@]}") ;;
  bench) want+=("${test[@]}" "${bench[@]}") ;;
  fuzz) want+=("${test[@]}" "${fuzz[@]}") ;;
  format) want=("${format[@]}") ;;
  *) echo "install-deps.sh: unknown set '$1' (expected build, test, bench, fuzz or format)" >&2; exit 2 ;;
esac

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps.sh: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
