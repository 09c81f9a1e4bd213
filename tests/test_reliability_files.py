"""Reliability: nothing is read that was not asked for, nothing written where nobody asked.

A saved result embeds only the files the scenario loader opened (maps, their images,
profiles), resolved below the scenario's folder or the shipped data; a string of the
scenario that merely names a file (``description: creds.json``) reads nothing, and one
naming a YAML "billion laughs" no longer hangs the save. A scenario ``name`` decides no
path outside ``out/``. docs/reliability.md.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

import hyperspring as hs
from hyperspring import result_files, runs, shipped
from hyperspring.safe_io import safe_name
from hyperspring.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]
DOORWAY = ROOT / "scenarios" / "doorway.yaml"
BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))


def _doorway(folder: Path, note=None, **top) -> Path:
    doc = yaml.safe_load(DOORWAY.read_text())
    doc.update(top)
    if note is not None:
        doc["expected"]["none"]["note"] = note
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "door.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_a_string_naming_a_bomb_yaml_does_not_hang_and_is_not_read(tmp_path):
    (tmp_path / "bomb.yaml").write_text(BOMB)
    sc = load_scenario(_doorway(tmp_path, description="bomb.yaml"))
    t0 = time.perf_counter()
    assert result_files.collect(sc) == {}
    # `scenarios copy` lists the file a string names but does not walk into the bomb (bounded reader)
    assert shipped.referenced_files(tmp_path / "door.yaml") == [(tmp_path / "bomb.yaml").resolve()]
    assert time.perf_counter() - t0 < 5.0


@pytest.mark.parametrize("how", ["absolute", "climbing", "beside"])
def test_strings_naming_files_are_not_embedded(tmp_path, how):
    secret = tmp_path / "secret" / "creds.json"
    secret.parent.mkdir()
    secret.write_text('{"token": "do-not-copy"}')
    folder = tmp_path / "scen"
    name = {"absolute": str(secret), "climbing": "../secret/creds.json", "beside": "notes.csv"}[how]
    if how == "beside":
        folder.mkdir()
        (folder / "notes.csv").write_text("a,b\n1,2\n")
    sc = load_scenario(_doorway(folder, description=name))
    assert result_files.collect(sc) == {}


@pytest.mark.skipif(not hasattr(hs, "Simulator"), reason="no closed-loop simulator in this build")
def test_saved_result_carries_no_unasked_bytes(tmp_path):
    secret = tmp_path / "creds.json"
    secret.write_text('{"token": "do-not-copy"}')
    (tmp_path / "bomb.yaml").write_text(BOMB)
    path = _doorway(tmp_path / "s", description=str(secret), note="../bomb.yaml")
    sc = load_scenario(path)
    res = runs.run_scenario(sc, "none")
    t0 = time.perf_counter()
    out = runs.save_result(tmp_path / "out" / "result.npz", res)
    assert time.perf_counter() - t0 < 10.0
    raw = out.read_bytes()
    assert b"do-not-copy" not in raw
    assert runs.load_result(out).scenario_files == {}


def test_maps_the_loader_opened_are_embedded(tmp_path):
    dest = tmp_path / "copy"
    shipped.copy("depot", dest)
    sc = load_scenario(dest / "depot.yaml")
    files = result_files.collect(sc)
    names = sorted(files)
    assert names == ["maps/depot/map.pgm", "maps/depot/map.yaml"], names
    assert files["maps/depot/map.pgm"] == (dest / "maps" / "depot" / "map.pgm").read_bytes()


def test_a_map_outside_the_scenario_folders_is_not_embedded(tmp_path):
    shipped.copy("depot", tmp_path / "copy")
    shutil.move(str(tmp_path / "copy" / "maps"), str(tmp_path / "elsewhere"))
    doc = yaml.safe_load((tmp_path / "copy" / "depot.yaml").read_text())
    text = yaml.safe_dump(doc, sort_keys=False).replace("maps/depot/map.yaml", str(tmp_path / "elsewhere" / "depot" / "map.yaml"))
    (tmp_path / "copy" / "depot.yaml").write_text(text)
    sc = load_scenario(tmp_path / "copy" / "depot.yaml")
    assert sc.obstacles.maps or sc.prior_map.maps
    assert result_files.collect(sc) == {}


@pytest.mark.parametrize("name,expected", [("/etc/cron.d/x", "etc_cron.d_x"), ("../../up", "up"),
                                           ("..", "scenario"), ("a b/c", "a_b_c"), ("ok-name_1.2", "ok-name_1.2")])
def test_names_are_safe_path_components(name, expected):
    got = safe_name(name)
    assert got == expected
    assert "/" not in got and got not in (".", "..") and "\0" not in got


def test_default_output_folder_stays_below_out(tmp_path):
    path = _doorway(tmp_path / "s", name="../../escaped")
    env = dict(os.environ)
    done = subprocess.run([sys.executable, "-m", "hyperspring", "optimize", str(path), "--method", "none"],
                          cwd=tmp_path, capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode in (0, 1), done.stderr
    assert (tmp_path / "out" / "escaped-optimize-none").is_dir()
    assert not list(tmp_path.parent.glob("escaped-optimize*"))


def test_nul_in_name_names_the_file(tmp_path):
    path = tmp_path / "nul.yaml"
    doc = yaml.safe_load(DOORWAY.read_text())
    doc["name"] = "a\0b"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(ScenarioError, match=r"nul\.yaml: name: .*control characters"):
        load_scenario(path)


def test_embedded_names_that_escape_are_refused():
    with pytest.raises(ValueError, match="not a relative path"):
        result_files.materialise("x.yaml", "", {"/etc/passwd": b""})
    with pytest.raises(ValueError, match="not a relative path"):
        result_files.materialise("x.yaml", "", {"a/../../b": b""})
