"""Running scenarios, and saving / loading their results.

:func:`run_scenario` drives the closed-loop ``Simulator`` of a scenario step by
step (progress on stderr, laser scans kept for the animation), :func:`save_result`
writes a ``SimulationResult`` to an ``.npz`` (NumPy arrays only, no pickles) and
:func:`load_result` reads it back as a :class:`SavedResult` with the same
attribute names, so the plotting functions take either. :func:`metrics` is the
summary written to metrics.json. SI units: metres, radians, seconds.
"""
from __future__ import annotations

import json
import sys
import time as _time
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Dict, List, Optional, TextIO, Union

import numpy as np

from .scenario import Scenario, load_scenario

PathLike = Union[str, Path]

SERIES = ("t", "object_true", "object_believed", "object_reference", "robot1_true", "robot2_true",
          "robot1_believed", "robot2_believed", "clearance", "robot_clearance", "formation_error", "joint_force")
SUMMARY = ("reached_goal", "collided", "object_collided", "robot_collided", "dropped", "timed_out", "stopped",
           "time", "path_length", "min_clearance", "min_robot_clearance", "max_formation_error", "max_joint_force",
           "goal_position_error", "goal_heading_error", "preplanned_clearance_prior", "preplanned_clearance_true",
           "replans", "wall_time", "optimizer_wall_time")

__all__ = ["SERIES", "SUMMARY", "SavedResult", "run_scenario", "save_result", "load_result", "metrics", "succeeded"]


@dataclass
class SavedResult:
    """A run as saved: the ``SimulationResult`` fields the figures use, plus the scans and run metadata."""

    arrays: Dict[str, np.ndarray]
    summary: Dict[str, Any]
    preplanned: Any
    replans_log: List[Any]
    events: List[Any]
    scan_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    scan_points: List[np.ndarray] = field(default_factory=list)
    meta: Dict[str, Any] = field(default_factory=dict)

    def __getattr__(self, name: str):
        arrays = self.__dict__.get("arrays", {})
        if name in arrays:
            return arrays[name]
        summary = self.__dict__.get("summary", {})
        if name in summary:
            return summary[name]
        raise AttributeError(name)


def _event_kind(e) -> str:
    k = e.kind
    return getattr(k, "name", str(k))


