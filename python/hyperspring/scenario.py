"""Scenario files: a YAML description of one closed-loop transport task.

A scenario (``format: hyperspring-scenario/1``, docs/scenarios.md) holds everything in
the C++ ``Scene`` plus a name, a description and the expected outcome of each method.
The one loader is C++ (``hyperspring::io``, bound as ``_core.load_scenario_file``): it
owns the defaults (the C++ settings structs'), the checks and the messages, and raises
:class:`ScenarioError` (a ``ValueError``) naming the file, the key path and what was
expected. This module is a thin wrapper: :class:`Scenario` shows the loaded file as
plain Python values (dicts in SI units) and builds C++ scenes from it.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import yaml

from . import _core
from .shipped import resolve

if TYPE_CHECKING:
    from numpy.typing import NDArray

FORMAT = "hyperspring-scenario/1"
#: The path methods as scenario files and the CLI name them, from the C++ method table.
METHODS = tuple(m["name"] for m in _core.registered("method"))
#: Method name -> the obstacle model it corrects the path with ("none" for a replanning method).
_METHOD_MODELS = {m["name"]: m["model"] for m in _core.registered("method")}
PathLike = Union[str, "os.PathLike[str]"]

__all__ = [
    "FORMAT", "METHODS", "ScenarioError", "Scenario", "ObstacleSpec", "Expected",
    "load_scenario", "parse_scenario", "obstacle_boundary_points", "exact_obstacles",
    "shape_polygons", "to_obstacle_set", "PreplannedPoses",
]

#: A scenario file is unreadable or invalid (raised by the C++ loader; a ValueError).
ScenarioError = _core.ScenarioError


def _fields(obj: object) -> Dict[str, Any]:
    """The bound struct's fields as plain values (enums by name, 2-vectors as tuples)."""
    out = {}
    for key, prop in vars(type(obj)).items():
        if not isinstance(prop, property) or key.startswith("_"):
            continue
        value = getattr(obj, key)
        if isinstance(value, np.ndarray) and value.shape == (2,):
            value = (float(value[0]), float(value[1]))
        elif hasattr(value, "name") and hasattr(type(value), "__members__"):
            value = value.name
        out[key] = value
    return out


def _pick(values: Dict[str, Any], keys: Sequence[str]) -> Dict[str, Any]:
    return {k: values[k] for k in keys}


@dataclass
class ObstacleSpec:
    """Obstacles of every kind, SI units (a view of a C++ ``ObstacleSet``).

    boxes: dicts ``center`` (x, y) [m], ``size_x``, ``size_y`` [m], ``theta`` [rad];
    circles: dicts ``center``, ``radius`` [m]; polygons: (K, 2) float64 arrays,
    convex, counter-clockwise [m]; maps: dicts ``file`` (absolute path of the ROS
    map yaml; empty for an inline ``grid:``), ``offset`` (dx, dy) [m] added to the map's origin, ``grid`` (the
    loaded ``OccupancyGrid``, origin already offset).
    """

    boxes: List[Dict[str, Any]] = field(default_factory=list)
    circles: List[Dict[str, Any]] = field(default_factory=list)
    polygons: List["NDArray[np.float64]"] = field(default_factory=list)
    maps: List[Dict[str, Any]] = field(default_factory=list)
    unknown_is_occupied: bool = False

    def count(self) -> int:
        return len(self.boxes) + len(self.circles) + len(self.polygons) + len(self.maps)

    @classmethod
    def from_core(cls, s: _core.ObstacleSet, sources: Sequence[Tuple[str, Any]]) -> "ObstacleSpec":
        return cls(
            boxes=[{"center": (float(b.center[0]), float(b.center[1])), "size_x": b.size_x, "size_y": b.size_y,
                    "theta": b.theta} for b in s.boxes],
            circles=[{"center": (float(c.center[0]), float(c.center[1])), "radius": c.radius} for c in s.circles],
            polygons=[np.array(p.vertices, dtype=np.float64) for p in s.polygons],
            maps=[{"file": f, "offset": (float(o[0]), float(o[1])), "grid": g} for (f, o), g in zip(sources, s.grids)],
            unknown_is_occupied=s.grid_unknown_is_occupied)


