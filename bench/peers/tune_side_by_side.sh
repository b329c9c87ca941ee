#!/usr/bin/env bash
# Peer comparison: `dvp tune --method cmaes` (C++, tune/cmaes.cpp) and Debian's
# python3-cmaes (bench/peers/tune_cmaes.py, the objective scored by `dvp tune --evaluate`)
# on the same spec, seed by seed, at the same budget: the best training objective after
# the same number of weight sets, and the validation objective of each one's best.
#
#   bench/peers/tune_side_by_side.sh [BUILD_DIR] [SPEC] [SEEDS]
#
# Defaults: ./build, experiments/tune_quick.toml (64 training runs a tune, about half a
# minute each on 2 cores), seeds "1 2 3". Both use the spec's [cmaes] population and sigma
# and start from the shipped weights; both count the start point in the budget.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
spec="${2:-$root/experiments/tune_quick.toml}"
seeds="${3:-1 2 3}"
dvp="$build/cli/dvp"
python=/usr/bin/python3  # Debian's, where python3-cmaes is installed

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "spec: $spec; python3-cmaes $($python -c 'import cmaes; print(cmaes.__version__)')"
for s in $seeds; do
  "$dvp" tune "$spec" -o "$work/cpp$s" --method cmaes --seed "$s" --jobs 2 >"$work/cpp$s.txt" 2>"$work/cpp$s.err"
  "$python" "$here/tune_cmaes.py" "$spec" --dvp "$dvp" --seed "$s" --jobs 2 -o "$work/py$s.csv" >"$work/py$s.txt"
done
"$python" - "$work" $seeds <<'EOF'
import csv, re, sys
work, seeds = sys.argv[1], sys.argv[2:]

def trace(path):
    with open(path) as f:
        return [(int(r["evaluations"]), float(r["best"])) for r in csv.DictReader(f)]

def best_at(t, n):  # best after at most n weight sets
    values = [b for e, b in t if e <= n]
    return values[-1] if values else float("nan")

def validation(text, pattern):
    return float(re.search(pattern, text).group(1))

print("seed | weight sets | C++ best training | python3-cmaes best training | C++ validation | python3-cmaes validation")
wins = 0
for s in seeds:
    cpp = trace(f"{work}/cpp{s}/progress.csv")
    py = trace(f"{work}/py{s}.csv")
    cpp_text = open(f"{work}/cpp{s}.txt").read()
    py_text = open(f"{work}/py{s}.txt").read()
    n = min(cpp[-1][0], py[-1][0])
    at = [e for e, _ in py if e > 1]
    steps = ", ".join(f"{e}: {best_at(cpp, e):.4g} vs {best_at(py, e):.4g}" for e in at)
    c, p = best_at(cpp, n), best_at(py, n)
    wins += c <= p
    cv = validation(cpp_text, r"validation objective: start \S+, tuned (\S+);")
    pv = validation(py_text, r"validation objective of the best: (\S+);")
    print(f"{s} | {n} | {c:.6g} | {p:.6g} | {cv:.6g} | {pv:.6g}")
    print(f"  best so far after k weight sets (C++ vs python3-cmaes): {steps}")
print(f"C++ CMA-ES at least as good on training in {wins} of {len(seeds)} seeds")
EOF
