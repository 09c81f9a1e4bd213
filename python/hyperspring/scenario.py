"""Scenario files: a YAML description of one closed-loop transport task.

A scenario (``format: hyperspring-scenario/1``) holds everything in the C++
``Scene`` -- workspace, true obstacles, prior map, object, supports, robots,
start and goal, preplanned path, method and coefficients, laser, localisation,
controller, simulation, seed -- plus metadata: a name, a description and the
expected outcome of each method. :func:`load_scenario` validates every key
(unknown keys are errors) and raises :class:`ScenarioError` naming the file,
the key path and what was expected. SI units (metres, radians, seconds,
kilograms); an angle may also be written as a string ``"90deg"``.
The format reference is docs/scenarios.md.
"""
from __future__ import annotations

import copy
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np
import yaml

FORMAT = "hyperspring-scenario/1"
METHODS = ("hyperelliptic", "baseline", "none")
PathLike = Union[str, "os.PathLike[str]"]

__all__ = [
    "FORMAT", "METHODS", "ScenarioError", "Scenario", "ObstacleSpec", "Expected",
    "load_scenario", "parse_scenario", "rasterize", "obstacle_boundary_points",
]


class ScenarioError(ValueError):
    """A scenario file is unreadable or invalid. The message names the file, the key path and what was expected."""


# --------------------------------------------------------------------------- validation helpers
class _Ctx:
    """Where we are in the file, for error messages: ``paper.yaml: obstacles.boxes[2].size``."""

    def __init__(self, source: str, base_dir: Path):
        self.source = source
        self.base_dir = base_dir

    def fail(self, key: str, expected: str, got: Any = None, show_got: bool = True) -> "ScenarioError":
        msg = f"{self.source}: {key}: expected {expected}"
        if show_got:
            msg += f", got {_show(got)}"
        return ScenarioError(msg)


def _show(v: Any) -> str:
    if isinstance(v, str):
        return repr(v)
    if isinstance(v, dict):
        return "a mapping" if len(v) > 4 else repr(v)
    text = repr(v)
    return text if len(text) <= 80 else text[:77] + "..."


def _join(path: str, key: Union[str, int]) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else key


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _mapping(ctx: _Ctx, v: Any, path: str, allowed: Tuple[str, ...], required: Tuple[str, ...] = ()) -> dict:
    if v is None:
        v = {}
    if not isinstance(v, dict):
        raise ctx.fail(path or "top level", "a mapping with keys " + ", ".join(allowed), v)
    for k in v:
        if k not in allowed:
            hint = _closest(str(k), allowed)
            raise ScenarioError(
                f"{ctx.source}: {_join(path, str(k))}: unknown key"
                + (f" (did you mean {hint!r}?)" if hint else "")
                + f"; allowed keys: {', '.join(allowed)}"
            )
    for k in required:
        if k not in v:
            raise ScenarioError(f"{ctx.source}: {_join(path, k)}: missing required key")
    return v


def _closest(word: str, choices: Tuple[str, ...]) -> Optional[str]:
    import difflib

    m = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    return m[0] if m else None


def _number(ctx: _Ctx, v: Any, path: str, *, lo: Optional[float] = None, hi: Optional[float] = None,
            lo_open: bool = False, hi_open: bool = False, desc: str = "a number") -> float:
    if not _is_number(v) or not math.isfinite(float(v)):
        raise ctx.fail(path, _range_text(desc, lo, hi, lo_open, hi_open), v)
    x = float(v)
    if lo is not None and (x < lo or (lo_open and x == lo)):
        raise ctx.fail(path, _range_text(desc, lo, hi, lo_open, hi_open), v)
    if hi is not None and (x > hi or (hi_open and x == hi)):
        raise ctx.fail(path, _range_text(desc, lo, hi, lo_open, hi_open), v)
    return x


def _range_text(desc: str, lo, hi, lo_open, hi_open) -> str:
    if lo == 0 and lo_open and hi is None:
        return "a positive number" if desc == "a number" else desc + " > 0"
    parts = []
    if lo is not None:
        parts.append(("> " if lo_open else ">= ") + f"{lo:g}")
    if hi is not None:
        parts.append(("< " if hi_open else "<= ") + f"{hi:g}")
    return desc + (" " + " and ".join(parts) if parts else "")


def _positive(ctx, v, path):
    return _number(ctx, v, path, lo=0.0, lo_open=True)


def _nonneg(ctx, v, path):
    return _number(ctx, v, path, lo=0.0, desc="a number")


def _integer(ctx: _Ctx, v: Any, path: str, lo: Optional[int] = None) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or (lo is not None and v < lo):
        raise ctx.fail(path, "an integer" + (f" >= {lo}" if lo is not None else ""), v)
    return int(v)


def _bool(ctx: _Ctx, v: Any, path: str) -> bool:
    if not isinstance(v, bool):
        raise ctx.fail(path, "true or false", v)
    return v


def _choice(ctx: _Ctx, v: Any, path: str, choices: Tuple[str, ...]) -> str:
    if not isinstance(v, str) or v not in choices:
        raise ctx.fail(path, "one of " + ", ".join(choices), v)
    return v


def _angle(ctx: _Ctx, v: Any, path: str) -> float:
    """Radians, or a string ``"<number>deg"``."""
    if isinstance(v, str):
        s = v.strip()
        if s.endswith("deg"):
            try:
                x = float(s[:-3])
            except ValueError:
                x = math.nan
            if math.isfinite(x):
                return math.radians(x)
        raise ctx.fail(path, "an angle in radians or a string like '90deg'", v)
    return _number(ctx, v, path, desc="an angle in radians or a string like '90deg'")


