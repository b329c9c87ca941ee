"""`dvp check` from Python, for the tuning scripts: run it and read its summary."""
import re
import subprocess
from dataclasses import dataclass, field

SUMMARY = re.compile(r"^(\d+) passed, (\d+) failed", re.M)
FAIL = re.compile(r"^  FAIL (.*?)\s+measured", re.M)
SCORE = re.compile(r", score ([-0-9.e+]+)$", re.M)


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
