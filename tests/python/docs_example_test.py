"""The notebook examples of docs/python.md (python/example_speeds.py and
python/example_scenario_dict.py), run as a user would run them from the checkout (ctest
dvp_python_docs_example). The page holds each file's text verbatim, so they cannot
drift apart.

Usage: docs_example_test.py SOURCE_DIR (PYTHONPATH holds the built module).
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

source = sys.argv[1]
with open(os.path.join(source, "python", "example_speeds.py")) as f:
    example = f.read()
with open(os.path.join(source, "docs", "python.md")) as f:
    page = f.read()
assert len(example.splitlines()) == 5, "the example is five lines"
assert "```python\n" + example + "```\n" in page, "docs/python.md does not hold python/example_speeds.py verbatim"

with tempfile.TemporaryDirectory(prefix="dvpsim-example-") as d:
    # The example names scenarios/ relative to the checkout; the picture lands here.
    os.symlink(os.path.join(source, "scenarios"), os.path.join(d, "scenarios"))
    subprocess.run([sys.executable, os.path.join(source, "python", "example_speeds.py")], cwd=d, check=True)
    img = matplotlib.image.imread(os.path.join(d, "mev_speeds.png"))
    assert img.shape == (480, 640, 4), img.shape
    rgb = np.rint(img[:, :, :3] * 255).astype(int)
    # Fig. 4 has five MEVs: one line in each of the first five default colours.
    for colour in ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"]:
        want = [int(colour[i:i + 2], 16) for i in (1, 3, 5)]
        n = int((rgb == want).all(axis=2).sum())
        assert n > 200, f"line colour {colour}: {n} pixels"
with open(os.path.join(source, "python", "example_scenario_dict.py")) as f:
    example = f.read()
assert "```python\n" + example + "```\n" in page, "docs/python.md does not hold python/example_scenario_dict.py verbatim"
out = subprocess.run([sys.executable, os.path.join(source, "python", "example_scenario_dict.py")],
                     capture_output=True, text=True, check=True).stdout.splitlines()
assert [line.split()[0] for line in out] == ["12.0", "15.0", "18.0"], out  # one run per speed
print("docs/python.md examples: ok")
