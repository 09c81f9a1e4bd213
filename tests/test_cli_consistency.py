"""The command line agrees with itself: one table of the ways its commands used to differ.

Each row runs ``hyperspring.cli.main`` in a fresh working folder, with some optional modules
made unimportable (``sys.modules[name] = None``, as when an extra is not installed), and checks
the exit code and the last line on stderr.
"""
import re
import sys
from pathlib import Path

import pytest

from hyperspring import cli

ROOT = Path(__file__).resolve().parent.parent
EVAL = ("pandas", "pyarrow", "dask", "distributed")
TUNE = ("optuna", "sqlalchemy", "dask", "distributed")
PLOT = ("matplotlib", "PIL")
ROS = ("mcap", "mcap_ros2")


def _hint(extra):
    return rf"pip install 'hyperspring\[{extra}\]'$"


# (id, argv, modules hidden, exit code, regex the last stderr line must match)
CASES = [
    ("evaluate without eval", ["evaluate", "doorway", "--n", "1"], EVAL, 2,
     r"^hyperspring: error: hyperspring evaluate needs pandas, which is not installed: " + _hint("eval")),
    ("report without eval", ["report", "somewhere"], EVAL, 2, r"hyperspring report needs pandas.*" + _hint("eval")),
    ("tune without tune", ["tune", "doorway", "--trials", "1", "--out", "t"], TUNE, 2,
     r"hyperspring tune needs \w+, which is not installed: " + _hint("tune")),
    ("plot without plot", ["plot", "r/result.npz"], PLOT, 2, r"hyperspring plot draws figures.*" + _hint("plot")),
    ("run --gif without plot", ["run", "doorway", "--quick", "--gif"], PLOT, 2, _hint("plot")),
    ("run --bag without ros", ["run", "doorway", "--quick", "--bag", "b.mcap"], ROS, 2,
     r"--bag needs mcap and mcap-ros2-support, which are not installed: " + _hint("ros")),
    # shipped names work the same in every command: `tune families/doorway` reaches the study (the
    # tune extra is hidden, so it stops there with the hint instead of "does not exist")
    ("tune families/doorway", ["tune", "families/doorway", "--trials", "1", "--out", "t"], TUNE, 2, _hint("tune")),
    ("evaluate families/doorway", ["evaluate", "families/doorway", "--n", "1"], EVAL, 2, _hint("eval")),
    ("run doorwy", ["run", "doorwy"], (), 2, r"did you mean 'doorway'\?"),
    ("optimize doorwy", ["optimize", "doorwy"], (), 2, r"did you mean 'doorway'\?"),
    ("evaluate doorwy", ["evaluate", "doorwy"], (), 2, r"did you mean 'doorway'"),
    ("tune slalon", ["tune", "slalon", "--out", "t"], (), 2, r"did you mean 'slalom'"),
    ("run a family", ["run", "families/doorway"], (), 2,
     r"is a scene family \(hyperspring-family/1\), not a scenario; run its scenes with `hyperspring evaluate "
     r"families/doorway`"),
    ("optimize a family", ["optimize", "families/map"], (), 2, r"is a scene family.*hyperspring evaluate"),
    ("evaluate a scenario file", ["evaluate", str(ROOT / "scenarios" / "depot.yaml")], EVAL, 2,
     r"is a scenario \(hyperspring-scenario/1\), not a scene family; run it with `hyperspring run"),
]


def _run(argv, hidden, monkeypatch, capsys, tmp_path):
    monkeypatch.chdir(tmp_path)
    for name in hidden:
        monkeypatch.setitem(sys.modules, name, None)
    rc = cli.main(argv)
    return rc, capsys.readouterr()


@pytest.mark.parametrize("argv, hidden, code, last", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_cli_agrees_with_itself(argv, hidden, code, last, monkeypatch, capsys, tmp_path):
    rc, out = _run(argv, hidden, monkeypatch, capsys, tmp_path)
    lines = out.err.strip().splitlines()
    assert rc == code, out.err
    assert "Traceback" not in out.err
    assert lines and re.search(last, lines[-1]), lines[-1:]


def test_evaluate_has_a_default_out_named_by_family_and_mode(monkeypatch, capsys, tmp_path):
    rc, out = _run(["evaluate", "families/doorway", "--mode", "closed_loop", "--n", "1"], EVAL, monkeypatch, capsys,
                   tmp_path)
    assert rc == 2 and "-> out/eval/doorway-closed_loop/" in out.err
    args = cli.build_parser().parse_args(["evaluate", "doorway"])
    assert args.out is None  # filled in by the command from the family and mode, not required


def test_optimize_folders_are_named_by_method_and_a_rerun_says_it_replaces(monkeypatch, capsys, tmp_path):
    for method in ("hyperelliptic", "baseline"):
        rc, _ = _run(["optimize", "doorway", "--method", method], PLOT, monkeypatch, capsys, tmp_path)
        assert rc in (0, 1)
    assert (tmp_path / "out" / "doorway-optimize-hyperelliptic" / "certificate.json").is_file()
    assert (tmp_path / "out" / "doorway-optimize-baseline" / "certificate.json").is_file()
    rc, out = _run(["optimize", "doorway", "--method", "baseline"], PLOT, monkeypatch, capsys, tmp_path)
    assert "holds an earlier run's results (certificate.json); this run replaces them" in out.err


def test_run_progress_has_no_empty_wall_times_and_says_when_drawing(monkeypatch, capsys, tmp_path):
    pytest.importorskip("matplotlib", reason="the figures' progress needs the plot extra")
    rc, out = _run(["run", "doorway", "--quick", "--gif", "--gif-size", "120", "--out", "r"], (), monkeypatch,
                   capsys, tmp_path)
    assert rc in (0, 1, 3), out.err
    assert "0.0 s wall" not in out.err and "~0.0 s expected" not in out.err
    assert "drawing the figures ..." in out.err
    assert re.search(r"rendering the animated GIF \(60 frames, 120 px", out.err)
    assert (tmp_path / "r" / "run_hyperelliptic.gif").is_file()


def test_bag_without_the_scan_topic_lists_the_bags_topics(monkeypatch, capsys, tmp_path):
    pytest.importorskip("mcap", reason="ROS 2 bags need the ros extra")
    rc, _ = _run(["run", "doorway", "--quick", "--bag", "run.mcap", "--out", "r"], PLOT, monkeypatch, capsys,
                 tmp_path)
    assert (tmp_path / "run.mcap").is_file()
    rc, out = _run(["optimize", "doorway", "--bag", "run.mcap", "--scan-topic", "/scan", "--path-topic", "/plan"],
                   PLOT, monkeypatch, capsys, tmp_path)
    assert rc == 2
    last = out.err.strip().splitlines()[-1]
    assert "no messages on scan topic '/scan'" in last
    assert re.search(r"the bag's topics: .*/robot1/scan \(sensor_msgs/msg/LaserScan, \d+ messages\)", last)
