"""Every run record validates against docs/run-record.schema.json (ctest dvp_run_record_schema).

Usage: run_record_schema_test.py DVP SOURCE_DIR [BUILD_DIR]

- The schema is a valid draft 2020-12 schema.
- `dvp run` of every shipped scenario (scenarios/, subfolders too), of runs that write
  the optional fields (a non-cooperative run, V2V loss, the planner's extensions, a
  collision) and of generated scenarios gives records that validate.
- Every run record already in BUILD_DIR and in SOURCE_DIR/out (what other tests,
  `make report` and sweeps left there) validates.
- The schema is strict: a record with a wrong type, a missing required field, an MEV
  without its mode or an unknown field fails, and dvp's own reader refuses the first
  three too.

Debian's python3-jsonschema (scripts/install-deps.sh test).
"""
import concurrent.futures
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    sys.exit("python3-jsonschema is missing: make deps-test (scripts/install-deps.sh test) installs it")

dvp, source = sys.argv[1], sys.argv[2]
build = sys.argv[3] if len(sys.argv) > 3 else None

with open(os.path.join(source, "docs", "run-record.schema.json"), encoding="utf-8") as f:
    schema = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)


def errors_of(record):
    return sorted(validator.iter_errors(record), key=lambda e: list(e.absolute_path))


def where(e):
    return "/" + "/".join(str(p) for p in e.absolute_path)


failures = []


def validate(record, name):
    errs = errors_of(record)
    for e in errs[:5]:
        failures.append(f"{name}: {where(e)}: {e.message[:300]}")
    return not errs


