"""YAML alias bombs ("billion laughs", 1.8 KB, 9^9 nodes expanded), recursive
aliases and alias floods are refused with a clear error by every YAML reader: scenario files
(C++ loader), map files (C++ reader) and family files / embedded scenarios (Python,
hyperspring.yaml_limits). Before the bound the scenario case took 49 s and 5.6 GB."""
from __future__ import annotations

import pytest
import yaml

import hyperspring as hs
from hyperspring.evaluation import families
from hyperspring.yaml_limits import MAX_ALIASES, YamlLimitError, safe_load, short_repr


def laughs() -> str:
    s = "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"
    for i in range(1, 10):
        s += f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9)}]\n"
    return s


def test_bomb_is_small():
    assert len(laughs()) < 2000


def test_scenario_file_bomb_refused(tmp_path):
    p = tmp_path / "bomb.yaml"
    p.write_text(laughs() + "start: *l9\n")
    with pytest.raises(hs.ScenarioError, match=r"bomb.yaml: YAML document refused at line \d+: the document expands"):
        hs.io.load_scenario_file(str(p))
    with pytest.raises(hs.ScenarioError, match="expands to more than 1000000 nodes"):
        hs.io.parse_scenario_text(laughs() + "goal: *l9\n", "text.yaml")


def test_map_file_bomb_refused(tmp_path):
    p = tmp_path / "map.yaml"
    p.write_text(laughs() + "image: m.pgm\nresolution: *l9\n")
    with pytest.raises(ValueError, match="map.yaml: YAML document refused.*expands to more than"):
        hs.maps.load_ros_map(str(p))


def test_family_file_bomb_refused(tmp_path):
    p = tmp_path / "fam.yaml"
    p.write_text(laughs() + "format: *l9\n")
    with pytest.raises(families.FamilyError, match="fam.yaml: not valid YAML: YAML document refused.*expands"):
        families.load_family(p)


def test_recursive_and_flooding_aliases_refused():
    with pytest.raises(YamlLimitError, match="recursive"):
        safe_load("a: &a [1, *a]\n")
    with pytest.raises(hs.ScenarioError, match="recursive"):
        hs.io.parse_scenario_text("a: &a [1, *a]\n", "loop.yaml")
    flood = "x: &x 1\nl: [" + ", ".join(["*x"] * (MAX_ALIASES + 1)) + "]\n"
    with pytest.raises(YamlLimitError, match=f"more than {MAX_ALIASES} aliases"):
        safe_load(flood)


def test_deep_nesting_is_an_error_not_a_crash():
    with pytest.raises(yaml.YAMLError):
        safe_load("[" * 100000)
    with pytest.raises(hs.ScenarioError, match="not valid YAML"):
        hs.io.parse_scenario_text("start: " + "[" * 100000, "deep.yaml")


def test_ordinary_aliases_still_load():
    assert safe_load("p: &p [1, 2]\nq: *p\n") == {"p": [1, 2], "q": [1, 2]}
    assert safe_load("") is None


def test_short_repr_matches_repr_and_stays_bounded():
    for v in ([1, -2.5, "a'b"], {"k": (1,)}, "x" * 200, None, [[1] * 50] * 50):
        text = repr(v)
        assert short_repr(v) == (text if len(text) <= 80 else text[:77] + "...")
    shared = ["lol"] * 9
    for _ in range(9):
        shared = [shared] * 9  # 9^10 leaves if expanded
    assert len(short_repr(shared)) == 80


def test_family_message_of_a_huge_value_is_cut(tmp_path):
    p = tmp_path / "big.yaml"
    p.write_text("format: [" + ", ".join(str(i) for i in range(100000)) + "]\nname: x\nkind: doorway\n")
    with pytest.raises(families.FamilyError) as e:
        families.load_family(p)
    assert "format: expected" in str(e.value) and len(str(e.value)) < 200
