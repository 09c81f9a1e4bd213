"""The map-based family kinds: ``map`` (ROS maps with random start/goal pairs) and ``barn`` (BARN worlds).

Both perturb the prior map with seeded fractions of missing and moved obstacles
(and, for ``map``, added ones) and preplan on the prior map by A* or, with the
parameter ``planner: se2``, by the SE(2) planner of the carried system. Lengths in
metres, angles in radians.
"""
from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

import yaml

from .. import _core
from .. import yaml_limits as bounded_yaml
from ..maps import load_ros_map
from ..safe_io import read_json, read_text
from .._optional import optional_module
from ..yaml_limits import short_repr
from .params import FamilyError, ParamSpec
from .generators import SCENARIO_FORMAT, _Kind, _base_raw, _box, _object_specs, _scene

_PLAN = {"type": "astar", "clearance": 0.3, "resolution": 0.05, "unknown_is_occupied": True}
_SE2 = {"type": "se2", "planner": "rrt_connect", "margin": 0.05, "iterations": 20000}
PLANNER_SPEC = ParamSpec("astar", choices=("astar", "se2"), what="the preplanner on the prior map", own_stream=True)


def _preplanned(params: Dict[str, Any], seed: int, points: int = 30) -> Dict[str, Any]:
    """The scene's `path:`: A* on the prior map (``planner: astar``) or the SE(2) planner (``se2``, seeded by
    the scene's seed, so deterministic); when it finds nothing the A* fallbacks of _planner_paths follow."""
    if params["planner"] == "se2":
        return {"points": points, "heading_rule": "interpolate", "planner": dict(_SE2, seed=int(seed))}
    return {"points": points, "heading_rule": "interpolate", "planner": dict(_PLAN)}


def _planner_paths(params: Dict[str, Any], points: int = 30) -> List[Dict[str, Any]]:
    """`path:` alternatives when the preplanner finds nothing: (after SE(2), A* with 0.3 m clearance) A* with
    0.2, 0.1 m, then the straight line."""
    first = [0.3] if params["planner"] == "se2" else []
    alts = [{"points": points, "heading_rule": "interpolate", "planner": dict(_PLAN, clearance=c)}
            for c in first + [0.2, 0.1]]
    return alts + [{"points": points, "heading_rule": "interpolate", "waypoints": []}]


def _perturb(rng, count: int, missing: float, moved: float, distance: float, kind: str):
    """Prior-map differences over obstacles 0..count-1 of one kind: each independently missing (probability
    ``missing``), moved by ``distance`` in a random direction (``moved``), or exact."""
    out_missing, out_moved = [], []
    for i in range(count):
        u = rng.random()
        a = rng.uniform(0.0, 2 * math.pi)
        if u < missing:
            out_missing.append(i)
        elif u < missing + moved:
            out_moved.append({"index": i, "offset": [distance * math.cos(a), distance * math.sin(a)]})
    prior: Dict[str, Dict[str, Any]] = {}
    if out_missing:
        prior["missing"] = {kind: out_missing}
    if out_moved:
        prior["moved"] = {kind: out_moved}
    return prior, len(out_missing), len(out_moved)


# --------------------------------------------------------------------------- ROS maps
@lru_cache(maxsize=8)
def _grid(path: str):
    """The occupancy grid of a map file, once per process."""
    return load_ros_map(path)


@lru_cache(maxsize=8)
def _map_info(path: str):
    """(grid cells, resolution, origin, exact obstacles) of a map file, once per process."""
    g = _grid(path)
    cells = np.asarray(g.cells)
    exact = _core.Obstacles(polygons=list(_core.merge_occupied_cells(g, True)), circles=[])
    return cells, float(g.resolution), np.asarray(g.origin, dtype=float), exact


def _map_entry(path: str) -> Dict[str, Any]:
    """The scenario's `obstacles.maps` entry of a map file: the file itself when its image is a PGM (the
    scenario loader reads those), else the grid Python decoded, inline (a ROS OccupancyGrid)."""
    if Path(_core.map_image_path(path)).suffix.lower() == ".pgm":
        return {"file": path}
    g = _grid(path)
    cells = np.asarray(g.cells)
    return {"grid": {"width": int(cells.shape[1]), "height": int(cells.shape[0]), "resolution": float(g.resolution),
                     "origin": [float(v) for v in np.asarray(g.origin)[:2]] + [0.0],
                     "data": cells.astype(int).ravel().tolist()}}


