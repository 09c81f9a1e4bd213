"""Ctrl-C at any moment of every command: exit 130 within a second, one line, no traceback.

Each long command (``run``, ``optimize``, ``evaluate``, ``tune``, ``plot``, ``ros launch``) is
started and sent SIGINT after several delays -- from the first moment hyperspring's code runs,
through the imports (the compiled module, NumPy, matplotlib, Dask, rclpy), to the middle of the
work -- alternately to the process alone and to its whole process group (as a terminal does).
The delays count from the moment the process catches SIGTERM (``SigCgt`` in /proc/PID/status):
``hyperspring.interrupts.install_early``, the package's first statement, installs that handler;
before it, Python's own start-up (the site module, runpy) runs no hyperspring code and is
Python's business (docs/reliability.md). Every sample that was still running when
the signal came must end with exit status 130 within 1.5 s (1 s promised; slack for the shared
machine), print exactly one ``interrupted`` line -- nothing after it, and before it only the
command's own progress lines (no traceback, error, warning or shutdown message) -- and leave no
process of its group running. docs/reliability.md, "Interrupts".
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, List

import pytest

from hyperspring import interrupts

if not Path("/proc/self/status").is_file():
    pytest.skip("the samples are timed from /proc/PID/status (Linux)", allow_module_level=True)

ROOT = Path(__file__).resolve().parents[1]
CI = str(ROOT / "scenarios" / "families" / "ci_small.yaml")
DELAYS = (0.0, 0.1, 0.4, 1.0, 2.0, 3.5)
LIMIT = 1.5  # seconds from the signal to the exit (1 s promised)

#: what, in a line printed before the ``interrupted`` one, means the signal made it (not the
#: command's own progress lines): a traceback, an error or warning, a Dask or Python shutdown message
NOISE = re.compile(r"Traceback|Error|Exception|Warning|KeyboardInterrupt|^\s+File \"|distributed\.|Fatal|"
                   r"Killed|Aborted|interrupted")


def _argv(command: str, out: Path, result: Path) -> List[str]:
    args: Dict[str, List[str]] = {
        "run": ["run", "doorway", "--out", str(out)],
        "optimize": ["optimize", "doorway", "--spacing", "0.002", "--out", str(out)],
        "evaluate": ["evaluate", CI, "--n", "200", "--workers", "2", "--chunk-size", "1", "--out", str(out),
                     "--no-progress"],
        "tune": ["tune", CI, "--method", "baseline", "--trials", "200", "--n-train", "4", "--n-test", "2",
                 "--workers", "2", "--out", str(out), "--no-progress"],
        "plot": ["plot", str(result), "--gif", "--out", str(out)],
        "ros launch": ["ros", "launch", "doorway", "--quick", "--out", str(out)],
    }
    return [sys.executable, "-m", "hyperspring", *args[command]]


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _catches_sigterm(pid: int) -> bool:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    mask = next((int(ln.split()[1], 16) for ln in status.splitlines() if ln.startswith("SigCgt:")), 0)
    return bool(mask >> (signal.SIGTERM - 1) & 1)


def _sample(argv: List[str], cwd: Path, delay: float, group: bool) -> dict:
    proc = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        end = time.monotonic() + 60.0
        while not _catches_sigterm(proc.pid) and proc.poll() is None and time.monotonic() < end:
            time.sleep(0.002)
        time.sleep(delay)
        if proc.poll() is not None:
            return {"finished": True, "code": proc.returncode, "err": proc.communicate()[1]}
        t0 = time.monotonic()
        if group:
            os.killpg(proc.pid, signal.SIGINT)
        else:
            proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        took = time.monotonic() - t0
        # whatever the command started must be gone too (workers, ROS nodes); a moment to be reaped
        end = time.monotonic() + 3.0
        while _group_alive(proc.pid) and time.monotonic() < end:
            time.sleep(0.05)
        left = _group_alive(proc.pid)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
        if _group_alive(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
    return {"finished": False, "code": proc.returncode, "err": err, "took": took, "left": left}


def _problems(s: dict) -> List[str]:
    lines = [ln for ln in s["err"].splitlines() if ln.strip()]
    found = []
    if s["code"] != 130:
        found.append(f"exit {s['code']}")
    if "Traceback" in s["err"]:
        found.append("a traceback")
    if sum("interrupted" in ln for ln in lines) != 1:
        found.append(f"{sum('interrupted' in ln for ln in lines)} 'interrupted' lines")
    at = next((k for k, ln in enumerate(lines) if "interrupted" in ln), len(lines))
    extra = [ln for ln in lines[:at] if NOISE.search(ln)] + lines[at + 1:]  # nothing after the one line
    if extra:
        found.append(f"{len(extra)} lines besides the one: {extra[:4]}")
    if s["took"] > LIMIT:
        found.append(f"{s['took']:.2f} s to exit")
    if s["left"]:
        found.append("processes of its group still running")
    return found


@pytest.fixture(scope="module")
def result(tmp_path_factory) -> Path:
    """A saved result for ``plot`` (a quick run of the doorway)."""
    out = tmp_path_factory.mktemp("result")
    subprocess.run([sys.executable, "-m", "hyperspring", "run", "doorway", "--quick", "--out", str(out)],
                   check=False, capture_output=True, timeout=600)
    path = out / "result.npz"
    assert path.is_file()
    return path


def _needs(command: str) -> None:
    if command in ("evaluate", "tune"):
        pytest.importorskip("dask.distributed", reason="evaluate and tune run on Dask (requirements-dev.txt)")
    if command == "tune":
        pytest.importorskip("optuna", reason="hyperspring tune needs optuna (requirements-dev.txt)")
    if command == "ros launch":
        pytest.importorskip("rclpy", reason="ros launch needs the ros2 extra (pip install 'hyperspring[ros2]')")


@pytest.mark.parametrize("command", ["run", "optimize", "evaluate", "tune", "plot", "ros launch"])
def test_ctrl_c_at_several_moments_exits_130_at_once_with_one_line(command, tmp_path, result):
    _needs(command)
    report, interrupted = [], 0
    for k, delay in enumerate(DELAYS):
        group = k % 2 == 0
        s = _sample(_argv(command, tmp_path / f"o{k}", result), tmp_path, delay, group)
        where = f"{'group' if group else 'process'} SIGINT at {delay:.2f} s"
        if s["finished"]:
            report.append(f"{where}: finished before it (exit {s['code']})")
            continue
        interrupted += 1
        bad = _problems(s)
        if bad:
            report.append(f"{where}: " + "; ".join(bad) + "\n" + "\n".join(s["err"].splitlines()[-12:]))
    assert interrupted >= 3, report  # the samples must reach into the work, not only its start
    assert not [r for r in report if "finished before" not in r], "\n".join(report)


#: samples of the stress variant per command (``HYPERSPRING_INTERRUPT_SAMPLES`` raises it for a long run)
STRESS = int(os.environ.get("HYPERSPRING_INTERRUPT_SAMPLES", "0")) or None


@pytest.mark.parametrize("command, samples, lo, hi", [("run", 10, 0.1, 1.0), ("tune", 6, 0.5, 3.0)])
def test_ctrl_c_to_the_group_at_many_moments(command, samples, lo, hi, tmp_path, result):
    """The stress variant: group SIGINT (as a terminal sends it) at evenly spread moments in [lo, hi].

    Each moment is a fresh process, so the signal lands in a different place each time: an import
    (``import logging`` inside matplotlib's, an extension module's initialisation), the physics,
    a Dask worker process still importing Dask. Before the fixes these gave, once in tens of runs,
    ``Fatal Python error: PyThreadState_Get`` with exit -6 (``run``: the interpreter's finalisation
    after an interrupt that an import had turned into an ImportError), a handler that itself failed
    on a half-imported ``logging`` (no watchdog, the command went on), and a worker's traceback
    (``tune``: the worker took the group's SIGINT while importing ``distributed``).
    """
    _needs(command)
    samples = STRESS or samples
    report, interrupted = [], 0
    for k in range(samples):
        delay = lo + (hi - lo) * k / max(1, samples - 1)
        s = _sample(_argv(command, tmp_path / f"o{k}", result), tmp_path, delay, True)
        if s["finished"]:
            continue
        interrupted += 1
        bad = _problems(s)
        if bad:
            report.append(f"group SIGINT at {delay:.2f} s: " + "; ".join(bad) + "\n" + "\n".join(s["err"].splitlines()[-12:]))
    assert interrupted >= samples // 2, f"only {interrupted} of {samples} samples were still running"
    assert not report, "\n".join(report)


def test_threads_started_deaf_block_sigint_and_pass_it_on_to_their_processes():
    """children_start_deaf: a thread started inside has SIGINT blocked, and so has a process it spawns
    (the mask survives exec); the calling thread and threads started afterwards are untouched."""
    from hyperspring.interrupts import children_start_deaf

    def blocked_here(into: list) -> None:
        into.append(signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, []))
        status = subprocess.run([sys.executable, "-c", "print(open('/proc/self/status').read())"],
                                capture_output=True, text=True, check=True).stdout
        mask = next(int(ln.split()[1], 16) for ln in status.splitlines() if ln.startswith("SigBlk:"))
        into.append(bool(mask >> (signal.SIGINT - 1) & 1))

    inside: list = []
    after: list = []
    with children_start_deaf():
        t = __import__("threading").Thread(target=blocked_here, args=(inside,))
        t.start()
        t.join()
        assert signal.SIGINT not in signal.pthread_sigmask(signal.SIG_BLOCK, [])  # this thread still hears it
    t = __import__("threading").Thread(target=blocked_here, args=(after,))
    t.start()
    t.join()
    assert inside == [True, True]
    assert after == [False, False]


def test_a_ctrl_c_turned_into_an_import_error_still_ends_the_command(monkeypatch):
    """An extension module's initialisation turns a KeyboardInterrupt into ImportError ("initialization
    failed"); after Ctrl-C that must not read as "matplotlib is not installed" and let the command go on."""
    import importlib

    from hyperspring import _optional, interrupts

    def broken(name):
        raise ImportError("initialization failed")

    monkeypatch.setattr(importlib, "import_module", broken)
    assert _optional.missing_plot_modules() == ["matplotlib", "Pillow"]  # no Ctrl-C: simply missing
    monkeypatch.setitem(interrupts._state, "hit", True)
    with pytest.raises(KeyboardInterrupt):
        _optional.missing_plot_modules()


HALF_IMPORTED_LOGGING = """
import os, signal, sys, time, types
from hyperspring import interrupts
interrupts.install()
sys.modules["logging"] = types.ModuleType("logging")  # as while ``import logging`` runs its first lines
try:
    os.kill(os.getpid(), signal.SIGINT)
    for _ in range(1000):
        pass
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
time.sleep(20)
print("still running", flush=True)
"""


def test_ctrl_c_while_logging_is_half_imported_raises_keyboard_interrupt_and_ends_in_the_grace():
    """Ctrl-C during ``import logging`` (matplotlib's, the first in ``run``) used to make the handler fail
    with AttributeError (no ``getLogger`` yet) before it started its watchdog: the command went on."""
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-c", HALF_IMPORTED_LOGGING], capture_output=True, text=True, timeout=60)
    took = time.monotonic() - t0
    assert p.stdout.split() == ["KeyboardInterrupt"], p.stdout + p.stderr
    assert p.returncode == 130 and "Traceback" not in p.stderr, p.stderr
    assert took < 15, f"{took:.1f} s: the watchdog did not end it"


INSIDE_AN_EXTENSION_INIT = """
import os, runpy, signal, sys
fired = []

def profile(frame, event, arg):  # Ctrl-C while matplotlib.ft2font's (pybind11) initialisation builds its enums
    if not fired and "matplotlib.ft2font" in sys.modules and frame.f_globals.get("__name__") == "enum":
        fired.append(1)
        sys.setprofile(None)
        os.write(2, b"signal sent inside matplotlib.ft2font's initialisation\\n")
        os.kill(os.getpid(), signal.SIGINT)

sys.argv = ["hyperspring", "run", "doorway", "--out", sys.argv[1]]
import hyperspring._optional as optional
plain = optional.missing_plot_modules

def missing_plot_modules():
    sys.setprofile(profile)
    try:
        return plain()
    finally:
        sys.setprofile(None)

optional.missing_plot_modules = missing_plot_modules
runpy.run_module("hyperspring", run_name="__main__", alter_sys=True)
"""


def test_ctrl_c_inside_an_extension_modules_initialisation_exits_130_without_an_abort(tmp_path):
    """The ``run`` defect seen once in CI, made deterministic: SIGINT while matplotlib's ft2font module
    initialises (``run`` asks whether figures can be drawn). pybind11 turns the KeyboardInterrupt into
    ``ImportError: initialization failed``; the command took that for "matplotlib is not installed" and
    went on, and at the exit the C++ static map of ft2font's half-built module (Python objects) was
    destroyed after the interpreter had finalised: ``Fatal Python error: PyThreadState_Get`` and SIGABRT.
    Now the ImportError after Ctrl-C is the interrupt, and the command line ends with a flushed
    ``os._exit(130)``, which runs no C++ static destructor."""
    pytest.importorskip("matplotlib", reason="the case is an interrupt inside matplotlib's extension module")
    p = subprocess.run([sys.executable, "-c", INSIDE_AN_EXTENSION_INIT, str(tmp_path / "o")], cwd=tmp_path,
                       capture_output=True, text=True, timeout=300)
    if "signal sent inside" not in p.stderr:
        pytest.skip("this matplotlib's ft2font does not call Python's enum module while it initialises")
    lines = [ln for ln in p.stderr.splitlines() if ln.strip() and "signal sent inside" not in ln]
    assert p.returncode == 130, p.stderr
    assert lines == [interrupts.MESSAGE], p.stderr
    assert not (tmp_path / "o" / "result.npz").exists()  # the run did not go on
