"""Reliability: writes are atomic, a truncated file is named (exit 2), a damaged bag is an
error, and a resumed evaluation trusts a chunk only when its recorded settings match.
docs/reliability.md."""
from __future__ import annotations

import errno
import json
import os
import re
from pathlib import Path

import numpy as np
import pytest

from hyperspring import cli, safe_io
from hyperspring.evaluation import harness

ROOT = Path(__file__).resolve().parents[1]


# ---- atomic writes ---------------------------------------------------------------------------------
def test_atomic_write_keeps_the_old_file_when_the_write_fails(tmp_path):
    target = tmp_path / "summary.json"
    safe_io.atomic_write_text(target, '{"old": true}')

    with pytest.raises(OSError, match="summary.json: cannot be written"):
        with safe_io.atomic_path(target) as tmp:
            tmp.write_text('{"new": tr')
            raise OSError(errno.ENOSPC, "No space left on device")
    assert json.loads(target.read_text()) == {"old": True}
    assert [p.name for p in tmp_path.iterdir()] == ["summary.json"]  # no temporary file left


def test_atomic_write_leaves_nothing_on_interrupt(tmp_path):
    target = tmp_path / "result.npz"
    with pytest.raises(KeyboardInterrupt):
        with safe_io.atomic_path(target) as tmp:
            np.savez(tmp, a=np.arange(3))
            raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []


def test_save_result_is_atomic(tmp_path, monkeypatch):
    from hyperspring import runs

    def full_disk(path, **data):
        Path(path).write_bytes(b"PK\x03\x04 truncated")
        raise OSError(errno.ENOSPC, "No space left on device")

    from hyperspring import saved

    defaults = {f["name"]: f["default"] for f in saved.declared("SimulationResult")}
    res = runs.SavedResult(meta={"method": "none"}, **defaults)   # every declared field at its default
    monkeypatch.setattr(np, "savez_compressed", full_disk)
    with pytest.raises(OSError, match="result.npz: cannot be written"):
        runs.save_result(tmp_path / "result.npz", res)
    assert list(tmp_path.iterdir()) == []


def test_plot_of_a_truncated_result_names_it_and_exits_2(tmp_path, capsys):
    bad = tmp_path / "result.npz"
    np.savez(bad, a=np.arange(1000))
    bad.write_bytes(bad.read_bytes()[:200])
    assert cli.main(["plot", str(bad)]) == cli.EXIT_USAGE
    err = capsys.readouterr().err
    assert str(bad) in err and "Traceback" not in err


# ---- evaluation resume -------------------------------------------------------------------------------
def _config(seed=1, methods=("none",), mode="optimize", raw=None):
    return {"family": "f", "family_file_raw": raw or {"name": "f"}, "methods": list(methods), "seed": seed,
            "mode": mode}


def test_truncated_run_json_is_named(tmp_path):
    (tmp_path / "run.json").write_text('{"family": "f", "meth')
    with pytest.raises(ValueError, match=r"run\.json: not a complete run file"):
        harness._check_run(tmp_path, _config())


@pytest.mark.parametrize("change,key", [({"seed": 2}, "seed"), ({"methods": ("baseline",)}, "methods"),
                                        ({"mode": "closed_loop"}, "mode"),
                                        ({"raw": {"name": "f", "scene": 1}}, "family_hash")])
def test_a_chunk_from_other_settings_is_not_trusted(tmp_path, change, key):
    rows = [{"family": "f", "mode": "optimize", "scene": 0, "method": "none", "seed": 1, "success": True}]
    harness._write_chunk(tmp_path, [0], rows, harness.chunk_settings(_config()))
    assert harness._done_scenes(tmp_path, harness.chunk_settings(_config())) == {0}
    other = harness.chunk_settings(_config(**change))
    with pytest.raises(ValueError, match=rf"chunk_0000000_0000000\.parquet: was computed with other settings: {key}"):
        harness._done_scenes(tmp_path, other)


def test_a_chunk_from_another_code_version_is_not_trusted(tmp_path, monkeypatch):
    rows = [{"family": "f", "mode": "optimize", "scene": 0, "method": "none", "seed": 1, "success": True}]
    harness._write_chunk(tmp_path, [0], rows, harness.chunk_settings(_config()))
    from hyperspring import _core

    monkeypatch.setattr(_core, "__version__", "0.0.0-other")
    with pytest.raises(ValueError, match="version"):
        harness._done_scenes(tmp_path, harness.chunk_settings(_config()))


def test_a_chunk_without_settings_is_not_trusted(tmp_path):
    import pandas as pd

    (tmp_path / "chunks").mkdir()
    pd.DataFrame([{"scene": 0}]).to_parquet(tmp_path / "chunks" / "chunk_0000000_0000000.parquet")
    with pytest.raises(ValueError, match="records no settings"):
        harness._done_scenes(tmp_path, harness.chunk_settings(_config()))


def test_evaluate_with_another_seed_after_deleting_run_json_refuses_the_old_chunks(tmp_path):
    fam = ROOT / "scenarios" / "families" / "ci_small.yaml"
    out = tmp_path / "ev"
    harness.evaluate(fam, methods=["none"], n=2, out=out, workers=1, progress=False)
    (out / "run.json").unlink()
    with pytest.raises(ValueError, match=r"seed '\d+' \(this run: '12345'\)"):
        harness.evaluate(fam, methods=["none"], n=2, seed=12345, out=out, workers=1, progress=False)