def find_map_files(path) -> Dict[str, str]:
    """The ROS map YAMLs a user names: ``path`` itself (a map YAML) or, for a folder, every ``*.yaml`` in it
    and one folder down that has the map keys ``image`` and ``resolution`` (named by the file's stem, or by
    its folder for ``<name>/map.yaml``). FamilyError when there is none or two share a name."""
    p = Path(path)
    if not p.exists():
        raise FamilyError(f"--maps: '{p}' does not exist")
    files = [p] if p.is_file() else sorted([*p.glob("*.yaml"), *p.glob("*/*.yaml"), *p.glob("*.yml"), *p.glob("*/*.yml")])
    out: Dict[str, str] = {}
    for f in files:
        try:
            doc = bounded_yaml.safe_load(read_text(f, "map file"))
        except (ValueError, yaml.YAMLError) as e:
            if p.is_file():
                raise FamilyError(f"--maps: '{f}' is not readable YAML: {e}") from None
            continue
        if not (isinstance(doc, dict) and "image" in doc and "resolution" in doc):
            if p.is_file():
                raise FamilyError(f"--maps: '{f}' is not a ROS map YAML (no image and resolution keys)")
            continue
        name = f.parent.name if f.stem == "map" and f.parent != p else f.stem
        if name in out:
            raise FamilyError(f"--maps: two maps named {name!r} ('{out[name]}', '{f}'); rename one")
        out[name] = str(f.resolve())
    if not out:
        raise FamilyError(f"--maps: no ROS map YAML (keys image, resolution) in '{p}' or its subfolders")
    return out


#: Above this many occupied and unknown cells the free-pose pre-check reads one distance transform of the
#: map instead of measuring each draw against every such cell (the same test up to rounding at exact ties).
BRUTE_FORCE_CELLS = 2_000_000


def _free_pose(rng, info, L, H, clearance, near=None, dist=(0.0, 1e9)):
    cells, res, origin, exact = info
    free = np.argwhere(cells == 0)
    if not len(free):
        raise FamilyError("map: the map has no free cell")
    xy = origin + (free[:, ::-1] + 0.5) * res
    if near is not None:
        d = np.linalg.norm(xy - near, axis=1)
        band = (d >= dist[0]) & (d <= dist[1])
        xy = xy[band] if band.any() else xy[d >= np.quantile(d, 0.9)]   # small map: the farthest tenth
    blocked = np.argwhere(cells != 0)
    occupied = origin + (blocked[:, ::-1] + 0.5) * res
    room = None
    if len(blocked) > BRUTE_FORCE_CELLS:   # a large map (or large unknown areas): one distance transform
        room = optional_module("scipy.ndimage").distance_transform_edt(cells == 0) * res
    for _ in range(150 if len(xy) else 0):
        p = xy[int(rng.integers(len(xy)))]
        if room is not None:
            c, r = np.floor((p - origin) / res).astype(int)
            near = room[r, c] < H / 2 + clearance
        else:
            near = bool(len(occupied)) and np.min(np.sum((occupied - p) ** 2, axis=1)) < (H / 2 + clearance) ** 2
        if near:
            continue   # an occupied or unknown cell within H/2 + clearance: no heading fits (cheap pre-check)
        th0 = rng.uniform(-math.pi, math.pi)
        for k in range(8):   # the drawn heading first, then turned by 22.5 deg steps
            pose = np.array([[p[0], p[1], th0 + k * math.pi / 8]])
            if _core.certify_path(pose, L, H, exact).min_clearance >= clearance:
                return pose[0]
    raise FamilyError("map: no free start/goal pose found in 150 draws")


