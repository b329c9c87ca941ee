#!/usr/bin/env python3
"""scripts/tune_weights.py, a thin caller of `dvp tune`: its spec scores the paper checks
first, a short search on one use-case writes a weight file that `dvp check` reads and
that keeps every check the start weights keep, and bad input is one line, exit code 2,
nothing written.

    tune_weights_test.py DVP SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import unittest

DVP, SOURCE = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import tune_weights as tw  # noqa: E402
from dvp_check import run_check, write_text  # noqa: E402

SCRIPT = os.path.join(SOURCE, "scripts", "tune_weights.py")
FIG1 = os.path.join(SOURCE, "scenarios", "fig1_two_mevs.toml")


def tune(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


class TuneWeights(unittest.TestCase):
    def test_the_spec_trains_and_validates_on_the_use_cases_with_the_checks_first(self):
        text = tw.spec_text([FIG1], "cmaes", 3, 12)
        self.assertIn('method = "cmaes"\nseed = 3\nbudget = 12\n', text)
        self.assertEqual(text.count(f'scenarios = ["{FIG1}"]'), 2)
        self.assertIn('checks = "penalty"', text)
        self.assertGreater(tw.CHECK_PENALTY, 1000)

    def test_short_search_writes_a_weight_file_dvp_accepts(self):
        start = run_check(DVP, [FIG1])
        self.assertEqual((start.passed, start.failed), (16, 0))  # Fig. 1 declares 16 criteria, all holding
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "best.toml")
            r = tune("--dvp", DVP, "--trials", "3", "--out", out, "--seed", "7", "--folder", os.path.join(d, "t"), FIG1)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("tune random: 3 weight sets, 3 training runs", r.stdout)
            with open(out) as f:
                self.assertIn("method random, seed 7, budget 3 training runs", f.read())
            found = run_check(DVP, [FIG1], out)
            self.assertEqual((found.passed, found.failed), (16, 0), found.output)
            self.assertTrue(os.path.exists(os.path.join(d, "t", "progress.csv")))  # --folder keeps dvp tune's files

    def test_bad_input_is_one_line_and_exit_2_with_nothing_written(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "best.toml")
            unreadable = os.path.join(d, "unreadable.toml")  # dvp rejects it
            write_text(unreadable, "overlap_hdv = 1e999\n")
            for args, named in ((["--start", os.path.join(d, "missing.toml")], "missing.toml"),
                                (["--start", unreadable], "unreadable.toml"),
                                (["--trials", "0"], "--trials"),
                                (["--resume"], "--resume: needs --folder"),
                                ([os.path.join(d, "nofig.toml")], "nofig.toml"),
                                (["--dvp", os.path.join(d, "no-dvp")], "no-dvp")):
                r = tune(*(["--dvp", DVP] if "--dvp" not in args else []), "--trials", "1", "--out", out,
                         *args, *([] if any(a.endswith("nofig.toml") for a in args) else [FIG1]))
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
                self.assertIn(named, r.stderr)
            self.assertEqual(sorted(os.listdir(d)), ["unreadable.toml"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
