"""Feasibility witnesses: a carry path through the true map that the exact certificate proves collision-free.

Candidates are the generator's via-points (e.g. through the real door along its
normal) and, when those fail, A* on the **true** map. Each becomes object poses
with the heading along the path (tangent), turned in place from the start heading
at the start and to the goal heading at the goal, and is certified by
``certify_path`` on the exact true obstacles (walls included), motion between poses
included. The robots are discs inside the object's footprint (the generators keep
r <= H/2 and C/2 + r <= L/2), so the object's certificate covers them too.
A scene without a certified witness is *not known to be feasible*; it is not shown
to be infeasible. The denominators of the tables come from the SE(2) oracle
(:mod:`.oracle`), which is stronger; :func:`truth_of` serves both.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterator, Optional

import numpy as np

from .. import _core
from ..scenario import ScenarioError, exact_obstacles, parse_scenario

ASTAR_CLEARANCES = (0.35, 0.25)
SPACING = 0.1          # m between witness poses (the certificate also checks the motion between them)


@dataclass
class Witness:
    feasible: bool
    clearance: float            # certified min clearance of the best candidate [m] (nan: no candidate)
    how: str                    # "vias", "astar" or "" (none certified)
    poses: Optional[np.ndarray] = None


def truth_of(sc):
    """The exact true obstacles (``hyperspring.Obstacles``), walls included."""
    return exact_obstacles(sc.obstacles, sc.workspace)


def carry_poses(polyline: np.ndarray, start, goal, rule: str = "tangent") -> np.ndarray:
    """Object poses along a centre polyline: heading along the path (``tangent``, turned in place at both
    ends) or start to goal heading linear in arc length (``interpolate``)."""
    pts = [np.asarray(start[:2], float)]
    for p in np.asarray(polyline, float).reshape(-1, 2):
        if np.linalg.norm(p - pts[-1]) > 1e-6:
            pts.append(p)
    if np.linalg.norm(np.asarray(goal[:2]) - pts[-1]) > 1e-6:
        pts.append(np.asarray(goal[:2], float))
    poly = np.ascontiguousarray(np.vstack(pts))
    if len(poly) < 2:
        return np.array([list(start), list(goal)], dtype=float)
    length = float(np.asarray(_core.arc_length(poly))[-1])
    n = max(10, int(math.ceil(length / SPACING)) + 1)
    centres = np.asarray(_core.resample_polyline(poly, n))
    if rule == "interpolate":
        th = np.asarray(_core.path_headings(centres, _core.HeadingRule.interpolate, start[2], goal[2]))
        return np.ascontiguousarray(np.column_stack([centres, th]))
    th = np.unwrap(np.asarray(_core.path_headings(centres, _core.HeadingRule.tangent)))
    th0 = start[2] + 2 * math.pi * round((th[0] - start[2]) / (2 * math.pi))
    th1 = goal[2] + 2 * math.pi * round((th[-1] - goal[2]) / (2 * math.pi))
    poses = np.column_stack([centres, th])
    return np.ascontiguousarray(np.vstack([[centres[0][0], centres[0][1], th0], poses,
                                           [centres[-1][0], centres[-1][1], th1]]))


def keypose_path(keys: np.ndarray, step: float = 0.05) -> np.ndarray:
    """Key poses joined by straight moves with the heading interpolated linearly (about ``step`` m or rad apart)."""
    keys = np.asarray(keys, dtype=float)
    out = [keys[:1]]
    for a, b in zip(keys[:-1], keys[1:]):
        k = max(1, int(math.ceil(max(np.linalg.norm(b[:2] - a[:2]), abs(b[2] - a[2])) / step)))
        t = np.linspace(0.0, 1.0, k + 1)[1:, None]
        out.append(a + t * (b - a))
    return np.ascontiguousarray(np.vstack(out))


def _astar_paths(gs) -> Iterator[np.ndarray]:
    """A* centre paths on the true map (the scene's raw dict without its prior map)."""
    for c in ASTAR_CLEARANCES:
        raw = {k: v for k, v in gs.raw.items() if k != "prior_map"}
        raw["path"] = {"points": 60, "heading_rule": "tangent",
                       "planner": {"type": "astar", "clearance": c, "resolution": 0.05, "unknown_is_occupied": True}}
        try:
            yield np.asarray(parse_scenario(raw, source=gs.source, base_dir=gs.base_dir).waypoints())
        except ScenarioError:
            continue


def find_witness(gs, sc, truth=None) -> Witness:
    """The first certified candidate (generator via-points first, then A* on the truth)."""
    truth = truth if truth is not None else truth_of(sc)
    L, H = sc.object["length"], sc.object["width"]
    best = Witness(False, float("nan"), "")

    def candidates():
        for v in gs.witness_vias:
            yield "vias", v, "tangent"
            yield "vias", v, "interpolate"
        if gs.astar_witness:
            for p in _astar_paths(gs):
                yield "astar", p, "tangent"

    for keys in getattr(gs, "witness_keyposes", []):
        poses = keypose_path(keys)
        cert = _core.certify_path(poses, L, H, truth)
        if cert.collision_free:
            return Witness(True, float(cert.min_clearance), "keyposes", poses)
        if not best.clearance >= cert.min_clearance:
            best = Witness(False, float(cert.min_clearance), "", poses)
    for how, poly, rule in candidates():
        poses = carry_poses(poly, sc.start, sc.goal, rule)
        cert = _core.certify_path(poses, L, H, truth)
        if cert.collision_free:
            return Witness(True, float(cert.min_clearance), how, poses)
        if not best.clearance >= cert.min_clearance:
            best = Witness(False, float(cert.min_clearance), "", poses)
    return best