def _vec2(ctx: _Ctx, v: Any, path: str, positive: bool = False) -> Tuple[float, float]:
    what = "a list of 2 positive numbers" if positive else "a list of 2 numbers [x, y]"
    if not isinstance(v, (list, tuple)) or len(v) != 2 or not all(_is_number(x) and math.isfinite(x) for x in v):
        raise ctx.fail(path, what, v)
    if positive and not all(x > 0 for x in v):
        raise ctx.fail(path, what, v)
    return float(v[0]), float(v[1])


def _pose(ctx: _Ctx, v: Any, path: str) -> Tuple[float, float, float]:
    what = "a pose [x, y, theta] (metres, metres, radians or '<n>deg')"
    if isinstance(v, dict):
        d = _mapping(ctx, v, path, ("x", "y", "theta"), ("x", "y"))
        return (_number(ctx, d["x"], _join(path, "x")), _number(ctx, d["y"], _join(path, "y")),
                _angle(ctx, d.get("theta", 0.0), _join(path, "theta")))
    if not isinstance(v, (list, tuple)) or len(v) not in (2, 3):
        raise ctx.fail(path, what, v)
    x = _number(ctx, v[0], _join(path, 0))
    y = _number(ctx, v[1], _join(path, 1))
    th = _angle(ctx, v[2], _join(path, 2)) if len(v) == 3 else 0.0
    return x, y, th


def _points(ctx: _Ctx, v: Any, path: str, min_rows: int) -> np.ndarray:
    what = f"a list of at least {min_rows} points [x, y]"
    if not isinstance(v, (list, tuple)) or len(v) < min_rows:
        raise ctx.fail(path, what, v)
    out = np.array([_vec2(ctx, p, _join(path, i)) for i, p in enumerate(v)], dtype=np.float64).reshape(-1, 2)
    return out


def _section(ctx: _Ctx, raw: Any, path: str, fields: Dict[str, Tuple[Callable, Any]]) -> dict:
    """A flat mapping of validated scalars: fields = {key: (validator(ctx, v, path), default)}."""
    d = _mapping(ctx, raw, path, tuple(fields))
    out = {}
    for key, (check, default) in fields.items():
        out[key] = check(ctx, d[key], _join(path, key)) if key in d else default
    return out


# --------------------------------------------------------------------------- the parsed model
@dataclass
class ObstacleSpec:
    """Obstacles of every kind, validated, SI units.

    boxes: dicts ``center`` (x, y) [m], ``size_x``, ``size_y`` [m], ``theta`` [rad];
    circles: dicts ``center``, ``radius`` [m]; polygons: (K, 2) float64 arrays,
    convex, counter-clockwise [m]; maps: dicts ``file`` (absolute path of the ROS
    map yaml), ``offset`` (dx, dy) [m] added to the map's origin, ``grid`` (the
    loaded ``OccupancyGrid``, origin already offset).
    """

    boxes: List[dict] = field(default_factory=list)
    circles: List[dict] = field(default_factory=list)
    polygons: List[np.ndarray] = field(default_factory=list)
    maps: List[dict] = field(default_factory=list)
    unknown_is_occupied: bool = False

    def count(self) -> int:
        return len(self.boxes) + len(self.circles) + len(self.polygons) + len(self.maps)


@dataclass
class Expected:
    """The outcome a scenario's author claims for one method (asserted by the tests)."""

    collided: Optional[bool] = None        # closed-loop run (simulator): any collision
    reached_goal: Optional[bool] = None    # closed-loop run: reached the goal
    optimize_collision_free: Optional[bool] = None  # `hyperspring optimize`: certified collision-free
    note: str = ""


_KINDS = ("boxes", "circles", "polygons", "maps")


def _polygon(ctx: _Ctx, v: Any, path: str) -> np.ndarray:
    d = _mapping(ctx, v, path, ("vertices",), ("vertices",))
    verts = _points(ctx, d["vertices"], _join(path, "vertices"), 3)
    k = len(verts)
    cross = []
    for i in range(k):
        a, b, c = verts[i], verts[(i + 1) % k], verts[(i + 2) % k]
        cross.append((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]))
        if np.hypot(*(b - a)) < 0.005:
            raise ctx.fail(_join(path, "vertices"), "no edge shorter than 5 mm", v["vertices"])
    if not all(c > 0 for c in cross):
        raise ctx.fail(_join(path, "vertices"), "a convex polygon with vertices counter-clockwise", v["vertices"])
    return verts


def _box(ctx: _Ctx, v: Any, path: str) -> dict:
    d = _mapping(ctx, v, path, ("center", "size", "theta"), ("center", "size"))
    sx, sy = _vec2(ctx, d["size"], _join(path, "size"), positive=True)
    return {"center": _vec2(ctx, d["center"], _join(path, "center")), "size_x": sx, "size_y": sy,
            "theta": _angle(ctx, d.get("theta", 0.0), _join(path, "theta"))}


def _circle(ctx: _Ctx, v: Any, path: str) -> dict:
    d = _mapping(ctx, v, path, ("center", "radius"), ("center", "radius"))
    return {"center": _vec2(ctx, d["center"], _join(path, "center")),
            "radius": _positive(ctx, d["radius"], _join(path, "radius"))}


def _map(ctx: _Ctx, v: Any, path: str) -> dict:
    d = _mapping(ctx, v, path, ("file", "offset"), ("file",))
    f = d["file"]
    if not isinstance(f, str) or not f:
        raise ctx.fail(_join(path, "file"), "the path of a ROS map yaml (relative to the scenario file)", f)
    file = Path(f)
    if not file.is_absolute():
        file = ctx.base_dir / file
    if not file.is_file():
        raise ScenarioError(f"{ctx.source}: {_join(path, 'file')}: map file {str(file)!r} does not exist")
    offset = _vec2(ctx, d.get("offset", [0.0, 0.0]), _join(path, "offset"))
    from .maps import load_ros_map

    try:
        grid = load_ros_map(file)
    except (OSError, ValueError) as e:
        raise ScenarioError(f"{ctx.source}: {_join(path, 'file')}: cannot load map {str(file)!r}: {e}") from None
    origin = np.asarray(grid.origin, dtype=float)
    grid.origin = (origin[0] + offset[0], origin[1] + offset[1])
    return {"file": str(file), "offset": offset, "grid": grid}


