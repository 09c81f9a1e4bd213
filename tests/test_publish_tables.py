"""scripts/publish_tables.py: the ledger that lets a test seed be used once, the argument checks, the
marked blocks it rewrites, and the tables it writes from results."""
from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("publish_tables", ROOT / "scripts" / "publish_tables.py")
assert _spec is not None and _spec.loader is not None
pt = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(pt)

SETTINGS = {"n": 1000, "methods": list(pt.METHODS), "sensings": list(pt.SENSINGS), "mode": "closed_loop"}


def test_the_committed_ledger_is_valid_and_names_only_families_with_a_test_seed():
    led = pt.read_ledger(pt.LEDGER)
    assert led["format"] == pt.LEDGER_FORMAT
    for fam, entry in led["used"].items():
        assert entry["seed"] == pt.TEST_SEEDS[fam]


def test_a_test_seed_is_used_once_unless_forced(tmp_path):
    ledger = tmp_path / "ledger.json"
    pt.claim_test_seed(ledger, "doorway", 7101, SETTINGS, force=False)
    pt.claim_test_seed(ledger, "doorway", 7101, SETTINGS, force=False)          # the same run resumes
    with pytest.raises(pt.UsageError, match="started .* with other settings"):
        pt.claim_test_seed(ledger, "doorway", 7101, dict(SETTINGS, n=2000), force=False)
    pt.finish_test_seed(ledger, "doorway")
    with pytest.raises(pt.UsageError, match=r"test seed 7101 of 'doorway' was used on .*pass --force"):
        pt.check_test_seed(ledger, "doorway", SETTINGS, force=False)
    pt.claim_test_seed(ledger, "doorway", 7101, SETTINGS, force=True)
    entry = json.loads(ledger.read_text())["used"]["doorway"]
    assert entry["forced"] == 1 and entry["finished"] is None
    pt.check_test_seed(ledger, "slalom", SETTINGS, force=False)                  # other families unaffected


def test_main_refuses_before_running_anything(tmp_path, capsys):
    ledger = tmp_path / "ledger.json"
    pt.claim_test_seed(ledger, "slalom", 7104, {**SETTINGS, "oracle_budget": "x"}, force=False)
    pt.finish_test_seed(ledger, "slalom")
    out = tmp_path / "out"
    assert pt.main(["--seed-role", "test", "--families", "doorway,slalom", "--ledger", str(ledger),
                    "--out", str(out)]) == 2
    assert "test seed 7104 of 'slalom' was used" in capsys.readouterr().err
    assert not out.exists()                                      # doorway did not start either
    assert "doorway" not in json.loads(ledger.read_text())["used"]


@pytest.mark.parametrize("argv,message", [
    (["--seed-role", "test", "--seed", "3"], "--seed: a test run uses each family's test seed"),
    (["--seed-role", "test", "--n", "10"], "--n: the published tables need n >= "),
    (["--seed-role", "test", "--tables", "x.md"], "--tables: a test run writes docs/evaluation.md"),
    (["--seed-role", "dev", "--seed", "101"], "--seed-role dev needs --seed"),
    (["--seed-role", "dev", "--seed", "101", "--tables", str(ROOT / "docs" / "evaluation.md")], "holds the test-seed"),
    (["--seed-role", "dev", "--seed", "7101", "--families", "doorway", "--n", "1", "--tables", "x.md"],
     "the test seed of 'doorway'"),
    (["--seed-role", "dev", "--seed", "1", "--families", "hallway", "--tables", "x.md"], "--families: expected"),
])
def test_argument_errors(argv, message, tmp_path, capsys):
    assert pt.main(argv + ["--ledger", str(tmp_path / "l.json"), "--out", str(tmp_path / "o")]) == 2
    assert message in capsys.readouterr().err


def test_the_marked_blocks_are_replaced_and_bad_markers_refused(tmp_path):
    f = tmp_path / "doc.md"
    f.write_text(f"intro\n{pt.TABLES_MARK[0]}\nold\n{pt.TABLES_MARK[1]}\noutro\n")
    pt.replace_block(f, pt.TABLES_MARK, ["new", "lines"])
    assert f.read_text() == f"intro\n{pt.TABLES_MARK[0]}\nnew\nlines\n{pt.TABLES_MARK[1]}\noutro\n"
    f.write_text("no markers\n")
    with pytest.raises(pt.UsageError, match="expected the markers"):
        pt.replace_block(f, pt.TABLES_MARK, ["x"])
    for path in (pt.DOC, pt.README):                             # the shipped files hold each block once
        text = path.read_text()
        marks = pt.TABLES_MARK if path == pt.DOC else pt.HEADLINE_MARK
        assert text.count(marks[0]) == 1 and text.count(marks[1]) == 1


def _rows():
    rows = []
    for scene, oracle in enumerate(["feasible", "feasible", "infeasible", "undecided"]):
        for m in pt.METHODS:
            ok = m == "adaptive" and oracle == "feasible" or (m == "none" and scene == 0)
            rows.append({"scene": scene, "method": m, "oracle": oracle, "feasible": oracle == "feasible",
                         "success": ok, "outcome": "reached" if ok else ("blocked" if oracle != "feasible" else "failed"),
                         "failure": "" if ok else "blocked", "object_collided": False,
                         "robot_collided": False, "wall_time": 2.0, "oracle_wall_time": 4.0, "min_clearance": 0.1})
    return pd.DataFrame(rows)


def test_tables_headline_and_cost_from_results():
    frames = {"doorway": {"realistic": _rows(), "ideal": _rows()}}
    table = "\n".join(pt.family_table("doorway", 101, "dev", frames["doorway"]))
    assert "2 feasible, 1 infeasible, **1 undecided**" in table
    assert "| adaptive | realistic | 50.0 % [15.0, 85.0] (2/4) | 100.0 % [34.2, 100.0] (2/2) | 2 / 2 / 0 |" in table
    head = "\n".join(pt.headline(frames, "dev", {"doorway": 101}))
    assert "| doorway | 4 (2, 1) | 100.0 % [34.2, 100.0] (2/2) | 50.0 % [15.0, 85.0] (2/4) |" in head
    cost = "\n".join(pt.cost_estimate(frames, {"doorway": 1000}, workers=2))
    # per scene: 4 methods x 2 s + 4 s oracle, twice (both sensings) = 24 s; x 1000 scenes = 6.7 CPU hours
    assert "| doorway | 4 | 24.0 | 1000 | 6.7 |" in cost and "**6.7** (≈ 3.3 h elapsed with 2 workers)" in cost