# ---- bags ----------------------------------------------------------------------------------------------
def test_a_damaged_bag_chunk_is_an_error_naming_the_file(tmp_path):
    pytest.importorskip("mcap_ros2.writer", reason="ROS bags need the mcap packages (hyperspring[ros])")
    from mcap.writer import CompressionType
    from mcap_ros2.writer import Writer

    from hyperspring.ros import read_path
    from hyperspring.ros.bag import quaternion, stamp
    from hyperspring.ros.bag_read import BagError
    from hyperspring.ros.msgdefs import schema_text

    bag = tmp_path / "plan.mcap"
    with open(bag, "wb") as f:
        w = Writer(f, compression=CompressionType.NONE)
        s = w.register_msgdef("nav_msgs/msg/Path", schema_text("nav_msgs/msg/Path"))
        hdr = {"stamp": stamp(0.0), "frame_id": "map"}
        poses = [{"header": hdr, "pose": {"position": {"x": 6.0 * k, "y": 1.25, "z": 0.0},
                                          "orientation": quaternion(0.0)}} for k in range(3)]
        w.write_message("/plan", s, {"header": hdr, "poses": poses}, log_time=0)
        w.finish()
    good, _ = read_path(bag, "/plan")
    assert good[1, 0] == 6.0
    data = bytearray(bag.read_bytes())
    at = data.find(np.float64(6.0).tobytes())
    assert at > 0
    data[at:at + 8] = np.float64(60.0).tobytes()
    bag.write_bytes(bytes(data))
    with pytest.raises(BagError, match=str(bag)):
        read_path(bag, "/plan")


def test_regular_file_problem_names_the_kind(tmp_path):
    fifo = tmp_path / "f"
    os.mkfifo(fifo)
    assert "FIFO" in safe_io.regular_file_problem(fifo)
    assert "device" in safe_io.regular_file_problem("/dev/zero")
    assert safe_io.regular_file_problem(tmp_path / "missing") == "does not exist"
    with pytest.raises(ValueError, match="not a regular file"):
        safe_io.read_text("/dev/zero")


def test_tune_with_unwritable_storage_names_it_and_exits_2(tmp_path, capsys):
    pytest.importorskip("optuna", reason="hyperspring tune needs optuna (requirements-dev.txt)")
    storage = f"sqlite:///{tmp_path}/no/such/folder/study.db"  # sqlite cannot create the file (as on a read-only disk)
    rc = cli.main(["tune", str(ROOT / "scenarios" / "families" / "ci_small.yaml"), "--method", "baseline",
                   "--trials", "1", "--n-train", "2", "--n-test", "1", "--storage", storage,
                   "--out", str(tmp_path / "o"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == cli.EXIT_USAGE, err
    assert f"study storage {storage}: cannot be read or written" in err and "Traceback" not in err


#: writes that need no rename: into a folder the writer has just created for itself (a scratch
#: copy of a result's embedded files, a ROS package's build folder) or a log it appends to
SCRATCH_WRITES = {("result_files.py", "target.write_bytes(content)"), ("result_files.py", "path.write_text(scenario_text)"),
                  ("ros/tf2_build.py", '(src / name).write_text(text)'), ("ros/tf2_build.py", 'log.write_text("")'),
                  ("ros/tf2_build.py", 'with open(log, "ab") as f:'), ("ros/launch.py", 'f = open(log, "wb")')}
DIRECT_WRITE = re.compile(r"\.write_text\(|\.write_bytes\(|\.savefig\(|np\.savez|np\.savetxt\(|\.to_parquet\(|\.to_csv\(|"
                          r"open\([^)]*['\"][wa]b?['\"]")
#: a write counts as atomic when the lines around it name a temporary file that is then renamed
ATOMIC_HINT = re.compile(r"atomic_path|tmp|NamedTemporaryFile")


def test_every_write_of_the_package_goes_through_a_temporary_file_and_a_rename():
    """A result, summary, metrics file, figure or table appears complete or not at all: each write in
    python/hyperspring/ is to a temporary name (safe_io.atomic_path, save_figure, atomic_write_*) or
    into a scratch folder of its own. (ros launch's metrics.json, optimize's path.csv and the report
    and tuning figures used to be written in place.)"""
    pkg = ROOT / "python" / "hyperspring"
    offenders = []
    for f in sorted(pkg.rglob("*.py")):
        if f.name == "safe_io.py":
            continue
        lines = f.read_text().splitlines()
        for k, line in enumerate(lines):
            code = line.split("#")[0]
            if not DIRECT_WRITE.search(code):
                continue
            rel = f.relative_to(pkg).as_posix()
            if (rel, code.strip()) in SCRATCH_WRITES or ATOMIC_HINT.search("\n".join(lines[max(0, k - 3):k + 2])):
                continue
            offenders.append(f"{rel}:{k + 1}: {line.strip()}")
    assert not offenders, "written in place (no temporary file + rename):\n" + "\n".join(offenders)


def test_save_figure_writes_beside_and_renames(tmp_path):
    written = []

    class Fig:
        def savefig(self, path, **kw):
            written.append((Path(path), kw))
            Path(path).write_bytes(b"\x89PNG fake")

    out = safe_io.save_figure(Fig(), tmp_path / "history.png", dpi=100)
    assert out == tmp_path / "history.png" and out.read_bytes() == b"\x89PNG fake"
    (tmp, kw), = written
    assert tmp.parent == tmp_path and tmp.name != "history.png" and tmp.suffix == ".png" and kw == {"dpi": 100}
    assert [p.name for p in tmp_path.iterdir()] == ["history.png"]