def run_scenario(scenario: Scenario, method: Optional[str] = None, *, progress: Optional[TextIO] = None,
                 record_scans: int = 0, progress_interval: float = 10.0):
    """Simulate a scenario with one method.

    Parameters
    ----------
    scenario : Scenario
    method : {"hyperelliptic", "baseline", "none"}, optional
        Defaults to the scenario's ``method.default``.
    progress : text stream, optional
        Where to report progress (e.g. ``sys.stderr``) every ``progress_interval`` simulated seconds.
    record_scans : int
        Keep about this many scans (both robots' believed hits merged, (K, 2) [m]) spread over
        the run, for the animation; 0 keeps none.

    Returns
    -------
    SavedResult
        The run, with ``scan_times`` / ``scan_points`` filled when ``record_scans`` > 0.
    """
    from . import _core

    m = method or scenario.method
    scene = scenario.scene(m)
    sim = _core.Simulator(scene)
    dt = 1.0 / scenario.controller["control_rate"]
    expected_steps = scenario.simulation["timeout"] / dt
    scan_every = max(1, int(expected_steps // max(1, record_scans * 4))) if record_scans else 0
    scan_times: List[float] = []
    scan_points: List[np.ndarray] = []
    next_report = progress_interval
    step = 0
    t0 = _time.perf_counter()
    while sim.step():
        step += 1
        st = sim.state()
        if scan_every and step % scan_every == 0 and m != "none":
            pts = [np.asarray(sim.scan(r).points_believed()) for r in (0, 1)]
            scan_times.append(st.time)
            scan_points.append(np.vstack(pts)[::4])
        if progress is not None and st.time >= next_report:
            progress.write(f"  [{scenario.name}/{m}] t = {st.time:6.1f} s  progress {st.progress:5.1f}/"
                           f"{scenario.path['points'] - 1}  clearance {st.clearance:+.3f} m  "
                           f"replans {st.replans}  ({_time.perf_counter() - t0:.1f} s wall)\n")
            progress.flush()
            next_report += progress_interval
    res = sim.result()
    saved = from_simulation(res, scenario, m)
    if scan_times:
        keep = np.unique(np.linspace(0, len(scan_times) - 1, min(len(scan_times), record_scans * 2)).round().astype(int))
        saved.scan_times = np.asarray(scan_times)[keep]
        saved.scan_points = [scan_points[i] for i in keep]
    return saved


def from_simulation(res, scenario: Scenario, method: str) -> SavedResult:
    """A :class:`SavedResult` holding copies of a ``SimulationResult``'s arrays."""
    arrays = {k: np.array(getattr(res, k), dtype=np.float64) for k in SERIES}
    summary = {k: _plain(getattr(res, k)) for k in SUMMARY}
    pre = res.preplanned
    preplanned = SimpleNamespace(object_poses=np.array(pre.object_poses), P=np.array(pre.P), Q=np.array(pre.Q),
                                 theta=np.array(pre.theta))
    replans = [SimpleNamespace(time=float(r.time), P=np.array(r.P), Q=np.array(r.Q), theta=np.array(r.theta),
                               obstacle_points=int(r.obstacle_points), active_points=int(r.active_points))
               for r in res.replans_log]
    events = [SimpleNamespace(time=float(e.time), kind=_event_kind(e), position=np.array(e.position),
                              robot=int(e.robot), value=float(e.value)) for e in res.events]
    meta = {"scenario": scenario.name, "scenario_file": str(scenario.base_dir / scenario.source),
            "method": method, "seed": scenario.seed}
    return SavedResult(arrays=arrays, summary=summary, preplanned=preplanned, replans_log=replans, events=events,
                       meta=meta)


def _plain(v):
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    return float(v)


def succeeded(result) -> bool:
    """Reached the goal without a collision or a drop (the CLI's exit code 0)."""
    return bool(result.reached_goal) and not bool(result.collided) and not bool(result.dropped)


def metrics(result, scenario: Optional[Scenario] = None, method: Optional[str] = None) -> Dict[str, Any]:
    """The summary of a run for metrics.json; with a scenario, whether it matches the file's expectation."""
    out = {k: _plain(result.summary[k]) if isinstance(result, SavedResult) else _plain(getattr(result, k))
           for k in SUMMARY}
    out["collision_events"] = [{"time": e.time, "kind": e.kind, "position": [float(x) for x in e.position]}
                               for e in result.events if e.kind in ("object_collision", "robot_collision")][:20]
    if scenario is not None and method in scenario.expected:
        exp = scenario.expected[method]
        out["expected"] = {"collided": exp.collided, "reached_goal": exp.reached_goal}
        out["matches_expected"] = ((exp.collided is None or exp.collided == out["collided"])
                                   and (exp.reached_goal is None or exp.reached_goal == out["reached_goal"]))
    return out


# --------------------------------------------------------------------------- npz I/O
def save_result(path: PathLike, result: SavedResult) -> Path:
    """Write a run to ``path`` (.npz): time series, summary, preplanned path, replans, events, scans."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data: Dict[str, np.ndarray] = {f"series_{k}": v for k, v in result.arrays.items()}
    for k in ("object_poses", "P", "Q", "theta"):
        data[f"pre_{k}"] = np.asarray(getattr(result.preplanned, k))
    rl = result.replans_log
    data["replan_time"] = np.array([r.time for r in rl], dtype=float)
    data["replan_count"] = np.array([len(r.theta) for r in rl], dtype=np.int64)
    data["replan_obstacle_points"] = np.array([r.obstacle_points for r in rl], dtype=np.int64)
    data["replan_active_points"] = np.array([r.active_points for r in rl], dtype=np.int64)
    for k in ("P", "Q"):
        data[f"replan_{k}"] = np.vstack([r.__dict__[k] for r in rl]) if rl else np.zeros((0, 2))
    data["replan_theta"] = np.concatenate([r.theta for r in rl]) if rl else np.zeros(0)
    ev = result.events
    data["event_time"] = np.array([e.time for e in ev], dtype=float)
    data["event_kind"] = np.array([e.kind for e in ev], dtype="U24")
    data["event_position"] = np.array([e.position for e in ev], dtype=float).reshape(-1, 2)
    data["event_robot"] = np.array([e.robot for e in ev], dtype=np.int64)
    data["event_value"] = np.array([e.value for e in ev], dtype=float)
    data["scan_times"] = np.asarray(result.scan_times, dtype=float)
    data["scan_count"] = np.array([len(s) for s in result.scan_points], dtype=np.int64)
    data["scan_points"] = np.vstack(result.scan_points) if result.scan_points else np.zeros((0, 2))
    data["summary_json"] = np.array(json.dumps(result.summary))
    data["meta_json"] = np.array(json.dumps(result.meta))
    np.savez_compressed(path, **data)
    return path


def load_result(path: PathLike) -> SavedResult:
    """Read a run written by :func:`save_result`. Raises ValueError for a file that is not one."""
    path = Path(path)
    try:
        z = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: not a hyperspring result (.npz): {e}") from None
    with z:
        if "meta_json" not in z.files:
            raise ValueError(f"{path}: not a hyperspring result (no meta_json)")
        arrays = {k[len("series_"):]: z[k] for k in z.files if k.startswith("series_")}
        pre = SimpleNamespace(**{k: z[f"pre_{k}"] for k in ("object_poses", "P", "Q", "theta")})
        counts = z["replan_count"]
        offs = np.concatenate([[0], np.cumsum(counts)]).astype(int)
        replans = [SimpleNamespace(time=float(z["replan_time"][i]), P=z["replan_P"][offs[i]:offs[i + 1]],
                                   Q=z["replan_Q"][offs[i]:offs[i + 1]], theta=z["replan_theta"][offs[i]:offs[i + 1]],
                                   obstacle_points=int(z["replan_obstacle_points"][i]),
                                   active_points=int(z["replan_active_points"][i])) for i in range(len(counts))]
        events = [SimpleNamespace(time=float(z["event_time"][i]), kind=str(z["event_kind"][i]),
                                  position=z["event_position"][i], robot=int(z["event_robot"][i]),
                                  value=float(z["event_value"][i])) for i in range(len(z["event_time"]))]
        sc = z["scan_count"]
        so = np.concatenate([[0], np.cumsum(sc)]).astype(int)
        scans = [z["scan_points"][so[i]:so[i + 1]] for i in range(len(sc))]
        return SavedResult(arrays=arrays, summary=json.loads(str(z["summary_json"])), preplanned=pre,
                           replans_log=replans, events=events, scan_times=z["scan_times"], scan_points=scans,
                           meta=json.loads(str(z["meta_json"])))


def scenario_of(result: SavedResult) -> Scenario:
    """The scenario a saved result was run from (re-read from its file)."""
    return load_scenario(result.meta["scenario_file"])
