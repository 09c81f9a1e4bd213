"""The product speaks of what is: no issue numbers, no "session", no commit ids and no files
"kept apart" in code, docstrings, CLI text, README and docs. The scan is plain text over the
shipped sources and documents; a hit names the file, the line and what matched."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCANNED = ("src", "bindings", "include", "python", "docs", "examples", "scripts", "benchmarks", "scenarios",
           "cpp_tests", "tests", "fuzz/run.py", "fuzz/targets.py", "CMakeLists.txt", "cmake", "README.md")
# The checks themselves name what they look for.
CHECKERS = {"tests/test_no_history.py", "tests/test_readme.py"}
TEXT_SUFFIXES = {".cpp", ".hpp", ".h", ".py", ".pyi", ".md", ".sh", ".txt", ".yaml", ".yml", ".toml", ".cmake"}

ISSUE = re.compile(r"issue ?#?[0-9]+", re.I)
SESSION = re.compile(r"\bsessions?\b", re.I)
KEPT_APART = re.compile(r"kept apart|merge conflict", re.I)
# A commit id is 7 to 40 lower-case hex digits standing alone (not part of a word, a number, a
# path or a file name). The 16-digit tokens are the 64-bit result fingerprints the benchmarks
# print, which are hashes of results, not revisions.
HEX = re.compile(r"(?<![0-9A-Za-z_.\-/])[0-9a-f]{7,40}(?![0-9A-Za-z_\-])")


def commit_ids(line: str) -> list[str]:
    found = []
    for token in HEX.findall(line):
        if len(token) != 16 and re.search(r"[a-f]", token) and re.search(r"[0-9]", token):
            found.append(token)
    return found


def history_hits(line: str) -> list[str]:
    hits = [m.group(0) for rx in (ISSUE, SESSION, KEPT_APART) for m in rx.finditer(line)]
    return hits + commit_ids(line)


def product_files(root: Path) -> list[Path]:
    files = []
    for name in SCANNED:
        path = root / name
        if path.is_file():
            files.append(path)
        elif path.is_dir():
            files += [p for p in sorted(path.rglob("*")) if p.is_file() and p.suffix in TEXT_SUFFIXES]
    return [f for f in files if f.relative_to(root).as_posix() not in CHECKERS]


def scan(root: Path) -> list[str]:
    found = []
    for path in product_files(root):
        for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            for hit in history_hits(line):
                found.append(f"{path.relative_to(root)}:{number}: {hit!r}")
    return found


def test_the_product_names_no_issue_session_or_commit():
    hits = scan(ROOT)
    assert not hits, "development history in the product:\n" + "\n".join(hits)


@pytest.mark.parametrize("line", [
    "// Map correction (issue 17): the localiser",
    "see Issue #12 for why",
    "measured in the second session",
    "the runs as committed in e65c8d3 (before)",
    "git show 0123456789abcdef0123456789abcdef01234567",
    "bindings kept apart from bind_simulator.cpp",
])
def test_the_scan_finds_history(line):
    assert history_hits(line)


@pytest.mark.parametrize("line", [
    "fingerprint ALL 53 cases bc116d6defc3202d",
    "kIndexLimit = 1073741824.0",
    "Z95 = 1.959963984540054",
    "fuzz/known/optimizer-0e07451f",
    "start_new_session=True",
    "the issue of step size",
])
def test_the_scan_passes_plain_text(line):
    assert not history_hits(line)


def test_the_scan_reports_file_and_line(tmp_path):
    (tmp_path / "src").mkdir()
    (tmp_path / "src" / "a.cpp").write_text("int x;\n// since issue 9\n")
    assert scan(tmp_path) == ["src/a.cpp:2: 'issue 9'"]
