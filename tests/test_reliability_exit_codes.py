"""The exit-code table of docs/reliability.md ("Interrupts, exit codes") against the command
line's actual codes: every command of the parser has a row, and each case below -- one per row
and code that can be triggered cheaply -- exits with a code the table gives for that command.
Exit 130 (Ctrl-C) is checked by tests/test_interrupts_cli.py."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Dict, List

import pytest

from hyperspring import cli

try:
    import rclpy  # noqa: F401

    HAVE_ROS = True
except ImportError:
    HAVE_ROS = False

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "reliability.md"
CODES = (0, 1, 2, 3, 130)


def table() -> Dict[str, Dict[int, str]]:
    """{command: {code: meaning}} from the table whose header is ``| command | 0 | 1 | ...``."""
    text = DOC.read_text()
    rows: Dict[str, Dict[int, str]] = {}
    header = "| command | " + " | ".join(str(c) for c in CODES) + " |"
    assert header in text, f"{DOC} has no exit-code table with the header {header!r}"
    body = text[text.index(header):].splitlines()[2:]
    for line in body:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        assert len(cells) == 1 + len(CODES), line
        for name in re.findall(r"`([^`]+)`", cells[0]):
            rows[name] = {code: cell for code, cell in zip(CODES, cells[1:]) if cell not in ("", "—")}
    return rows


def parser_commands() -> List[str]:
    p = cli.build_parser()
    sub = next(a for a in p._actions if a.dest == "command")
    names = []
    for name, sp in sub.choices.items():
        nested = [a for a in sp._actions if getattr(a, "choices", None) and a.dest.endswith("_command")]
        names += [f"{name} {n}" for n in nested[0].choices] if nested else [name]
    return names


def test_every_command_has_a_row_with_130():
    rows = table()
    missing = [c for c in parser_commands() if c not in rows]
    assert not missing, f"commands without a row in the exit-code table: {missing}"
    # version reads no input; ros record stops on SIGINT by design (a launch ends it so) and exits 0.
    assert all(130 in codes and 2 in codes for name, codes in rows.items() if name not in ("version", "ros record")), rows
    assert 2 in rows["ros record"] and 130 not in rows["ros record"]


DOORWAY_NONE_CLEAR = "  none: {optimize_collision_free: false, collided: false, reached_goal: true}\n"


def _doorway_expecting_none_to_pass(tmp_path: Path) -> Path:
    text = (ROOT / "scenarios" / "doorway.yaml").read_text()
    lines = [DOORWAY_NONE_CLEAR if ln.startswith("  none: {") else ln for ln in text.splitlines(keepends=True)]
    path = tmp_path / "doorway_wrong_expectation.yaml"
    path.write_text("".join(lines))
    return path


def cases(tmp: Path) -> List[tuple]:
    """(row, argv, expected code): each cheap to run in this process."""
    bad_npz = tmp / "not_a_result.npz"
    bad_npz.write_bytes(b"not a zip")
    out = str(tmp / "out")
    rows = [
        ("version", ["version"], 0),
        ("run", ["run", str(tmp / "missing.yaml")], 2),
        ("run", ["run", "doorway", "--seed", "-1"], 2),
        ("run", ["run", "doorway", "--quick", "--method", "hyperelliptic", "--out", out + "/r0"], 0),
        ("run", ["run", "doorway", "--quick", "--method", "none", "--out", out + "/r1"], 1),
        ("run", ["run", str(_doorway_expecting_none_to_pass(tmp)), "--quick", "--strict", "--method", "none",
                 "--out", out + "/r3"], 3),
        ("demo", ["demo", "--scenario", str(tmp / "missing.yaml"), "--out", out + "/d"], 2),
        ("optimize", ["optimize", "doorway", "--spacing", "0"], 2),
        ("optimize", ["optimize", "doorway", "--method", "none", "--out", out + "/o1"], 1),
        ("optimize", ["optimize", "doorway", "--method", "hyperelliptic", "--out", out + "/o0"], 0),
        ("plot", ["plot", str(bad_npz)], 2),
        ("plot", ["plot", out + "/r0/result.npz", "--out", out + "/p0"], 0),
        ("evaluate", ["evaluate", str(tmp / "missing_family.yaml")], 2),
        ("report", ["report", str(tmp / "no_evaluation")], 2),
        ("tune", ["tune", str(tmp / "missing_family.yaml")], 2),
        ("scenarios", ["scenarios", "list"], 0),
        ("scenarios", ["scenarios", "show", "no_such_scenario"], 2),
        ("examples", ["examples", "list"], 0),
        ("ros params", ["ros", "params", "doorway"], 0),
        ("ros params", ["ros", "params", str(tmp / "missing.yaml")], 2),
        ("ros launch", ["ros", "launch", "doorway", "--bag", str(tmp / "run.txt"), "--out", out + "/l"], 2),
        ("ros planner", ["ros", "planner", "doorway", "--duration", "-1"], 2),
        ("ros sim", ["ros", "sim", str(tmp / "missing.yaml")], 2),
        ("ros controller", ["ros", "controller", "doorway", "--duration", "nan"], 2),
    ]
    return rows


def test_the_command_line_exits_with_the_documented_codes(tmp_path, capsys):
    rows = table()
    wrong = []
    for row, argv, code in cases(tmp_path):
        if row.startswith("ros ") and not HAVE_ROS and code != 2:
            continue  # without the ros2 extra every ros command is a usage error (exit 2)
        if code not in rows[row]:
            wrong.append(f"{row}: code {code} is not in the table's row for it ({rows[row]})")
            continue
        try:
            got = cli.main(argv)
        except SystemExit as e:  # argparse's usage errors
            got = e.code
        err = capsys.readouterr().err
        if got != code:
            wrong.append(f"hyperspring {' '.join(argv)}: exit {got}, expected {code} ({rows[row][code]}); "
                         f"stderr: {err.strip().splitlines()[-1:] if err.strip() else ''}")
    assert not wrong, "\n".join(wrong)
