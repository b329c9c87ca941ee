#!/usr/bin/env python3
"""Sweep a use-case's starting positions and score each layout with `dvp check`.

The paper gives no distances for its use-cases; this is how Fig. 4's layout was chosen
and how its sensitivity was measured (docs/results/reproduction.md). Each --x ID=V1,V2,...
sets the x (m) of vehicle ID; every combination is written to a copy of SCENARIO, run
with `dvp check`, and reported on one line: how many checks pass, and which fail.
Layouts dvp rejects (vehicles overlapping at t = 0) are reported with dvp's error.

    scripts/layout_sweep.py scenarios/fig4_five_mevs.toml --x M3=4.4,4.5,4.6 --x M4=-7,-6.5,-6
"""
import argparse
import itertools
import os
import re
import sys
from concurrent.futures import ThreadPoolExecutor

from dvp_check import InputError, read_text, require_dvp, run_check, temporary_toml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
X_LINE = re.compile(r"^x\s*=\s*[-+0-9.eE]+", re.M)


def with_x(text, vehicle_id, x, name="scenario"):
    """`text` (the scenario file `name`) with the x of the [[vehicles]] table whose id is
    `vehicle_id` set to `x`; everything else, comments included, unchanged."""
    tables = text.split("[[vehicles]]")
    id_line = re.compile(r'^id\s*=\s*"%s"\s*$' % re.escape(vehicle_id), re.M)
    hits = [i for i, t in enumerate(tables) if i > 0 and id_line.search(t)]
    if len(hits) != 1 or not X_LINE.search(tables[hits[0]]):
        raise InputError(f"{name}: no [[vehicles]] table with id = \"{vehicle_id}\" and an x")
    tables[hits[0]] = X_LINE.sub(f"x = {x:g}", tables[hits[0]], count=1)
    return "[[vehicles]]".join(tables)


def parse_axis(spec):
    vehicle_id, sep, values = spec.partition("=")
    try:
        xs = [float(v) for v in values.split(",")]
    except ValueError:
        xs = []
    if not sep or not vehicle_id or not xs:
        raise argparse.ArgumentTypeError(f"--x {spec!r}: expected ID=X1,X2,... (metres)")
    return vehicle_id, xs


def score_layout(dvp, weights, text, name):
    """run_check on the layout `text`; dvp's errors name it `name`, not the temporary file."""
    with temporary_toml(text) as path:
        r = run_check(dvp, [path], weights)
        r.error = r.error.replace(path, name)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--x", dest="axes", action="append", type=parse_axis, required=True, metavar="ID=X1,X2,...")
    ap.add_argument("--dvp", default=os.path.join(ROOT, "build", "cli", "dvp"))
    ap.add_argument("--weights", help="weight file (default: the built-in scenarios/weights.toml)")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    try:
        require_dvp(a.dvp)
        base = read_text(a.scenario)
        as_given = run_check(a.dvp, [a.scenario], a.weights)
        if as_given.passed < 0:
            raise InputError(as_given.error)  # dvp's own one-line error, naming the file
        layouts = []
        for xs in itertools.product(*(values for _, values in a.axes)):
            text = base
            for (vehicle_id, _), x in zip(a.axes, xs):
                text = with_x(text, vehicle_id, x, a.scenario)
            layouts.append((" ".join(f"{v}={x:g}" for (v, _), x in zip(a.axes, xs)), text))
    except InputError as e:
        print(f"layout_sweep: {e}", file=sys.stderr)
        return 2
    holding = 0
    with ThreadPoolExecutor(a.jobs) as pool:
        results = pool.map(lambda layout: score_layout(a.dvp, a.weights, layout[1], f"{a.scenario} [{layout[0]}]"),
                           layouts)
        for (name, _), r in zip(layouts, results):
            if r.passed < 0:
                print(f"{name}: not run: {r.error}")
                continue
            holding += r.failed == 0
            fails = "; ".join(r.failures)
            print(f"{name}: {r.passed} of {r.passed + r.failed} checks pass" + (f"; fails: {fails}" if fails else ""))
    print(f"{holding} of {len(layouts)} layouts pass every check")
    return 0


if __name__ == "__main__":
    sys.exit(main())
