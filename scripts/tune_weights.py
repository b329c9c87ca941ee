#!/usr/bin/env python3
"""Search the cost weights on the use-cases, scored by the paper checks: `dvp tune`.

A thin caller of `dvp tune` (docs/tuning.md): it writes a tuning spec whose training
and validation sets are the given use-cases (default: the shipped suite) and whose
objective is the IV.B.2 score plus a large penalty per failed paper check (so more
checks holding always wins, and among equals the lower score), runs it from the start
weights, and copies the tuned weights.toml (a --weights file whose header records the
search and its scores) to --out. The weights tuned are dvp tune's default: every
III.A-III.I weight with a positive shipped value, from a tenth to ten times it.

    scripts/tune_weights.py --dvp build/cli/dvp --trials 200 --out /tmp/best.toml

A trial is one weight set scored on every use-case. --folder keeps dvp tune's own
outputs (progress.csv, index.html, cache.json; --resume continues there).
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

from dvp_check import InputError, read_text, require_dvp, write_text

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Per failed check and run: above any IV.B.2 score of the use-cases (at most a few
# hundred), so the checks come first, as they did for the earlier random search.
CHECK_PENALTY = 10000


def spec_text(scenarios, method, seed, budget):
    files = json.dumps([os.path.abspath(s) for s in scenarios])
    return (f'name = "tune_weights"\nmethod = "{method}"\nseed = {seed}\nbudget = {budget}\n\n'
            f"[training]\nscenarios = {files}\n\n[validation]\nscenarios = {files}\n\n"
            f'[objective]\nchecks = "penalty"\ncheck_penalty = {CHECK_PENALTY}\n')


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dvp", default=os.path.join(ROOT, "build", "cli", "dvp"))
    ap.add_argument("--start", help="start weights (default: the built-in scenarios/weights.toml)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--trials", type=int, default=200, help="weight sets to score")
    ap.add_argument("--method", default="random", choices=["random", "cmaes", "ga", "twiddle"])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--folder", help="keep dvp tune's outputs here (default: a temporary folder)")
    ap.add_argument("--resume", action="store_true", help="reuse the runs already scored in --folder")
    ap.add_argument("scenarios", nargs="*", help="default: the shipped use-cases")
    a = ap.parse_args()
    try:
        return search(a)
    except InputError as e:
        print(f"tune_weights: {e}", file=sys.stderr)
        return 2


def search(a):
    require_dvp(a.dvp)
    if a.trials < 1:
        raise InputError(f"--trials: expected a whole number >= 1, got {a.trials}")
    if a.resume and not a.folder:
        raise InputError("--resume: needs --folder")
    scenarios = a.scenarios or sorted(glob.glob(os.path.join(ROOT, "scenarios", "fig*.toml")))
    for s in scenarios:
        read_text(s)  # one line naming it if it cannot be read
    if a.start:
        read_text(a.start)
    with tempfile.TemporaryDirectory() as scratch:
        folder = a.folder or os.path.join(scratch, "tune")
        spec = os.path.join(scratch, "tune_weights.toml")
        write_text(spec, spec_text(scenarios, a.method, a.seed, a.trials * len(scenarios)))
        cmd = [a.dvp, "tune", spec, "-o", folder, "--jobs", str(a.jobs)]
        cmd += ["--weights", a.start] if a.start else []
        cmd += ["--resume"] if a.resume else []
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            lines = r.stderr.strip().splitlines()
            raise InputError(lines[-1] if lines else f"dvp tune exited with code {r.returncode}")
        print(r.stdout, end="")
        write_text(a.out, read_text(os.path.join(folder, "weights.toml")))
    print(f"best written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