class MapKind(_Kind):
    """Random start/goal pairs on a ROS map; ``clutter`` boxes near the map-only A* path (the movable things a
    map lacks), each missing from the prior with ``missing_fraction``, moved ``move_distance`` with
    ``moved_fraction``; ``added`` boxes on the prior that do not exist."""

    PARAMS = {"map": ParamSpec({"choice": ["turtlebot3_world", "depot"]}, what="a map name from data.maps", string=True),
              "clutter": ParamSpec({"integer": [1, 4]}, 0, 20, integer=True, what="boxes"),
              "missing_fraction": ParamSpec(0.5, 0.0, 1.0, what="fraction"),
              "moved_fraction": ParamSpec(0.3, 0.0, 1.0, what="fraction"),
              "move_distance": ParamSpec(0.3, 0.0, 2.0, what="[m]"),
              "added": ParamSpec({"integer": [0, 1]}, 0, 10, integer=True, what="boxes"),
              "distance": ParamSpec({"uniform": [2.5, 6.0]}, 1.0, 50.0, what="start-goal distance [m]"),
              **_object_specs(1.6, 0.4, 0.75), "planner": PLANNER_SPEC}

    @classmethod
    def parse_data(cls, source, data, base_dir):
        if not isinstance(data, dict) or set(data) - {"maps"} or not isinstance(data.get("maps"), dict) \
                or not data["maps"]:
            raise FamilyError(f"{source}: data: expected {{maps: {{name: map.yaml, ...}}}}, got {short_repr(data)}")
        out = {}
        for name, f in data["maps"].items():
            p = (base_dir / str(f)).resolve()
            if not p.is_file():
                raise FamilyError(f"{source}: data.maps.{name}: map file '{p}' does not exist")
            try:                                # read once here, so a bad map fails at load time, naming itself
                cells = np.asarray(_grid(str(p)).cells)
            except (ValueError, OSError) as e:
                raise FamilyError(f"{source}: data.maps.{name}: not a usable ROS map: {e}") from None
            if not (cells == 0).any():
                raise FamilyError(f"{source}: data.maps.{name}: map '{p}' has no free cell")
            out[name] = str(p)
        return {"maps": out}

    @classmethod
    def build(cls, fam, index, params, rng, seed):
        name = params["map"]
        if name not in fam.data["maps"]:
            raise FamilyError(f"{fam.source}: parameters.map: expected one of {', '.join(fam.data['maps'])}, "
                              f"got {name!r}")
        mfile = fam.data["maps"][name]
        info = _map_info(mfile)
        cells, res, origin, _ = info
        L, H = params["length"], params["width"]
        for attempt in range(10):   # a start whose distance band holds no free goal pose: draw another start
            start = _free_pose(rng, info, L, H, 0.15)
            try:
                goal = _free_pose(rng, info, L, H, 0.15, start[:2], (params["distance"] * 0.8, params["distance"] * 1.2))
                break
            except FamilyError:
                if attempt == 9:
                    raise
        line = goal[:2] - start[:2]
        normal = np.array([-line[1], line[0]]) / np.linalg.norm(line)
        boxes = []
        keep_off = L / 2 + 0.8                  # box centres this far from start and goal: both stay free
        for _ in range(params["clutter"]):      # along the straight line, reaching into it or just beside it
            c = start[:2] + rng.uniform(0.3, 0.7) * line + normal * rng.uniform(-0.6, 0.6)
            size, th = rng.uniform(0.4, 0.8, 2), rng.uniform(0, math.pi)
            if min(np.linalg.norm(c - start[:2]), np.linalg.norm(c - goal[:2])) >= keep_off:
                boxes.append(_box(c, size, th))
        prior, nmiss, nmove = _perturb(rng, len(boxes), params["missing_fraction"], params["moved_fraction"],
                                       params["move_distance"], "boxes")
        added = [_box(start[:2] + rng.uniform(0.3, 0.7) * line + normal * rng.choice([-1, 1]) * rng.uniform(0.8, 1.4),
                      rng.uniform(0.4, 0.8, 2)) for _ in range(params["added"])]
        if added:
            prior["added"] = {"boxes": added}
        params.update(clutter_placed=len(boxes), missing=nmiss, moved=nmove, start_goal_distance=float(np.linalg.norm(line)))
        upper = origin + np.array(cells.shape[::-1]) * res
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": origin.tolist(), "upper": upper.tolist(), "walls": False},
                        obstacles={"maps": [_map_entry(mfile)], "boxes": boxes, "unknown_is_occupied": False},
                        start=start.tolist(), goal=goal.tolist(),
                        path=_preplanned(params, seed))
        if prior:
            raw["prior_map"] = prior
        return _scene(fam, index, seed, params, raw, path_fallbacks=_planner_paths(params))


