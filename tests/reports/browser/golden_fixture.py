"""Writes a golden manifest of one case whose baseline is a blank image, runs
`dvp golden check -o OUT` on it and expects the failure (exit 1) and OUT/golden.html:
the page the browser check then opens (check_golden.js).

Usage: python3 golden_fixture.py DVP SCENARIO WORK_DIR
"""
import os
import shutil
import struct
import subprocess
import sys
import zlib

WIDTH, HEIGHT = 480, 180


def blank_png(path):
    """A white RGBA PNG of WIDTH x HEIGHT: a baseline no frame matches."""
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
    rows = b"".join(b"\x00" + b"\xff" * (4 * WIDTH) for _ in range(HEIGHT))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 6, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def main():
    dvp, scenario, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    stem = os.path.splitext(os.path.basename(scenario))[0]
    shutil.copy(scenario, os.path.join(work, stem + ".toml"))
    os.makedirs(os.path.join(work, "baselines", "cairo", stem))
    blank_png(os.path.join(work, "baselines", "cairo", stem, "step-0000.png"))
    with open(os.path.join(work, "manifest.toml"), "w", encoding="utf-8") as f:
        f.write(f'schema = "dvpsim.golden/1"\nscenarios_dir = "."\nbaselines_dir = "baselines"\n'
                f'width_px = {WIDTH}\nheight_px = {HEIGHT}\n'
                '[backends.cairo]\nthreshold = 0.1\ninclude_aa = false\nmax_mismatched_pixels = 0\n'
                f'[[entries]]\nscenario = "{stem}.toml"\nsteps = [0]\nbackends = ["cairo"]\n')
    out = os.path.join(work, "out")
    p = subprocess.run([dvp, "golden", "check", "--manifest", os.path.join(work, "manifest.toml"), "-o", out],
                       capture_output=True, text=True)
    if p.returncode != 1 or not os.path.exists(os.path.join(out, "golden.html")):
        print(f"dvp golden check: exit {p.returncode}, expected 1 and golden.html\n{p.stdout}{p.stderr}")
        return 1
    print(p.stdout, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
