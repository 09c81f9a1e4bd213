"""Shipped scenarios: package data, names, `hyperspring scenarios` list/show/copy/--format."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import hyperspring as hs
from hyperspring import cli, shipped
from hyperspring.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]


def test_every_repository_scenario_file_is_shipped():
    root = shipped.scenarios_root()
    repo = sorted(p.relative_to(ROOT / "scenarios") for p in (ROOT / "scenarios").rglob("*") if p.is_file())
    have = sorted(p.relative_to(root) for p in root.rglob("*") if p.is_file())
    assert repo == have  # maps, families, BARN data, licences: the whole tree
    for rel in repo:
        assert (root / rel).read_bytes() == (ROOT / "scenarios" / rel).read_bytes(), rel


def test_installed_package_carries_its_data():
    # the test suite runs against the installed package (scripts/setup.sh installs it non-editable)
    pkg = Path(hs.__file__).resolve().parent
    if not (pkg / "scenarios").is_dir():
        pytest.skip("hyperspring is imported from the source tree, not an installed copy")
    assert shipped.scenarios_root() == pkg / "scenarios"
    assert shipped.docs_root() == pkg / "docs"
    assert (pkg / "docs" / "scenarios.md").read_text() == (ROOT / "docs" / "scenarios.md").read_text()


def test_list_names_scenarios_and_families():
    entries = {e.name: e for e in shipped.shipped()}
    for name in ("paper", "doorway", "corridor_turn", "slalom", "depot"):
        assert entries[name].kind == "scenario"
    for name in ("families/doorway", "families/barn", "families/map"):
        assert entries[name].kind == "family"
    assert "maps/depot/map" not in entries  # a map's YAML is data, not a scenario
    assert all(e.description for e in entries.values() if e.kind == "family")


def test_resolve_by_name_and_by_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no scenarios/ folder here
    assert shipped.resolve("doorway") == shipped.scenarios_root() / "doorway.yaml"
    assert shipped.resolve("doorway.yaml") == shipped.scenarios_root() / "doorway.yaml"
    assert shipped.resolve("doorway", "family") == shipped.scenarios_root() / "families" / "doorway.yaml"
    assert shipped.resolve("families/map", "any") == shipped.scenarios_root() / "families" / "map.yaml"
    with pytest.raises(ValueError, match=r"families/map: is a scene family .*hyperspring evaluate families/map"):
        shipped.resolve("families/map")  # where a scenario is expected
    own = tmp_path / "doorway"  # an existing file wins over a shipped name
    own.write_text("x")
    assert shipped.resolve("doorway").resolve() == own
    own.unlink()
    with pytest.raises(FileNotFoundError, match=r"nope: no such file, and not a shipped scenario \(shipped: .*doorway"):
        shipped.resolve("nope")
    with pytest.raises(FileNotFoundError):
        shipped.resolve("maps/depot/map")  # data, not a scenario
    with pytest.raises(FileNotFoundError):
        shipped.resolve("../scenarios/doorway")


def test_load_scenario_takes_a_shipped_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    sc = load_scenario("depot")
    assert sc.name == "depot" and len(sc.scene().obstacles.grids) == 1  # its map found beside the shipped file
    with pytest.raises(ScenarioError, match="nothere.yaml"):
        load_scenario("nothere.yaml")


def test_referenced_files_follow_maps_to_their_images():
    root = shipped.scenarios_root().resolve()
    refs = [p.relative_to(root).as_posix() for p in shipped.referenced_files(root / "depot.yaml")]
    assert refs == ["maps/depot/map.pgm", "maps/depot/map.yaml"]
    fam = [p.relative_to(root).as_posix() for p in shipped.referenced_files(root / "families" / "map.yaml")]
    assert {"maps/depot/map.pgm", "maps/turtlebot3_world/map.pgm"} <= set(fam)
    assert "barn/barn_train.json" in [p.relative_to(root).as_posix()
                                      for p in shipped.referenced_files(root / "families" / "barn.yaml")]
    assert shipped.referenced_files(root / "doorway.yaml") == []


def test_copy_keeps_layout_and_loads(tmp_path):
    written = shipped.copy("depot", tmp_path / "mine")
    assert written[0] == tmp_path / "mine" / "depot.yaml"
    assert (tmp_path / "mine" / "maps" / "depot" / "map.pgm").is_file()
    sc = load_scenario(written[0])
    assert len(sc.scene().obstacles.grids) == 1
    # a second copy over identical files is fine; over an edited one it refuses without --force
    shipped.copy("depot", tmp_path / "mine")
    written[0].write_text(written[0].read_text() + "\n# edited\n")
    with pytest.raises(ValueError, match="would overwrite .*depot.yaml"):
        shipped.copy("depot", tmp_path / "mine")
    shipped.copy("depot", tmp_path / "mine", force=True)
    assert "# edited" not in written[0].read_text()


def test_scenarios_command(tmp_path, capsys):
    assert cli.main(["scenarios"]) == 0
    out = capsys.readouterr().out
    maps_line = next(line for line in out.splitlines() if line.startswith("maps: "))
    assert "doorway" in out and "families/barn" in out and {"maps/depot", "maps/turtlebot3_world"} <= set(
        maps_line[len("maps: "):].split(", "))
    assert cli.main(["scenarios", "show", "doorway"]) == 0
    assert yaml.safe_load(capsys.readouterr().out)["name"] == "doorway"
    assert cli.main(["scenarios", "copy", "families/map", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert str(tmp_path / "families" / "map.yaml") in out and (tmp_path / "maps" / "depot" / "map.yaml").is_file()
    assert cli.main(["scenarios", "--format"]) == 0
    assert "hyperspring-scenario/1" in capsys.readouterr().out
    assert cli.main(["scenarios", "--format", "family"]) == 0
    assert "hyperspring-family/1" in capsys.readouterr().out
    assert cli.main(["scenarios", "show"]) == cli.EXIT_USAGE
    assert "NAME is missing" in capsys.readouterr().err
    assert cli.main(["scenarios", "show", "nope"]) == cli.EXIT_USAGE
    assert "not a shipped scenario" in capsys.readouterr().err
    assert cli.main(["scenarios", "copy", "doorway"]) == cli.EXIT_USAGE
    assert "DIR is missing" in capsys.readouterr().err


def test_optimize_takes_a_name(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert cli.main(["optimize", "doorway", "--out", str(tmp_path / "o")]) == cli.EXIT_OK
    assert (tmp_path / "o" / "certificate.json").is_file()
    assert cli.main(["optimize", "nope"]) == cli.EXIT_USAGE
    assert "nope: no such file, and not a shipped scenario" in capsys.readouterr().err


def test_python_dash_m_and_version():
    out = subprocess.run([sys.executable, "-m", "hyperspring", "--version"], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == f"hyperspring {hs.__version__}"
    help_text = subprocess.run([sys.executable, "-m", "hyperspring", "run", "--help"], capture_output=True,
                               text=True, check=True).stdout
    assert "hyperspring scenarios --format" in help_text and "shipped" in help_text
