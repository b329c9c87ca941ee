#!/usr/bin/env python3
"""scripts/tune_weights.py: rewriting a weight file touches only tunable values, and a
short search on one use-case writes a weight file that `dvp check` reads and that scores
no worse than where it started.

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

WEIGHTS = os.path.join(SOURCE, "scenarios", "weights.toml")
FIG1 = os.path.join(SOURCE, "scenarios", "fig1_two_mevs.toml")


class TuneWeights(unittest.TestCase):
    def test_rewrite_changes_only_tunable_values_and_keeps_comments(self):
        text = tw.read_text(WEIGHTS)
        values = tw.read_values(text)
        changed = dict(values, overlap_hdv=123.5, road_keeping=7.0)
        out = tw.with_values(text, changed)
        again = tw.read_values(out)
        self.assertEqual(again["overlap_hdv"], 123.5)
        self.assertEqual(again["road_keeping"], values["road_keeping"])  # not tunable
        self.assertEqual([l for l in out.splitlines() if l.startswith("#")],
                         [l for l in text.splitlines() if l.startswith("#")])

    def test_short_search_writes_a_weight_file_dvp_accepts(self):
        start, _ = tw.score(DVP, tw.read_text(WEIGHTS), [FIG1])
        self.assertEqual(start[0], 10)  # Fig. 1 has ten checks, all holding
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "best.toml")
            subprocess.run([sys.executable, os.path.join(SOURCE, "scripts", "tune_weights.py"), "--dvp", DVP,
                            "--trials", "2", "--out", out, "--seed", "7", FIG1], check=True, capture_output=True)
            found, report = tw.score(DVP, tw.read_text(out), [FIG1])
            self.assertGreaterEqual(found, start, report)

    def test_bad_input_is_one_line_and_exit_2_with_nothing_written(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "best.toml")
            unreadable = os.path.join(d, "unreadable.toml")  # dvp rejects it
            tw.write_text(unreadable, "overlap_hdv = 1e999\n")
            partial = os.path.join(d, "partial.toml")  # dvp accepts it, but nothing to tune
            tw.write_text(partial, "overlap_hdv = 80.0\n")
            for args, named in ((["--start", os.path.join(d, "missing.toml")], "missing.toml"),
                                (["--start", unreadable], "unreadable.toml"),
                                (["--start", partial], "partial.toml: no value for overlap_planned"),
                                (["--dvp", os.path.join(d, "no-dvp")], "no-dvp")):
                r = subprocess.run([sys.executable, os.path.join(SOURCE, "scripts", "tune_weights.py"),
                                    *(["--dvp", DVP] if "--dvp" not in args else []), *args,
                                    "--trials", "1", "--out", out, FIG1], capture_output=True, text=True)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
                self.assertIn(named, r.stderr)
            self.assertEqual(sorted(os.listdir(d)), ["partial.toml", "unreadable.toml"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
