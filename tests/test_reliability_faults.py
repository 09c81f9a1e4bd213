"""Reliability: faults of the distributed parts and Ctrl-C at any moment.

* A Dask worker killed (SIGKILL) in the middle of ``evaluate`` loses nothing: its tasks
  run again and the table equals a clean run's. A scheduler that goes away mid-run
  (its cluster closed) ends the call; rerunning it resumes from the finished chunks and
  the table again equals the clean run's.
* A worker killed in the middle of a ``tune`` study: the study finishes with the clean
  run's trials.
* Ctrl-C sent to the whole process group of ``hyperspring evaluate`` / ``tune`` ends it
  within a second (exit 130), with one line on stderr and no traceback; a
  ``KeyboardInterrupt`` that lands in a destructor still ends the command with 130.

All on a LocalCluster on loopback, a few ``ci_small`` scenes. docs/reliability.md.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("dask.distributed", reason="evaluate and tune run on Dask (requirements-dev.txt)")

from hyperspring.evaluation import harness  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CI = ROOT / "scenarios" / "families" / "ci_small.yaml"
N = 6


def _table(out: Path):
    import pandas as pd

    df = pd.read_parquet(out / "results.parquet")
    return df.drop(columns=[c for c in harness.NONDETERMINISTIC if c in df.columns])


@pytest.fixture(scope="module")
def clean(tmp_path_factory):
    out = tmp_path_factory.mktemp("clean")
    harness.evaluate(CI, methods=["none", "hyperelliptic"], n=N, out=out, workers=1, chunk_size=1, progress=False)
    return _table(out)


def _cluster(n=2):
    from dask.distributed import LocalCluster

    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                        host="127.0.0.1", silence_logs=50)


def _when_chunks(out: Path, k: int, action, timeout=300.0) -> threading.Thread:
    def watch():
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if len(list((out / "chunks").glob("chunk_*.parquet"))) >= k if (out / "chunks").is_dir() else False:
                action()
                return
            time.sleep(0.05)

    t = threading.Thread(target=watch, daemon=True)
    t.start()
    return t


def test_worker_killed_mid_evaluate_loses_nothing(tmp_path, clean):
    cluster = _cluster(2)
    killed = []

    def kill_one():
        for nanny in list(cluster.workers.values()):
            pid = nanny.process.pid if getattr(nanny, "process", None) else None
            if pid:
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
                return

    try:
        watcher = _when_chunks(tmp_path, 1, kill_one)
        harness.evaluate(CI, methods=["none", "hyperelliptic"], n=N, out=tmp_path, scheduler=cluster.scheduler_address,
                         chunk_size=1, progress=False)
        watcher.join(1)
    finally:
        cluster.close()
    assert killed, "a worker was killed mid-run"
    assert _table(tmp_path).equals(clean)


def test_scheduler_gone_mid_evaluate_then_resume_equals_clean(tmp_path, clean):
    cluster = _cluster(1)
    _when_chunks(tmp_path, 2, lambda: threading.Thread(target=cluster.close, daemon=True).start())
    with pytest.raises(Exception):  # noqa: B017 -- whichever error Dask gives for its lost scheduler
        harness.evaluate(CI, methods=["none", "hyperelliptic"], n=N, out=tmp_path,
                         scheduler=cluster.scheduler_address, chunk_size=1, progress=False)
    done = len(list((tmp_path / "chunks").glob("chunk_*.parquet")))
    assert 2 <= done < N
    s = harness.evaluate(CI, methods=["none", "hyperelliptic"], n=N, out=tmp_path, workers=1, chunk_size=1,
                         progress=False)
    assert s["scenes_run_this_run"] == N - done
    assert _table(tmp_path).equals(clean)


def _children(pid: int):
    """The process ids whose parent is ``pid`` (Linux /proc)."""
    kids = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(d.name))
    return kids


TUNE = textwrap.dedent("""
    import sys
    from hyperspring.tuning import tune
    s = tune({ci!r}, method="baseline", trials=4, n_train=12, n_test=2, seed=4, out=sys.argv[1], workers=1,
             study="faults", prune_fraction=1.0, progress=False)
