"""The plot extra is optional, --strict, self-contained results (maps too), readable figures."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import yaml

import hyperspring as hs
from hyperspring import cli, runs, shipped
from hyperspring.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
HAS_SIM = hasattr(hs, "Simulator")

# Runs hyperspring's CLI in a fresh interpreter where matplotlib and PIL cannot be imported
# (a None entry in sys.modules makes `import` raise ImportError, as when they are not installed).
NO_PLOT = textwrap.dedent("""
    import sys
    sys.modules["matplotlib"] = None
    sys.modules["PIL"] = None
    import hyperspring, hyperspring.scenario, hyperspring.runs, hyperspring.optimize, hyperspring.shipped
    from hyperspring.cli import main
    code = main(sys.argv[1:])
    assert "matplotlib" not in [m for m, v in sys.modules.items() if v is not None]
    sys.exit(code)
""")


def _no_plot(args, cwd):
    return subprocess.run([sys.executable, "-c", NO_PLOT, *args], capture_output=True, text=True, cwd=cwd)


def test_core_commands_work_without_plotting_libraries(tmp_path):
    r = _no_plot(["scenarios"], tmp_path)
    assert r.returncode == 0 and "doorway" in r.stdout
    r = _no_plot(["optimize", "doorway", "--out", "o"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert "figures skipped" in r.stderr and "pip install 'hyperspring[plot]'" in r.stderr
    assert (tmp_path / "o" / "certificate.json").is_file() and not (tmp_path / "o" / "optimize.png").exists()


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
def test_plotting_asked_for_without_the_extra_is_a_clear_error(tmp_path):
    r = _no_plot(["run", "doorway", "--method", "none", "--out", "a"], tmp_path)
    assert r.returncode == cli.EXIT_FAILED, r.stderr  # the run itself works (and collides, as expected)
    assert "figures skipped" in r.stderr and (tmp_path / "a" / "result.npz").is_file()
    r = _no_plot(["plot", "a/result.npz"], tmp_path)
    assert r.returncode == cli.EXIT_USAGE
    assert "hyperspring plot draws figures, which needs matplotlib and Pillow" in r.stderr
    assert "pip install 'hyperspring[plot]'" in r.stderr
    r = _no_plot(["run", "doorway", "--gif", "--out", "b"], tmp_path)
    assert r.returncode == cli.EXIT_USAGE and "hyperspring run --gif draws figures" in r.stderr
    assert not (tmp_path / "b").exists()  # refused before simulating


def test_require_plotting_names_what_is_missing(monkeypatch):
    from hyperspring import _optional

    pytest.importorskip("matplotlib")  # imported while Pillow is still there (matplotlib itself imports PIL)
    monkeypatch.setitem(sys.modules, "PIL", None)
    assert _optional.missing_plot_modules() == ["Pillow"]
    with pytest.raises(_optional.PlottingUnavailable, match=r"the GIF draws figures, which needs Pillow"):
        _optional.require_plotting("the GIF")
    assert isinstance(_optional.PlottingUnavailable("x"), ImportError)


def test_exit_code_rules():
    # a difference from `expected` under --quick warns only (unless --strict); with full settings it is 3
    assert cli._exit_code(True, False, quick=True) == cli.EXIT_OK
    assert cli._exit_code(False, False, quick=True) == cli.EXIT_FAILED
    assert cli._exit_code(True, False, quick=True, strict=True) == cli.EXIT_UNEXPECTED
    assert cli._exit_code(True, False, quick=False) == cli.EXIT_UNEXPECTED
    assert cli._exit_code(True, True, quick=True, strict=True) == cli.EXIT_OK


def _short(tmp_path: Path, name: str, timeout: float) -> Path:
    """A shipped scenario copied (with its maps) into tmp_path, cut to `timeout` simulated seconds."""
    path = shipped.copy(name, tmp_path)[0]
    doc = yaml.safe_load(path.read_text())
    doc.setdefault("simulation", {})["timeout"] = timeout
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
def test_strict_under_quick(tmp_path, capsys):
    # the doorway cut to 2 s cannot reach the goal, but its file expects the method to: a mismatch
    path = _short(tmp_path / "s", "doorway", 2.0)
    rc = cli.main(["run", str(path), "--quick", "--out", str(tmp_path / "q")])
    err = capsys.readouterr().err
    assert "WARNING: doorway/hyperelliptic: outcome differs" in err and "--quick" in err
    assert rc == cli.EXIT_FAILED  # the goal's exit code: the warning alone under --quick
    rc = cli.main(["run", str(path), "--quick", "--strict", "--out", str(tmp_path / "q2")])
    assert rc == cli.EXIT_UNEXPECTED
    assert json.loads((tmp_path / "q2" / "metrics.json").read_text())["matches_expected"] is False


@pytest.mark.skipif(not HAS_SIM, reason="the closed-loop simulator (hyperspring.Simulator) is not in this build")
def test_result_on_a_map_is_self_contained(tmp_path, capsys):
    path = _short(tmp_path / "copy", "depot", 1.0)
    sc = load_scenario(path)
    res = runs.run_scenario(sc, "none")
    assert set(res.scenario_files) == {"maps/depot/map.yaml", "maps/depot/map.pgm"}
    out = runs.save_result(tmp_path / "out" / "result.npz", res)
    shutil.rmtree(tmp_path / "copy")  # the scenario and its map are gone
    loaded = runs.load_result(out)
    assert loaded.scenario_files == res.scenario_files
    again = runs.scenario_of(loaded)
    grid, orig = again.scene().obstacles.grids[0], sc.scene().obstacles.grids[0]
    np.testing.assert_array_equal(np.asarray(grid.cells), np.asarray(orig.cells))
    assert cli.main(["plot", str(out), "--gif", "--gif-size", "300"]) == cli.EXIT_OK
    assert (tmp_path / "out" / "trajectory_none.png").is_file()
    from PIL import Image

    with Image.open(tmp_path / "out" / "run_none.gif") as gif:
        assert gif.size == (300, 300)


def test_materialise_rejects_unsafe_names(tmp_path):
    from hyperspring import result_files

    p = result_files.materialise("s.yaml", "name: x\n", {"../maps/m.yaml": b"a", "sub/b.pgm": b"b"})
    assert p.read_text() == "name: x\n" and (p.parent.parent / "maps" / "m.yaml").read_bytes() == b"a"
    assert (p.parent / "sub" / "b.pgm").read_bytes() == b"b"
    for bad in ("/etc/passwd", "a/../../x", ".."):
        with pytest.raises(ValueError, match="not a relative path"):
            result_files.materialise("s.yaml", "", {bad: b""})


def test_formation_panel_is_scaled_to_the_data(tmp_path):
    import matplotlib.pyplot as plt

    from hyperspring import plotting

    fig, ax = plt.subplots()
    plotting._formation_scale(ax, [np.array([0.0, 0.0004, 0.0007])], 0.1)  # 0.7 mm of data, 100 mm threshold
    lo, hi = ax.get_ylim()
    assert lo == 0.0 and 0.7 < hi < 1.0
    assert "drop threshold 100 mm, off the scale" in ax.get_title()
    fig2, ax2 = plt.subplots()
    plotting._formation_scale(ax2, [np.array([0.0, 0.08])], 0.1)  # near the threshold: drawn on the scale
    assert ax2.get_ylim()[1] >= 110.0 and "off the scale" not in ax2.get_title()
    plt.close("all")


def test_map_scenes_are_zoomed_to_the_path():
    from hyperspring import plotting

    sc = load_scenario(ROOT / "scenarios" / "depot.yaml")
    poses = sc.preplanned().object_poses
    (x0, x1), (y0, y1) = plotting.view_limits(sc, poses[:, :2])
    ws = sc.scene().workspace
    full = (ws.upper[0] - ws.lower[0]) * (ws.upper[1] - ws.lower[1])
    assert (x1 - x0) * (y1 - y0) < 0.8 * full
    assert x0 <= poses[:, 0].min() and x1 >= poses[:, 0].max() and y0 <= poses[:, 1].min() and y1 >= poses[:, 1].max()
    door = load_scenario(ROOT / "scenarios" / "doorway.yaml")  # no map: the whole workspace
    (a0, a1), _ = plotting.view_limits(door, door.preplanned().object_poses)
    assert a0 == pytest.approx(door.scene().workspace.lower[0] - 0.3)


def test_optimize_figure_legend_shows_obstacle_points(tmp_path):
    import matplotlib.pyplot as plt

    from hyperspring import plotting

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], ".", ms=1, label="obstacle points given to the optimiser")
    plotting.side_legend(ax)
    (handle,) = ax.get_legend().legend_handles
    assert handle.get_markersize() >= 6 and ax.get_legend().get_texts()[0].get_text().startswith("obstacle points")
    plt.close(fig)
