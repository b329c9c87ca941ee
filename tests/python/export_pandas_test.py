"""`dvp export` read back by pandas holds the run.json values (ctest dvp_export_pandas).

Usage: export_pandas_test.py DVP SOURCE_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import pandas as pd

dvp, source = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory(prefix="dvp-export-") as d:
    run, steps_csv, points_csv = (os.path.join(d, n) for n in ("run.json", "steps.csv", "points.csv"))
    # Fig. 4 with one MEV non-cooperative: every kind of row (cooperative and
    # non-cooperative MEVs, HDVs).
    subprocess.run([dvp, "run", os.path.join(source, "scenarios", "fig4_five_mevs.toml"), "--set", "duration_s=1",
                    "--set", "vehicles.M1.mode=non_cooperative", "-o", run], check=True, capture_output=True)
    subprocess.run([dvp, "export", run, "--format", "csv", "-o", steps_csv, "--points", points_csv], check=True)
    with open(run) as f:
        record = json.load(f)

    # pandas' default float parser may be 1 ulp off; round_trip reads the shortest
    # round-trip text back to the exact double.
    steps = pd.read_csv(steps_csv, float_precision="round_trip")
    assert list(steps.columns) == ["step", "t", "id", "kind", "mode", "x", "y", "heading", "speed", "accel",
                                   "importance", "planned_cost", "desired_cost", "collided"], steps.columns
    assert steps["collided"].dtype == bool, steps["collided"].dtype
    rows = [(st, v) for st in record["steps"] for v in st["vehicles"]]
    assert len(steps) == len(rows), (len(steps), len(rows))
    kinds = set()
    for (st, v), row in zip(rows, steps.itertuples(index=False)):
        assert row.step == st["step"] and row.t == st["t_s"] and row.id == v["id"] and row.kind == v["kind"]
        for name in ("x", "y", "heading", "speed", "accel"):
            assert getattr(row, name) == v[name], (st["step"], v["id"], name, getattr(row, name), v[name])
        assert row.collided == v["collided"]
        if v["kind"] == "mev":
            assert row.mode == v["mode"] and row.importance == v["importance"]
            assert row.planned_cost == v["planned"]["cost"] and row.desired_cost == v["desired"]["cost"]
        else:
            assert all(math.isnan(x) for x in (row.importance, row.planned_cost, row.desired_cost))
            assert isinstance(row.mode, float) and math.isnan(row.mode)
        kinds.add((v["kind"], v.get("mode")))
    assert kinds == {("mev", "cooperative"), ("mev", "non_cooperative"), ("hdv", None)}, kinds

    points = pd.read_csv(points_csv, float_precision="round_trip")
    assert list(points.columns) == ["step", "id", "trajectory", "k", "t", "x", "y"], points.columns
    dt = record["scenario"]["prediction"]["dt_s"]
    expected = [(st["step"], v["id"], name, k, st["t_s"] + (k + 1) * dt, p[0], p[1])
                for st in record["steps"] for v in st["vehicles"] for name in ("planned", "desired") if name in v
                for k, p in enumerate(v[name]["points"])]
    got = list(points.itertuples(index=False, name=None))
    assert got == expected, next((g, e) for g, e in zip(got, expected) if g != e)
print(f"dvp export: {len(steps)} state rows and {len(points)} point rows read back by pandas")
