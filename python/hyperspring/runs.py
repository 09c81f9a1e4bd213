"""Running scenarios, and saving / loading their results.

:func:`run_scenario` drives the closed-loop ``Simulator`` of a scenario step by
step (progress on stderr, laser scans kept for the animation) and returns a
:class:`SavedResult`: a plain copy of the ``SimulationResult`` with the same
attribute names (time series, summary, ``preplanned``, ``replans_log``,
``events`` whose ``kind`` is a real :class:`hyperspring.sim.EventKind`) plus the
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
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, TextIO, Union

import numpy as np

from . import _core, result_files, saved
from .scenario import Scenario, load_scenario, ScenarioError, parse_scenario
from .yaml_limits import safe_load
import yaml
from .safe_io import atomic_path, read_text, regular_file_problem

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

PathLike = Union[str, Path]

#: the declared array fields of SimulationResult (time series, one row per control step)
SERIES = tuple(f["name"] for f in saved.declared("SimulationResult") if saved.kind(f["type"]) in ("rows", "vector"))
#: the summary metrics reported in metrics.json and by ``summary()``
SUMMARY = ("reached_goal", "collided", "object_collided", "robot_collided", "dropped", "timed_out", "stopped",
           "time", "path_length", "min_clearance", "min_robot_clearance", "max_formation_error", "max_joint_force",
           "goal_position_error", "goal_heading_error", "preplanned_clearance_prior", "preplanned_clearance_true",
           "replans", "uncertified_replans", "uncertified_stops", "wall_time", "optimizer_wall_time",
           "real_time_factor", "outcome", "outcome_reason", "global_replans", "global_replan_wall_time")
#: the event kinds that are collisions (metrics.json lists them)
COLLISION_KINDS = (_core.EventKind.object_collision, _core.EventKind.robot_collision)

__all__ = ["SERIES", "SUMMARY", "COLLISION_KINDS", "SavedRecord", "SavedResult",
           "ResultLike", "run_scenario", "from_simulation", "save_result", "load_result", "metrics", "succeeded",
           "scenario_of", "event_kind"]


# --------------------------------------------------------------------------- the saved types
SavedRecord = saved.SavedRecord


class SavedResult(saved.SavedRecord):
    """A run as saved: every field ``SimulationResult`` declares, the scans and the run's metadata.

    The declared fields (``hyperspring._core.fields(SimulationResult)``) carry the names and
    units of ``SimulationResult``; nested records (``preplanned``, ``replans_log[i]``,
    ``events[i]``, ``safety_log[i]``) are :class:`SavedRecord` with their declared fields;
    ``events[i].kind`` is a :class:`hyperspring.sim.EventKind`. ``scan_times`` (K,) [s] and
    ``scan_points`` (K arrays (M_k, 2) [m]) are the scans kept for the animation; ``meta``
    holds scenario, scenario_file, method, seed (and quick); ``scenario_yaml`` is the scenario
    file's text as run and ``scenario_files`` the bytes of the files it refers to (maps, images,
    data; by path relative to its folder), so that a saved result is self-contained
    (:mod:`hyperspring.result_files`).
    """

    scan_times: "NDArray[np.float64]"
    scan_points: List["NDArray[np.float64]"]
    meta: Dict[str, Any]
    scenario_yaml: str
    scenario_files: Dict[str, bytes]

    def __init__(self, *, scan_times: "Optional[ArrayLike]" = None,
                 scan_points: "Optional[List[NDArray[np.float64]]]" = None, meta: Optional[Dict[str, Any]] = None,
                 scenario_yaml: str = "", scenario_files: Optional[Dict[str, bytes]] = None, **values: Any) -> None:
        super().__init__("SimulationResult", **values)
        self.scan_times = np.asarray(scan_times if scan_times is not None else np.zeros(0), dtype=float)
        self.scan_points = list(scan_points or [])
        self.meta = dict(meta or {})
        self.scenario_yaml = scenario_yaml
        self.scenario_files = dict(scenario_files or {})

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
    """The :class:`hyperspring.sim.EventKind` of a kind or its name ("object_collision", ...)."""
    if isinstance(kind, _core.EventKind):
        return kind
    try:
        return _core.EventKind.__members__[str(kind)]
    except KeyError:
        raise ValueError(f"unknown event kind {kind!r} (known: {', '.join(_core.EventKind.__members__)})") from None


def _plain(v: Any) -> Union[bool, int, float, str]:
    if isinstance(v, str):
        return v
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
                 record_scans: int = 0, progress_interval: float = 10.0, progress_wall: float = 1.0,
                 on_step: Optional[Callable[[Any, Any], None]] = None) -> SavedResult:
    """Simulate a scenario with one method.

    Parameters
    ----------
    scenario : Scenario
    method : {"hyperelliptic", "baseline", "none", "adaptive"}, optional
        Defaults to the scenario's ``method.default``.
    progress : text stream, optional
        Where to report progress (e.g. ``sys.stderr``) every ``progress_interval`` simulated
        seconds once at least ``progress_wall`` seconds of wall time have passed since the
        last line (a fast run prints none): share of the preplanned path done, distance to the
        goal, elapsed and expected wall time.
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
    last_wall = 0.0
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
            next_report += progress_interval
            wall = _time.perf_counter() - t0
            if wall - last_wall >= progress_wall:  # a line only once enough wall time has passed
                progress.write(meter.line(f"{scenario.name}/{m}", st, wall))
                progress.flush()
                last_wall = wall
    saved = from_simulation(sim.result(), scenario, m)
    if scan_times:
        want = min(len(scan_times), record_scans * 2)
        keep = np.unique(np.linspace(0, len(scan_times) - 1, want).round().astype(int))
        saved.scan_times = np.asarray(scan_times)[keep]
        saved.scan_points = [scan_points[i] for i in keep]
    return saved


