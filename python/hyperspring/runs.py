"""Running scenarios, and saving / loading their results.

:func:`run_scenario` drives the closed-loop ``Simulator`` of a scenario step by
step (progress on stderr, laser scans kept for the animation) and returns a
:class:`SavedResult`: a plain copy of the ``SimulationResult`` with the same
attribute names (time series, summary, ``preplanned``, ``replans_log``,
``events`` whose ``kind`` is a real :class:`hyperspring.EventKind`) plus the
scans and the run's metadata. :func:`save_result` writes one to an ``.npz``
(NumPy arrays only, no pickles; event kinds by name) and :func:`load_result`
reads it back with the kinds restored to the enum. :func:`metrics` (the summary
written to metrics.json) and :func:`succeeded` take a core ``SimulationResult``
or a :class:`SavedResult` alike. SI units: metres, radians, seconds.
"""
from __future__ import annotations

import json
import math
import time as _time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, TextIO, Union

import numpy as np

from . import _core, result_files
from .safe_io import atomic_path, read_text, regular_file_problem
from .scenario import Scenario, load_scenario

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

PathLike = Union[str, Path]

SERIES = ("t", "object_true", "object_believed", "object_reference", "robot1_true", "robot2_true",
          "robot1_believed", "robot2_believed", "clearance", "robot_clearance", "formation_error", "joint_force")
SUMMARY = ("reached_goal", "collided", "object_collided", "robot_collided", "dropped", "timed_out", "stopped",
           "time", "path_length", "min_clearance", "min_robot_clearance", "max_formation_error", "max_joint_force",
           "goal_position_error", "goal_heading_error", "preplanned_clearance_prior", "preplanned_clearance_true",
           "replans", "uncertified_replans", "uncertified_stops", "wall_time", "optimizer_wall_time",
           "real_time_factor")
#: the event kinds that are collisions (metrics.json lists them)
COLLISION_KINDS = (_core.EventKind.object_collision, _core.EventKind.robot_collision)

__all__ = ["SERIES", "SUMMARY", "COLLISION_KINDS", "SavedEvent", "SavedReplan", "SavedPath", "SavedResult",
           "ResultLike", "run_scenario", "from_simulation", "save_result", "load_result", "metrics", "succeeded",
           "scenario_of", "event_kind"]


# --------------------------------------------------------------------------- the saved types
@dataclass
class SavedEvent:
    """A ``SimulationEvent`` as saved: time [s], kind, position (2,) [m], robot (-1: none), value."""

    time: float
    kind: _core.EventKind
    position: "NDArray[np.float64]"
    robot: int
    value: float


@dataclass
class SavedReplan:
    """A ``ReplanRecord`` as saved: one path correction."""

    time: float
    P: "NDArray[np.float64]"
    Q: "NDArray[np.float64]"
    theta: "NDArray[np.float64]"
    obstacle_points: int
    active_points: int
    wall_time: float = 0.0


@dataclass
class SavedPath:
    """A ``PreplannedPath`` as saved: object poses (N, 3), P, Q (N, 2), theta (N,)."""

    object_poses: "NDArray[np.float64]"
    P: "NDArray[np.float64]"
    Q: "NDArray[np.float64]"
    theta: "NDArray[np.float64]"


def _array() -> "NDArray[np.float64]":
    return np.zeros(0)