def _obstacle_set(ctx: _Ctx, raw: Any, path: str) -> ObstacleSpec:
    d = _mapping(ctx, raw, path, _KINDS + ("unknown_is_occupied",))
    out = ObstacleSpec()
    parsers = {"boxes": _box, "circles": _circle, "polygons": _polygon, "maps": _map}
    for kind in _KINDS:
        items = d.get(kind, [])
        if items is None:
            items = []
        if not isinstance(items, list):
            raise ctx.fail(_join(path, kind), f"a list of {kind}", items)
        getattr(out, kind).extend(parsers[kind](ctx, it, _join(_join(path, kind), i)) for i, it in enumerate(items))
    out.unknown_is_occupied = _bool(ctx, d.get("unknown_is_occupied", False), _join(path, "unknown_is_occupied"))
    return out


def _translate(kind: str, item: Any, offset: Tuple[float, float]) -> Any:
    dx, dy = offset
    if kind in ("boxes", "circles"):
        item = dict(item)
        item["center"] = (item["center"][0] + dx, item["center"][1] + dy)
        return item
    if kind == "polygons":
        return item + np.array([dx, dy])
    item = dict(item)  # maps: shift the grid's origin on a copy
    from ._core import OccupancyGrid

    g = item["grid"]
    o = np.asarray(g.origin, dtype=float)
    item["grid"] = OccupancyGrid(g.cells, g.resolution, (o[0] + dx, o[1] + dy))
    item["offset"] = (item["offset"][0] + dx, item["offset"][1] + dy)
    return item


def _prior_map(ctx: _Ctx, raw: Any, truth: ObstacleSpec) -> ObstacleSpec:
    path = "prior_map"
    d = _mapping(ctx, raw, path, ("same_as_truth", "obstacles", "missing", "moved", "added"))
    if "obstacles" in d:
        for k in ("missing", "moved", "added", "same_as_truth"):
            if k in d:
                raise ScenarioError(f"{ctx.source}: {path}.{k}: not allowed together with prior_map.obstacles "
                                    "(give either a separate obstacle set or differences from the truth)")
        return _obstacle_set(ctx, d["obstacles"], _join(path, "obstacles"))
    if "same_as_truth" in d:
        _bool(ctx, d["same_as_truth"], _join(path, "same_as_truth"))
    prior = ObstacleSpec(boxes=list(truth.boxes), circles=list(truth.circles), polygons=list(truth.polygons),
                         maps=list(truth.maps), unknown_is_occupied=truth.unknown_is_occupied)
    # moved: {kind: [{index, offset}]}
    mv = _mapping(ctx, d.get("moved"), _join(path, "moved"), _KINDS)
    for kind in _KINDS:
        items = mv.get(kind) or []
        kpath = _join(_join(path, "moved"), kind)
        if not isinstance(items, list):
            raise ctx.fail(kpath, "a list of {index, offset}", items)
        for i, it in enumerate(items):
            ipath = _join(kpath, i)
            e = _mapping(ctx, it, ipath, ("index", "offset"), ("index", "offset"))
            idx = _index(ctx, e["index"], _join(ipath, "index"), len(getattr(truth, kind)), kind)
            getattr(prior, kind)[idx] = _translate(kind, getattr(truth, kind)[idx],
                                                   _vec2(ctx, e["offset"], _join(ipath, "offset")))
    # missing: {kind: [index, ...]} -- in the truth, absent from the prior map
    ms = _mapping(ctx, d.get("missing"), _join(path, "missing"), _KINDS)
    for kind in _KINDS:
        items = ms.get(kind) or []
        kpath = _join(_join(path, "missing"), kind)
        if not isinstance(items, list):
            raise ctx.fail(kpath, f"a list of indices into obstacles.{kind}", items)
        drop = {_index(ctx, it, _join(kpath, i), len(getattr(truth, kind)), kind) for i, it in enumerate(items)}
        setattr(prior, kind, [x for j, x in enumerate(getattr(prior, kind)) if j not in drop])
    # added: an obstacle set only the prior map has
    if "added" in d:
        add = _obstacle_set(ctx, d["added"], _join(path, "added"))
        for kind in _KINDS:
            getattr(prior, kind).extend(getattr(add, kind))
    return prior


def _index(ctx: _Ctx, v: Any, path: str, n: int, kind: str) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < n:
        raise ctx.fail(path, f"an index into obstacles.{kind} (0 … {n - 1})" if n else
                       f"no index (obstacles.{kind} is empty)", v)
    return v


# Scalar sections: key -> (validator, default). Defaults are the C++ Scene's (scene.hpp).
def _fields_potential():
    return {
        "n": (lambda c, v, p: _number(c, v, p, lo=1.0), 10.0),
        "B": (_nonneg, 0.020),
        "d_max": (_positive, 1.0),
        "d_min": (_positive, 1.25),
        "normalization": (lambda c, v, p: _choice(c, v, p, ("active", "all_points", "sum")), "active"),
    }


def _fields_optimizer():
    return {
        "k": (_positive, 3.0),
        "iterations": (lambda c, v, p: _integer(c, v, p, 1), 30),
        "order": (lambda c, v, p: _choice(c, v, p, ("sweep_major", "point_major")), "sweep_major"),
        "levenberg": (_positive, 1e-3),
        "max_step": (_positive, 0.05),
        "max_dtheta": (_positive, 0.1),
        "tolerance": (_nonneg, 1e-6),
    }


