"""Reliability: every YAML the project reads (scenarios, families, profiles, maps) refuses a
key given twice, in the C++ loader and in Python's one bounded loader; a large document
without aliases is not a "billion laughs"; CR-only line endings load; the documented
``method: NAME`` form loads. docs/reliability.md."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

import hyperspring as hs
from hyperspring import _core, runs, shipped, yaml_limits
from hyperspring.maps import load_ros_map
from hyperspring.evaluation.families import FamilyError, load_family
from hyperspring.profile import load_profile
from hyperspring.scenario import ScenarioError, load_scenario, parse_scenario

ROOT = Path(__file__).resolve().parents[1]
DOORWAY = (ROOT / "scenarios" / "doorway.yaml").read_text()
BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))


def _with_line(text: str, after: str, line: str) -> str:
    """``text`` with ``line`` inserted after the first line that starts with ``after``."""
    out, done = [], False
    for ln in text.splitlines():
        out.append(ln)
        if not done and ln.startswith(after):
            out.append(line)
            done = True
    assert done, after
    return "\n".join(out) + "\n"


def test_doorway_has_the_keys_the_tests_repeat():
    doc = yaml.safe_load(DOORWAY)
    assert "start" in doc and "seed" in doc and "length" in doc["object"]


@pytest.mark.parametrize("edit,key", [
    (lambda t: _with_line(t, "start:", "start: [0.0, 0.0, 0.0]"), "start"),
    (lambda t: _with_line(t, "seed:", "seed: 99"), "seed"),
    (lambda t: t.replace("{length: 2.0,", "{length: 2.0, length: 9.0,"), "object.length"),
])
def test_cpp_loader_refuses_a_repeated_key(edit, key):
    text = edit(DOORWAY)
    with pytest.raises(ScenarioError, match=rf"dup\.yaml: duplicate key '{key}' at line \d+ \(first given at line \d+\)"):
        _core.parse_scenario_text(text, "dup.yaml", str(ROOT / "scenarios"))


def test_plot_reads_the_same_scene_as_the_run(tmp_path):
    """runs.scenario_of (used by `plot`) refuses the duplicate too, instead of taking the last value."""
    text = _with_line(DOORWAY, "seed:", "seed: 99")
    saved = runs.SavedResult.__new__(runs.SavedResult)
    saved.meta = {"scenario_file": str(tmp_path / "dup.yaml"), "method": "none"}
    saved.scenario_yaml = text
    saved.scenario_files = {}
    with pytest.raises(ScenarioError, match="duplicate key 'seed'"):
        runs.scenario_of(saved)


def test_python_loader_refuses_a_repeated_key_and_keeps_merge_keys():
    with pytest.raises(yaml_limits.DuplicateKeyError, match=r"duplicate key 'a' at line 2 \(first given at line 1\)"):
        yaml_limits.safe_load("a: 1\na: 2\n")
    with pytest.raises(yaml_limits.DuplicateKeyError):
        yaml_limits.safe_load("x: {b: 1, c: 2, b: 3}\n")
    assert yaml_limits.safe_load("base: &b {k: 1, j: 2}\nuse:\n  <<: *b\n  k: 5\n")["use"] == {"k": 5, "j": 2}


def test_family_file_refuses_a_repeated_key(tmp_path):
    src = ROOT / "scenarios" / "families" / "doorway.yaml"
    text = src.read_text()
    first = next(ln for ln in text.splitlines() if ln.startswith("seed:"))
    (tmp_path / "fam.yaml").write_text(_with_line(text, "seed:", first))
    with pytest.raises(FamilyError, match="duplicate key 'seed'"):
        load_family(tmp_path / "fam.yaml")


def test_profile_file_refuses_a_repeated_key(tmp_path):
    text = (ROOT / "scenarios" / "profiles" / "doorway-baseline.yaml").read_text()
    (tmp_path / "p.yaml").write_text(_with_line(text, "method:", "method: baseline"))
    with pytest.raises(ScenarioError, match="p.yaml: duplicate key 'method'"):
        load_profile(tmp_path / "p.yaml")


def test_map_yaml_refuses_a_repeated_key(tmp_path):
    shipped.copy("depot", tmp_path)
    m = tmp_path / "maps" / "depot" / "map.yaml"
    text = m.read_text()
    first = next(ln for ln in text.splitlines() if ln.startswith("resolution:"))
    m.write_text(_with_line(text, "resolution:", first))
    with pytest.raises(ValueError, match="duplicate key 'resolution'"):
        load_ros_map(m)
    with pytest.raises(ScenarioError, match="duplicate key 'resolution'"):
        load_scenario(tmp_path / "depot.yaml")


def test_method_as_a_plain_name_loads():
    head, rest = DOORWAY.split("\nmethod:\n", 1)
    tail = rest[rest.index("\nsensor:"):]
    for name in ("hyperelliptic", "baseline", "none"):
        assert parse_scenario(f"{head}\nmethod: {name}{tail}", "m.yaml", ROOT / "scenarios").method == name


def test_cr_only_line_endings_load():
    lf = parse_scenario(DOORWAY, "lf.yaml", ROOT / "scenarios")
    cr = parse_scenario(DOORWAY.replace("\n", "\r"), "cr.yaml", ROOT / "scenarios")
    crlf = parse_scenario(DOORWAY.replace("\n", "\r\n"), "crlf.yaml", ROOT / "scenarios")
    for other in (cr, crlf):
        assert other.start == lf.start and other.object == lf.object and other.seed == lf.seed
    assert yaml_limits.safe_load("a: 1\rb: 2\r") == {"a": 1, "b": 2}


def test_bombs_stay_refused():
    with pytest.raises(yaml_limits.YamlLimitError, match="billion laughs"):
        yaml_limits.safe_load(BOMB)
    with pytest.raises(ScenarioError, match="billion laughs"):
        _core.parse_scenario_text(BOMB, "bomb.yaml", ".")


def test_a_large_document_without_aliases_is_no_bomb(monkeypatch):
    """Only the nodes aliases add count: with the limit lowered to 1000 nodes (the real one is a
    million; documents that size take minutes to compose in pure Python on a loaded machine), a
    3000-node list without aliases loads, and aliases adding more than 1000 nodes are refused.
    The C++ twin (cpp_tests/io/test_reliability_loader.cpp) uses the real limit."""
    monkeypatch.setattr(yaml_limits, "MAX_EXPANDED_NODES", 1000)
    assert len(yaml_limits.safe_load("[" + ", ".join(["1"] * 3000) + "]")) == 3000
    nine = "a: &a [" + ", ".join(["x"] * 40) + "]\nb: [" + ", ".join(["*a"] * 30) + "]\n"  # 30 x 41 nodes added
    with pytest.raises(yaml_limits.YamlLimitError, match="expands to more than 1000 nodes beyond its own"):
        yaml_limits.safe_load(nine)


def test_map_image_that_is_a_device_or_fifo_is_not_called_missing(tmp_path):
    import os

    shipped.copy("depot", tmp_path)
    m = tmp_path / "maps" / "depot" / "map.yaml"
    fifo = tmp_path / "fifo.pgm"
    os.mkfifo(fifo)
    for image, kind in (("/dev/zero", "a device"), (str(fifo), "a FIFO")):
        m.write_text("\n".join(f"image: {image}" if ln.startswith("image:") else ln
                               for ln in m.read_text().splitlines()) + "\n")
        with pytest.raises(ValueError, match=rf"not a regular file \({kind}\)"):
            load_ros_map(m)
    with pytest.raises(ValueError, match=r"not a regular file \(a device\)"):
        _core.read_pgm("/dev/zero")


@pytest.mark.parametrize("key,value", [("resolution", "1e300"), ("origin", "[1e300, 0.0, 0.0]")])
def test_huge_map_numbers_blame_their_key(tmp_path, key, value):
    shipped.copy("depot", tmp_path)
    m = tmp_path / "maps" / "depot" / "map.yaml"
    m.write_text("\n".join(f"{key}: {value}" if ln.startswith(f"{key}:") else ln
                           for ln in m.read_text().splitlines()) + "\n")
    with pytest.raises(ScenarioError, match=rf"map\.yaml: key '{key}' must"):
        load_scenario(tmp_path / "depot.yaml")


@pytest.mark.parametrize("text", [",f'", "\0,\0f'\0"])
def test_a_document_the_parser_cannot_advance_through_is_refused_at_once(text):
    # yaml-cpp repeats events on some malformed input; the node count is bounded by the text's length
    with pytest.raises(ScenarioError, match="malformed document"):
        hs.io.parse_profile_text(text, "loop.yaml")
    with pytest.raises(ScenarioError, match="malformed document"):
        hs.io.parse_scenario_text(text, "loop.yaml")
