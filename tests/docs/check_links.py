"""The documentation's links and the code's citations of it resolve (ctest dvp_docs_links).

Usage: check_links.py SOURCE_DIR

- Every relative link of README.md, CONTRIBUTING.md, CHANGELOG.md and docs/**/*.md
  ([text](target), ![alt](target), outside code) names a file or folder inside the
  repository, and a `#anchor` names a heading of the Markdown file it points to (anchors
  as GitHub makes them from headings).
- Every citation of the docs in the repository's files, `docs/PAGE.md` or
  `docs/PAGE.md#anchor` (the one convention: a path from the repository's root, an
  optional anchor), names a page that exists and a heading it has.
- No file cites the README by section (`README "Tuning"`) or a design document outside
  the repository; those citations are docs/ pages now.

Prints one line per problem, FILE:LINE: what, and exits 1 if there is any.
"""
import os
import re
import subprocess
import sys
import unicodedata

root = os.path.realpath(sys.argv[1])

# Files a citation can hide in: everything git tracks except binary and recorded data.
SKIP_DIRS = ("golden/baselines/", "tests/fuzz_regressions/")
TEXT_SUFFIXES = (".md", ".cpp", ".hpp", ".inl", ".h", ".py", ".sh", ".cmake", ".toml", ".js", ".mjs", ".txt",
                 ".supp", ".json", ".xsd")
TEXT_NAMES = ("Makefile", "CMakeLists.txt", "run", ".clang-format", ".gitignore")


def tracked_files():
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard"], check=True, capture_output=True, text=True).stdout
        files = out.splitlines()
    except (OSError, subprocess.CalledProcessError):  # not a git checkout: walk it
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if not x.startswith(".") and not x.startswith("build") and x != "node_modules"]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    keep = []
    for f in files:
        if f.startswith(SKIP_DIRS) or "node_modules/" in f or f.endswith("package-lock.json"):
            continue
        if f.endswith(TEXT_SUFFIXES) or os.path.basename(f) in TEXT_NAMES:
            if os.path.isfile(os.path.join(root, f)):
                keep.append(f)
    return sorted(keep)


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"!\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # images
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links keep their text
    text = text.replace("`", "").strip().lower()
    out = []
    for ch in text:
        cat = unicodedata.category(ch)
        if ch in "-_" or ch.isalnum() or cat.startswith("M"):
            out.append(ch)
        elif ch == " ":
            out.append("-")
        # everything else (punctuation, symbols) is dropped
    return "".join(out)


def without_code(lines, inline=True):
    """The lines with fenced blocks blanked (and inline code removed), numbered from 1."""
    fenced = False
    for n, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            yield n, ""
            continue
        yield n, "" if fenced else re.sub(r"`[^`]*`", "", line) if inline else line


_anchors = {}


def anchors(path):
    if path not in _anchors:
        found, seen = set(), {}
        with open(path, encoding="utf-8") as f:
            for _, line in without_code(f.read().splitlines(), inline=False):
                m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
                if not m:
                    continue
                base = slug(m.group(2))
                k = seen.get(base, 0)
                seen[base] = k + 1
                found.add(base if k == 0 else f"{base}-{k}")
        _anchors[path] = found
    return _anchors[path]


problems = []


def problem(f, n, what):
    line = f"{f}:{n}: {what}"
    if line not in problems:
        problems.append(line)


def check_target(f, n, path, anchor, what):
    """`path` is absolute; `anchor` may be empty."""
    real = os.path.realpath(path)
    if real != root and not real.startswith(root + os.sep):
        problem(f, n, f"{what} leaves the repository")
        return
    if not os.path.exists(real):
        problem(f, n, f"{what}: no such file or folder")
        return
    if anchor:
        if not real.endswith(".md") or not os.path.isfile(real):
            problem(f, n, f"{what}: an anchor needs a Markdown file")
        elif anchor not in anchors(real):
            problem(f, n, f"{what}: no heading with anchor #{anchor} in {os.path.relpath(real, root)}")


LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
CITATION = re.compile(r"(?<![\w/.-])docs/((?:[\w.-]+/)*[\w.-]*\w\.(?:md|json|png|svg))(?:#([\w-]+))?")
OLD_CITATION = re.compile(r"README[ ,:]{0,3}\\?\"|\bDESIGN\.md\b|\.\./shared\b|/work/shared\b")

files = tracked_files()
docs = [f for f in files if f.endswith(".md") and (f.startswith("docs/") or "/" not in f)]

for f in docs:
    with open(os.path.join(root, f), encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    base = os.path.dirname(os.path.join(root, f))
    for n, line in without_code(lines):
        for m in LINK.finditer(line):
            target = m.group(1)
            if not target or re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, mailto:, ...
                continue
            path, _, anchor = target.partition("#")
            full = os.path.join(root, f) if path == "" else os.path.join(base, path)
            if os.path.isabs(path):
                problem(f, n, f"link {target}: an absolute path")
                continue
            check_target(f, n, full, anchor, f"link {target}")

for f in files:
    if f in ("tests/docs/check_links.py", "tests/docs/check_links_selftest.py"):
        continue  # their text holds the forms checked, broken on purpose
    with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
        text = fh.read()
    for n, line in enumerate(text.splitlines(), 1):
        for m in CITATION.finditer(line):
            check_target(f, n, os.path.join(root, "docs", m.group(1)), m.group(2) or "", f"citation {m.group(0)}")
        if not f.endswith(".md"):
            for m in OLD_CITATION.finditer(line):
                problem(f, n, f"'{m.group(0)}': cite a docs/ page (docs/PAGE.md#anchor) instead")
        elif f.endswith(".md") and re.search(r"\.\./shared\b|/work/shared\b", line):
            problem(f, n, "a path outside the repository")

for p in problems:
    print(p)
if problems:
    print(f"{len(problems)} problem(s) with links and citations", file=sys.stderr)
    sys.exit(1)
print(f"links and citations: {len(docs)} Markdown files and {len(files)} files checked")