@dataclass
class PreplannedPoses:
    """The preplanned path as NumPy arrays (:meth:`Scenario.preplanned`): ``object_poses`` (N, 3)
    [m, m, rad], ``P``, ``Q`` (N, 2) [m] (robot 1 and 2 at s1, s2), ``theta`` (N,) [rad]."""

    object_poses: "NDArray[np.float64]"
    P: "NDArray[np.float64]"
    Q: "NDArray[np.float64]"
    theta: "NDArray[np.float64]"


@dataclass
class Expected:
    """The outcome a scenario's author claims for one method (asserted by the tests)."""

    collided: Optional[bool] = None        # closed-loop run (simulator): any collision
    reached_goal: Optional[bool] = None    # closed-loop run: reached the goal
    optimize_collision_free: Optional[bool] = None  # `hyperspring optimize`: certified collision-free
    note: str = ""


class Scenario:
    """A loaded scenario: metadata plus everything a ``hyperspring.Scene`` needs.

    Attributes are plain Python values in SI units (docs/scenarios.md), read from the C++
    loader's result (``_core.ScenarioFile``); with ``quick`` the file's quick overrides are
    applied, with ``realistic`` its drift and laser-noise overrides. Build the C++
    scene with :meth:`scene`.
    """

    def __init__(self, file: _core.ScenarioFile, *, quick: bool = False, method: Optional[str] = None,
                 seed: Optional[int] = None, _cache: Optional[Dict[str, Any]] = None, realistic: bool = False) -> None:
        self._file = file
        self._quick = quick
        self._realistic = realistic
        self._cache = {} if _cache is None else _cache  # planned waypoints, shared by with_overrides copies
        s = file.scene
        laser, opt, ctl, sim = file.quick_scene_settings() if quick else (s.laser, s.optimizer, s.controller,
                                                                          s.simulation)
        self.name, self.description, self.source = file.name, file.description, file.source
        self.base_dir = Path(file.base_dir)
        self.seed = int(s.seed) if seed is None else int(seed)
        self.method = file.method if method is None else method
        self.profile_file: str = file.profile_file  # method.profile or --profile ("" if none; docs/tuning.md)
        self.workspace = _fields(s.workspace)
        self.obstacles = ObstacleSpec.from_core(s.obstacles, file.obstacle_maps)
        self.prior_map = ObstacleSpec.from_core(s.prior_map, file.prior_maps)
        obj = _fields(s.object)
        self.object = _pick(obj, ("length", "width", "mass"))
        self.supports = (obj["s1"], obj["s2"])
        self.robots = _fields(s.robot)
        self.start = tuple(float(x) for x in s.start)
        self.goal = tuple(float(x) for x in s.goal)
        self.path = {"points": s.path_points, "spacing": file.path_spacing, "heading_rule": s.heading_rule.name,
                     "waypoints": np.array(s.waypoints, dtype=np.float64).reshape(-1, 2), "planner": file.planner}
        self.potential = _pick(_fields(s.potential), ("n", "B", "d_max", "d_min", "normalization"))
        o = _fields(opt)
        self.optimizer = _pick(o, ("k", "iterations", "order", "levenberg", "max_step", "max_dtheta", "tolerance"))
        self.baseline = {"radius": o["baseline_radius"], "k": o["baseline_k"]}
        # method.adaptive: the AdaptiveSettings fields a file sets (robot_radius comes from robots.radius)
        self.adaptive = {k: v for k, v in _fields(opt.adaptive).items() if k not in ("robot_radius", "candidates")}
        self.adaptive_profiles = [c.name for c in opt.adaptive.candidates]  # method.adaptive.profiles, by name
        self.laser, self.controller, self.simulation = _fields(laser), _fields(ctl), _fields(sim)
        self.localization = _fields(s.localization)
        if realistic:
            r_laser, r_loc = file.realistic_scene_settings(quick)
            self.laser, self.localization = _fields(r_laser), _fields(r_loc)
        self.realistic: Dict[str, Any] = file.realistic
        self.expected: Dict[str, Expected] = {m: Expected(**e) for m, e in file.expected.items()}
        self.quick: Dict[str, Any] = file.quick

    def __repr__(self) -> str:
        return (f"Scenario(name={self.name!r}, source={self.source!r}, method={self.method!r}, quick={self._quick}"
                + (", realistic=True)" if self._realistic else ")"))

    # ---------------------------------------------------------------- derived
    @property
    def robot_distance(self) -> float:
        """C = s2 − s1 [m]."""
        return self.supports[1] - self.supports[0]

    def with_overrides(self, *, method: Optional[str] = None, seed: Optional[int] = None,
                       quick: bool = False, realistic: bool = False) -> "Scenario":
        """A copy with another default method, seed, and/or the file's ``quick`` or ``realistic``
        overrides applied."""
        if method is not None and method not in METHODS:
            raise ScenarioError(f"{self.source}: method: expected one of {', '.join(METHODS)}, got {method!r}")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))
                                 or not 0 <= int(seed) < 2 ** 64):
            raise ScenarioError(f"{self.source}: seed: expected an integer in [0, 2**64 - 1], got {seed!r}")
        return Scenario(self._file, quick=quick or self._quick, method=method or self.method,
                        seed=self.seed if seed is None else seed, _cache=self._cache,
                        realistic=realistic or self._realistic)

    def waypoints(self) -> "NDArray[np.float64]":
        """Via-points of the object's centre (K×2 float64 [m]): the file's, or the A* path on the prior map."""
        if "waypoints" not in self._cache:
            self._cache["waypoints"] = np.ascontiguousarray(self._file.waypoints(), dtype=np.float64)
        return self._cache["waypoints"]

    def scene(self, method: Optional[str] = None) -> _core.Scene:
        """The C++ ``hyperspring.Scene`` for this scenario (``method`` overrides the default); validated."""
        scene = self._file.build_scene(method or self.method, self._quick, self.waypoints(), self._realistic)
        scene.seed = self.seed
        return scene

    def preplanned(self) -> PreplannedPoses:
        """The preplanned path, ``Scene.preplanned_path()``, as :class:`PreplannedPoses`: ``object_poses``
        (N×3 [m, m, rad]), ``P``, ``Q`` (N×2 [m], robot 1 and 2 at s1, s2) and ``theta`` (N [rad])."""
        p = self.scene().preplanned_path()
        return PreplannedPoses(object_poses=np.asarray(p.object_poses, dtype=np.float64),
                               P=np.asarray(p.P, dtype=np.float64), Q=np.asarray(p.Q, dtype=np.float64),
                               theta=np.asarray(p.theta, dtype=np.float64))

    def true_obstacles(self) -> _core.Obstacles:
        """``hyperspring.Obstacles`` of the truth, walls included (``Scene.true_obstacles``)."""
        return self._file.scene.true_obstacles()

    def prior_obstacles(self) -> _core.Obstacles:
        """``hyperspring.Obstacles`` of the prior map, walls included (``Scene.prior_obstacles``)."""
        return self._file.scene.prior_obstacles()

    def planner_grid(self) -> _core.OccupancyGrid:
        """The planner's ``OccupancyGrid``: the prior map rasterised (``path.planner`` scenarios only)."""
        return self._file.planner_grid()

    def potential_params(self) -> _core.PotentialParams:
        """``PotentialParams`` with the object's L, H, s1, s2 and this scenario's coefficients."""
        return self._file.scene.potential_params()

    def potential_object(self) -> _core.HyperellipticPotential:
        """The ``HyperellipticPotential`` of the carried object with this scenario's coefficients."""
        p = self.potential_params()
        return _core.HyperellipticPotential(p.length, p.width, n=p.n, B=p.B, d_max=p.d_max, d_min=p.d_min,
                                            s1=p.s1, s2=p.s2, normalization=p.normalization)

    def optimizer_settings(self, method: Optional[str] = None) -> _core.OptimizerSettings:
        """``OptimizerSettings`` for ``method`` (default: the scenario's), quick overrides included; its
        ``adaptive`` settings are the file's ``method.adaptive`` (or a profile's), robot_radius = robots.radius."""
        settings = self._file.quick_scene_settings()[1] if self._quick else self._file.scene.optimizer
        out = _core.OptimizerSettings(**{k: getattr(settings, k) for k in _fields(settings)})
        out.model = _METHOD_MODELS[method or self.method]
        out.adaptive.robot_radius = float(self.robots["radius"])  # the adaptive self-check's discs
        return out


