#!/usr/bin/env python3
"""Random search over the cost weights (issue 3's tuning loop).

Each trial perturbs a few weights of the current best by a log-normal factor, scores
the candidate with `dvp check --weights FILE` (the number of paper-behaviour checks
that pass; ties broken by the lower sum of the use-cases' IV.B.2 scores) and keeps it
when it is better. The best set is written, comments intact, to --out after every
improvement (so the search can be stopped at any time) and at the end.

    scripts/tune_weights.py --dvp build/cli/dvp --trials 500 --out /tmp/best.toml
"""
import argparse
import math
import os
import random
import re
import sys
from concurrent.futures import ThreadPoolExecutor

from dvp_check import InputError, read_text, require_dvp, run_check, temporary_toml, write_text

# The weights the search may change; thresholds and limits stay as the paper sets them.
TUNABLE = [
    "overlap_hdv", "overlap_planned", "overlap_desired", "overlap_max_distance_m",
    "overlap_max_lateral_m", "collision_hdv", "collision_mev", "collision_desired",
    "long_jerk", "forward_accel", "lat_jerk", "progress", "lane_keeping",
]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINE = re.compile(r"^(?P<key>\w+)(?P<eq>\s*=\s*)(?P<value>[-+0-9.eE]+)", re.M)


def read_values(text):
    return {m["key"]: float(m["value"]) for m in LINE.finditer(text)}


def with_values(text, values):
    def put(m):
        if m["key"] not in TUNABLE:
            return m.group(0)
        return f"{m['key']}{m['eq']}{values[m['key']]:.6g}"
    return LINE.sub(put, text)


def score_file(dvp, weights_file, scenarios):
    """(checks passed, -sum of scores): larger is better; and dvp's output, or its error."""
    r = run_check(dvp, scenarios, weights_file)
    if r.passed < 0:
        return (-1, -math.inf), r.error
    return (r.passed, -r.score_sum), r.output


def score(dvp, text, scenarios):
    """score_file for the weight file `text`."""
    with temporary_toml(text) as path:
        return score_file(dvp, path, scenarios)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dvp", default=os.path.join(ROOT, "build", "cli", "dvp"))
    ap.add_argument("--start", default=os.path.join(ROOT, "scenarios", "weights.toml"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--trials", type=int, default=200)
    ap.add_argument("--perturb", type=int, default=3, help="weights changed per trial")
    ap.add_argument("--sigma", type=float, default=0.5, help="std. dev. of the log factor")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("scenarios", nargs="*", help="default: the built-in suite")
    a = ap.parse_args()

    try:
        return search(a)
    except InputError as e:
        print(f"tune_weights: {e}", file=sys.stderr)
        return 2


def search(a):
    require_dvp(a.dvp)
    rng = random.Random(a.seed)
    text = read_text(a.start)
    best_score, out = score_file(a.dvp, a.start, a.scenarios)
    if best_score[0] < 0:
        raise InputError(out)  # dvp's own one-line error, naming the file
    best = read_values(text)
    missing = [k for k in TUNABLE if k not in best]
    if missing:
        raise InputError(f"{a.start}: no value for {', '.join(missing)}")
    print(f"start: {best_score[0]} checks pass, score sum {-best_score[1]:.2f}", flush=True)
    with ThreadPoolExecutor(a.jobs) as pool:
        for trial in range(0, a.trials, a.jobs):
            candidates = []
            for _ in range(a.jobs):
                c = dict(best)
                for key in rng.sample(TUNABLE, a.perturb):
                    c[key] = best[key] * math.exp(rng.gauss(0.0, a.sigma)) if best[key] else rng.uniform(0, 10)
                candidates.append(c)
            results = pool.map(lambda c: score(a.dvp, with_values(text, c), a.scenarios),
                               candidates)
            for c, (s, _) in zip(candidates, results):
                if s > best_score:
                    best, best_score = c, s
                    write_text(a.out, with_values(text, best))
                    changed = {k: round(v, 4) for k, v in c.items() if k in TUNABLE}
                    print(f"trial {trial}: {s[0]} checks pass, score sum {-s[1]:.2f} {changed}", flush=True)
    write_text(a.out, with_values(text, best))
    print(f"best: {best_score[0]} checks pass, written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
