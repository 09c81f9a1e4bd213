"""``hyperspring ros launch SCENARIO``: the planner, the simulator and the controller as three
processes over DDS on simulated time (localhost-only discovery, a domain id of their own),
every topic recorded to an MCAP bag, and the run's outcome and metrics as ``hyperspring run``
reports them (the simulator node writes the result)."""
from __future__ import annotations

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


def launch(scenario: str, method: str, out: Path, *, bag: Optional[str], domain_id: Optional[int] = None,
           timeout: float = 300.0, quick: bool = False, step_timeout: float = 2.0) -> Dict[str, Any]:
    """Runs the three nodes until the simulator finishes (or ``timeout`` wall seconds pass).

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
    result = out / "result.npz"
    result.unlink(missing_ok=True)
    common = [scenario, "--domain-id", str(dom)] + (["--quick"] if quick else [])
    chosen = ["--method", method]
    life = f"{timeout + 15.0:g}"
    recorder = node = None
    live.apply_discovery(dom)
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    # the command line's Ctrl-C handler stays the only one (rclpy's would shut the context down first,
    # the loop would then report a node that stopped)
    rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
    procs: List["subprocess.Popen[bytes]"] = []
    t0 = time.monotonic()
    try:
        if bag is not None:
            from .recorder import BagRecorder

            Path(bag).parent.mkdir(parents=True, exist_ok=True)
            node = rclpy.create_node("hyperspring_recorder")
            recorder = BagRecorder(node, bag)
        procs = [_spawn(["planner", *common, *chosen, "--duration", life, "--use-sim-time"], env, out / "planner.log"),
                 _spawn(["controller", *common, "--duration", life], env, out / "controller.log"),
                 _spawn(["sim", *common, *chosen, "--duration", f"{timeout:g}", "--result", str(result),
                         "--step-timeout", f"{step_timeout:g}"], env, out / "sim.log")]
        end = t0 + timeout + 30.0
        while procs[2].poll() is None and time.monotonic() < end:
            for name, p in zip(("planner", "controller"), procs):
                if p.poll() is not None:
                    raise RuntimeError(f"the {name} node stopped (exit code {p.returncode}; log {out / (name + '.log')})")
            if node is not None:
                rclpy.spin_once(node, timeout_sec=0.05)
            else:
                time.sleep(0.05)
        if node is not None:  # what is still in flight
            for _ in range(20):
                rclpy.spin_once(node, timeout_sec=0.01)
    finally:
        _stop(procs)
        counts = recorder.close() if recorder is not None else None
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    codes = {n: p.returncode for n, p in zip(("planner", "controller", "sim"), procs)}
    if not result.is_file():
        raise RuntimeError(f"the simulator node wrote no result (exit codes {codes}; logs in {out}/)")
    return {"result": result, "bag": counts, "domain_id": dom, "wall": time.monotonic() - t0, "returncodes": codes}