# --------------------------------------------------------------------------- obstacle sets
def to_obstacle_set(spec: ObstacleSpec) -> _core.ObstacleSet:
    """The C++ ``ObstacleSet`` of an :class:`ObstacleSpec`."""
    return _core.ObstacleSet(
        boxes=[_core.BoxObstacle(center=np.array(b["center"]), size_x=b["size_x"], size_y=b["size_y"],
                                 theta=b["theta"]) for b in spec.boxes],
        circles=[_core.Circle(center=np.array(c["center"]), radius=c["radius"]) for c in spec.circles],
        polygons=[_core.ConvexPolygon(np.ascontiguousarray(p)) for p in spec.polygons],
        grids=[m["grid"] for m in spec.maps],
        grid_unknown_is_occupied=spec.unknown_is_occupied,
    )


def _workspace(workspace: Dict[str, Any]) -> _core.Workspace:
    return _core.Workspace(**{k: (np.array(v) if k in ("lower", "upper") else v) for k, v in workspace.items()})


def shape_polygons(spec: ObstacleSpec) -> List["NDArray[np.float64]"]:
    """Boxes (``make_box``) and polygons of a spec as (K, 2) counter-clockwise vertex arrays [m]."""
    boxes = [np.asarray(_core.make_box(np.array(b["center"]), b["size_x"], b["size_y"], b["theta"]).vertices)
             for b in spec.boxes]
    return boxes + [np.asarray(p) for p in spec.polygons]