@dataclass
class SavedResult:
    """A run as saved: every ``SimulationResult`` field the package reads, the scans and the run's metadata.

    The time series (:data:`SERIES`) and the summary (:data:`SUMMARY`) carry the names and
    units of ``SimulationResult``; ``events[i].kind`` is a :class:`hyperspring.EventKind`.
    ``scan_times`` (K,) [s] and ``scan_points`` (K arrays (M_k, 2) [m]) are the scans kept for
    the animation; ``meta`` holds scenario, scenario_file, method, seed (and quick);
    ``scenario_yaml`` is the scenario file's text as run and ``scenario_files`` the bytes of the
    files it refers to (maps, images, data; by path relative to its folder), so that a saved
    result is self-contained (:mod:`hyperspring.result_files`).
    """

    # Deliberately one field per line, as SimulationResult has them (bindings/bind_simulator.cpp):
    # the repeated ``field(default_factory=_array)`` / scalar-default lines are the schema, not logic.
    preplanned: SavedPath
    replans_log: List[SavedReplan]
    events: List[SavedEvent]
    t: "NDArray[np.float64]" = field(default_factory=_array)
    object_true: "NDArray[np.float64]" = field(default_factory=_array)
    object_believed: "NDArray[np.float64]" = field(default_factory=_array)
    object_reference: "NDArray[np.float64]" = field(default_factory=_array)
    robot1_true: "NDArray[np.float64]" = field(default_factory=_array)
    robot2_true: "NDArray[np.float64]" = field(default_factory=_array)
    robot1_believed: "NDArray[np.float64]" = field(default_factory=_array)
    robot2_believed: "NDArray[np.float64]" = field(default_factory=_array)
    clearance: "NDArray[np.float64]" = field(default_factory=_array)
    robot_clearance: "NDArray[np.float64]" = field(default_factory=_array)
    formation_error: "NDArray[np.float64]" = field(default_factory=_array)
    joint_force: "NDArray[np.float64]" = field(default_factory=_array)
    reached_goal: bool = False
    collided: bool = False
    object_collided: bool = False
    robot_collided: bool = False
    dropped: bool = False
    timed_out: bool = False
    stopped: bool = False
    time: float = 0.0
    path_length: float = 0.0
    min_clearance: float = math.inf
    min_robot_clearance: float = math.inf
    max_formation_error: float = 0.0
    max_joint_force: float = 0.0
    goal_position_error: float = 0.0
    goal_heading_error: float = 0.0
    preplanned_clearance_prior: float = math.inf
    preplanned_clearance_true: float = math.inf
    replans: int = 0
    uncertified_replans: int = 0
    uncertified_stops: int = 0
    wall_time: float = 0.0
    optimizer_wall_time: float = 0.0
    real_time_factor: float = 0.0
    scan_times: "NDArray[np.float64]" = field(default_factory=_array)
    scan_points: List["NDArray[np.float64]"] = field(default_factory=list)
    meta: Dict[str, Any] = field(default_factory=dict)
    scenario_yaml: str = ""
    scenario_files: Dict[str, bytes] = field(default_factory=dict)

    def summary(self) -> Dict[str, Any]:
        """The summary metrics (:data:`SUMMARY`) as plain Python values."""
        return {k: _plain(getattr(self, k)) for k in SUMMARY}

    @property
    def replan_times(self) -> "NDArray[np.float64]":
        """(R,) time of each replan [s]."""
        return np.array([r.time for r in self.replans_log], dtype=float)


#: what :func:`metrics`, :func:`succeeded` and the plotting functions take
ResultLike = Union[_core.SimulationResult, SavedResult]


def event_kind(kind: Union[str, _core.EventKind]) -> _core.EventKind:
    """The :class:`hyperspring.EventKind` of a kind or its name ("object_collision", ...)."""
    if isinstance(kind, _core.EventKind):
        return kind
    try:
        return _core.EventKind.__members__[str(kind)]
    except KeyError:
        raise ValueError(f"unknown event kind {kind!r} (known: {', '.join(_core.EventKind.__members__)})") from None


def _plain(v: Any) -> Union[bool, int, float]:
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    return float(v)


# --------------------------------------------------------------------------- running
class _ProgressLine:
    """Progress of the object along the preplanned centre path, for the progress line.

    Percentage: arc length [m] of the closest point of the preplanned centre polyline to the
    true object centre over the polyline's length (searched forward only, so it never jumps
    back to an earlier pass); distance to the goal: straight line [m]; the expected wall
    time is extrapolated from the percentage.
    """

    def __init__(self, centre: "ArrayLike", goal: "ArrayLike") -> None:
        self.pts = np.asarray(centre, dtype=float)[:, :2]
        self.s = np.asarray(_core.arc_length(np.ascontiguousarray(self.pts)), dtype=float)
        self.goal = np.asarray(goal, dtype=float)[:2]
        self.first = 0

    def fraction(self, xy: "ArrayLike") -> float:
        """Share of the path done (0 … 1) at position ``xy`` [m]."""
        total = float(self.s[-1]) if len(self.s) else 0.0
        if len(self.pts) < 2 or total <= 0.0:
            return 1.0
        p = np.asarray(xy, dtype=float)[:2]
        a, b = self.pts[self.first:-1], self.pts[self.first + 1:]
        e = b - a
        ee = np.maximum(np.einsum("ij,ij->i", e, e), 1e-300)
        t = np.clip(np.einsum("ij,ij->i", p - a, e) / ee, 0.0, 1.0)
        d = np.linalg.norm(a + t[:, None] * e - p, axis=1)
        i = int(np.argmin(d))
        self.first += i
        return float(min(1.0, (self.s[self.first] + t[i] * math.sqrt(ee[i])) / total))

    def line(self, label: str, st: _core.SimulationState, wall: float) -> str:
        f = self.fraction(st.object_true)
        left = float(np.linalg.norm(np.asarray(st.object_true, dtype=float)[:2] - self.goal))
        eta = f"of ~{wall / f:.1f} s expected" if f > 0.05 else "of ? s expected"
        return (f"  [{label}] t = {st.time:6.1f} s  {100.0 * f:5.1f} % of the path, {left:5.2f} m to the goal  "
                f"clearance {st.clearance:+.3f} m  replans {st.replans}  ({wall:.1f} s wall {eta})\n")


