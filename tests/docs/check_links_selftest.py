"""check_links.py fails on what it is meant to catch (ctest dvp_docs_links_selftest).

Usage: check_links_selftest.py SOURCE_DIR

Builds small trees outside git and runs the checker on each: a clean one passes; a
broken link, a missing anchor, a link out of the tree, a citation of a missing section
and a README-section citation each fail, naming the file and line.
"""
import os
import subprocess
import sys
import tempfile

checker = os.path.join(sys.argv[1], "tests", "docs", "check_links.py")

GOOD = {
    "README.md": "# Top\n\nSee [the design](docs/design.md#data-flow) and [here](#top).\n",
    "docs/design.md": "# Design\n\n## Data flow\n\nBack to the [README](../README.md).\n\n```\n[not a link](nowhere.md)\n```\n",
    "sim/a.cpp": "// The layers (docs/design.md#data-flow).\nint a;\n",
}
BROKEN = {
    "a broken link": ("README.md", "# Top\n\n[x](docs/missing.md)\n", "README.md:3"),
    "a missing anchor": ("README.md", "# Top\n\n[x](docs/design.md#no-such-section)\n", "README.md:3"),
    "a link out of the tree": ("docs/design.md", "# Design\n\n## Data flow\n\n[x](../../outside.md)\n",
                               "docs/design.md:5"),
    "a citation of a missing section": ("sim/a.cpp", "// See docs/design.md#layers.\n", "sim/a.cpp:1"),
    "a README-section citation": ("sim/a.cpp", "// See README \"Tuning\".\n", "sim/a.cpp:1"),
}


def run(tree):
    with tempfile.TemporaryDirectory(prefix="dvp-links-") as d:
        for path, text in tree.items():
            full = os.path.join(d, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, "w", encoding="utf-8") as f:
                f.write(text)
        return subprocess.run([sys.executable, checker, d], capture_output=True, text=True)


failures = []
r = run(GOOD)
if r.returncode != 0:
    failures.append(f"a clean tree fails: {r.stdout.strip()}")
for what, (path, text, where) in BROKEN.items():
    r = run({**GOOD, path: text})
    if r.returncode != 1 or where not in r.stdout:
        failures.append(f"{what} is not reported at {where} (exit {r.returncode}): {r.stdout.strip()}")
for line in failures:
    print(line)
sys.exit(1 if failures else 0)