def _fields_baseline():
    return {"radius": (_positive, 0.6), "k": (_nonneg, 0.05)}


def _fields_laser():
    return {
        "beams": (lambda c, v, p: _integer(c, v, p, 1), 1000),
        "angle_min": (_angle, -math.pi),
        "angle_increment": (lambda c, v, p: _positive_angle(c, v, p), 2.0 * math.pi / 1000.0),
        "range_min": (_nonneg, 0.0),
        "range_max": (_positive, 4.0),
        "noise_std": (_nonneg, 0.0),
        "dropout_probability": (lambda c, v, p: _number(c, v, p, lo=0.0, hi=1.0, hi_open=True), 0.0),
    }


def _positive_angle(ctx, v, path):
    x = _angle(ctx, v, path)
    if not x > 0:
        raise ctx.fail(path, "a positive angle", v)
    return x


_FIELDS = {
    "workspace": lambda: {
        "lower": (_vec2, (-1.5, -1.5)),
        "upper": (_vec2, (7.5, 7.5)),
        "walls": (_bool, True),
        "wall_thickness": (lambda c, v, p: _number(c, v, p, lo=0.05, lo_open=True), 0.2),
    },
    "object": lambda: {"length": (_positive, 2.0), "width": (_positive, 0.4), "mass": (_positive, 10.0)},
    "robots": lambda: {
        "radius": (_positive, 0.2), "mass": (_positive, 30.0),
        "max_speed": (_positive, 0.5), "max_acceleration": (_positive, 1.0),
    },
    "localization": lambda: {"drift_xy": (_nonneg, 0.0), "drift_theta": (_nonneg, 0.0)},
    "controller": lambda: {
        "control_rate": (_positive, 20.0), "replan_rate": (_positive, 2.0), "cruise_speed": (_positive, 0.4),
        "kp": (_positive, 2.0), "lookahead": (_positive, 0.15), "goal_tolerance": (_positive, 0.05),
        "goal_heading_tolerance": (_positive, 0.05), "cull_margin": (_nonneg, 0.1), "point_spacing": (_nonneg, 0.0),
    },
    "simulation": lambda: {
        "physics_rate": (_positive, 120.0),
        "velocity_iterations": (lambda c, v, p: _integer(c, v, p, 1), 8),
        "position_iterations": (lambda c, v, p: _integer(c, v, p, 1), 3),
        "timeout": (_positive, 120.0),
        "max_formation_error": (_positive, 0.1),
        "max_joint_force": (_positive, 2000.0),
        "stop_on_collision": (_bool, False),
    },
}

_TOP_KEYS = ("format", "name", "description", "seed", "workspace", "obstacles", "prior_map", "object", "supports",
             "robots", "start", "goal", "path", "method", "sensor", "localization", "controller", "simulation",
             "expected", "quick")