# --------------------------------------------------------------------------- real buildings
def _route(mfile: str, start, goal, clearance: float):
    """The centre path of A* on the map (``clearance`` [m] around blocked and unknown cells), or None when
    start and goal are not connected: a necessary condition for a carry, not a sufficient one."""
    s = _core.PlannerSettings(clearance=clearance, points=60, unknown_is_occupied=True)
    try:
        return np.asarray(_core.plan_path(_grid(mfile), start[:2], goal[:2], s).grid_path)
    except (_core.NoPathError, ValueError):
        return None


class Building(_Kind):
    """A real building's occupancy map (any ROS map YAML under data.maps): start and goal poses of the object
    drawn on free space where the object fits (≥ 0.15 m certified clearance), the goal `distance` ±20 %
    away and connected to the start through the map for the object's width (A* with H/2 clearance);
    `pallets` unmapped pallets or carts (`pallet_length` × `pallet_width`) on that route, none on the prior
    map. Feasibility is left to the SE(2) oracle on the true geometry."""

    PARAMS = {"map": ParamSpec({"choice": ["warehouse", "depot"]}, what="a map name from data.maps", string=True),
              "pallets": ParamSpec({"integer": [1, 2]}, 0, 10, integer=True, what="unmapped pallets or carts"),
              "pallet_length": ParamSpec({"uniform": [0.8, 1.2]}, 0.1, 3.0, what="[m]"),
              "pallet_width": ParamSpec({"uniform": [0.6, 0.8]}, 0.1, 3.0, what="[m]"),
              "offset": ParamSpec({"uniform": [-0.8, 0.8]}, -5.0, 5.0, what="pallet centre beside the route [m]"),
              "distance": ParamSpec({"uniform": [4.0, 12.0]}, 1.0, 100.0, what="start-goal distance [m]"),
              **_object_specs(1.6, 0.4, 0.75), "planner": PLANNER_SPEC}
    parse_data = MapKind.parse_data

    @classmethod
    def build(cls, fam, index, params, rng, seed):
        name = params["map"]
        if name not in fam.data["maps"]:
            raise FamilyError(f"{fam.source}: parameters.map: expected one of {', '.join(fam.data['maps'])}, "
                              f"got {name!r}")
        mfile = fam.data["maps"][name]
        info = _map_info(mfile)
        cells, res, origin, _ = info
        L, H = params["length"], params["width"]
        start, goal, route = cls._poses(rng, info, mfile, L, H, params["distance"])
        arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(route, axis=0), axis=1))]
        keep_off = L / 2 + 0.8                  # pallets this far from start and goal: both stay free
        pallets = []
        for k in range(params["pallets"]):
            u = rng.uniform(0.25, 0.75) * arc[-1]
            i = int(np.clip(np.searchsorted(arc, u), 1, len(route) - 1))
            d = route[i] - route[i - 1]
            t = d / max(np.linalg.norm(d), 1e-9)
            c = route[i - 1] + t * (u - arc[i - 1]) + np.array([-t[1], t[0]]) * params["offset"] * (-1) ** k
            th = math.atan2(t[1], t[0]) + rng.uniform(-0.3, 0.3)
            if min(np.linalg.norm(c - start[:2]), np.linalg.norm(c - goal[:2])) >= keep_off:
                pallets.append(_box(c, (params["pallet_length"], params["pallet_width"]), th))
        params.update(pallets_placed=len(pallets), start_goal_distance=float(np.linalg.norm(goal[:2] - start[:2])),
                      route_length=float(arc[-1]))
        upper = origin + np.array(cells.shape[::-1]) * res
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": origin.tolist(), "upper": upper.tolist(), "walls": False},
                        obstacles={"maps": [_map_entry(mfile)], "boxes": pallets, "unknown_is_occupied": True},
                        start=start.tolist(), goal=goal.tolist(), path=_preplanned(params, seed))
        if pallets:
            raw["prior_map"] = {"missing": {"boxes": list(range(len(pallets)))}}
        return _scene(fam, index, seed, params, raw, path_fallbacks=_planner_paths(params))

    @staticmethod
    def _poses(rng, info, mfile, L, H, distance):
        """Start, goal and the A* route between them (redrawn up to 10 times when the route does not exist)."""
        for attempt in range(10):
            start = _free_pose(rng, info, L, H, 0.15)
            try:
                goal = _free_pose(rng, info, L, H, 0.15, start[:2], (distance * 0.8, distance * 1.2))
            except FamilyError:
                continue
            route = _route(mfile, start, goal, H / 2)
            if route is not None and len(route) >= 2:
                return start, goal, route
        raise FamilyError("building: no start/goal pair connected for the object's width in 10 draws")