def dvp_run(args):
    return subprocess.run([dvp, "run", *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory(prefix="dvp-schema-") as tmp:
    scenarios = sorted(p for p in glob.glob(os.path.join(source, "scenarios", "**", "*.toml"), recursive=True)
                       if os.path.basename(p) != "weights.toml")
    assert scenarios, "no shipped scenarios found"
    jobs = []
    for p in scenarios:
        name = os.path.relpath(p, os.path.join(source, "scenarios")).replace(os.sep, "_")[:-5]
        jobs.append((name, [p]))
    fig1 = os.path.join(source, "scenarios", "fig1_two_mevs.toml")
    race = os.path.join(source, "scenarios", "fig5_race_symmetric.toml")
    fig4 = os.path.join(source, "scenarios", "fig4_five_mevs.toml")
    # Runs that write what the shipped scenarios leave out.
    jobs += [
        ("fig1_non_cooperative", [fig1, "--set", "vehicles.*.mode=non_cooperative"]),
        ("race_v2v_loss", [race, "--set", "v2v.loss=0.4", "--set", "v2v.latency_steps=2"]),
        ("fig4_extensions", [fig4, "--set", "weights.speed_deficit=0.02", "--set", "planner.manoeuvre_starts=1",
                             "--set", "planner.safe_default_decel=8", "--set", "planner.safe_default_ahead=1"]),
        ("race_collision", [race, "--set", "vehicles.*.mode=non_cooperative"]),
    ]
    gen = os.path.join(tmp, "gen")
    r = subprocess.run([dvp, "generate", "--count", "3", "--seed", "7", "--keep-trivial", "-o", gen],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    # The dense style: cut-ins are recorded tracks.
    r = subprocess.run([dvp, "generate", "--style", "dense", "--count", "3", "--seed", "7", "--keep-trivial",
                        "-o", gen], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for p in sorted(glob.glob(os.path.join(gen, "*.toml"))):
        jobs.append((os.path.basename(p)[:-5], [p]))
    # A recorded track from a CommonRoad import.
    jobs.append(("commonroad", [os.path.join(source, "tests", "data", "commonroad", "USA_US101-3_3_T-1.toml")]))

    def run(job):
        name, args = job
        out = os.path.join(tmp, name + ".json")
        r = dvp_run([*args, "-o", out, "--threads", "1"])
        return name, out, r

    records = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for name, out, r in pool.map(run, jobs):
            if r.returncode != 0:
                failures.append(f"dvp run {name}: exit {r.returncode}: {r.stderr.strip()}")
                continue
            with open(out, encoding="utf-8") as f:
                records[name] = json.load(f)
    for name, record in records.items():
        validate(record, f"dvp run {name}")

    # The runs above write every optional field at least once.
    def any_vehicle(pred):
        return any(pred(v) for rec in records.values() for s in rec["steps"] for v in s["vehicles"])
    seen = {
        "lost_by": any_vehicle(lambda v: "lost_by" in v),
        "forecast": any_vehicle(lambda v: "forecast" in v),
        "non_cooperative": any_vehicle(lambda v: v.get("mode") == "non_cooperative"),
        "expect": any("expect" in rec["scenario"] for rec in records.values()),
        "collisions": any(rec["collisions"] for rec in records.values()),
        "speed_deficit": any("speed_deficit" in rec["scenario"]["weights"] for rec in records.values()),
        "safe_default_decel": any("safe_default_decel" in rec["scenario"]["planner"] for rec in records.values()),
        "track": any("track" in v for rec in records.values() for v in rec["scenario"]["vehicles"]),
        "profile safe": any(rec["scenario"].get("profile") == "safe" for rec in records.values()),
    }
    for key, found in seen.items():
        if not found:
            failures.append(f"no record written '{key}': the schema's optional part went untested")

    # Records other tests and runs left in the build tree and in out/.
    found = 0
    for top in [t for t in (build, os.path.join(source, "out")) if t and os.path.isdir(t)]:
        for d, dirs, names in os.walk(top):
            dirs[:] = [x for x in dirs if x not in ("CMakeFiles", "node_modules")]
            for n in names:
                if not (n.endswith(".json") and n.startswith("run")):
                    continue
                path = os.path.join(d, n)
                try:
                    with open(path, encoding="utf-8") as f:
                        text = f.read()
                except OSError:  # removed by the test that wrote it
                    continue
                if '"schema": "dvpsim.run/1"' not in text[:200]:
                    continue
                try:
                    record = json.loads(text)
                except ValueError:  # a test's deliberately broken record
                    continue
                found += 1
                validate(record, os.path.relpath(path, top))

    # Strictness: each of these must fail, and the first ones dvp's reader refuses too.
    base = records["fig1_two_mevs"]

    def mutated(change):
        r = copy.deepcopy(base)
        change(r)
        return r

    def drop_mode(r):
        del r["steps"][0]["vehicles"][0]["mode"]

    cases = [
        ("a number as a string", lambda r: r["steps"][1]["vehicles"][0].__setitem__("x", "1.0"), True),
        ("a missing required field", lambda r: r["outcome"].pop("score"), True),
        ("an MEV without its mode", drop_mode, True),
        ("lanes not an integer", lambda r: r["scenario"]["road"].__setitem__("lanes", 2.5), True),
        ("an unknown field", lambda r: r.__setitem__("comment", "hello"), False),
        ("a planned trajectory on an HDV",
         lambda r: r["steps"][0]["vehicles"][2].__setitem__("planned", {"points": [], "cost": 0.0}), False),
    ]
    for what, change, reader_refuses in cases:
        bad = mutated(change)
        if not errors_of(bad):
            failures.append(f"the schema accepts a record with {what}")
        if reader_refuses:
            path = os.path.join(tmp, "bad.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(bad, f)
            r = subprocess.run([dvp, "export", path, "--format", "csv", "-o", os.path.join(tmp, "bad.csv")],
                               capture_output=True, text=True)
            if r.returncode != 2:
                failures.append(f"dvp's reader accepts a record with {what} (exit {r.returncode})")

for line in failures:
    print(line)
if failures:
    sys.exit(1)
print(f"run record schema: {len(records)} records of dvp run and {found} found in the build tree and out/ valid; "
      f"{len(cases)} broken records refused")
