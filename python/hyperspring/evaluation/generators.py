"""The generators behind the family kinds: each turns sampled parameters into a raw scenario dict.

Every generator builds a plain dict in the scenario-file format (docs/scenarios.md)
and lets :func:`hyperspring.scenario.parse_scenario` validate and build it, so the
families never construct the C++ ``Scene`` by hand. Each also proposes
*witness candidates*: via-points of a path for the object's centre through the
true geometry, which :mod:`.witness` certifies exactly (or rejects).
Lengths in metres, angles in radians.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Type

import numpy as np

from ..registry import Registry
from ..scenario import ScenarioError, parse_scenario
from .families import FamilyError, ParamSpec, _fail

SCENARIO_FORMAT = "hyperspring-scenario/1"


@dataclass
class GeneratedScene:
    """Scene ``index`` of a family: the raw scenario dict, its parameters and witness candidates."""

    family: str
    index: int
    seed: int                                   # the scenario's seed (noise, dropouts, drift)
    params: Dict[str, Any]                      # sampled (and derived) parameters
    raw: Dict[str, Any]                         # scenario-file dict
    source: str
    base_dir: Path
    witness_vias: List[np.ndarray] = field(default_factory=list)   # K×2 via-points of the object's centre
    witness_keyposes: List[np.ndarray] = field(default_factory=list)   # K×3 key poses, start and goal included
    astar_witness: bool = True                  # also try A* on the true map for a witness
    path_fallbacks: List[Dict[str, Any]] = field(default_factory=list)   # `path:` alternatives if planning fails
    _scenario: Any = field(default=None, repr=False)

    def scenario(self):
        """The validated :class:`hyperspring.scenario.Scenario` (planned once; fallbacks when A* finds no path)."""
        if self._scenario is None:
            options = [self.raw.get("path")] + self.path_fallbacks
            for k, path in enumerate(options):
                raw = dict(self.raw, path=path)
                sc = parse_scenario(raw, source=self.source, base_dir=self.base_dir)
                try:
                    sc.preplanned()
                except ScenarioError:
                    if k == len(options) - 1:
                        raise
                    continue
                planner = (path or {}).get("planner")
                self.params["preplanned_by"] = planner.get("type", "astar") if planner else "waypoints"
                self._scenario = sc
                break
        return self._scenario


def _object_specs(length=2.0, width=0.4, fraction=0.75) -> Dict[str, ParamSpec]:
    return {"length": ParamSpec(length, 1.0, 4.0, what="object length L [m]"),
            "width": ParamSpec(width, 0.2, 1.0, what="object width H [m]"),
            "support_fraction": ParamSpec(fraction, 0.3, 0.9, what="robot distance C as a fraction of L")}


def _object_raw(params: Dict[str, Any]) -> Dict[str, Any]:
    """object/supports/robots keys; robots fit under the object (r <= H/2, C/2 + r <= L/2), recorded as C."""
    L, H = params["length"], params["width"]
    C = params["support_fraction"] * L
    r = min(0.2, H / 2.0, (L - C) / 2.0)
    params["robot_distance"] = C
    return {"object": {"length": L, "width": H, "mass": 10.0}, "supports": {"robot_distance": C},
            "robots": {"radius": r}}


def _base_raw(fam, index, seed, params, **keys) -> Dict[str, Any]:
    raw = {"format": SCENARIO_FORMAT, "name": f"{fam.name}-{index}", "seed": seed, **_object_raw(params), **keys}
    return fam.merged(raw)


def _scene(fam, index, seed, params, raw, **kw) -> GeneratedScene:
    return GeneratedScene(family=fam.name, index=index, seed=seed, params=params, raw=raw,
                          source=f"{fam.source}#{index}", base_dir=fam.base_dir, **kw)


def _box(c, size, theta=0.0) -> Dict[str, Any]:
    return {"center": [float(c[0]), float(c[1])], "size": [float(size[0]), float(size[1])], "theta": float(theta)}


def _wall(a, b, side, t=0.2) -> Dict[str, Any]:
    """A wall box whose face is the segment a→b, thickness t on the side of unit normal ``side``."""
    a, b, side = np.asarray(a, float), np.asarray(b, float), np.asarray(side, float)
    d = b - a
    return _box((a + b) / 2 + side * t / 2, (np.linalg.norm(d), t), math.atan2(d[1], d[0]))


def _intersect(p1, d1, p2, d2) -> np.ndarray:
    """The point where the lines p1 + t d1 and p2 + s d2 meet."""
    A = np.column_stack([d1, -np.asarray(d2)])
    t, _ = np.linalg.solve(A, np.asarray(p2, float) - np.asarray(p1, float))
    return np.asarray(p1, float) + t * np.asarray(d1, float)


class _Kind:
    PARAMS: Dict[str, ParamSpec] = {}

    @classmethod
    def build(cls, fam: Any, index: int, params: Dict[str, Any], rng: np.random.Generator,
              seed: int) -> "GeneratedScene":
        """Scene ``index`` of family ``fam`` from its sampled ``params`` (every kind defines it)."""
        raise NotImplementedError(f"{cls.__name__}: a scene kind must define build()")

    @classmethod
    def parse_data(cls, source: str, data: Any, base_dir: Path) -> Dict[str, Any]:
        if data:
            raise FamilyError(f"{source}: data: this kind takes no data (got keys {', '.join(map(str, data))})")
        return {}


# --------------------------------------------------------------------------- doorway
class Doorway(_Kind):
    """A wall across the path at ``wall_angle`` with a door ``door_width`` wide (along the wall), whose real
    position is ``door_offset`` along the wall from the mapped one (on the straight preplanned path)."""

    PARAMS = {"wall_angle": ParamSpec({"uniform": ["60deg", "120deg"]}, math.radians(20), math.radians(160),
                                      what="angle between wall and path [rad]"),
              "door_width": ParamSpec({"uniform": [0.8, 1.3]}, 0.3, 3.0, what="door width [m]"),
              "door_offset": ParamSpec({"uniform": [0.1, 0.7]}, 0.0, 2.0, what="real door's offset [m]"),
              "offset_side": ParamSpec({"choice": [-1, 1]}, choices=(-1, 1)),
              **_object_specs()}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        a, w = params["wall_angle"], params["door_width"]
        o = params["door_offset"] * params["offset_side"]
        u = np.array([math.cos(a), math.sin(a)])
        door = np.array([3.0, 0.0]) + o * u
        half = 3.5
        lw = (half + 0.6 + abs(o)) / max(math.sin(a), 0.2)
        boxes = [_box(door + s * u * (w / 2 + lw / 2), (lw, 0.2), a) for s in (-1, 1)]
        shift = [float(-o * u[0]), float(-o * u[1])]
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": [-1.5, -half], "upper": [7.5, half], "walls": True},
                        obstacles={"boxes": boxes},
                        prior_map={"moved": {"boxes": [{"index": 0, "offset": shift}, {"index": 1, "offset": shift}]}},
                        start=[0.0, 0.0, 0.0], goal=[6.0, 0.0, 0.0],
                        path={"points": 30, "heading_rule": "interpolate", "waypoints": []})
        n = np.array([math.sin(a), -math.cos(a)])           # door normal, pointing along +x
        vias = [np.array([door - k * n, door + k * n]) for k in (1.3, 1.1)]
        return _scene(fam, index, seed, params, raw, witness_vias=vias)


# --------------------------------------------------------------------------- corridor turn
class CorridorTurn(_Kind):
    """An L-corridor ``corridor_width`` wide turning left by ``turn_angle``; a cabinet (a square of side
    ``cabinet_size`` centred on the inner corner, turned by half the turn) that the prior map does not have."""

    PARAMS = {"corridor_width": ParamSpec({"uniform": [1.2, 1.8]}, 0.5, 4.0, what="corridor width [m]"),
              "turn_angle": ParamSpec({"uniform": ["60deg", "120deg"]}, math.radians(20), math.radians(150),
                                      what="turn angle [rad]"),
              "cabinet_size": ParamSpec({"uniform": [0.3, 0.6]}, 0.0, 2.0, what="cabinet side [m] (0: none)"),
              **_object_specs()}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        W, b, cs = params["corridor_width"], params["turn_angle"], params["cabinet_size"]
        corner, leg1, leg2, t = np.array([3.5, 0.0]), 5.0, 4.0, 0.2
        d1, d2 = np.array([1.0, 0.0]), np.array([math.cos(b), math.sin(b)])
        n1, n2 = np.array([0.0, 1.0]), np.array([-math.sin(b), math.cos(b)])
        i_in = _intersect(corner + n1 * W / 2, d1, corner + n2 * W / 2, d2)
        i_out = _intersect(corner - n1 * W / 2, d1, corner - n2 * W / 2, d2)
        back = corner - d1 * leg1
        end = corner + d2 * (leg2 + 1.0)
        ext = t / max(math.sin(b), 0.2) + t
        walls = [_wall(back + n1 * W / 2, i_in, n1), _wall(back - n1 * W / 2, i_out + d1 * ext, -n1),
                 _wall(i_in, end + n2 * W / 2, n2), _wall(i_out - d2 * ext, end - n2 * W / 2, -n2)]
        obstacles = {"boxes": walls}
        prior = None
        if cs > 0:
            obstacles["boxes"].append(_box(i_in, (cs, cs), b / 2))
            prior = {"missing": {"boxes": [4]}}
        pts = np.array([back + n1 * W, back - n1 * W, end + n2 * W, end - n2 * W, i_in, i_out])
        lo, hi = pts.min(axis=0) - 0.5, pts.max(axis=0) + 0.5
        goal = corner + d2 * leg2
        keys = dict(workspace={"lower": lo.tolist(), "upper": hi.tolist(), "walls": True}, obstacles=obstacles,
                    start=[0.0, 0.0, 0.0], goal=[float(goal[0]), float(goal[1]), float(b)],
                    path={"points": 30, "heading_rule": "interpolate", "waypoints": [corner.tolist()]})
        if prior:
            keys["prior_map"] = prior
        raw = _base_raw(fam, index, seed, params, **keys)
        bis = (i_out - i_in) / np.linalg.norm(i_out - i_in)            # from the inner to the outer corner
        half = np.linalg.norm(i_out - i_in) / 2
        vias = [np.array([corner + bis * k * half]) for k in (0.3, 0.5, 0.7)]
        keyposes = []   # straight along leg 1, turn while passing the corner (centre inside or outside), straight along leg 2
        for e in (0.4, 0.8, 1.2):
            for k in (-0.4, -0.2, 0.0, 0.2, 0.45):
                keyposes.append(np.array([[0.0, 0.0, 0.0], [*(corner - d1 * e), 0.0], [*(corner + bis * k * half), b / 2],
                                      [*(corner + d2 * e), b], [goal[0], goal[1], b]]))
        return _scene(fam, index, seed, params, raw, witness_vias=vias, witness_keyposes=keyposes)


# --------------------------------------------------------------------------- aisles
def _aisle_scene(fam, index, params, seed, xs, sides, sizes, intrusion, map_offset, width, goal_x) -> GeneratedScene:
    """Boxes along a straight aisle (the workspace walls), each reaching ``intrusion`` into the object's band
    around the straight preplanned path and mapped ``map_offset`` further out."""
    H = params["width"]
    boxes, moved, vias = [], [], []
    for i, (x, s, (sx, sy)) in enumerate(zip(xs, sides, sizes)):
        face = s * (H / 2 - intrusion)
        boxes.append(_box((x, face + s * sy / 2), (sx, sy)))
        moved.append({"index": i, "offset": [0.0, float(s * map_offset)]})
    for m in (0.12, 0.25):
        vias.append(np.array([[x, -s * (intrusion + m)] for x, s in zip(xs, sides)]))
    raw = _base_raw(fam, index, seed, params,
                    workspace={"lower": [-1.5, -width / 2], "upper": [goal_x + 1.5, width / 2], "walls": True},
                    obstacles={"boxes": boxes}, prior_map={"moved": {"boxes": moved}},
                    start=[0.0, 0.0, 0.0], goal=[float(goal_x), 0.0, 0.0],
                    path={"points": 30, "heading_rule": "interpolate", "waypoints": []})
    return _scene(fam, index, seed, params, raw, witness_vias=vias)


class ClutterAisle(_Kind):
    """``box_count`` boxes on either side of an aisle (alternating sides or each side at random)."""

    PARAMS = {"box_count": ParamSpec({"integer": [2, 4]}, 1, 8, integer=True, what="boxes"),
              "alternating": ParamSpec({"choice": [True, False]}, choices=(True, False)),
              "intrusion": ParamSpec({"uniform": [0.05, 0.3]}, 0.0, 1.0, what="reach into the object's band [m]"),
              "map_offset": ParamSpec({"uniform": [0.2, 0.6]}, 0.0, 2.0, what="mapped this much further out [m]"),
              "box_size": ParamSpec({"uniform": [0.5, 1.0]}, 0.1, 2.0, what="box side [m]"),
              "aisle_width": ParamSpec({"uniform": [2.6, 3.4]}, 1.0, 6.0, what="aisle width [m]"),
              **_object_specs()}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        k = params["box_count"]
        xs = np.linspace(2.0, 6.5, k) + rng.uniform(-0.3, 0.3, k)
        first = 1 if rng.random() < 0.5 else -1
        sides = [first * (-1) ** i for i in range(k)] if params["alternating"] else \
            [1 if rng.random() < 0.5 else -1 for _ in range(k)]
        sizes = [(params["box_size"], params["box_size"])] * k
        return _aisle_scene(fam, index, params, seed, xs.tolist(), sides, sizes, params["intrusion"],
                            params["map_offset"], params["aisle_width"], 8.5)


class Slalom(_Kind):
    """``pallet_count`` pallets alternately left and right, ``spacing`` apart along the aisle."""

    PARAMS = {"pallet_count": ParamSpec({"integer": [3, 5]}, 1, 10, integer=True, what="pallets"),
              "spacing": ParamSpec({"uniform": [1.8, 2.6]}, 0.5, 6.0, what="pallet spacing [m]"),
              "intrusion": ParamSpec({"uniform": [0.05, 0.2]}, 0.0, 1.0, what="reach into the object's band [m]"),
              "map_offset": ParamSpec({"uniform": [0.2, 0.4]}, 0.0, 2.0, what="mapped this much further out [m]"),
              "pallet_size": ParamSpec(0.8, 0.1, 2.0, what="pallet side [m]"),
              "aisle_width": ParamSpec(3.2, 1.0, 6.0, what="aisle width [m]"),
              **_object_specs()}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        k, sp = params["pallet_count"], params["spacing"]
        xs = [2.5 + i * sp for i in range(k)]
        first = 1 if rng.random() < 0.5 else -1
        sides = [first * (-1) ** i for i in range(k)]
        sizes = [(params["pallet_size"], params["pallet_size"])] * k
        return _aisle_scene(fam, index, params, seed, xs, sides, sizes, params["intrusion"], params["map_offset"],
                            params["aisle_width"], xs[-1] + 2.5)


def _builtin_kinds() -> Dict[str, Type[_Kind]]:
    from .maps_kinds import Barn, MapKind

    return {"doorway": Doorway, "corridor_turn": CorridorTurn, "clutter_aisle": ClutterAisle,
            "slalom": Slalom, "map": MapKind, "barn": Barn}


#: A scene family's generator: subclass it (PARAMS, build, optionally parse_data) and
#: register it in SCENE_FAMILIES to make a family file's ``kind`` name it.
SceneKind = _Kind

#: The scene-family kinds by name (the two map-based kinds live in maps_kinds.py).
SCENE_FAMILIES: Registry[Type[_Kind]] = Registry("scene family kind", _builtin_kinds)


def registry() -> Dict[str, Type[_Kind]]:
    """Kind name -> generator class, built-ins and registered plug-ins (SCENE_FAMILIES)."""
    return {name: SCENE_FAMILIES.get(name) for name in SCENE_FAMILIES.names()}
