#!/usr/bin/env python3
"""scripts/layout_sweep.py: moving one vehicle leaves the rest of the scenario file as it
was, and a sweep scores each layout with `dvp check`, reporting layouts dvp rejects.

    layout_sweep_test.py DVP SOURCE_DIR
"""
import os
import subprocess
import sys
import unittest

DVP, SOURCE = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import layout_sweep as ls  # noqa: E402

SWEEP = os.path.join(SOURCE, "scripts", "layout_sweep.py")
FIG4 = os.path.join(SOURCE, "scenarios", "fig4_five_mevs.toml")


def sweep(*args):
    return subprocess.run([sys.executable, SWEEP, "--dvp", DVP, FIG4, *args], capture_output=True, text=True)


class LayoutSweep(unittest.TestCase):
    def test_with_x_moves_only_the_named_vehicle(self):
        with open(FIG4) as f:
            text = f.read()
        moved = ls.with_x(text, "M4", -3.25)
        changed = [(a, b) for a, b in zip(text.splitlines(), moved.splitlines()) if a != b]
        self.assertEqual(changed, [("x = -6.5", "x = -3.25")])
        with self.assertRaises(ls.InputError):
            ls.with_x(text, "M9", 0.0)

    def test_sweep_scores_each_layout_and_reports_rejected_ones(self):
        r = sweep("--x", "M3=4.5,0")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "M3=4.5: 11 of 11 checks pass")
        self.assertRegex(lines[1], r"^M3=0: not run: dvp: .*fig4_five_mevs.toml \[M3=0\]:.*overlap at t = 0$")
        self.assertEqual(lines[2], "1 of 2 layouts pass every check")

    def test_bad_input_is_one_line_and_exit_2(self):
        self.assertEqual(sweep("--x", "M3=").returncode, 2)
        for args, named in ((["--x", "M9=1"], "M9"), (["--x", "M3=1", "--dvp", "/no/dvp"], "/no/dvp"),
                            (["--x", "M3=1", "--weights", "/no/weights.toml"], "/no/weights.toml")):
            r = sweep(*args)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
            self.assertIn(named, r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
