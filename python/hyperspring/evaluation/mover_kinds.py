"""The scene-family kinds with movers (docs/movers.md): people in an aisle, a person crossing a
doorway as the object passes, carts and a forklift on the depot warehouse map.

Density and speed are parameters. Every mover starts clear of the formation (at least
``KEEP_OFF`` beyond the object's front at the start) and of the static obstacles; the
scenario loader checks the rest. Lengths in metres, speeds in metres per second.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

from .generators import GeneratedScene, _base_raw, _box, _Kind, _object_specs, _scene
from .params import FamilyError, ParamSpec

KEEP_OFF = 1.5  # a mover's start lies this far beyond the object's front edge at the start [m]
_CRUISE = 0.4   # the controller's default cruise speed: when the object reaches the door [m/s]


def _person(start, waypoints, speed, model="social_force", start_time=0.0, loop=True) -> Dict[str, Any]:
    return {"kind": "person", "model": model, "start": [float(start[0]), float(start[1])],
            "waypoints": [[float(x), float(y)] for x, y in waypoints], "speed": float(speed),
            "start_time": float(start_time), "loop": bool(loop)}


class AislePeople(_Kind):
    """People walking along and across a straight aisle ``aisle_width`` wide; ``density`` people per metre
    of aisle ahead of the object, a ``crossing_fraction`` of them crossing it (to and fro, starting at a
    random time in the first 10 s), the others walking along it to its ends and back."""

    PARAMS = {"density": ParamSpec({"uniform": [0.1, 0.4]}, 0.0, 3.0, what="people per metre of aisle"),
              "speed": ParamSpec({"uniform": [0.6, 1.4]}, 0.1, 3.0, what="walking speed [m/s]"),
              "crossing_fraction": ParamSpec(0.5, 0.0, 1.0, what="fraction of people crossing the aisle"),
              "aisle_width": ParamSpec({"uniform": [2.6, 3.4]}, 1.6, 6.0, what="aisle width [m]"),
              **_object_specs()}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        half, goal_x, L = params["aisle_width"] / 2, 9.0, params["length"]
        lo_x, hi_x = L / 2 + KEEP_OFF, goal_x + 1.0
        count = max(1, int(round(params["density"] * (hi_x - lo_x))))
        people: List[Dict[str, Any]] = []
        for _ in range(count):
            x, side = rng.uniform(lo_x, hi_x), 1 if rng.random() < 0.5 else -1
            speed = params["speed"] * rng.uniform(0.8, 1.2)
            if rng.random() < params["crossing_fraction"]:
                y0 = half - 0.45
                people.append(_person((x, side * y0), [(x, -side * y0)], speed, start_time=rng.uniform(0.0, 10.0)))
            else:
                y = rng.uniform(-half + 0.45, half - 0.45)
                end = -1.0 if side < 0 else goal_x + 1.0
                people.append(_person((x, y), [(end, y)], speed))
        params["people"] = count
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": [-1.5, -half], "upper": [goal_x + 1.5, half], "walls": True},
                        obstacles={"movers": people}, start=[0.0, 0.0, 0.0], goal=[goal_x, 0.0, 0.0],
                        path={"points": 30, "heading_rule": "interpolate", "waypoints": []})
        return _scene(fam, index, seed, params, raw, witness_vias=[np.array([[goal_x / 2, 0.0]])])


class DoorwayCrossing(_Kind):
    """A wall across the path at x = 3 m with a door ``door_width`` wide on the path; ``people`` persons
    walk across the path just beyond the door, the first reaching the path ``timing`` seconds after the
    object's front reaches the door (at the cruise speed), the others ``spacing`` seconds apart."""

    PARAMS = {"door_width": ParamSpec({"uniform": [1.0, 1.6]}, 0.6, 3.0, what="door width [m]"),
              "people": ParamSpec({"integer": [1, 2]}, 1, 6, integer=True, what="persons crossing"),
              "speed": ParamSpec({"uniform": [0.6, 1.4]}, 0.1, 3.0, what="walking speed [m/s]"),
              "timing": ParamSpec({"uniform": [-2.0, 2.0]}, -20.0, 20.0, what="arrival after the object [s]"),
              "spacing": ParamSpec({"uniform": [1.0, 3.0]}, 0.0, 20.0, what="between persons [s]"),
              "beyond": ParamSpec({"uniform": [0.6, 1.2]}, 0.4, 3.0, what="crossing line beyond the wall [m]"),
              **_object_specs()}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        w, half, L = params["door_width"], 3.5, params["length"]
        wall_len = half + 0.6
        boxes = [_box((3.0, s * (w / 2 + wall_len / 2)), (0.2, wall_len)) for s in (-1, 1)]
        x = 3.1 + params["beyond"]
        arrive = max(0.0, (3.0 - 0.1 - L / 2) / _CRUISE + params["timing"])
        people = []
        for k in range(params["people"]):
            side = 1 if rng.random() < 0.5 else -1
            y0 = half - 0.45
            t0 = max(0.0, arrive + k * params["spacing"] - y0 / params["speed"])
            people.append(_person((x, side * y0), [(x, -side * y0)], params["speed"], start_time=t0, loop=False))
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": [-1.5, -half], "upper": [7.5, half], "walls": True},
                        obstacles={"boxes": boxes, "movers": people}, start=[0.0, 0.0, 0.0], goal=[6.0, 0.0, 0.0],
                        path={"points": 30, "heading_rule": "interpolate", "waypoints": []})
        return _scene(fam, index, seed, params, raw, witness_vias=[np.array([[2.0, 0.0], [4.0, 0.0]])])


