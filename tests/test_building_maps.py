"""The building generator on every shipped ROS map and on odd maps (0.1 m cells, negate, scale mode, PNG,
large unknown areas, a rotated origin refused), ``evaluate --maps`` on a user's own folder of maps, and the
oracle's blocked-cell test being sound."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import hyperspring._core as core
from hyperspring import cli
from hyperspring.evaluation import FamilyError, parse_family
from hyperspring.evaluation import maps_kinds
from hyperspring.evaluation.families import family_with_maps
from hyperspring.evaluation.maps_kinds import find_map_files
from hyperspring.evaluation.oracle import _Grid
from hyperspring.maps import load_ros_map

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted((ROOT / "scenarios" / "maps").glob("*/map.yaml"))


def _family(maps, base_dir, **params):
    return parse_family({"format": "hyperspring-family/1", "name": "user", "kind": "building", "seed": 11,
                         "data": {"maps": {k: str(v) for k, v in maps.items()}},
                         "parameters": dict({"map": {"choice": list(maps)}}, **params)},
                        source="user.yaml", base_dir=base_dir)


def _check_scene(fam, index, name):
    """Scene ``index`` builds into a C++ scene whose start and goal are free, known cells of the map,
    inside its bounds and clear of the true obstacles."""
    gs = fam.scene(index)
    sc = gs.scenario()
    grid = load_ros_map(fam.data["maps"][name])
    cells, res, origin = np.asarray(grid.cells), float(grid.resolution), np.asarray(grid.origin)[:2]
    L, H = sc.object["length"], sc.object["width"]
    for pose in (sc.start, sc.goal):
        c, r = np.floor((np.asarray(pose[:2]) - origin) / res).astype(int)
        assert 0 <= r < cells.shape[0] and 0 <= c < cells.shape[1]
        assert cells[r, c] == 0, f"{name}: pose {pose} on a cell of value {cells[r, c]}"
        assert core.certify_path(np.array([pose]), L, H, sc.true_obstacles()).min_clearance > 0.0
    assert gs.params["route_length"] > 0.0
    sc.scene()                                                 # the scenario loader accepts it
    return gs


@pytest.mark.parametrize("path", SHIPPED, ids=[p.parent.name for p in SHIPPED])
def test_the_building_generator_runs_on_every_shipped_map(path, tmp_path):
    name = path.parent.name
    fam = _family({name: path}, tmp_path, length=1.0, width=0.3, distance={"uniform": [2.0, 4.0]})
    gs = _check_scene(fam, 0, name)
    assert gs.raw["obstacles"]["maps"][0] == {"file": str(path.resolve())}     # PGM maps: the file itself


def _odd_map(folder: Path, suffix: str, yaw: float = 0.0) -> Path:
    """A 12 m x 8 m floor in 0.1 m cells, origin (-3.7, 12.3), negate: 1 and scale mode (dark = free),
    the left 40 % unknown, an inner wall with a door on the right."""
    w, h = 120, 80
    occ = np.full((h, w), 0.0)                                 # occupancy probability per pixel
    occ[:, :48] = 0.5                                          # unknown (between the thresholds)
    occ[:2, :] = occ[-2:, :] = occ[:, -2:] = 1.0               # walls
    occ[:, 48:50] = 1.0
    occ[:, 84:86] = 1.0
    occ[30:52, 84:86] = 0.0                                    # the door, 2.2 m
    img = np.rint(occ * 255).astype(np.uint8)                  # negate: 1 reads p = v / 255
    image = folder / f"odd{suffix}"
    if suffix == ".pgm":
        image.write_bytes(f"P5\n{w} {h}\n255\n".encode() + img.tobytes())
    else:
        Image = pytest.importorskip("PIL.Image", reason="PNG maps are decoded with Pillow (the maps extra)")
        Image.fromarray(img, mode="L").save(image)
    y = folder / f"odd_{suffix[1:]}.yaml"
    y.write_text(f"image: {image.name}\nresolution: 0.1\norigin: [-3.7, 12.3, {yaw}]\nmode: scale\nnegate: 1\n"
                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return y


@pytest.mark.parametrize("suffix", [".pgm", ".png"])
def test_the_building_generator_on_an_odd_map(tmp_path, suffix):
    y = _odd_map(tmp_path, suffix)
    fam = _family({"odd": y}, tmp_path, length=1.2, width=0.4, distance={"uniform": [3.0, 5.0]}, pallets=1)
    for i in range(2):
        gs = _check_scene(fam, i, "odd")
        sc = gs.scenario()
        for pose in (sc.start, sc.goal):                        # never in the unknown 40 % (x < -3.7 + 4.8)
            assert pose[0] > -3.7 + 5.0
        entry = gs.raw["obstacles"]["maps"][0]
        if suffix == ".png":                                   # the scenario loader reads PGM: inlined grid
            assert set(entry) == {"grid"} and entry["grid"]["resolution"] == pytest.approx(0.1)
            assert entry["grid"]["width"] == 120 and entry["grid"]["height"] == 80
            assert entry["grid"]["origin"][:2] == pytest.approx([-3.7, 12.3])
        else:
            assert entry == {"file": str(y.resolve())}


def test_a_rotated_map_and_a_map_without_free_space_are_refused_at_load_time(tmp_path):
    y = _odd_map(tmp_path, ".pgm", yaw=0.3)
    with pytest.raises(FamilyError, match=r"user.yaml: data.maps.odd: not a usable ROS map: .*yaw"):
        _family({"odd": y}, tmp_path)
    full = tmp_path / "full.pgm"
    full.write_bytes(b"P5\n4 4\n255\n" + bytes([0] * 16))
    (tmp_path / "full.yaml").write_text("image: full.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    with pytest.raises(FamilyError, match=r"data.maps.full: map '.*full.yaml' has no free cell"):
        _family({"full": tmp_path / "full.yaml"}, tmp_path)


def test_a_users_folder_of_maps(tmp_path, capsys):
    (tmp_path / "site_a").mkdir()
    _odd_map(tmp_path / "site_a", ".pgm").rename(tmp_path / "site_a" / "map.yaml")
    (tmp_path / "nav2_params.yaml").write_text("controller_server: {ros__parameters: {}}\n")   # not a map: skipped
    maps = find_map_files(tmp_path)
    assert maps == {"site_a": str((tmp_path / "site_a" / "map.yaml").resolve())}
    raw = {"format": "hyperspring-family/1", "name": "building", "kind": "building",
           "data": {"maps": {"depot": "x.yaml"}}, "parameters": {"map": "depot", "pallets": 1}}
    fam = parse_family(family_with_maps(raw, maps), source="building.yaml", base_dir=tmp_path)
    assert fam.data["maps"] == maps and fam.scene(0).params["map"] == "site_a"
    with pytest.raises(FamilyError, match="--maps: applies to the kinds map, building; this family's kind is 'doorway'"):
        family_with_maps({"kind": "doorway"}, maps)
    with pytest.raises(FamilyError, match="--maps: no ROS map YAML"):
        find_map_files(_empty(tmp_path))
    assert cli.main(["evaluate", "doorway", "--maps", str(tmp_path), "--n", "1", "--out", str(tmp_path / "o")]) == 2
    assert "--maps: applies to the kinds map, building" in capsys.readouterr().err
    assert cli.main(["evaluate", "building", "--maps", str(tmp_path / "nowhere"), "--n", "1",
                     "--out", str(tmp_path / "o")]) == 2
    assert "--maps: '" in capsys.readouterr().err


def _empty(tmp_path: Path) -> Path:
    d = tmp_path / "empty"
    d.mkdir()
    return d


def _system_distance(sysm, q, pose) -> float:
    """Signed distance from point q to the carried system (rectangle and both robot discs) at ``pose``."""
    x, y, t = pose
    c, s = math.cos(t), math.sin(t)
    bx, by = c * (q[0] - x) + s * (q[1] - y), -s * (q[0] - x) + c * (q[1] - y)
    dx, dy = abs(bx) - sysm.length / 2, abs(by) - sysm.width / 2
    d = math.hypot(max(dx, 0.0), max(dy, 0.0)) + min(max(dx, dy), 0.0)
    return min([d] + [math.hypot(bx - sup, by) - sysm.robot_radius for sup in (sysm.s1, sysm.s2)])


@pytest.mark.parametrize("res,heads", [(0.05, 72), (0.025, 144), (0.0125, 288)])
def test_the_oracles_blocked_cells_are_sound(res, heads):
    """Every grid offset the blocked-cell kernel marks is within the margin of the system at every pose of
    the cell (sampled densely, corners of the cell and the heading interval's ends included)."""
    sysm = core.Se2System()
    sysm.length, sysm.width, sysm.s1, sysm.s2, sysm.robot_radius = 1.57, 0.4, -0.59, 0.59, 0.196
    g = _Grid(core.Obstacles(polygons=[], circles=[]), sysm, [0, 0], [5, 5], [1, 1, 0], [2, 2, 0])
    rng = np.random.default_rng(1)
    margin, a = 0.01, math.pi / heads
    pad = int(math.ceil((g.reach + 0.1) / res)) + 1
    for th in np.r_[0.0, math.pi / 2, rng.uniform(-math.pi, math.pi, 3)]:
        kernel = g._blocked_kernel(float(th), res, heads, margin, pad)
        old = g._kernel(float(th), res, margin - (res * math.sqrt(0.5) + g.reach * a), pad)
        assert not (old & ~kernel).any() and kernel.sum() > old.sum()     # tighter than the uniform shrink
        rr, cc = np.nonzero(kernel)
        for j in rng.choice(len(rr), 150, replace=False):
            q = ((cc[j] - pad) * res, (rr[j] - pad) * res)
            poses = [(dx, dy, th + dt) for dx in (-res / 2, res / 2) for dy in (-res / 2, res / 2) for dt in (-a, a)]
            poses += [(rng.uniform(-res / 2, res / 2), rng.uniform(-res / 2, res / 2), th + rng.uniform(-a, a))
                      for _ in range(12)]
            assert max(_system_distance(sysm, q, p) for p in poses) < margin


def test_large_maps_take_the_distance_transform_and_draw_the_same_poses(tmp_path, monkeypatch):
    y = _odd_map(tmp_path, ".pgm")
    fam = _family({"odd": y}, tmp_path, length=1.2, width=0.4, distance={"uniform": [3.0, 5.0]}, pallets=1)
    brute = [fam.scene(i).raw for i in range(2)]
    monkeypatch.setattr(maps_kinds, "BRUTE_FORCE_CELLS", 0)          # every map counts as large now
    fast = [fam.scene(i).raw for i in range(2)]
    for a, b in zip(brute, fast):
        assert a["start"] == b["start"] and a["goal"] == b["goal"] and a["obstacles"] == b["obstacles"]


def test_evaluate_runs_the_building_family_on_a_users_maps(tmp_path, capsys):
    maps = tmp_path / "maps"
    (maps / "odd").mkdir(parents=True)
    _odd_map(maps / "odd", ".pgm").rename(maps / "odd" / "map.yaml")
    out = tmp_path / "out"
    assert cli.main(["evaluate", "building", "--maps", str(maps), "--methods", "none", "--n", "2", "--seed", "5",
                     "--workers", "1", "--no-progress", "--out", str(out)]) == 0
    assert "maps odd (" in capsys.readouterr().err
    run = json.loads((out / "run.json").read_text())
    assert run["family_file_raw"]["data"]["maps"] == {"odd": str((maps / "odd" / "map.yaml").resolve())}
    df = pd.read_parquet(out / "results.parquet")
    assert set(df["param_map"]) == {"odd"} and len(df) == 2 and df["oracle"].notna().all()