@dataclass
class Scenario:
    """A validated scenario: metadata plus everything a ``hyperspring.Scene`` needs.

    Attributes are plain Python values in SI units (see docs/scenarios.md); build the
    C++ scene with :meth:`scene`.
    """

    name: str
    description: str
    source: str                      # the file it was read from (or "<string>")
    base_dir: Path
    seed: int
    workspace: dict
    obstacles: ObstacleSpec
    prior_map: ObstacleSpec
    object: dict                     # length, width, mass [m, m, kg]
    supports: Tuple[float, float]    # s1, s2 [m]
    robots: dict
    start: Tuple[float, float, float]
    goal: Tuple[float, float, float]
    path: dict                       # points, heading_rule, waypoints (K×2) or planner (dict)
    method: str                      # default method
    potential: dict
    optimizer: dict
    baseline: dict
    laser: dict
    localization: dict
    controller: dict
    simulation: dict
    expected: Dict[str, Expected]
    quick: dict                      # overrides for --quick runs: {section: {key: value}}
    _waypoints_cache: Optional[np.ndarray] = field(default=None, repr=False)
    planner_result: Any = field(default=None, repr=False)

    # ---------------------------------------------------------------- derived
    @property
    def robot_distance(self) -> float:
        """C = s2 − s1 [m]."""
        return self.supports[1] - self.supports[0]

    def with_overrides(self, *, method: Optional[str] = None, seed: Optional[int] = None,
                       quick: bool = False) -> "Scenario":
        """A copy with another default method, seed, and/or the file's ``quick`` overrides applied."""
        s = copy.copy(self)
        for sec in ("optimizer", "laser", "controller", "simulation", "potential", "baseline", "localization"):
            setattr(s, sec, dict(getattr(self, sec)))
        s.path = dict(self.path)
        if method is not None:
            if method not in METHODS:
                raise ScenarioError(f"{self.source}: method: expected one of {', '.join(METHODS)}, got {method!r}")
            s.method = method
        if seed is not None:
            s.seed = int(seed)
        if quick:
            for sec, values in self.quick.items():
                getattr(s, sec).update(values)
            if "points" in self.quick.get("path", {}):
                s._waypoints_cache = None
        return s

    def waypoints(self) -> np.ndarray:
        """Via-points of the object's centre (K×2 float64 [m]): the file's, or the A* path on the prior map."""
        if self._waypoints_cache is None:
            if self.path.get("planner") is None:
                self._waypoints_cache = np.asarray(self.path.get("waypoints", np.zeros((0, 2))), dtype=np.float64)
            else:
                self._waypoints_cache = self._plan()
        return self._waypoints_cache

    def _plan(self) -> np.ndarray:
        from . import _core

        p = self.path["planner"]
        grid = rasterize(self.prior_map, self.workspace, p["resolution"])
        settings = _core.PlannerSettings(clearance=p["clearance"], unknown_is_occupied=p["unknown_is_occupied"],
                                         diagonal=p["diagonal"], shortcut=p["shortcut"], points=self.path["points"])
        try:
            res = _core.plan_path(grid, self.start[:2], self.goal[:2], settings)
        except _core.NoPathError as e:
            raise ScenarioError(f"{self.source}: path.planner: no path on the prior map with clearance "
                                f"{p['clearance']:g} m: {e}") from None
        except ValueError as e:
            raise ScenarioError(f"{self.source}: path.planner: {e}") from None
        self.planner_result = res
        return np.ascontiguousarray(res.path, dtype=np.float64)

    def preplanned(self):
        """The preplanned path, as ``Scene.preplanned_path()`` builds it (same library calls).

        Returns a namespace with ``object_poses`` (N×3 [m, m, rad]), ``P``, ``Q`` (N×2 [m],
        robot 1 and 2 at s1, s2) and ``theta`` (N [rad]).
        """
        from types import SimpleNamespace

        from . import _core

        poly = [np.array(self.start[:2])]
        for w in self.waypoints():
            if np.linalg.norm(w - poly[-1]) > 1e-9:
                poly.append(np.array(w))
        g = np.array(self.goal[:2])
        if np.linalg.norm(g - poly[-1]) > 1e-9:
            poly.append(g)
        else:
            poly[-1] = g
        centres = np.asarray(_core.resample_polyline(np.ascontiguousarray(np.vstack(poly)), self.path["points"]))
        theta = np.asarray(_core.path_headings(centres, getattr(_core.HeadingRule, self.path["heading_rule"]),
                                               self.start[2], self.goal[2]))
        u = np.column_stack([np.cos(theta), np.sin(theta)])
        return SimpleNamespace(object_poses=np.column_stack([centres, theta]), P=centres + self.supports[0] * u,
                               Q=centres + self.supports[1] * u, theta=theta)

    def scene(self, method: Optional[str] = None):
        """The C++ ``hyperspring.Scene`` for this scenario (``method`` overrides the default)."""
        from . import _core

        m = method or self.method
        scene = _core.Scene(
            workspace=_core.Workspace(lower=np.array(self.workspace["lower"]), upper=np.array(self.workspace["upper"]),
                                      walls=self.workspace["walls"], wall_thickness=self.workspace["wall_thickness"]),
            obstacles=to_obstacle_set(self.obstacles),
            prior_map=to_obstacle_set(self.prior_map),
            object=_core.ObjectSpec(length=self.object["length"], width=self.object["width"],
                                    mass=self.object["mass"], s1=self.supports[0], s2=self.supports[1]),
            robot=_core.RobotSpec(**self.robots),
            start=np.array(self.start), goal=np.array(self.goal),
            waypoints=self.waypoints(),
            path_points=self.path["points"],
            heading_rule=getattr(_core.HeadingRule, self.path["heading_rule"]),
            potential=self.potential_params(),
            optimizer=self.optimizer_settings(m),
            laser=_core.LaserSettings(**self.laser),
            localization=_core.LocalizationSettings(**self.localization),
            controller=_core.ControllerSettings(**self.controller),
            simulation=_core.SimulationSettings(**self.simulation),
            seed=self.seed,
        )
        return scene

    def potential_params(self):
        from . import _core

        p = self.potential
        return _core.PotentialParams(length=self.object["length"], width=self.object["width"], n=p["n"], B=p["B"],
                                     d_max=p["d_max"], d_min=p["d_min"], s1=self.supports[0], s2=self.supports[1],
                                     normalization=getattr(_core.Normalization, p["normalization"]))

    def potential_object(self):
        """The ``HyperellipticPotential`` of the carried object with this scenario's coefficients."""
        from . import _core

        p = self.potential
        return _core.HyperellipticPotential(self.object["length"], self.object["width"], n=p["n"], B=p["B"],
                                            d_max=p["d_max"], d_min=p["d_min"], s1=self.supports[0],
                                            s2=self.supports[1],
                                            normalization=getattr(_core.Normalization, p["normalization"]))

    def optimizer_settings(self, method: Optional[str] = None):
        from . import _core

        m = method or self.method
        model = {"hyperelliptic": "hyperelliptic", "baseline": "compression_spring", "none": "none"}[m]
        o = self.optimizer
        return _core.OptimizerSettings(k=o["k"], iterations=o["iterations"], order=getattr(_core.IterationOrder, o["order"]),
                                       model=getattr(_core.ObstacleModel, model), levenberg=o["levenberg"],
                                       max_step=o["max_step"], max_dtheta=o["max_dtheta"], tolerance=o["tolerance"],
                                       baseline_radius=self.baseline["radius"], baseline_k=self.baseline["k"])


def to_obstacle_set(spec: ObstacleSpec):
    """The C++ ``ObstacleSet`` of an :class:`ObstacleSpec`."""
    from . import _core

    return _core.ObstacleSet(
        boxes=[_core.BoxObstacle(center=np.array(b["center"]), size_x=b["size_x"], size_y=b["size_y"],
                                 theta=b["theta"]) for b in spec.boxes],
        circles=[_core.Circle(center=np.array(c["center"]), radius=c["radius"]) for c in spec.circles],
        polygons=[_core.ConvexPolygon(np.ascontiguousarray(p)) for p in spec.polygons],
        grids=[m["grid"] for m in spec.maps],
        grid_unknown_is_occupied=spec.unknown_is_occupied,
    )


# --------------------------------------------------------------------------- geometry in NumPy
def _box_vertices(b: dict) -> np.ndarray:
    hx, hy = b["size_x"] / 2.0, b["size_y"] / 2.0
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = math.cos(b["theta"]), math.sin(b["theta"])
    return local @ np.array([[c, s], [-s, c]]) + np.asarray(b["center"])


