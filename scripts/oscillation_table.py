#!/usr/bin/env python3
"""The oscillation and V2V tables from a sweep's results.csv (docs/results/open-problems.md,
docs/results/v2v.md).

  scripts/oscillation_table.py out/oscillation/results.csv        per variant: resolved races
  scripts/oscillation_table.py --v2v out/v2v/results.csv          latency x loss grid

A race is resolved when no MEV collides, no MEV's plan flips more than twice between
changing lane and keeping it (max_plan_flips), and at least one MEV gets past its
obstruction (mevs_passed). Intervals are Wilson 95 %, as `dvp sweep` reports them.
"""
import csv
import math
import re
import sys


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (c - h) / d, (c + h) / d


def rows_by_variant(path):
    """Rows per variant; variants NAME_seed_K (experiments/oscillation_seeds.toml) pool as NAME."""
    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out.setdefault(re.sub(r"_seed_\d+$", "", r["variant"]), []).append(r)
    return out


def oscillation(path):
    print("| variant | runs | resolved | 95 % interval | mean max flips | runs with a collision | mean MEVs past "
          "| mean speed kept |")
    print("|---|---|---|---|---|---|---|---|")
    for variant, rows in rows_by_variant(path).items():
        n = len(rows)
        ok = sum(int(r["mev_collisions"]) == 0 and int(r["max_plan_flips"]) <= 2 and int(r["mevs_passed"]) >= 1
                 for r in rows)
        lo, hi = wilson(ok, n)
        flips = sum(int(r["max_plan_flips"]) for r in rows) / n
        coll = sum(int(r["mev_collisions"]) > 0 for r in rows)
        passed = sum(int(r["mevs_passed"]) for r in rows) / n
        kept = [float(r["mean_speed_kept"]) for r in rows if r["mean_speed_kept"]]
        speed = f"{sum(kept) / len(kept):.2f}" if kept else "-"
        print(f"| {variant} | {n} | {ok} | [{lo:.2f}, {hi:.2f}] | {flips:.1f} | {coll} | {passed:.2f} | {speed} |")


def v2v(path):
    print("| latency (steps) | loss | runs | runs with an MEV collision | rate [95 %] | mean halting cost | lost |")
    print("|---|---|---|---|---|---|---|")
    for variant, rows in rows_by_variant(path).items():
        m = re.fullmatch(r"latency_(\d+)_loss_(\d+)", variant)  # experiments/v2v*.toml's names
        parts = ["", m.group(1), "", m.group(2)] if m else ["", "1", "", "0"]  # else the paper's link
        n = len(rows)
        k = sum(int(r["mev_collisions"]) > 0 for r in rows)
        lo, hi = wilson(k, n)
        halting = sum(float(r["halting_cost"]) for r in rows) / n
        lost = sum(int(r["lost_messages"]) for r in rows)
        print(f"| {parts[1]} | {parts[3]} % | {n} | {k} | {k / n:.3f} [{lo:.3f}, {hi:.3f}] | {halting:.2f} | {lost} |")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--v2v":
        v2v(sys.argv[2])
    elif len(sys.argv) == 2:
        oscillation(sys.argv[1])
    else:
        sys.exit("usage: oscillation_table.py [--v2v] RESULTS.csv")
