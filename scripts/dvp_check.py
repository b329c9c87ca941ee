"""`dvp check` from Python, for the tuning scripts: run it and read its summary; and
the file handling they share (one-line errors, outputs written whole or not at all)."""
import os
import re
import subprocess
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass, field

SUMMARY = re.compile(r"^(\d+) passed, (\d+) failed", re.M)
FAIL = re.compile(r"^  FAIL (.*?)\s+measured", re.M)
SCORE = re.compile(r", score ([-0-9.e+]+)$", re.M)


class InputError(Exception):
    """Bad input named with its file: the scripts print it on one line and exit 2."""


def read_text(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})") from None


def write_text(path, text):
    """Writes to a temporary name beside `path`, then renames: never half a file."""
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), prefix=".", suffix=".tmp")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        if tmp and os.path.exists(tmp):
            os.unlink(tmp)
        raise InputError(f"{path}: cannot write ({e.strerror})") from None


@contextmanager
def temporary_toml(text):
    """The path of a temporary .toml file holding `text`, removed afterwards."""
    with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
        f.write(text)
    try:
        yield f.name
    finally:
        os.unlink(f.name)


def require_dvp(dvp):
    if not (os.path.isfile(dvp) and os.access(dvp, os.X_OK)):
        raise InputError(f"{dvp}: no dvp executable there (build it: cmake --build build)")


@dataclass
class CheckResult:
    passed: int = -1             # -1 when dvp check could not run the use-cases
    failed: int = 0
    failures: list = field(default_factory=list)  # names of the failing checks
    score_sum: float = 0.0       # sum of the use-cases' IV.B.2 scores
    error: str = ""              # dvp's error line when it exited with an input error
    output: str = ""


def run_check(dvp, scenarios, weights=None):
    """Runs `dvp check [--weights W] SCENARIOS...` (no scenarios: the built-in suite)."""
    cmd = [dvp, "check", *(["--weights", weights] if weights else []), *scenarios]
    p = subprocess.run(cmd, capture_output=True, text=True)
    r = CheckResult(output=p.stdout)
    summary = SUMMARY.search(p.stdout)
    if not summary:
        r.error = (p.stderr.strip().splitlines() or [f"dvp check exited with {p.returncode}"])[-1]
        return r
    r.passed, r.failed = int(summary[1]), int(summary[2])
    r.failures = FAIL.findall(p.stdout)
    r.score_sum = sum(float(s) for s in SCORE.findall(p.stdout))
    return r
