"""``hyperspring ros launch SCENARIO``: the planner, the simulator and the controller as three
processes over DDS on simulated time (localhost-only discovery, a domain id of their own),
every topic recorded to an MCAP bag, and the run's outcome and metrics as ``hyperspring run``
reports them (the simulator node writes the result)."""
from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Optional

from ..interrupts import track
from . import live

__all__ = ["launch"]


def _spawn(args: List[str], env: Dict[str, str], log: Path) -> "subprocess.Popen[bytes]":
    f = open(log, "wb")
    try:
        return track(subprocess.Popen([sys.executable, "-m", "hyperspring", "ros", *args], env=env, stdout=f,
                                      stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL))  # killed on Ctrl-C's exit
    finally:
        f.close()


def _stop(procs: List["subprocess.Popen[bytes]"], grace: float = 5.0) -> None:
    """SIGINT, then (after ``grace`` s) SIGKILL, to each process still running; waits for all."""
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    end = time.monotonic() + grace
    for p in procs:
        try:
            p.wait(timeout=max(0.1, end - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait(timeout=5.0)


def _check_running(procs: Dict[str, "subprocess.Popen[bytes]"], out: Path) -> None:
    for name, p in procs.items():
        if name != "sim" and p.poll() is not None:
            raise RuntimeError(f"the {name} node stopped (exit code {p.returncode}; log {out / (name + '.log')})")


def launch(scenario: str, method: str, out: Path, *, bag: Optional[str], domain_id: Optional[int] = None,
           timeout: float = 300.0, quick: bool = False, step_timeout: float = 2.0, poses: str = "odom",
           startup: float = 30.0) -> Dict[str, Any]:
    """Runs the three nodes (and the recorder, when ``bag`` is given) until the simulator finishes
    (or ``timeout`` wall seconds pass).

    The recorder is a process of its own (``hyperspring ros record``); the simulator waits until
    it is matched to every topic before it publishes anything, and the recorder is stopped last
    (after the simulator's last messages were acknowledged) and drains what is in flight.
    Returns ``{"result": path of result.npz, "bag": counts per topic or None, "domain_id",
    "wall": seconds, "returncodes": per node}``; raises RuntimeError when the simulator wrote no result.
    """
    if not (timeout > 0 and math.isfinite(timeout)):
        raise ValueError(f"--timeout must be a finite number of seconds > 0, got {timeout!r}")
    if bag is not None and Path(bag).suffix != ".mcap":
        raise ValueError(f"--bag {bag!r} must end in .mcap")
    live.require_rclpy()
    dom = live.pick_domain_id() if domain_id is None else domain_id
    env = live.discovery_environment(dom)
    out.mkdir(parents=True, exist_ok=True)
    result, counts_file = out / "result.npz", out / "bag_counts.json"
    result.unlink(missing_ok=True)
    counts_file.unlink(missing_ok=True)
    common = [scenario, "--domain-id", str(dom)] + (["--quick"] if quick else [])
    chosen = ["--method", method]
    life = f"{timeout + 15.0:g}"
    procs: Dict[str, "subprocess.Popen[bytes]"] = {}
    t0 = time.monotonic()
    try:
        if bag is not None:
            Path(bag).parent.mkdir(parents=True, exist_ok=True)
            procs["recorder"] = _spawn(["record", bag, "--domain-id", str(dom), "--duration", life, "--counts",
                                        str(counts_file)], env, out / "recorder.log")
        procs["planner"] = _spawn(["planner", *common, *chosen, "--duration", life, "--use-sim-time", "--poses",
                                   poses], env, out / "planner.log")
        procs["controller"] = _spawn(["controller", *common, "--duration", life, "--lockstep"], env,
                                     out / "controller.log")
        procs["sim"] = _spawn(["sim", *common, *chosen, "--duration", f"{timeout:g}", "--result", str(result),
                               "--step-timeout", f"{step_timeout:g}", "--startup", f"{startup:g}"]
                              + (["--wait-recorder"] if bag else []), env,
                              out / "sim.log")
        end = t0 + timeout + 30.0
        while procs["sim"].poll() is None and time.monotonic() < end:
            _check_running(procs, out)
            time.sleep(0.05)
    finally:
        _stop([p for n, p in procs.items() if n != "recorder"])
        if "recorder" in procs:  # last: it drains what is still in flight
            _stop([procs["recorder"]], grace=15.0)
    codes = {n: p.returncode for n, p in procs.items()}
    if not result.is_file():
        raise RuntimeError(f"the simulator node wrote no result (exit codes {codes}; logs in {out}/)")
    counts = None
    if bag is not None:
        if not counts_file.is_file():
            raise RuntimeError(f"the recorder wrote no bag (exit code {codes.get('recorder')}; log {out}/recorder.log)")
        counts = json.loads(counts_file.read_text())
    return {"result": result, "bag": counts, "domain_id": dom, "wall": time.monotonic() - t0, "returncodes": codes}