def shape_polygons(spec: ObstacleSpec) -> List[np.ndarray]:
    """Boxes and polygons of a spec as (K, 2) counter-clockwise vertex arrays [m] (maps and circles excluded)."""
    return [_box_vertices(b) for b in spec.boxes] + [np.asarray(p) for p in spec.polygons]


def _polygon_sdf(points: np.ndarray, verts: np.ndarray) -> np.ndarray:
    """Signed distance of points (M, 2) to a convex CCW polygon [m] (negative inside)."""
    k = len(verts)
    dist = np.full(len(points), np.inf)
    inside = np.ones(len(points), dtype=bool)
    for i in range(k):
        a, b = verts[i], verts[(i + 1) % k]
        e = b - a
        w = points - a
        t = np.clip((w @ e) / (e @ e), 0.0, 1.0)
        dist = np.minimum(dist, np.hypot(*(w - t[:, None] * e).T))
        inside &= (e[0] * w[:, 1] - e[1] * w[:, 0]) > 0
    return np.where(inside, -dist, dist)


def rasterize(spec: ObstacleSpec, workspace: dict, resolution: float):
    """An ``OccupancyGrid`` of an obstacle set for the global planner.

    If the set holds a map, the grid is the (first) map's, with every other obstacle burnt
    in; otherwise a free grid covering the workspace at ``resolution`` [m]. A cell is
    occupied when any obstacle comes within half a cell diagonal of its centre (so thin
    obstacles are never lost). Unknown cells are kept as unknown (-1).
    """
    from . import _core

    if spec.maps:
        base = spec.maps[0]["grid"]
        cells = np.array(base.cells, dtype=np.int8)
        res = float(base.resolution)
        origin = np.asarray(base.origin, dtype=float)
        others = spec.maps[1:]
    else:
        lo, hi = np.asarray(workspace["lower"]), np.asarray(workspace["upper"])
        res = float(resolution)
        cols, rows = int(math.ceil((hi[0] - lo[0]) / res - 1e-9)), int(math.ceil((hi[1] - lo[1]) / res - 1e-9))
        cells = np.zeros((rows, cols), dtype=np.int8)
        origin = lo.astype(float)
        others = []
    rows, cols = cells.shape
    xs = origin[0] + (np.arange(cols) + 0.5) * res
    ys = origin[1] + (np.arange(rows) + 0.5) * res
    X, Y = np.meshgrid(xs, ys)
    centres = np.column_stack([X.ravel(), Y.ravel()])
    margin = res * math.sqrt(0.5)
    occ = np.zeros(len(centres), dtype=bool)
    for verts in shape_polygons(spec):
        lo_v, hi_v = verts.min(axis=0) - margin, verts.max(axis=0) + margin
        sel = np.all((centres >= lo_v) & (centres <= hi_v), axis=1)
        if sel.any():
            occ[np.flatnonzero(sel)[_polygon_sdf(centres[sel], verts) <= margin]] = True
    for c in spec.circles:
        occ |= np.hypot(centres[:, 0] - c["center"][0], centres[:, 1] - c["center"][1]) <= c["radius"] + margin
    for m in others:  # further maps: mark the cells whose centres fall on their occupied cells
        g = m["grid"]
        gc = np.array(g.cells)
        go = np.asarray(g.origin, dtype=float)
        cc = np.floor((centres[:, 0] - go[0]) / g.resolution).astype(int)
        rr = np.floor((centres[:, 1] - go[1]) / g.resolution).astype(int)
        ok = (rr >= 0) & (rr < gc.shape[0]) & (cc >= 0) & (cc < gc.shape[1])
        vals = np.zeros(len(centres), dtype=np.int8)
        vals[ok] = gc[rr[ok], cc[ok]]
        occ |= vals == 100
        if spec.unknown_is_occupied:
            occ |= vals == -1
    flat = cells.ravel()
    flat[occ] = 100
    if spec.unknown_is_occupied:
        flat[flat == -1] = 100
    return _core.OccupancyGrid(flat.reshape(rows, cols), res, (float(origin[0]), float(origin[1])))


def obstacle_boundary_points(spec: ObstacleSpec, workspace: Optional[dict] = None, spacing: float = 0.02) -> np.ndarray:
    """Points on the boundaries of every obstacle of a set, (M, 2) float64 [m].

    Polygon and box edges and circles are sampled every ``spacing`` [m]; maps contribute
    their occupied boundary cells' centres; with a ``workspace`` whose walls are on, the
    walls' inner faces are sampled too. These stand in for laser returns in the
    optimiser-only mode (``hyperspring optimize``).
    """
    pts: List[np.ndarray] = []
    for verts in shape_polygons(spec):
        for i in range(len(verts)):
            a, b = verts[i], verts[(i + 1) % len(verts)]
            n = max(1, int(math.ceil(np.hypot(*(b - a)) / spacing)))
            t = np.arange(n)[:, None] / n
            pts.append(a + t * (b - a))
    for c in spec.circles:
        n = max(8, int(math.ceil(2 * math.pi * c["radius"] / spacing)))
        a = np.arange(n) * 2 * math.pi / n
        pts.append(np.column_stack([c["center"][0] + c["radius"] * np.cos(a), c["center"][1] + c["radius"] * np.sin(a)]))
    for m in spec.maps:
        g = m["grid"]
        gc = np.array(g.cells)
        blocked = (gc == 100) | ((gc == -1) if spec.unknown_is_occupied else False)
        pad = np.pad(blocked, 1, constant_values=False)
        border = blocked & ~(pad[:-2, 1:-1] & pad[2:, 1:-1] & pad[1:-1, :-2] & pad[1:-1, 2:])
        r, c = np.nonzero(border)
        o = np.asarray(g.origin, dtype=float)
        pts.append(np.column_stack([o[0] + (c + 0.5) * g.resolution, o[1] + (r + 0.5) * g.resolution]))
    if workspace is not None and workspace.get("walls"):
        (x0, y0), (x1, y1) = workspace["lower"], workspace["upper"]
        corners = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
        for i in range(4):
            a, b = corners[i], corners[(i + 1) % 4]
            n = max(1, int(math.ceil(np.hypot(*(b - a)) / spacing)))
            pts.append(a + (np.arange(n)[:, None] / n) * (b - a))
    if not pts:
        return np.zeros((0, 2))
    return np.ascontiguousarray(np.vstack(pts), dtype=np.float64)