def run_scenario(scenario: Scenario, method: Optional[str] = None, *, progress: Optional[TextIO] = None,
                 record_scans: int = 0, progress_interval: float = 10.0,
                 on_step: Optional[Callable[[Any, Any], None]] = None) -> SavedResult:
    """Simulate a scenario with one method.

    Parameters
    ----------
    scenario : Scenario
    method : {"hyperelliptic", "baseline", "none", "adaptive"}, optional
        Defaults to the scenario's ``method.default``.
    progress : text stream, optional
        Where to report progress (e.g. ``sys.stderr``) every ``progress_interval`` simulated
        seconds: share of the preplanned path done, distance to the goal, elapsed and expected
        wall time.
    record_scans : int
        Keep about this many scans (both robots' believed hits merged, (K, 2) [m]) spread over
        the run, for the animation; 0 keeps none.
    on_step : callable(simulator, state), optional
        Called after every control step (e.g. ``hyperspring.ros.ScanRecorder`` for ``--bag``).

    Returns
    -------
    SavedResult
        The run, with ``scan_times`` / ``scan_points`` filled when ``record_scans`` > 0.
    """
    m = method or scenario.method
    sim = _core.Simulator(scenario.scene(m))
    dt = 1.0 / scenario.controller["control_rate"]
    expected_steps = scenario.simulation["timeout"] / dt
    scan_every = max(1, int(expected_steps // max(1, record_scans * 4))) if record_scans else 0
    scan_times: List[float] = []
    scan_points: List[np.ndarray] = []
    meter = _ProgressLine(scenario.preplanned().object_poses, scenario.goal) if progress is not None else None
    next_report = progress_interval
    step = 0
    t0 = _time.perf_counter()
    while sim.step():
        step += 1
        st = sim.state()
        if on_step is not None:
            on_step(sim, st)
        if scan_every and step % scan_every == 0 and m != "none":
            pts = [np.asarray(sim.scan(r).points_believed()) for r in (0, 1)]
            scan_times.append(st.time)
            scan_points.append(np.vstack(pts)[::4])
        if progress is not None and meter is not None and st.time >= next_report:
            progress.write(meter.line(f"{scenario.name}/{m}", st, _time.perf_counter() - t0))
            progress.flush()
            next_report += progress_interval
    saved = from_simulation(sim.result(), scenario, m)
    if scan_times:
        want = min(len(scan_times), record_scans * 2)
        keep = np.unique(np.linspace(0, len(scan_times) - 1, want).round().astype(int))
        saved.scan_times = np.asarray(scan_times)[keep]
        saved.scan_points = [scan_points[i] for i in keep]
    return saved


def from_simulation(res: ResultLike, scenario: Optional[Scenario] = None, method: Optional[str] = None) -> SavedResult:
    """A :class:`SavedResult` holding copies of a ``SimulationResult`` (or of another SavedResult)."""
    pre = res.preplanned
    preplanned = SavedPath(object_poses=np.array(pre.object_poses, dtype=float), P=np.array(pre.P, dtype=float),
                           Q=np.array(pre.Q, dtype=float), theta=np.array(pre.theta, dtype=float))
    replans = [SavedReplan(time=float(r.time), P=np.array(r.P, dtype=float), Q=np.array(r.Q, dtype=float),
                           theta=np.array(r.theta, dtype=float), obstacle_points=int(r.obstacle_points),
                           active_points=int(r.active_points), wall_time=float(getattr(r, "wall_time", 0.0)))
               for r in res.replans_log]
    events = [SavedEvent(time=float(e.time), kind=event_kind(e.kind), position=np.array(e.position, dtype=float),
                         robot=int(e.robot), value=float(e.value)) for e in res.events]
    meta: Dict[str, Any] = dict(getattr(res, "meta", {}))
    text = str(getattr(res, "scenario_yaml", ""))
    files: Dict[str, bytes] = dict(getattr(res, "scenario_files", {}))
    if scenario is not None:
        source = Path(scenario.base_dir) / scenario.source
        meta.update(scenario=scenario.name, scenario_file=str(source), method=method or scenario.method,
                    seed=scenario.seed)
        text = read_text(source, "scenario file") if source.is_file() else text
        files = result_files.collect(scenario) if source.is_file() else files
    values: Dict[str, Any] = {k: np.array(getattr(res, k), dtype=np.float64) for k in SERIES}
    values.update({k: _plain(getattr(res, k)) for k in SUMMARY})
    return SavedResult(preplanned=preplanned, replans_log=replans, events=events, meta=meta, scenario_yaml=text,
                       scenario_files=files, **values)


def succeeded(result: ResultLike) -> bool:
    """Reached the goal without a collision or a drop (the CLI's exit code 0)."""
    return bool(result.reached_goal) and not bool(result.collided) and not bool(result.dropped)


def metrics(result: ResultLike, scenario: Optional[Scenario] = None, method: Optional[str] = None) -> Dict[str, Any]:
    """The summary of a run for metrics.json, the same for a ``SimulationResult`` and a :class:`SavedResult`.

    Keys: :data:`SUMMARY`, ``collision_events`` (the first 20 collision events: time [s], kind
    name, position [m]); with a scenario whose ``expected`` names ``method``: ``expected`` and
    ``matches_expected``.
    """
    out: Dict[str, Any] = {k: _plain(getattr(result, k)) for k in SUMMARY}
    out["collision_events"] = [{"time": float(e.time), "kind": event_kind(e.kind).name,
                                "position": [float(x) for x in np.asarray(e.position)]}
                               for e in result.events if event_kind(e.kind) in COLLISION_KINDS][:20]
    if scenario is not None and method in scenario.expected:
        exp = scenario.expected[method]
        out["expected"] = {"collided": exp.collided, "reached_goal": exp.reached_goal}
        out["matches_expected"] = ((exp.collided is None or exp.collided == out["collided"])
                                   and (exp.reached_goal is None or exp.reached_goal == out["reached_goal"]))
    return out


# --------------------------------------------------------------------------- npz I/O
def save_result(path: PathLike, result: SavedResult) -> Path:
    """Write a run to ``path`` (.npz): time series, summary, preplanned path, replans, events (kinds by name), scans."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data: Dict[str, np.ndarray] = {f"series_{k}": np.asarray(getattr(result, k), dtype=float) for k in SERIES}
    for k in ("object_poses", "P", "Q", "theta"):
        data[f"pre_{k}"] = np.asarray(getattr(result.preplanned, k))
    rl = result.replans_log
    data["replan_time"] = np.array([r.time for r in rl], dtype=float)
    data["replan_count"] = np.array([len(r.theta) for r in rl], dtype=np.int64)
    data["replan_obstacle_points"] = np.array([r.obstacle_points for r in rl], dtype=np.int64)
    data["replan_active_points"] = np.array([r.active_points for r in rl], dtype=np.int64)
    data["replan_wall_time"] = np.array([r.wall_time for r in rl], dtype=float)
    for k in ("P", "Q"):
        data[f"replan_{k}"] = np.vstack([getattr(r, k) for r in rl]) if rl else np.zeros((0, 2))
    data["replan_theta"] = np.concatenate([r.theta for r in rl]) if rl else np.zeros(0)
    ev = result.events
    data["event_time"] = np.array([e.time for e in ev], dtype=float)
    data["event_kind"] = np.array([event_kind(e.kind).name for e in ev], dtype="U24")
    data["event_position"] = np.array([e.position for e in ev], dtype=float).reshape(-1, 2)
    data["event_robot"] = np.array([e.robot for e in ev], dtype=np.int64)
    data["event_value"] = np.array([e.value for e in ev], dtype=float)
    data["scan_times"] = np.asarray(result.scan_times, dtype=float)
    data["scan_count"] = np.array([len(s) for s in result.scan_points], dtype=np.int64)
    data["scan_points"] = np.vstack(result.scan_points) if result.scan_points else np.zeros((0, 2))
    data["summary_json"] = np.array(json.dumps(result.summary()))
    data["meta_json"] = np.array(json.dumps(result.meta))
    data["scenario_yaml"] = np.array(result.scenario_yaml)
    data.update(result_files.pack(result.scenario_files))
    write: Callable[..., None] = np.savez_compressed  # (its stub types every keyword as allow_pickle's bool)
    with atomic_path(path) as tmp:  # a full disk or Ctrl-C leaves the old file or none, never a truncated one
        write(tmp, **data)
    return path


def _split(flat: np.ndarray, counts: np.ndarray) -> List[np.ndarray]:
    offs = np.concatenate([[0], np.cumsum(counts)]).astype(int)
    return [flat[offs[i]:offs[i + 1]] for i in range(len(counts))]


def load_result(path: PathLike) -> SavedResult:
    """Read a run written by :func:`save_result`. Raises ValueError for a file that is not one."""
    path = Path(path)
    problem = regular_file_problem(path)
    if problem:
        raise ValueError(f"{path}: result file {problem}")
    with open(path, "rb") as f:  # closed on every path (np.load leaks it when the archive is truncated)
        try:
            z = np.load(f, allow_pickle=False)
        except (OSError, ValueError, EOFError, zipfile.BadZipFile) as e:
            raise ValueError(f"{path}: not a hyperspring result (.npz; truncated or another format): {e}") from None
        with z:
            try:
                return _read_saved(z, path)
            except (KeyError, IndexError, TypeError, ValueError, OSError, zipfile.BadZipFile, EOFError) as e:
                if isinstance(e, ValueError) and str(e).startswith(f"{path}: "):
                    raise
                raise ValueError(f"{path}: not a hyperspring result (.npz): {type(e).__name__}: {e}") from None


def _read_saved(z: Any, path: Path) -> SavedResult:
    """The arrays of an open result file as a SavedResult (load_result maps any failure to ValueError)."""
    if "meta_json" not in z.files:
        raise ValueError(f"{path}: not a hyperspring result (no meta_json)")
    pre = SavedPath(**{k: z[f"pre_{k}"] for k in ("object_poses", "P", "Q", "theta")})
    counts = z["replan_count"]
    walls = z["replan_wall_time"] if "replan_wall_time" in z.files else np.zeros(len(counts))
    Ps, Qs, ths = (_split(z[f"replan_{k}"], counts) for k in ("P", "Q", "theta"))
    replans = [SavedReplan(time=float(z["replan_time"][i]), P=Ps[i], Q=Qs[i], theta=ths[i],
                           obstacle_points=int(z["replan_obstacle_points"][i]),
                           active_points=int(z["replan_active_points"][i]), wall_time=float(walls[i]))
               for i in range(len(counts))]
    events = [SavedEvent(time=float(z["event_time"][i]), kind=event_kind(str(z["event_kind"][i])),
                         position=z["event_position"][i], robot=int(z["event_robot"][i]),
                         value=float(z["event_value"][i])) for i in range(len(z["event_time"]))]
    summary = json.loads(str(z["summary_json"]))
    meta = json.loads(str(z["meta_json"]))
    if not isinstance(meta, dict) or not isinstance(meta.get("method"), str) or not isinstance(summary, dict):
        raise ValueError(f"{path}: not a hyperspring result (meta_json has no method, or summary_json is not a table)")
    values: Dict[str, Any] = {k: z[f"series_{k}"] for k in SERIES if f"series_{k}" in z.files}
    values.update({k: summary[k] for k in SUMMARY if k in summary})
    return SavedResult(preplanned=pre, replans_log=replans, events=events, scan_times=z["scan_times"],
                       scan_points=_split(z["scan_points"], z["scan_count"]),
                       meta=meta,
                       scenario_yaml=str(z["scenario_yaml"]) if "scenario_yaml" in z.files else "",
                       scenario_files=result_files.unpack(z), **values)


def scenario_of(result: SavedResult) -> Scenario:
    """The scenario a saved result was run from.

    Parsed from the text embedded in the result (the file as it was run) with the embedded map
    and data files (written to a temporary folder), so it works after the scenario moved; for a
    result saved without embedded files, maps are resolved beside the original file, and one
    saved without the text is re-read from ``scenario_file``.
    """
    source = Path(result.meta["scenario_file"])
    if not result.scenario_yaml:
        return load_scenario(source)
    import yaml

    from .scenario import ScenarioError, parse_scenario
    from .yaml_limits import safe_load

    try:
        safe_load(result.scenario_yaml)  # the bounded, duplicate-key-checking reader first
    except yaml.YAMLError as e:
        raise ScenarioError(f"{source.name} (embedded in the result): not valid YAML: {e}") from None
    if result.scenario_files:
        base_dir = result_files.materialise(source.name, result.scenario_yaml, result.scenario_files).parent
        try:
            return parse_scenario(result.scenario_yaml, source=source.name, base_dir=base_dir)
        except ScenarioError:
            if not source.parent.is_dir():
                raise  # a file it refers to was not embedded (outside its folders) and the original is gone
    return parse_scenario(result.scenario_yaml, source=source.name, base_dir=source.parent)
