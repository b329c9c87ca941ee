#!/usr/bin/env python3
"""Random search over the cost weights (issue 3's tuning loop).

Each trial perturbs a few weights of the current best by a log-normal factor, scores
the candidate with `dvp check --weights FILE` (the number of paper-behaviour checks
that pass; ties broken, with --brake-and-steer, by how near Fig. 4 comes to its
brake-and-steer check, then by the lower sum of the use-cases' IV.B.2 scores) and keeps it
when it is better. The best set is written, comments intact, to --out after every
improvement (so the search can be stopped at any time) and at the end.

    scripts/tune_weights.py --dvp build/cli/dvp --trials 500 --out /tmp/best.toml \
        --brake-and-steer scenarios/fig4_five_mevs.toml
"""
import argparse
import json
import math
import os
import random
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

# The weights the search may change; thresholds and limits stay as the paper sets them.
TUNABLE = [
    "overlap_hdv", "overlap_planned", "overlap_desired", "overlap_max_distance_m",
    "overlap_max_lateral_m", "collision_hdv", "collision_mev", "collision_desired",
    "long_jerk", "forward_accel", "lat_jerk", "progress", "lane_keeping",
]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINE = re.compile(r"^(?P<key>\w+)(?P<eq>\s*=\s*)(?P<value>[-+0-9.eE]+)", re.M)


def read_text(path):
    with open(path) as f:
        return f.read()


def write_text(path, text):
    with open(path, "w") as f:
        f.write(text)


def read_values(text):
    return {m["key"]: float(m["value"]) for m in LINE.finditer(text)}


def with_values(text, values):
    def put(m):
        if m["key"] not in TUNABLE:
            return m.group(0)
        return f"{m['key']}{m['eq']}{values[m['key']]:.6g}"
    return LINE.sub(put, text)


def brake_and_steer(dvp, weights_file, scenario):
    """How near the run of `scenario` comes to two MEVs that both brake (<= -5 m/s^2) and
    steer (>= 0.5 m): the second largest, over its MEVs, of min(|dy|/0.5, 1) *
    min(-a_min/5, 1); 1 when Fig. 4's check holds. A tie-break, not a check."""
    with tempfile.TemporaryDirectory() as d:
        run = os.path.join(d, "run.json")
        subprocess.run([dvp, "run", scenario, "--weights", weights_file, "-o", run], capture_output=True)
        if not os.path.exists(run):
            return 0.0
        steps = json.loads(read_text(run))["steps"]
    near = []
    for i, v0 in enumerate(steps[0]["vehicles"]):
        if v0["kind"] != "mev":
            continue
        dy = max(abs(s["vehicles"][i]["y"] - v0["y"]) for s in steps)
        a_min = min(s["vehicles"][i]["accel"] for s in steps)
        near.append(min(dy / 0.5, 1.0) * min(max(-a_min, 0.0) / 5.0, 1.0))
    return sorted(near, reverse=True)[1] if len(near) > 1 else 0.0


def score(dvp, text, scenarios, tie_break_scenario=None):
    """(checks passed, optional brake-and-steer nearness, -sum of scores): larger is better."""
    with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
        f.write(text)
    try:
        out = subprocess.run([dvp, "check", "--weights", f.name, *scenarios],
                             capture_output=True, text=True).stdout
        near = brake_and_steer(dvp, f.name, tie_break_scenario) if tie_break_scenario else 0.0
    finally:
        os.unlink(f.name)
    passed = re.search(r"^(\d+) passed, (\d+) failed", out, re.M)
    if not passed:
        return (-1, 0.0, -math.inf), out
    total = sum(float(s) for s in re.findall(r", score ([-0-9.e+]+)$", out, re.M))
    return (int(passed[1]), near, -total), out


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
    ap.add_argument("--brake-and-steer", metavar="SCENARIO",
                    help="break ties by how near SCENARIO comes to two MEVs that brake and steer")
    ap.add_argument("scenarios", nargs="*", help="default: the built-in suite")
    a = ap.parse_args()

    rng = random.Random(a.seed)
    text = read_text(a.start)
    best = read_values(text)
    best_score, _ = score(a.dvp, text, a.scenarios, a.brake_and_steer)
    print(f"start: {best_score[0]} checks pass, brake-and-steer {best_score[1]:.2f}, "
          f"score sum {-best_score[2]:.2f}", flush=True)
    with ThreadPoolExecutor(a.jobs) as pool:
        for trial in range(0, a.trials, a.jobs):
            candidates = []
            for _ in range(a.jobs):
                c = dict(best)
                for key in rng.sample(TUNABLE, a.perturb):
                    c[key] = best[key] * math.exp(rng.gauss(0.0, a.sigma)) if best[key] else rng.uniform(0, 10)
                candidates.append(c)
            results = pool.map(lambda c: score(a.dvp, with_values(text, c), a.scenarios, a.brake_and_steer),
                               candidates)
            for c, (s, _) in zip(candidates, results):
                if s > best_score:
                    best, best_score = c, s
                    write_text(a.out, with_values(text, best))
                    changed = {k: round(v, 4) for k, v in c.items() if k in TUNABLE}
                    print(f"trial {trial}: {s[0]} checks pass, brake-and-steer {s[1]:.2f}, "
                          f"score sum {-s[2]:.2f} {changed}", flush=True)
    write_text(a.out, with_values(text, best))
    print(f"best: {best_score[0]} checks pass, written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