def exact_obstacles(spec: ObstacleSpec, workspace: Optional[dict] = None):
    """The ``hyperspring.Obstacles`` (exact polygons and circles) of a set; walls added when on."""
    from . import _core

    polys = [_core.ConvexPolygon(np.ascontiguousarray(v)) for v in shape_polygons(spec)]
    for m in spec.maps:
        polys.extend(_core.merge_occupied_cells(m["grid"], spec.unknown_is_occupied))
    if workspace is not None and workspace.get("walls"):
        (x0, y0), (x1, y1) = workspace["lower"], workspace["upper"]
        t = workspace["wall_thickness"]
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        sx, sy = x1 - x0 + 2 * t, y1 - y0 + 2 * t
        for cx, cy, a, b in ((mx, y0 - t / 2, sx, t), (mx, y1 + t / 2, sx, t), (x0 - t / 2, my, t, sy),
                             (x1 + t / 2, my, t, sy)):
            polys.append(_core.ConvexPolygon(np.ascontiguousarray(
                _box_vertices({"center": (cx, cy), "size_x": a, "size_y": b, "theta": 0.0}))))
    circles = [_core.Circle(center=np.array(c["center"]), radius=c["radius"]) for c in spec.circles]
    return _core.Obstacles(polygons=polys, circles=circles)


# --------------------------------------------------------------------------- loading
def load_scenario(path: PathLike) -> Scenario:
    """Read and validate a scenario file.

    Parameters
    ----------
    path : str or os.PathLike
        A YAML file with ``format: hyperspring-scenario/1``. Map files are resolved
        relative to it.

    Raises
    ------
    ScenarioError
        The file is missing, not YAML, or any key is unknown, of the wrong type or out of
        range; the message names the file, the key path and what was expected.
    """
    p = Path(path)
    if not p.is_file():
        raise ScenarioError(f"{p}: scenario file does not exist")
    try:
        raw = yaml.safe_load(p.read_text())
    except yaml.YAMLError as e:
        raise ScenarioError(f"{p.name}: not valid YAML: {e}") from None
    return parse_scenario(raw, source=p.name, base_dir=p.resolve().parent)


def parse_scenario(raw: Any, source: str = "<string>", base_dir: PathLike = ".") -> Scenario:
    """Validate an already-parsed YAML document (see :func:`load_scenario`)."""
    ctx = _Ctx(source, Path(base_dir))
    d = _mapping(ctx, raw, "", _TOP_KEYS, ("format", "name", "obstacles", "start", "goal"))
    if d["format"] != FORMAT:
        raise ctx.fail("format", repr(FORMAT), d["format"])
    name = d["name"]
    if not isinstance(name, str) or not name:
        raise ctx.fail("name", "a non-empty string", name)
    desc = d.get("description", "")
    if not isinstance(desc, str):
        raise ctx.fail("description", "a string", desc)
    seed = _integer(ctx, d.get("seed", 0), "seed", 0)

    sections = {k: _section(ctx, d.get(k), k, f()) for k, f in _FIELDS.items()}
    ws = sections["workspace"]
    if not (ws["upper"][0] > ws["lower"][0] and ws["upper"][1] > ws["lower"][1]):
        raise ctx.fail("workspace.upper", f"a corner above and right of workspace.lower {list(ws['lower'])}",
                       list(ws["upper"]))
    truth = _obstacle_set(ctx, d["obstacles"], "obstacles")
    prior = _prior_map(ctx, d.get("prior_map"), truth)

    obj = sections["object"]
    sup = _mapping(ctx, d.get("supports"), "supports", ("s1", "s2", "robot_distance"))
    if "robot_distance" in sup:
        if "s1" in sup or "s2" in sup:
            raise ScenarioError(f"{source}: supports.robot_distance: give either robot_distance or s1 and s2, not both")
        C = _positive(ctx, sup["robot_distance"], "supports.robot_distance")
        s1, s2 = -C / 2.0, C / 2.0
    elif "s1" in sup or "s2" in sup:
        s1 = _number(ctx, sup.get("s1"), "supports.s1")
        s2 = _number(ctx, sup.get("s2"), "supports.s2")
    else:
        s1, s2 = -obj["length"] * 3 / 8, obj["length"] * 3 / 8
    half = obj["length"] / 2.0
    if not -half <= s1 < s2 <= half:
        raise ctx.fail("supports", f"-L/2 <= s1 < s2 <= L/2 with L = {obj['length']:g} m", {"s1": s1, "s2": s2})

    start = _pose(ctx, d["start"], "start")
    goal = _pose(ctx, d["goal"], "goal")
    path = _path(ctx, d.get("path"))

    meth = d.get("method")
    if isinstance(meth, str):
        meth = {"default": meth}
    m = _mapping(ctx, meth, "method", ("default", "potential", "optimizer", "baseline"))
    method = _choice(ctx, m.get("default", "hyperelliptic"), "method.default", METHODS)
    potential = _section(ctx, m.get("potential"), "method.potential", _fields_potential())
    if potential["d_max"] > potential["d_min"]:
        raise ctx.fail("method.potential.d_max", f"<= d_min = {potential['d_min']:g}", potential["d_max"])
    optimizer = _section(ctx, m.get("optimizer"), "method.optimizer", _fields_optimizer())
    baseline = _section(ctx, m.get("baseline"), "method.baseline", _fields_baseline())

    sensor = _mapping(ctx, d.get("sensor"), "sensor", ("laser",))
    laser = _section(ctx, sensor.get("laser"), "sensor.laser", _fields_laser())
    if (laser["beams"] - 1) * laser["angle_increment"] >= 2 * math.pi + 1e-9:
        raise ctx.fail("sensor.laser.angle_increment", f"(beams - 1) * angle_increment < 2 pi with beams = {laser['beams']}",
                       laser["angle_increment"])
    if laser["range_min"] >= laser["range_max"]:
        raise ctx.fail("sensor.laser.range_min", f"< range_max = {laser['range_max']:g}", laser["range_min"])
    ctl, sim = sections["controller"], sections["simulation"]
    if ctl["cruise_speed"] > sections["robots"]["max_speed"]:
        raise ctx.fail("controller.cruise_speed", f"<= robots.max_speed = {sections['robots']['max_speed']:g}",
                       ctl["cruise_speed"])
    if ctl["replan_rate"] > ctl["control_rate"]:
        raise ctx.fail("controller.replan_rate", f"<= controller.control_rate = {ctl['control_rate']:g}",
                       ctl["replan_rate"])
    if ctl["control_rate"] > sim["physics_rate"]:
        raise ctx.fail("controller.control_rate", f"<= simulation.physics_rate = {sim['physics_rate']:g}",
                       ctl["control_rate"])

    expected = _expected(ctx, d.get("expected"))
    quick = _quick(ctx, d.get("quick"))

    return Scenario(name=name, description=desc.strip(), source=source, base_dir=Path(base_dir), seed=seed,
                    workspace=ws, obstacles=truth, prior_map=prior, object=obj, supports=(s1, s2),
                    robots=sections["robots"], start=start, goal=goal, path=path, method=method, potential=potential,
                    optimizer=optimizer, baseline=baseline, laser=laser, localization=sections["localization"],
                    controller=ctl, simulation=sim, expected=expected, quick=quick)


