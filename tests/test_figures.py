"""Figures: --dpi and --format, the robots drawn, the workspace of a small map never cut,
hyperspring.plot_result for an optimiser result, and the examples shipped with the package."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib", reason="figures need the plot extra")
pytest.importorskip("PIL", reason="figures need the plot extra")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from PIL import Image  # noqa: E402

import hyperspring as hs  # noqa: E402
from hyperspring import cli, plotting  # noqa: E402
from hyperspring.scenario import load_scenario, parse_scenario  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def saved_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    assert cli.main(["run", "doorway", "--quick", "--out", str(out), "--dpi", "40"]) in (0, 1, 3)
    return out


def test_dpi_and_format(saved_run, tmp_path):
    with Image.open(saved_run / "trajectory_hyperelliptic.png") as im:
        small = im.size
    assert cli.main(["plot", str(saved_run / "result.npz"), "--out", str(tmp_path), "--dpi", "80"]) == 0
    with Image.open(tmp_path / "trajectory_hyperelliptic.png") as im:
        large = im.size
    assert large[0] == pytest.approx(2 * small[0], rel=0.1)   # bbox "tight": about proportional to the dpi
    for fmt, magic in (("pdf", b"%PDF"), ("svg", b"<?xml")):
        assert cli.main(["plot", str(saved_run / "result.npz"), "--out", str(tmp_path), "--format", fmt]) == 0
        assert (tmp_path / f"trajectory_hyperelliptic.{fmt}").read_bytes().startswith(magic)
        assert (tmp_path / f"time_series_hyperelliptic.{fmt}").read_bytes().startswith(magic)
    with pytest.raises(SystemExit):
        cli.build_parser().parse_args(["plot", "x.npz", "--format", "jpg"])
    with pytest.raises(ValueError, match="dpi: expected 20 ... 1200"):
        with plotting.figure_dpi(5):
            pass


def test_robots_and_supports_are_drawn():
    sc = load_scenario("doorway")
    poses = sc.preplanned().object_poses
    fig, ax = plt.subplots()
    plotting.plot_trajectory(ax, sc, poses, method="none", title="t", footprints=5)
    discs = [p for p in ax.patches if isinstance(p, Circle) and p.get_radius() == pytest.approx(sc.robots["radius"])]
    assert len(discs) == 2 * 5
    centres = np.array([d.center for d in discs])
    s1, s2 = sc.supports
    first = poses[0]
    want = [first[:2] + s * np.array([np.cos(first[2]), np.sin(first[2])]) for s in (s1, s2)]
    for w in want:  # the discs sit on the supports
        assert np.min(np.linalg.norm(centres - w, axis=1)) < 1e-9
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "robot 1" in labels and "robot 2" in labels and "supports" in labels
    plt.close(fig)


def test_a_small_map_is_drawn_whole(tmp_path):
    # a 6 m x 3 m map, free but for one occupied cell in its far corner, 4.8 m from the path's end
    cells = np.full((60, 120), 254, dtype=np.uint8)
    cells[0:2, 118:120] = 0  # image rows run top-down: the top-right corner, x ≈ 5.95 m, y ≈ 2.95 m
    (tmp_path / "m.pgm").write_bytes(b"P5\n120 60\n255\n" + cells.tobytes())
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    raw = {"format": "hyperspring-scenario/1", "name": "small",
           "workspace": {"lower": [0.0, 0.0], "upper": [6.0, 3.0], "walls": False},
           "obstacles": {"maps": [{"file": "m.yaml"}]},
           "object": {"length": 0.6, "width": 0.2}, "supports": {"robot_distance": 0.4}, "robots": {"radius": 0.08},
           "start": [0.6, 1.5, 0.0], "goal": [1.2, 1.5, 0.0], "path": {"points": 10, "waypoints": []}}
    sc = parse_scenario(raw, source="small.yaml", base_dir=tmp_path)
    (x0, x1), (y0, y1) = plotting.view_limits(sc, sc.preplanned().object_poses)
    assert x0 <= 0.0 and x1 >= 6.0 and y0 <= 0.0 and y1 >= 3.0  # the whole workspace, the occupied cell in it


def test_plot_result_draws_an_optimiser_result(tmp_path):
    potential = hs.HyperellipticPotential(2.0, 0.5, robot_distance=1.5)
    P = np.c_[np.linspace(0.0, 8.0, 30), np.zeros(30)]
    door = [hs.make_box((4.0, -1.575), 0.2, 2.85), hs.make_box((4.0, 1.875), 0.2, 2.25)]
    points = np.array([[4.0, y] for y in np.arange(-3.0, 3.0, 0.02) if abs(y - 0.3) > 0.45])
    result = hs.SpringPathOptimizer(potential).optimize(P, np.zeros(30), points)
    out = hs.plot_result(result, hs.Obstacles(polygons=door, points=points), tmp_path / "r.svg",
                         potential=potential, robot_radius=0.2, preplanned=P)
    assert out == tmp_path / "r.svg" and out.read_bytes().startswith(b"<?xml")
    fig, ax = plt.subplots()
    assert hs.plot_result(result, points, ax=ax) is None       # points alone, into the caller's axes
    assert "object between the supports" in [t.get_text() for t in ax.get_legend().get_texts()]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert x0 < 0.0 and x1 > 8.0 and y0 < -3.0 and y1 > 3.0  # nothing cut: path and every point in view
    plt.close(fig)
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        hs.plot_result(result, np.zeros(3))


def test_examples_are_listed_copied_and_run_on_their_own(tmp_path, capsys):
    assert cli.main(["examples"]) == 0
    listing = capsys.readouterr().out
    assert "doorway.py" in listing and "simulate_doorway.py" in listing and "doorway.cpp" in listing
    assert cli.main(["examples", "copy", "doorway.py", "simulate_doorway.py", str(tmp_path)]) == 0
    assert cli.main(["examples", "copy", "nope.py", str(tmp_path)]) == cli.EXIT_USAGE
    (tmp_path / "doorway.py").write_text("changed")
    assert cli.main(["examples", "copy", "doorway.py", str(tmp_path)]) == cli.EXIT_USAGE   # no silent overwrite
    assert cli.main(["examples", "copy", "doorway.py", str(tmp_path), "--force"]) == 0
    for name, args in (("doorway.py", ["--plot", "door.png"]), ("simulate_doorway.py", [])):
        proc = subprocess.run([sys.executable, str(tmp_path / name), *args], cwd=tmp_path, capture_output=True,
                              text=True, timeout=300)
        assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (tmp_path / "door.png").stat().st_size > 0