# --------------------------------------------------------------------------- BARN
@lru_cache(maxsize=4)
def _barn(path: str):
    d = read_json(path, "worlds file")
    worlds = [(int(w["world"]), float(w["radius"]), np.asarray(w["centres"], dtype=float)) for w in d["worlds"]]
    return d, worlds


def _is_boundary(c: np.ndarray) -> np.ndarray:
    """The U of boundary cylinders (x = -0.075 or -4.425, or the bottom row y = 0.075) in dataset units."""
    return (np.abs(c[:, 0] + 0.075) < 1e-6) | (np.abs(c[:, 0] + 4.425) < 1e-6) | (np.abs(c[:, 1] - 0.075) < 1e-6)


class Barn(_Kind):
    """A BARN world scaled by ``scale`` about the origin (radii too); the object carried lengthwise from the
    scaled start to 2 m beyond the field; ``missing_fraction`` of the clutter cylinders missing from the prior,
    another ``moved_fraction`` moved ``move_distance`` in a random direction; boundary cylinders exact."""

    PARAMS = {"world": ParamSpec({"integer": [0, 249]}, 0, 10000, integer=True, what="index into data.worlds"),
              "scale": ParamSpec({"choice": [1.0, 1.5, 2.0]}, 0.5, 5.0, what="scale factor"),
              "missing_fraction": ParamSpec(0.15, 0.0, 1.0, what="fraction"),
              "moved_fraction": ParamSpec(0.10, 0.0, 1.0, what="fraction"),
              "move_distance": ParamSpec(0.3, 0.0, 2.0, what="[m]"),
              **_object_specs(1.6, 0.4, 0.75), "planner": PLANNER_SPEC}

    @classmethod
    def parse_data(cls, source, data, base_dir):
        if not isinstance(data, dict) or set(data) != {"worlds"}:
            raise FamilyError(f"{source}: data: expected {{worlds: barn_train.json}}, got {short_repr(data)}")
        p = (base_dir / str(data["worlds"])).resolve()
        if not p.is_file():
            raise FamilyError(f"{source}: data.worlds: file '{p}' does not exist")
        try:
            _barn(str(p))
        except (ValueError, KeyError, TypeError) as e:
            raise FamilyError(f"{source}: data.worlds: expected the BARN JSON (worlds[].centres, radius): {e}") from None
        return {"worlds": str(p)}

    @classmethod
    def build(cls, fam, index, params, rng, seed):
        meta, worlds = _barn(fam.data["worlds"])
        if params["world"] >= len(worlds):
            raise FamilyError(f"{fam.source}: parameters.world: expected an index below {len(worlds)}, "
                              f"got {params['world']}")
        number, radius, centres = worlds[params["world"]]
        S = params["scale"]
        boundary = _is_boundary(centres)
        order = np.r_[np.flatnonzero(~boundary), np.flatnonzero(boundary)]       # clutter first: indices 0..k-1
        circles = [{"center": (S * centres[i]).tolist(), "radius": S * radius} for i in order]
        prior, nmiss, nmove = _perturb(rng, int((~boundary).sum()), params["missing_fraction"],
                                       params["moved_fraction"], params["move_distance"], "circles")
        params.update(barn_world=number, missing=nmiss, moved=nmove)
        sx, sy = S * np.asarray(meta["start"][:2], dtype=float)
        top = S * 9.6
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": [S * -4.5 - 0.3, -0.3], "upper": [0.3, top + 3.5], "walls": True},
                        obstacles={"circles": circles},
                        start=[float(sx), float(sy), math.pi / 2], goal=[float(sx), top + 2.0, math.pi / 2],
                        path=_preplanned(params, seed))
        if prior:
            raw["prior_map"] = prior
        return _scene(fam, index, seed, params, raw, path_fallbacks=_planner_paths(params))


__all__ = ["MapKind", "Building", "Barn", "SCENARIO_FORMAT", "find_map_files"]