def _path(ctx: _Ctx, raw: Any) -> dict:
    d = _mapping(ctx, raw, "path", ("points", "heading_rule", "waypoints", "planner"))
    out = {
        "points": _integer(ctx, d.get("points", 30), "path.points", 2),
        "heading_rule": _choice(ctx, d.get("heading_rule", "interpolate"), "path.heading_rule", ("interpolate", "tangent")),
        "waypoints": np.zeros((0, 2)),
        "planner": None,
    }
    if "waypoints" in d and "planner" in d:
        raise ScenarioError(f"{ctx.source}: path.planner: give either path.waypoints or path.planner, not both")
    if "waypoints" in d:
        out["waypoints"] = _points(ctx, d["waypoints"], "path.waypoints", 0) if d["waypoints"] else np.zeros((0, 2))
    if "planner" in d:
        pl = _mapping(ctx, d["planner"], "path.planner",
                      ("type", "clearance", "resolution", "diagonal", "shortcut", "unknown_is_occupied"), ("type",))
        out["planner"] = {
            "type": _choice(ctx, pl["type"], "path.planner.type", ("astar",)),
            "clearance": _nonneg(ctx, pl.get("clearance", 0.3), "path.planner.clearance"),
            "resolution": _positive(ctx, pl.get("resolution", 0.05), "path.planner.resolution"),
            "diagonal": _bool(ctx, pl.get("diagonal", True), "path.planner.diagonal"),
            "shortcut": _bool(ctx, pl.get("shortcut", True), "path.planner.shortcut"),
            "unknown_is_occupied": _bool(ctx, pl.get("unknown_is_occupied", True), "path.planner.unknown_is_occupied"),
        }
    return out


def _expected(ctx: _Ctx, raw: Any) -> Dict[str, Expected]:
    d = _mapping(ctx, raw, "expected", METHODS)
    out = {}
    for m, v in d.items():
        path = _join("expected", m)
        e = _mapping(ctx, v, path, ("collided", "reached_goal", "optimize_collision_free", "note"))
        note = e.get("note", "")
        if not isinstance(note, str):
            raise ctx.fail(_join(path, "note"), "a string", note)
        out[m] = Expected(
            collided=_bool(ctx, e["collided"], _join(path, "collided")) if "collided" in e else None,
            reached_goal=_bool(ctx, e["reached_goal"], _join(path, "reached_goal")) if "reached_goal" in e else None,
            optimize_collision_free=(_bool(ctx, e["optimize_collision_free"], _join(path, "optimize_collision_free"))
                                     if "optimize_collision_free" in e else None),
            note=note.strip(),
        )
    return out


def _quick(ctx: _Ctx, raw: Any) -> dict:
    """``quick:`` overrides for reduced, faster runs (``--quick``, the tests): a subset of the sections above."""
    fields = {
        "sensor.laser": _fields_laser(), "method.optimizer": _fields_optimizer(),
        "controller": _FIELDS["controller"](), "simulation": _FIELDS["simulation"](),
    }
    d = _mapping(ctx, raw, "quick", ("laser", "optimizer", "controller", "simulation"))
    out = {}
    for key, sec in (("laser", "sensor.laser"), ("optimizer", "method.optimizer"), ("controller", "controller"),
                     ("simulation", "simulation")):
        if key in d:
            sub = _mapping(ctx, d[key], _join("quick", key), tuple(fields[sec]))
            out[key] = {k: fields[sec][k][0](ctx, v, _join(_join("quick", key), k)) for k, v in sub.items()}
    return out
