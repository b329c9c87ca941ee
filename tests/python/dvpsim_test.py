"""The dvpsim Python module against the dvp command line it binds (ctest dvp_python_module,
and dvp_python_module_installed for the copy `pip install .` installs).

Environment: PYTHONPATH holds the module, DVP the dvp binary, DVP_SOURCE_DIR the
checkout (scenarios/); DVP_INSTALLED, when set, the folder pip installed the module into.
"""
import json
import os
import re
import subprocess
import tempfile
import sys
import threading
import time
import tomllib
import unittest

import numpy as np

import dvpsim

DVP = os.environ["DVP"]
SCENARIOS = os.path.join(os.environ["DVP_SOURCE_DIR"], "scenarios")
FIG1 = os.path.join(SCENARIOS, "fig1_two_mevs.toml")


def dvp(*args):
    """Runs dvp; returns (exit code, stdout, stderr)."""
    p = subprocess.run([DVP, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The one-line message dvp prints for bad input (exit 2), without "dvp: "."""
    code, _, err = dvp(*args)
    assert code == 2, (args, code, err)
    assert err.startswith("dvp: ") and err.count("\n") == 1, err
    return err[len("dvp: "):-1]


class Scratch(unittest.TestCase):
    def setUp(self):
        self._dir = tempfile.TemporaryDirectory(prefix="dvpsim-test-")
        self.dir = self._dir.name

    def tearDown(self):
        self._dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)


class Module(unittest.TestCase):
    def test_version_is_the_dvp_version(self):
        code, out, _ = dvp("--version")
        self.assertEqual(code, 0)
        self.assertEqual(out.split()[1], dvpsim.__version__)

    def test_installed_copy_is_the_one_imported(self):
        installed = os.environ.get("DVP_INSTALLED")
        if not installed:
            self.skipTest("the module as built (ctest dvp_python_module_installed runs the installed one)")
        self.assertEqual(os.path.dirname(os.path.realpath(dvpsim.__file__)), os.path.realpath(installed))


class Records(Scratch):
    @classmethod
    def setUpClass(cls):
        cls.scenario = dvpsim.load_scenario(FIG1, set={"duration_s": 1.0})
        cls.rec = dvpsim.run(cls.scenario, threads=1)

    def test_arrays_hold_the_run_json_values(self):
        self.rec.to_json(self.path("run.json"))
        with open(self.path("run.json")) as f:
            j = json.load(f)
        rec = self.rec
        steps = j["steps"]
        self.assertEqual(len(rec), len(steps))
        self.assertEqual(rec.ids, [v["id"] for v in j["scenario"]["vehicles"]])
        self.assertEqual(rec.kinds, ["mev", "mev", "hdv"])
        self.assertEqual(rec.modes, ["cooperative", "cooperative", None])
        self.assertEqual(rec.mevs, [0, 1])
        p = j["scenario"]["prediction"]["points"]
        self.assertEqual(rec.states.shape, (len(steps), 3, 6))
        self.assertEqual(rec.planned.shape, (len(steps), 3, p, 2))
        for i, st in enumerate(steps):
            self.assertEqual(rec.step[i], st["step"])
            self.assertEqual(rec.t[i], st["t_s"])
            for k, v in enumerate(st["vehicles"]):
                for f, name in enumerate(dvpsim.Record.state_fields):
                    self.assertEqual(rec.states[i, k, f], v[name], (i, k, name))
                    self.assertEqual(getattr(rec, name)[i, k], v[name])
                self.assertEqual(rec.collided[i, k], v["collided"])
                if v["kind"] == "mev":
                    self.assertEqual(rec.importance[i, k], v["importance"])
                    for traj in ("planned", "desired"):
                        self.assertEqual(getattr(rec, traj + "_cost")[i, k], v[traj]["cost"])
                        pts = np.array(v[traj]["points"])
                        np.testing.assert_array_equal(getattr(rec, traj)[i, k], pts)
                else:
                    self.assertTrue(np.isnan(rec.importance[i, k]))
                    self.assertTrue(np.isnan(rec.planned_cost[i, k]))
                    self.assertTrue(np.isnan(rec.desired[i, k]).all())
                    if "forecast" in v:
                        pts = np.array(v["forecast"])
                        np.testing.assert_array_equal(rec.forecast[i, k], pts)
        self.assertEqual(rec.outcome["score"], j["outcome"]["score"])
        self.assertEqual(len(rec.collisions), len(j["collisions"]))

    def test_arrays_are_built_once_and_read_only(self):
        rec = self.rec
        self.assertIs(rec.speed, rec.speed)
        self.assertIs(rec.planned, rec.planned)
        # The state columns are views into states, not copies.
        self.assertIs(rec.speed.base, rec.states)
        self.assertTrue(np.shares_memory(rec.x, rec.states))
        with self.assertRaises(ValueError):
            rec.speed[0, 0] = 1.0

    def test_run_takes_a_path(self):
        dvpsim.run(FIG1, threads=1).to_json(self.path("a.json"))
        dvpsim.run(dvpsim.load_scenario(FIG1), threads=1).to_json(self.path("b.json"))
        with open(self.path("a.json"), "rb") as a, open(self.path("b.json"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_to_json_is_the_bytes_of_dvp_run(self):
        self.rec.to_json(self.path("py.json"))
        code, _, err = dvp("run", FIG1, "--set", "duration_s=1.0", "-o", self.path("cli.json"))
        self.assertEqual(code, 0, err)
        with open(self.path("py.json"), "rb") as a, open(self.path("cli.json"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        # And read back, the same record writes the same bytes.
        dvpsim.load_run(self.path("cli.json")).to_json(self.path("again.json"))
        with open(self.path("again.json"), "rb") as a, open(self.path("cli.json"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_set_mirrors_the_cli_overrides(self):
        sets = {"duration_s": 0.4, "vehicles.M1.speed": 12, "vehicles.*.mode": "non_cooperative",
                "weights.overlap_planned": 500.5}
        sc = dvpsim.load_scenario(FIG1, set=sets)
        self.assertEqual(sc.overrides, ["duration_s=0.4", "vehicles.M1.speed=12",
                                        "vehicles.*.mode=non_cooperative", "weights.overlap_planned=500.5"])
        dvpsim.run(sc).to_json(self.path("py.json"))
        args = [a for k, v in [("duration_s", "0.4"), ("vehicles.M1.speed", "12"),
                               ("vehicles.*.mode", "non_cooperative"), ("weights.overlap_planned", "500.5")]
                for a in ("--set", f"{k}={v}")]
        code, _, err = dvp("run", FIG1, *args, "-o", self.path("cli.json"))
        self.assertEqual(code, 0, err)
        with open(self.path("py.json"), "rb") as a, open(self.path("cli.json"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_weights_and_max_work_are_the_cli_options(self):
        with open(self.path("w.toml"), "w") as f:
            f.write("overlap_planned = 250.0\n")
        sc = dvpsim.load_scenario(FIG1, set={"duration_s": 0.4}, weights=self.path("w.toml"))
        dvpsim.run(sc).to_json(self.path("py.json"))
        code, _, err = dvp("run", FIG1, "--set", "duration_s=0.4", "--weights", self.path("w.toml"),
                           "-o", self.path("cli.json"))
        self.assertEqual(code, 0, err)
        with open(self.path("py.json"), "rb") as a, open(self.path("cli.json"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        out = self.path("out.json")
        with self.assertRaises(dvpsim.InputError) as e:
            dvpsim.load_scenario(FIG1, max_work=10)
        self.assertEqual(str(e.exception), cli_error("run", FIG1, "--max-work", "10", "-o", out))
        # The budget is refused as the CLI refuses it, not taken as no budget at all.
        for bad in (float("nan"), float("inf"), 1e300, 0.5):
            with self.assertRaisesRegex(dvpsim.InputError, r"^max_work: expected a finite number in 1\.\.1e\+15"):
                dvpsim.load_scenario(FIG1, max_work=bad)
        # Text that has no UTF-8 (a lone surrogate) is bad input, not a cast error.
        with self.assertRaisesRegex(dvpsim.InputError, r"^set\['name'\]: not valid text"):
            dvpsim.load_scenario(FIG1, set={"name": "\ud800"})


class Frames(Scratch):
    @classmethod
    def setUpClass(cls):
        cls.rec = dvpsim.run(dvpsim.load_scenario(FIG1, set={"duration_s": 0.6}))

    def cli_frame(self, step, *args):
        self.rec.to_json(self.path("run.json"))
        out = self.path(f"frame{step}.png")
        code, _, err = dvp("render", self.path("run.json"), "--step", str(step), *args, "-o", out)
        self.assertEqual(code, 0, err)
        return out

    def test_render_is_the_dvp_render_png(self):
        img = dvpsim.render(self.rec, 10)
        # 1600 wide; a fitted window makes the frame no higher than it needs.
        self.assertEqual(img.shape[1:], (1600, 4))
        self.assertLessEqual(img.shape[0], 600)
        self.assertEqual(img.dtype, np.uint8)
        png = self.cli_frame(10)
        np.testing.assert_array_equal(img, dvpsim.read_png(png))
        # Read by another decoder too (matplotlib's, floats 0..1).
        import matplotlib.image
        np.testing.assert_array_equal(img, np.rint(matplotlib.image.imread(png) * 255).astype(np.uint8))

    def test_render_size_and_backend(self):
        img = dvpsim.render(self.rec, 3, backend="gl", size=(800, 300))
        self.assertEqual(img.shape[1:], (800, 4))
        self.assertLessEqual(img.shape[0], 300)
        np.testing.assert_array_equal(img, dvpsim.read_png(self.cli_frame(3, "--backend", "gl", "--size", "800x300")))

    def test_render_view_and_hdv_predictions(self):
        img = dvpsim.render(self.rec, 4, size=(640, 240), view=(-5.0, 40.0, -1.0, 8.5), hdv_predictions=True)
        png = self.cli_frame(4, "--size", "640x240", "--view", "-5,40,-1,8.5", "--hdv-predictions")
        np.testing.assert_array_equal(img, dvpsim.read_png(png))
        self.assertFalse(np.array_equal(img, dvpsim.render(self.rec, 4, size=(640, 240))))

    def test_compare_has_dvp_golden_diff_semantics(self):
        a, b = self.cli_frame(2), self.cli_frame(12)
        for threshold in (0.1, 0.3):
            code, out, err = dvp("golden", "diff", a, b, "--threshold", str(threshold), "-o", self.path("diff.png"))
            self.assertEqual(code, 1, err)  # the frames differ: over the default budget of 0
            expected = int(re.match(r"(\d+) mismatched pixels", out).group(1))
            self.assertGreater(expected, 0)
            count, diff = dvpsim.compare(a, b, threshold=threshold)
            self.assertEqual(count, expected)
            np.testing.assert_array_equal(diff, dvpsim.read_png(self.path("diff.png")))
            # Arrays give what their files give.
            count2, diff2 = dvpsim.compare(dvpsim.read_png(a), dvpsim.read_png(b), threshold=threshold)
            self.assertEqual(count2, count)
            np.testing.assert_array_equal(diff2, diff)
        same, diff = dvpsim.compare(a, a)
        self.assertEqual(same, 0)
        self.assertEqual(diff.shape, dvpsim.read_png(a).shape)


class Errors(Scratch):
    def assert_same_message(self, call, *cli_args):
        expected = cli_error(*cli_args)
        with self.assertRaises(dvpsim.InputError) as e:
            call()
        self.assertEqual(str(e.exception), expected)
        self.assertIsInstance(e.exception, ValueError)

    def test_messages_are_the_cli_lines(self):
        nope = self.path("nope.toml")
        out = self.path("out.json")
        self.assert_same_message(lambda: dvpsim.load_scenario(nope), "run", nope, "-o", out)
        self.assert_same_message(lambda: dvpsim.load_scenario(FIG1, set={"vehicles.M9.speed": 3}),
                                 "run", FIG1, "--set", "vehicles.M9.speed=3", "-o", out)
        self.assert_same_message(lambda: dvpsim.load_scenario(FIG1, set={"duration_s": float("nan")}),
                                 "run", FIG1, "--set", "duration_s=nan", "-o", out)
        with open(self.path("bad.toml"), "w") as f:
            f.write('name = "bad"\nduration_s = -1\n')
        self.assert_same_message(lambda: dvpsim.load_scenario(self.path("bad.toml")),
                                 "run", self.path("bad.toml"), "-o", out)
        with open(self.path("corrupt.json"), "w") as f:
            f.write('{"schema": "dvpsim.run/1", "steps": [')
        self.assert_same_message(lambda: dvpsim.load_run(self.path("corrupt.json")),
                                 "render", self.path("corrupt.json"), "--step", "0", "-o", self.path("f.png"))
        self.assertFalse(os.path.exists(out))

    def test_a_missing_file_is_also_a_file_not_found_error(self):
        nope = self.path("nope.toml")
        for call in (lambda: dvpsim.load_scenario(nope), lambda: dvpsim.run(nope),
                     lambda: dvpsim.load_run(self.path("nope.json")), lambda: dvpsim.read_png(self.path("nope.png"))):
            with self.assertRaises(FileNotFoundError) as e:
                call()
            self.assertIsInstance(e.exception, dvpsim.InputError)
            self.assertIsInstance(e.exception, dvpsim.MissingFileError)
        self.assertEqual(str(e.exception), cli_error("golden", "diff", self.path("nope.png"), self.path("nope.png"),
                                                     "-o", self.path("d.png")))
        # A file that exists but is bad is an InputError only.
        with open(self.path("bad.toml"), "w") as f:
            f.write("duration_s = -1\n")
        with self.assertRaises(dvpsim.InputError) as e:
            dvpsim.load_scenario(self.path("bad.toml"))
        self.assertNotIsInstance(e.exception, FileNotFoundError)

    def test_compare_sizes_and_render_steps(self):
        rec = dvpsim.run(dvpsim.load_scenario(FIG1, set={"duration_s": 0.2}))
        rec.to_json(self.path("run.json"))
        a, b = self.path("a.png"), self.path("b.png")
        self.assertEqual(dvp("render", self.path("run.json"), "--step", "0", "--size", "80x40", "-o", a)[0], 0)
        self.assertEqual(dvp("render", self.path("run.json"), "--step", "0", "--size", "40x80", "-o", b)[0], 0)
        self.assert_same_message(lambda: dvpsim.compare(a, b), "golden", "diff", a, b)
        with self.assertRaisesRegex(dvpsim.InputError,
                                    r"^fig1_two_mevs: step 99 is out of range \(the run has steps 0\.\.5\)$"):
            dvpsim.render(rec, 99)
        with self.assertRaisesRegex(dvpsim.InputError, r"^backend: unknown backend 'vulkan' \(expected cairo or gl\)$"):
            dvpsim.render(rec, 0, backend="vulkan")
        with self.assertRaisesRegex(dvpsim.InputError, r"^threads: expected a whole number >= 0, got -1$"):
            dvpsim.run(rec.scenario, threads=-1)
        with self.assertRaisesRegex(dvpsim.InputError,
                                    r"^a: expected an \(h, w, 4\) uint8 RGBA array, got shape \(4, 4\)$"):
            dvpsim.compare(np.zeros((4, 4), np.uint8), np.zeros((4, 4, 4), np.uint8))
        # Only uint8: other dtypes would be cast modulo 256 (300.0 to 44) and compare equal.
        for a, b in ((np.full((2, 2, 4), 300.0), np.full((2, 2, 4), 44.0)),
                     (np.full((2, 2, 4), 256, np.int64), np.zeros((2, 2, 4), np.int64)),
                     (np.full((2, 2, 4), np.nan), np.zeros((2, 2, 4)))):
            with self.assertRaisesRegex(dvpsim.InputError, r"^a: expected an \(h, w, 4\) uint8 RGBA array, got dtype "):
                dvpsim.compare(a, b)


class Threads(Scratch):
    def ticks_during(self, work):
        """Runs work() on a thread; counts how often this thread ran in the middle half of it."""
        span = {}

        def worker():
            span["start"] = time.perf_counter()
            work()
            span["end"] = time.perf_counter()

        ticks = []
        t = threading.Thread(target=worker)
        t.start()
        while t.is_alive():
            ticks.append(time.perf_counter())
            time.sleep(0.001)
        t.join()
        length = span["end"] - span["start"]
        lo, hi = span["start"] + length / 4, span["end"] - length / 4
        return length, sum(lo < x < hi for x in ticks)

    def test_gil_is_released_while_simulating_and_drawing(self):
        sc = dvpsim.load_scenario(os.path.join(SCENARIOS, "fig4_five_mevs.toml"), set={"duration_s": 2.0})
        out = {}
        length, ticks = self.ticks_during(lambda: out.setdefault("rec", dvpsim.run(sc, threads=1)))
        self.assertGreater(length, 0.05)
        # Held, the GIL would keep this thread out for the whole run: no tick at all.
        self.assertGreater(ticks, 5, f"{ticks} ticks in a {length:.2f} s run")
        # A view of its own keeps the whole 8192x4096 frame (a fitted one would be lower).
        length, ticks = self.ticks_during(
            lambda: dvpsim.render(out["rec"], 10, size=(8192, 4096), view=(-20.0, 40.0, -10.0, 20.0)))
        self.assertGreater(length, 0.05)
        self.assertGreater(ticks, 5, f"{ticks} ticks in a {length:.2f} s render")

    def test_runs_on_python_threads_match_one_run(self):
        sc = dvpsim.load_scenario(FIG1, set={"duration_s": 0.8})
        dvpsim.run(sc, threads=1).to_json(self.path("one.json"))
        with open(self.path("one.json"), "rb") as f:
            expected = f.read()
        results = [None] * 4

        def job(i):
            results[i] = dvpsim.run(sc, threads=i % 2 + 1)

        threads = [threading.Thread(target=job, args=(i,)) for i in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for i, rec in enumerate(results):
            rec.to_json(self.path(f"t{i}.json"))
            with open(self.path(f"t{i}.json"), "rb") as f:
                self.assertEqual(f.read(), expected, f"thread {i}")


def text_of(doc, name):
    """A pybind11 docstring without its signature lines: what it says beyond them."""
    lines = []
    for line in (doc or "").splitlines():
        if re.match(rf"^(\d+\. )?{re.escape(name)}\(", line) or line == "Overloaded function.":
            continue
        lines.append(line)
    return "\n".join(lines).strip()


class Docs(unittest.TestCase):
    def test_every_public_name_has_a_docstring(self):
        missing = []
        for name in dir(dvpsim):
            if name.startswith("_"):
                continue
            obj = getattr(dvpsim, name)
            if not text_of(obj.__doc__, name):
                missing.append(name)
            if isinstance(obj, type) and obj.__module__ == "dvpsim" and not issubclass(obj, BaseException):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") and attr not in ("__len__",):
                        continue
                    if isinstance(member, tuple):  # a constant: the class docstring names it
                        self.assertIn(attr, obj.__doc__)
                        continue
                    if not text_of(getattr(member, "__doc__", None), attr):
                        missing.append(f"{name}.{attr}")
        self.assertEqual(missing, [])


class ScenarioSources(Scratch):
    @classmethod
    def setUpClass(cls):
        with open(FIG1, encoding="utf-8") as f:
            cls.text = f.read()
        cls.short = {"duration_s": 0.6}
        cls.expected = dvpsim.run(dvpsim.load_scenario(FIG1, set=cls.short), threads=1)

    def same_run(self, scenario):
        rec = dvpsim.run(scenario, threads=1)
        self.assertEqual(rec.ids, self.expected.ids)
        np.testing.assert_array_equal(rec.states, self.expected.states)
        np.testing.assert_array_equal(rec.planned_cost, self.expected.planned_cost)
        self.assertEqual(rec.outcome, self.expected.outcome)

    def test_a_toml_string_is_read_as_the_file_is(self):
        scenario = dvpsim.parse_scenario(self.text, set=self.short)
        self.assertEqual(scenario.name, self.expected.name)
        self.same_run(scenario)

    def test_a_dict_is_read_as_the_file_is(self):
        tables = tomllib.loads(self.text)
        self.assertIsInstance(tables.get("vehicles"), list)
        self.same_run(dvpsim.parse_scenario(tables, set=self.short))
        tables["duration_s"] = 0.6
        self.same_run(dvpsim.parse_scenario(tables))

    def test_bad_text_and_values_are_named(self):
        with self.assertRaises(dvpsim.InputError) as e:
            dvpsim.parse_scenario("name = [", name="mine.toml")
        self.assertIn("mine.toml", str(e.exception))
        tables = tomllib.loads(self.text)
        tables["road"]["lanes"] = 0
        with self.assertRaises(dvpsim.InputError) as e:
            dvpsim.parse_scenario(tables, name="from-a-dict")
        self.assertIn("from-a-dict", str(e.exception))
        tables = tomllib.loads(self.text)
        tables["vehicles"][0]["speed"] = object()
        with self.assertRaises(TypeError) as e:
            dvpsim.parse_scenario(tables)
        self.assertIn("vehicles", str(e.exception))
        self.assertIn("speed", str(e.exception))


class Cameras(Scratch):
    @classmethod
    def setUpClass(cls):
        cls.rec = dvpsim.run(dvpsim.load_scenario(FIG1, set={"duration_s": 0.6}))

    def cli_frames(self, *args):
        self.rec.to_json(self.path("run.json"))
        out = self.path("frames")
        code, _, err = dvp("frames", self.path("run.json"), "-o", out, *args)
        self.assertEqual(code, 0, err)
        return out

    def test_camera_and_hud_are_dvp_frames(self):
        for args, kwargs in [(("--size", "640x240"), {"camera": "follow"}),
                             (("--size", "640x240", "--camera", "fit", "--hud"), {"camera": "fit", "hud": True}),
                             (("--size", "640x240", "--trail", "0.2"), {"camera": "follow", "trail": 0.2}),
                             (("--size", "640x240", "--camera", "fixed", "--view", "-5,40,-1,8.5"),
                              {"camera": "fixed", "view": (-5.0, 40.0, -1.0, 8.5)})]:
            folder = self.cli_frames(*args)
            for step in (0, 7):
                img = dvpsim.render(self.rec, step, size=(640, 240), **kwargs)
                png = os.path.join(folder, f"frame-{step:05d}.png")
                np.testing.assert_array_equal(img, dvpsim.read_png(png), f"{args} step {step}")
        self.assertFalse(np.array_equal(dvpsim.render(self.rec, 7, size=(640, 240), camera="fit"),
                                        dvpsim.render(self.rec, 7, size=(640, 240), camera="fit", hud=True)))

    def test_camera_errors_are_the_cli_rules(self):
        with self.assertRaises(dvpsim.InputError) as e:
            dvpsim.render(self.rec, 0, camera="fixed")
        self.assertIn("view", str(e.exception))
        with self.assertRaises(dvpsim.InputError):
            dvpsim.render(self.rec, 0, camera="follow", view=(0.0, 10.0, 0.0, 5.0))
        with self.assertRaises(dvpsim.InputError) as e:
            dvpsim.render(self.rec, 0, camera="orbit")
        self.assertIn("follow, fit or fixed", str(e.exception))


class WithoutNumpy(Scratch):
    def test_a_missing_numpy_is_one_clear_import_error(self):
        # numpy made unimportable before dvpsim is imported: scenarios, runs and run.json
        # work; what returns an array says it needs numpy and how to install it.
        script = f"""
import sys
sys.modules["numpy"] = None
import dvpsim
rec = dvpsim.run(dvpsim.load_scenario({FIG1!r}, set={{"duration_s": 0.2}}), threads=1)
rec.to_json({self.path("run.json")!r})
assert len(rec) > 0 and rec.ids
for call in (lambda: dvpsim.render(rec, 0), lambda: rec.speed, lambda: dvpsim.read_png("x.png")):
    try:
        call()
    except ImportError as e:
        print(type(e).__name__ + ": " + str(e))
    else:
        print("no error")
"""
        p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        lines = p.stdout.splitlines()
        self.assertEqual(len(lines), 3, p.stdout)
        for line, what in zip(lines, ("dvpsim.render", "dvpsim.Record.speed", "dvpsim.read_png")):
            self.assertTrue(line.startswith(f"ImportError: {what} needs numpy"), line)
            self.assertIn("python3-numpy", line)
        self.assertTrue(os.path.exists(self.path("run.json")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