def from_simulation(res: ResultLike, scenario: Optional[Scenario] = None, method: Optional[str] = None) -> SavedResult:
    """A :class:`SavedResult` holding copies of a ``SimulationResult`` (or of another SavedResult)."""
    meta: Dict[str, Any] = dict(getattr(res, "meta", {}))
    text = str(getattr(res, "scenario_yaml", ""))
    files: Dict[str, bytes] = dict(getattr(res, "scenario_files", {}))
    if scenario is not None:
        source = Path(scenario.base_dir) / scenario.source
        meta.update(scenario=scenario.name, scenario_file=str(source), method=method or scenario.method,
                    seed=scenario.seed)
        text = read_text(source, "scenario file") if source.is_file() else text
        files = result_files.collect(scenario) if source.is_file() else files
    return SavedResult(meta=meta, scenario_yaml=text, scenario_files=files,
                       **saved.copy_fields(res, "SimulationResult"))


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
    """Write a run to ``path`` (.npz): every declared field (:mod:`hyperspring.saved`), the scans and the metadata."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data, scalars = saved.columns(result, "SimulationResult")
    data["scan_times"] = np.asarray(result.scan_times, dtype=float)
    data["scan_count"] = np.array([len(s) for s in result.scan_points], dtype=np.int64)
    data["scan_points"] = np.vstack(result.scan_points) if result.scan_points else np.zeros((0, 2))
    data["summary_json"] = np.array(json.dumps(scalars))
    data["meta_json"] = np.array(json.dumps(result.meta))
    data["scenario_yaml"] = np.array(result.scenario_yaml)
    data.update(result_files.pack(result.scenario_files))
    write: Callable[..., None] = np.savez_compressed  # (its stub types every keyword as allow_pickle's bool)
    with atomic_path(path) as tmp:  # a full disk or Ctrl-C leaves the old file or none, never a truncated one
        write(tmp, **data)
    return path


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
    summary = json.loads(str(z["summary_json"]))
    meta = json.loads(str(z["meta_json"]))
    if not isinstance(meta, dict) or not isinstance(meta.get("method"), str) or not isinstance(summary, dict):
        raise ValueError(f"{path}: not a hyperspring result (meta_json has no method, or summary_json is not a table)")
    return SavedResult(scan_times=z["scan_times"], scan_points=saved.split(z["scan_points"], z["scan_count"]),
                       meta=meta,
                       scenario_yaml=str(z["scenario_yaml"]) if "scenario_yaml" in z.files else "",
                       scenario_files=result_files.unpack(z), **saved.read_columns(z, summary, "SimulationResult"))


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
