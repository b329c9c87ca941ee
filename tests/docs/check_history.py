"""No history in the code or the docs (ctest dvp_docs_history).

Usage: check_history.py SOURCE_DIR

Comments and docs state what the code does and why; what changed, and when, belongs in
CHANGELOG.md and the commit messages. So no tracked text file but CHANGELOG.md names an
issue number (the word issue and a number) or a commit by its hash (a short hash after
"commit", "at", "beside", "since", "before" or "after", or alone in parentheses). Prints FILE:LINE: text for each, exits 1 if there is any.
"""
import os
import re
import subprocess
import sys

root = os.path.realpath(sys.argv[1])

ISSUE = re.compile(r"\bissues?[ -]?#?[0-9]+\b", re.I)
# A short or full hash (hex with a digit and a letter) beside a word that names a commit,
# or in parentheses on its own.
HEX = r"(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}"
COMMIT = re.compile(rf"\bcommit\s+{HEX}\b|\b{HEX}\s+commit\b|\b(?:at|beside|since|before|after)\s+{HEX}\b|\({HEX}[,)]", re.I)

SKIP = ("CHANGELOG.md", "tests/docs/check_history.py")
SKIP_DIRS = ("golden/baselines/", "tests/fuzz_regressions/")
SKIP_SUFFIXES = (".png", ".svg", ".pdf", ".mp4", ".webm", "package-lock.json")

out = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard"], check=True,
                     capture_output=True, text=True).stdout.splitlines()
found = []
for f in sorted(out):
    if f in SKIP or f.startswith(SKIP_DIRS) or f.endswith(SKIP_SUFFIXES) or "node_modules/" in f:
        continue
    path = os.path.join(root, f)
    if not os.path.isfile(path):
        continue
    try:
        with open(path, encoding="utf-8") as fh:
            lines = fh.read().splitlines()
    except UnicodeDecodeError:
        continue  # binary
    for n, line in enumerate(lines, 1):
        if ISSUE.search(line) or COMMIT.search(line):
            found.append(f"{f}:{n}: {line.strip()[:160]}")
for line in found:
    print(line)
if found:
    print(f"{len(found)} line(s) of history: say what the code does and why; history goes in CHANGELOG.md",
          file=sys.stderr)
    sys.exit(1)
print("history: no issue numbers or commit hashes outside CHANGELOG.md")