class WarehouseTraffic(_Kind):
    """The depot map (scenarios/maps/depot): the object carried north through the gap between two shelf
    columns, as scenarios/depot.yaml, while a forklift drives the east-west lane at y = 7 m to and fro
    (``forklift_speed``, entering at a random phase) and ``carts`` carts drive straight with random turns
    in the open hall north of the shelves (``cart_speed``)."""

    PARAMS = {"carts": ParamSpec({"integer": [1, 3]}, 0, 8, integer=True, what="carts"),
              "cart_speed": ParamSpec({"uniform": [0.4, 0.8]}, 0.0, 3.0, what="cart speed [m/s]"),
              "forklift_speed": ParamSpec({"uniform": [0.8, 1.5]}, 0.0, 3.0, what="forklift speed [m/s]"),
              "forklift_phase": ParamSpec({"uniform": [0.0, 1.0]}, 0.0, 1.0, what="where on its lane it starts"),
              **_object_specs(1.6, 0.4, 0.75)}

    @classmethod
    def parse_data(cls, source, data, base_dir):
        if not isinstance(data, dict) or set(data) != {"map"}:
            raise FamilyError(f"{source}: data: expected {{map: depot/map.yaml}}, got {data!r}")
        p = (Path(base_dir) / str(data["map"])).resolve()
        if not p.is_file():
            raise FamilyError(f"{source}: data.map: map file '{p}' does not exist")
        return {"map": str(p)}

    @classmethod
    def build(cls, fam, index, params, rng, seed) -> GeneratedScene:
        lane_y, west, east = 7.0, 4.0, 28.0
        x0 = west + params["forklift_phase"] * (east - west)
        movers: List[Dict[str, Any]] = [
            {"kind": "forklift", "model": "waypoints", "start": [x0, lane_y], "length": 2.0, "width": 0.8,
             "waypoints": [[east, lane_y], [west, lane_y]], "speed": params["forklift_speed"], "loop": True}]
        for _ in range(params["carts"]):  # the open hall north of the posts: y in [8.4, 9.6]
            c = (rng.uniform(6.0, 26.0), rng.uniform(8.6, 9.4))
            movers.append({"kind": "cart", "model": "constant_velocity", "start": [float(c[0]), float(c[1])],
                           "heading": float(rng.uniform(-math.pi, math.pi)), "length": 1.0, "width": 0.6,
                           "speed": params["cart_speed"], "turn_interval": 3.0, "turn_std": 0.6})
        raw = _base_raw(fam, index, seed, params,
                        workspace={"lower": [0.0, 0.0], "upper": [30.2, 15.35], "walls": False},
                        obstacles={"maps": [{"file": fam.data["map"]}], "unknown_is_occupied": False, "movers": movers},
                        start=[17.0, 1.4, math.pi / 2], goal=[17.0, 8.6, math.pi / 2],
                        path={"points": 30, "heading_rule": "interpolate",
                              "planner": {"type": "astar", "clearance": 0.3, "unknown_is_occupied": True}})
        return _scene(fam, index, seed, params, raw, astar_witness=True)