def exact_obstacles(spec: ObstacleSpec, workspace: Optional[Dict[str, Any]] = None) -> _core.Obstacles:
    """The ``hyperspring.Obstacles`` (exact polygons and circles) of a set; walls added when on."""
    exact = _core.to_obstacles(to_obstacle_set(spec))
    return exact if workspace is None else _core.add_walls(_workspace(workspace), exact)


def obstacle_boundary_points(spec: ObstacleSpec, workspace: Optional[Dict[str, Any]] = None,
                             spacing: float = 0.02) -> "NDArray[np.float64]":
    """Points on the boundaries of every obstacle of a set, (M, 2) float64 [m].

    ``_core.boundary_points``: polygon and box edges and circles sampled every ``spacing`` [m];
    maps contribute ``occupied_boundary_points`` (blocked cells with a free 8-neighbour); with a
    ``workspace`` whose walls are on, the walls' inner faces too. These stand in for laser
    returns in the optimiser-only mode (``hyperspring optimize``).
    """
    ws = _workspace(workspace) if workspace is not None else _core.Workspace(walls=False)
    return np.ascontiguousarray(_core.boundary_points(to_obstacle_set(spec), ws, spacing), dtype=np.float64)


# --------------------------------------------------------------------------- loading
def load_scenario(path: PathLike) -> Scenario:
    """Read and validate a scenario file (the C++ loader; map files resolved relative to it).

    ``path`` may also name a scenario shipped with the package (``load_scenario("doorway")``,
    :func:`hyperspring.shipped.resolve`) when no such file exists.

    Raises
    ------
    ScenarioError
        The file is missing, not YAML, or any key is unknown, of the wrong type or out of
        range; the message names the file, the key path and what was expected.
    """
    if not Path(path).is_file():
        try:
            path = resolve(path)
        except FileNotFoundError:
            pass  # the C++ loader's own message names the missing file
    return Scenario(_core.load_scenario_file(os.fspath(path)))


def parse_scenario(raw: Union[str, Dict[str, Any]], source: str = "<string>", base_dir: PathLike = ".") -> Scenario:
    """Validate an already-parsed YAML document (see :func:`load_scenario`)."""
    text = raw if isinstance(raw, str) else yaml.safe_dump(raw, sort_keys=False)
    return Scenario(_core.parse_scenario_text(text, source, os.fspath(base_dir)))