""")


def _trials(out: Path):
    import optuna

    study = optuna.load_study(study_name="faults", storage=f"sqlite:///{out / 'study.db'}")
    return sorted((tuple(sorted(t.params.items())), tuple(t.values)) for t in study.trials
                  if t.state == optuna.trial.TrialState.COMPLETE)


def _is_worker(pid: int) -> bool:
    try:
        cmd = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False
    return b"multiprocessing" in cmd and b"resource_tracker" not in cmd


def _running(out: Path) -> bool:
    import sqlite3

    try:
        with sqlite3.connect(f"file:{out / 'study.db'}?mode=ro", uri=True, timeout=0.5) as db:
            return db.execute("select count(*) from trials where state = 'RUNNING'").fetchone()[0] > 0
    except sqlite3.Error:
        return False


def _completed(out: Path) -> int:
    import sqlite3

    try:
        with sqlite3.connect(f"file:{out / 'study.db'}?mode=ro", uri=True, timeout=0.5) as db:
            return db.execute("select count(*) from trials where state = 'COMPLETE'").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_worker_killed_mid_tune_study_keeps_the_clean_result(tmp_path):
    pytest.importorskip("optuna", reason="hyperspring tune needs optuna (requirements-dev.txt)")
    code = TUNE.format(ci=str(CI))
    subprocess.run([sys.executable, "-c", code, str(tmp_path / "clean")], check=True, timeout=600)
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path / "killed")], start_new_session=True)
    killed, seen = False, None
    try:
        deadline = time.monotonic() + 300
        while not killed and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
            workers = [k for k in _children(proc.pid) if _is_worker(k)]
            if not workers or not _running(tmp_path / "killed"):
                continue
            seen = seen or time.monotonic()
            if time.monotonic() - seen > 0.3:  # started, and a trial's scenes are running
                assert _completed(tmp_path / "killed") < 4, "killed in the middle of the study"
                os.kill(workers[0], signal.SIGKILL)
                killed = True
        assert proc.wait(timeout=600) == 0
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert killed
    assert _trials(tmp_path / "killed") == _trials(tmp_path / "clean")


def _interrupt_group(argv, ready, tmp_path, wait=300.0):
    proc = subprocess.Popen(argv, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True, text=True)
    try:
        deadline = time.monotonic() + wait
        while not ready() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert proc.poll() is None, proc.communicate()
        t0 = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C in a terminal: the whole foreground group
        out, err = proc.communicate(timeout=30)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
    return proc.returncode, err, took


@pytest.mark.parametrize("command", ["evaluate", "tune"])
def test_ctrl_c_on_the_process_group_exits_130_at_once_with_one_line(tmp_path, command):
    out = tmp_path / "o"
    if command == "evaluate":
        argv = [sys.executable, "-m", "hyperspring", "evaluate", str(CI), "--n", "400", "--workers", "2",
                "--chunk-size", "1", "--out", str(out), "--no-progress"]

        def ready():
            return (out / "chunks").is_dir() and any((out / "chunks").glob("chunk_*.parquet"))
    else:
        pytest.importorskip("optuna", reason="hyperspring tune needs optuna (requirements-dev.txt)")
        argv = [sys.executable, "-m", "hyperspring", "tune", str(CI), "--method", "baseline", "--trials", "200",
                "--n-train", "4", "--n-test", "2", "--workers", "2", "--out", str(out), "--no-progress"]

        def ready():
            return (out / "study.db").is_file() and (out / "study.db").stat().st_size > 0 and _busy(out)
    code, err, took = _interrupt_group(argv, ready, tmp_path)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 130, err
    assert "Traceback" not in err, err
    assert len([ln for ln in lines if "interrupted" in ln]) == 1 and len(lines) <= 2, err
    assert took < 1.5, f"{took:.2f} s"  # 1 s promised; slack for a loaded machine


def _busy(out: Path) -> bool:
    import sqlite3

    try:
        with sqlite3.connect(f"file:{out / 'study.db'}?mode=ro", uri=True, timeout=0.1) as db:
            return db.execute("select count(*) from trials").fetchone()[0] >= 1
    except sqlite3.Error:
        return False


SWALLOWED = {  # where Python swallows the handler's KeyboardInterrupt ("Exception ignored in ...")
    "destructor": """
        class Held:
            def __del__(self):
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.05)        # the handler's KeyboardInterrupt lands here and is swallowed
        Held()
    """,
    "weakref callback": """
        import weakref
        class Held:
            pass
        def gone(ref):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
        held = Held()
        ref = weakref.ref(held, gone)
        del held
    """,
}


@pytest.mark.parametrize("where", list(SWALLOWED))
def test_ctrl_c_inside_a_destructor_still_exits_130(tmp_path, where):
    script = textwrap.dedent("""
        import os, signal, sys, time
        from hyperspring import interrupts
        interrupts.install()
    """) + textwrap.dedent(SWALLOWED[where]) + textwrap.dedent("""
        print("still running", flush=True)
        time.sleep(20)
        print("finished", flush=True)
    """)
    t0 = time.monotonic()
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
    assert done.returncode == 130, done
    assert "finished" not in done.stdout and "Traceback" not in done.stderr and "Exception ignored" not in done.stderr
    assert done.stderr.count("interrupted") == 1
    assert time.monotonic() - t0 < 10


def _complete_trials(out: Path) -> int:
    import sqlite3

    try:
        with sqlite3.connect(f"file:{out / 'study.db'}?mode=ro", uri=True, timeout=0.1) as db:
            return db.execute("select count(*) from trials where state = 'COMPLETE'").fetchone()[0]
    except sqlite3.Error:
        return 0


@pytest.mark.parametrize("command", ["evaluate", "tune"])
def test_ctrl_c_near_the_end_exits_130_at_once(tmp_path, command):
    """Ctrl-C near the end used to take 4.5-10.6 s: ``tune`` in the held-out wait (every trial done, the
    test split running), ``evaluate`` in its last chunk and ``cluster.close``. Now within 1 s too."""
    out = tmp_path / "o"
    if command == "evaluate":
        argv = [sys.executable, "-m", "hyperspring", "evaluate", str(CI), "--n", str(N), "--workers", "2",
                "--chunk-size", "1", "--out", str(out), "--no-progress"]

        def ready():  # the last chunks running (one per worker): then the table, the summary, the cluster's close
            return (out / "chunks").is_dir() and len(list((out / "chunks").glob("chunk_*.parquet"))) >= N - 2
    else:
        pytest.importorskip("optuna", reason="hyperspring tune needs optuna (requirements-dev.txt)")
        argv = [sys.executable, "-m", "hyperspring", "tune", str(CI), "--method", "baseline", "--trials", "2",
                "--n-train", "2", "--n-test", "6", "--workers", "2", "--out", str(out), "--no-progress"]

        def ready():  # every trial complete: the held-out split is being evaluated
            return _complete_trials(out) >= 2
    code, err, took = _interrupt_group(argv, ready, tmp_path)
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == 130, err
    assert "Traceback" not in err, err
    assert len([ln for ln in lines if "interrupted" in ln]) == 1 and len(lines) <= 2, err
    assert took < 1.5, f"{took:.2f} s"  # 1 s promised; slack for a loaded machine
