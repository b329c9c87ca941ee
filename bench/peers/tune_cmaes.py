#!/usr/bin/python3
"""The peer of `dvp tune --method cmaes`: Debian's python3-cmaes (the CMA-ES library
Optuna samples with) driving the same objective, scored by `dvp tune SPEC --evaluate -
--unit` (one process, an ask/tell batch at a time over a pipe), at the same budget.

Like the C++ tuner it searches the unit cube of the spec's tuned weights from the start
weights (the shipped ones, or --weights), with the spec's [cmaes] population and sigma
and its seed, scores the start point first (counted in the budget), and stops after the
same number of weight sets: the spec's budget (training runs) over the training
scenarios. It writes a progress CSV (per batch: evaluations, runs, batch best and mean,
best so far) and prints the best point's training and validation objective.

    bench/peers/tune_cmaes.py SPEC.toml --dvp build/cli/dvp [--budget RUNS] [--seed S]
        [--jobs N] [--weights FILE] [-o PROGRESS.csv]
"""
import argparse
import math
import os
import subprocess
import sys
import tomllib

import numpy as np
from cmaes import CMA

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Evaluator:
    """One `dvp tune SPEC --evaluate - --unit` process: rows in, objective rows out."""

    def __init__(self, dvp, spec, names, on, jobs, weights):
        cmd = [dvp, "tune", spec, "--evaluate", "-", "--unit", "--on", on, "--jobs", str(jobs)]
        if weights:
            cmd += ["--weights", weights]
        self.names = names
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
        self.proc.stdin.write(",".join(names) + "\n")
        self.header = None

    def __call__(self, points):
        for p in points:
            self.proc.stdin.write(",".join(repr(float(v)) for v in p) + "\n")
        self.proc.stdin.write("\n")
        self.proc.stdin.flush()
        if self.header is None:
            self.header = self._line().split(",")
        rows = [dict(zip(self.header, self._line().split(","))) for _ in points]
        return [float(r["objective"]) for r in rows], rows

    def _line(self):
        line = self.proc.stdout.readline()
        if not line:
            self.proc.wait()
            sys.exit(f"tune_cmaes: dvp stopped (exit code {self.proc.returncode})")
        return line.rstrip("\n")

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


def unit_of(bounds, value):
    lo, hi, log = bounds
    value = min(max(value, lo), hi)
    if log:
        return (math.log(value) - math.log(lo)) / (math.log(hi) - math.log(lo))
    return (value - lo) / (hi - lo)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec")
    ap.add_argument("--dvp", default=os.path.join(ROOT, "build", "cli", "dvp"))
    ap.add_argument("--budget", type=int, help="training runs (default: the spec's)")
    ap.add_argument("--seed", type=int, help="default: the spec's")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--weights", help="start weights (default: scenarios/weights.toml)")
    ap.add_argument("-o", "--output", help="progress CSV")
    a = ap.parse_args()

    with open(a.spec, "rb") as f:
        spec = tomllib.load(f)
    if "weights" not in spec:
        sys.exit(f"tune_cmaes: {a.spec}: the spec must list its [weights] (bounds and scale)")
    with open(a.weights or os.path.join(ROOT, "scenarios", "weights.toml"), "rb") as f:
        start_weights = tomllib.load(f)
    names = list(spec["weights"])
    bounds = {n: (w["min"], w["max"], w.get("scale", "log") == "log") for n, w in spec["weights"].items()}
    budget_runs = a.budget or spec.get("budget", 100)
    seed = a.seed if a.seed is not None else spec.get("seed", 1)
    cm = spec.get("cmaes", {})
    population = cm.get("population") or 4 + int(math.floor(3 * math.log(len(names))))
    sigma = cm.get("sigma", 0.2)

    train = Evaluator(a.dvp, a.spec, names, "training", a.jobs, a.weights)
    start = np.array([unit_of(bounds[n], start_weights[n]) for n in names])
    values, rows = train([start])
    scenarios = int(rows[0]["runs"])
    budget = max(1, budget_runs // scenarios)  # weight sets, as `dvp tune` counts them
    best_value, best_point = values[0], start
    evaluations, progress = 1, []

    def record(batch_values):
        progress.append((len(progress), evaluations, evaluations * scenarios, min(batch_values),
                         sum(batch_values) / len(batch_values), best_value))

    record(values)
    opt = CMA(mean=start, sigma=sigma, bounds=np.array([[0.0, 1.0]] * len(names)), seed=seed,
              population_size=population)
    while evaluations < budget:
        points = [opt.ask() for _ in range(population)][: budget - evaluations]
        values, _ = train(points)
        evaluations += len(points)
        for p, v in zip(points, values):
            if v < best_value:
                best_value, best_point = v, p
        record(values)
        if len(points) < population:
            break  # the budget ran out inside this generation, as in the C++ tuner
        opt.tell(list(zip(points, values)))
    train.close()

    validate = Evaluator(a.dvp, a.spec, names, "validation", a.jobs, a.weights)
    (val,), (val_row,) = validate([best_point])
    validate.close()

    if a.output:
        tmp = a.output + ".tmp"
        with open(tmp, "w") as f:
            f.write("batch,evaluations,runs,batch_best,batch_mean,best\n")
            for r in progress:
                f.write(",".join(str(v) for v in r) + "\n")
        os.replace(tmp, a.output)
    print(f"python3-cmaes: {evaluations} weight sets, {evaluations * scenarios} training runs; "
          f"population {population}, sigma {sigma}, seed {seed}")
    print(f"training objective: start {progress[0][3]:.6g}, best {best_value:.6g}")
    print(f"validation objective of the best: {val:.6g}; MEV collisions in {val_row['collided']} / "
          f"{val_row['runs']} runs")
    print("best (unit coordinates): " + ", ".join(f"{n} {u:.4f}" for n, u in zip(names, best_point)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
