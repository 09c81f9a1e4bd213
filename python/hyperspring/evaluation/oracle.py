"""The SE(2) feasibility oracle that decides each scene's denominator: feasible, infeasible or undecided.

A scene is **feasible** when a carry exists from its start to its goal whose rectangle and robot
discs keep at least ``margin`` from the TRUE obstacles (the object's centre inside the
workspace), **infeasible** when no carry keeps that margin (proved), and
**undecided** when the oracle's budget shows neither. Two independent arguments, both on the
true geometry:

1. ``feasibility_witness`` (C++): RRT-Connect in SE(2) for ``iterations`` iterations; a path it
   finds is certified exactly (motion included). Found: feasible.
2. A grid over SE(2) (centre cells ``resolution`` apart on the workspace, ``headings`` heading
   cells). Over a cell, no point of the carried system moves more than
   δ = resolution·√2/2 + R·π/headings from where it is at the cell's centre pose (R: the
   system's largest distance from its centre). A cell is *blocked* when a point inside an
   obstacle lies within ``margin`` of the system at every pose of the cell (exact in the rotation,
   ``_Grid._blocked_kernel``), so no pose of the cell keeps the margin;
   centres whose disc of radius min(L, H)/2 + margin − δ holds such a point are blocked at every
   heading, so the grid is cut to the bounding box of the start's 8-connected component of the
   other centres (a goal outside it: infeasible). A continuous carry that keeps the margin passes
   through cells that touch one another (26-neighbours, heading periodic), none blocked: start and
   goal cells in different components of the unblocked cells prove **infeasible**. A cell centre
   is *clear* when the system there, grown by margin + ε + resolution·√2/2 with
   ε = max(resolution/2, R·π/headings), holds no grid point
   whose cell an obstacle comes near (``rasterize_obstacles``: within half a cell diagonal):
   the straight move to a neighbouring centre (one coordinate changes) then keeps ``margin``.
   Start and goal cells in one component of clear centres (6-neighbours), with the moves from
   the start to its centre and from the goal's centre to the goal certified exactly
   (``se2_path_clearance``), prove **feasible**. Failing that, the fewest-move path through
   centres that merely look clear (the system grown by margin + 3, 1.5, then 0 cm holds no point
   inside an obstacle) is certified exactly; certified, it proves **feasible** too.

The budget (iterations, resolution, headings, the largest grid) is recorded with every verdict.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from .. import _core
from .._optional import optional_module

FEASIBLE, INFEASIBLE, UNDECIDED = "feasible", "infeasible", "undecided"


@dataclass(frozen=True)
class OracleBudget:
    """What the oracle may spend on one scene (lengths in metres)."""

    iterations: int = 50000          # RRT-Connect iterations of feasibility_witness
    margin: float = 0.01             # clearance a feasible carry keeps [m]
    resolution: float = 0.05         # centre cell of the SE(2) grid [m]
    headings: int = 72               # heading cells over 2π
    max_states: int = 60_000_000     # largest grid (cells); a larger first level is gridded coarser
    refine: int = 2                  # times the grid is halved in both when undecided (within max_states)

    def describe(self) -> str:
        return (f"RRT-Connect {self.iterations} iterations; SE(2) grid {self.resolution:g} m x "
                f"{self.headings} headings (refined {self.refine}x), at most {self.max_states} cells; "
                f"margin {self.margin:g} m")


@dataclass
class OracleVerdict:
    verdict: str                     # feasible, infeasible or undecided
    how: str                         # rrt_connect, grid, grid_blocked or "" (undecided)
    rrt_iterations: int = 0
    grid_states: int = 0             # cells of the finest grid used
    grid_resolution: float = float("nan")
    grid_headings: int = 0
    wall_time: float = 0.0
    poses: Optional[np.ndarray] = field(default=None, repr=False)

    def row(self) -> Dict[str, Any]:
        """The result-table columns of the verdict."""
        return {"oracle": self.verdict, "oracle_how": self.how, "oracle_rrt_iterations": int(self.rrt_iterations),
                "oracle_grid_states": int(self.grid_states), "oracle_resolution": float(self.grid_resolution),
                "oracle_headings": int(self.grid_headings), "oracle_wall_time": float(self.wall_time)}


def classify(scene: _core.Scene, budget: OracleBudget = OracleBudget()) -> OracleVerdict:
    """The oracle's verdict on a scene's true geometry (see the module's docstring)."""
    t0 = time.perf_counter()
    settings = _core.feasibility_settings()
    settings.iterations = int(budget.iterations)
    settings.margin = float(budget.margin)
    fr = _core.feasibility_witness(scene, settings)
    used = int(fr.plan.iterations)
    if fr.found:
        return OracleVerdict(FEASIBLE, "rrt_connect", used, wall_time=time.perf_counter() - t0,
                             poses=np.asarray(fr.object_poses))
    grid = _Grid.of(scene)
    res, heads, level = float(budget.resolution), int(budget.headings), 0
    out = OracleVerdict(UNDECIDED, "", used)
    while level <= budget.refine:
        verdict, states = grid.decide(res, heads, budget.margin, budget.max_states)
        how = {FEASIBLE: "grid", INFEASIBLE: "grid_blocked", FEASIBLE + "_path": "grid_path"}.get(verdict, "")
        verdict = FEASIBLE if verdict == FEASIBLE + "_path" else verdict
        if not states:                    # the window exceeds max_states
            if level == 0 and res < 1.0:
                res *= 1.25               # the first level is gridded coarser until it fits
                continue
            break
        out.grid_states, out.grid_resolution, out.grid_headings = states, res, heads
        if verdict != UNDECIDED:
            out.verdict, out.how = verdict, how
            break
        res, heads, level = res / 2.0, heads * 2, level + 1
    out.wall_time = time.perf_counter() - t0
    return out


class _Grid:
    """The true obstacles, the carried system and the workspace of one scene."""

    def __init__(self, truth: _core.Obstacles, system: _core.Se2System, lower, upper, start, goal):
        self.truth, self.system = truth, system
        self.lower, self.upper = np.asarray(lower, float), np.asarray(upper, float)
        self.start, self.goal = np.asarray(start, float), np.asarray(goal, float)
        s = system
        corner = math.hypot(s.length / 2, s.width / 2)
        self.reach = max(corner, abs(s.s1) + s.robot_radius, abs(s.s2) + s.robot_radius)

    @classmethod
    def of(cls, scene: _core.Scene) -> "_Grid":
        return cls(scene.true_obstacles(), _core.se2_system_for(scene), scene.workspace.lower,
                   scene.workspace.upper, scene.start, scene.goal)

    def points(self, res: float) -> np.ndarray:
        """Centre grid points along x and y: lower + k·res up to the first at or past upper."""
        return (np.ceil((self.upper - self.lower) / res - 1e-9) + 1).astype(int)

    def decide(self, res: float, heads: int, margin: float, max_states: int) -> Tuple[str, int]:
        """The verdict at one grid level and the cells it gridded (0: more than ``max_states``, undecided)."""
        ndimage = optional_module("scipy.ndimage")
        delta = res * math.sqrt(0.5) + self.reach * math.pi / heads
        grow = margin + max(res / 2, self.reach * math.pi / heads) + res * math.sqrt(0.5)
        pad = int(math.ceil((self.reach + grow) / res)) + 1
        cols, rows = self.points(res)
        origin = self.lower - pad * res                       # grid point (r, c) at origin + (c, r)·res
        inside, near = self._masks(origin, res, (rows + 2 * pad, cols + 2 * pad))
        s, g = self._cell(self.start, res, heads), self._cell(self.goal, res, heads)
        # Centres whose disc of radius min(L, H)/2 − δ holds a point inside an obstacle are blocked at
        # every heading: a carry's centre stays in the start's 8-connected component of the others.
        disc = self._kernel(0.0, res, margin - delta, pad, disc_only=True)
        free2 = ~_hits(inside, disc)[pad:pad + rows, pad:pad + cols]
        lab2, _ = ndimage.label(free2, structure=np.ones((3, 3), bool))
        if not lab2[s[1:]] or lab2[s[1:]] != lab2[g[1:]]:
            return INFEASIBLE, int(rows * cols)
        rr, cc = np.nonzero(lab2 == lab2[s[1:]])
        r0, r1, c0, c1 = int(rr.min()), int(rr.max()), int(cc.min()), int(cc.max())
        wr, wc = r1 - r0 + 1, c1 - c0 + 1
        if wr * wc * heads > max_states:
            return UNDECIDED, 0
        win_in, win_near = inside[r0:r1 + 1 + 2 * pad, c0:c1 + 1 + 2 * pad], near[r0:r1 + 1 + 2 * pad, c0:c1 + 1 + 2 * pad]
        outside = lab2[r0:r1 + 1, c0:c1 + 1] != lab2[s[1:]]
        blocked = np.zeros((heads, wr, wc), bool)
        clear = np.zeros((heads, wr, wc), bool)
        for k in range(heads):
            th = 2 * math.pi * k / heads
            blocked[k] = _hits(win_in, self._blocked_kernel(th, res, heads, margin, pad))[pad:pad + wr, pad:pad + wc] | outside
            clear[k] = ~_hits(win_near, self._kernel(th, res, grow, pad))[pad:pad + wr, pad:pad + wc]
        ws, wg = (s[0], s[1] - r0, s[2] - c0), (g[0], g[1] - r0, g[2] - c0)
        states = int(heads * wr * wc)
        if blocked[ws] or blocked[wg] or not _connected(~blocked, ws, wg, np.ones((3, 3, 3), bool), ndimage, full=True):
            return INFEASIBLE, states
        if clear[ws] and clear[wg] and self._ends_clear(s, g, res, heads, margin) and \
                _connected(clear, ws, wg, ndimage.generate_binary_structure(3, 1), ndimage, full=False):
            return FEASIBLE, states
        # Last: a path through centres that merely look clear (the system grown by margin + extra holds
        # no point inside an obstacle), certified exactly; fewest moves, so tried with the most room first.
        del clear
        loose = np.zeros((heads, wr, wc), bool)
        for extra in (0.03, 0.015, 0.0):
            for k in range(heads):
                loose[k] = ~_hits(win_in, self._kernel(2 * math.pi * k / heads, res, margin + extra, pad))[
                    pad:pad + wr, pad:pad + wc]
            cells = _cell_path(loose & ~blocked, ws, wg)
            if cells is not None:
                poses = self._poses(cells, r0, c0, res, heads)
                if _core.se2_path_clearance(self.truth, poses, self.system, 0.002) >= margin + 0.001:
                    return FEASIBLE + "_path", states
        return UNDECIDED, states

    def _poses(self, cells: np.ndarray, r0: int, c0: int, res: float, heads: int) -> np.ndarray:
        """Start, the centres of ``cells`` (K×3 heading, row, column of the window; collinear runs
        merged) with the heading unwrapped from the start's, and the goal."""
        th = np.unwrap(np.r_[self.start[2], 2 * math.pi * cells[:, 0] / heads, self.goal[2]])
        xy = np.column_stack([self.lower[0] + (cells[:, 2] + c0) * res, self.lower[1] + (cells[:, 1] + r0) * res])
        xy = np.vstack([self.start[:2], xy, self.goal[:2]])
        pts = np.column_stack([xy, th])
        step = np.diff(pts, axis=0)
        keep = np.r_[True, np.any(np.abs(np.diff(step, axis=0)) > 1e-9, axis=1), True]
        return np.ascontiguousarray(pts[keep])

    def _ends_clear(self, s, g, res: float, heads: int, margin: float) -> bool:
        """The moves start → its cell centre and the goal's centre → goal keep ``margin`` (exactly)."""
        for pose, cell, first in ((self.start, s, True), (self.goal, g, False)):
            th = 2 * math.pi * cell[0] / heads
            centre = np.array([self.lower[0] + cell[2] * res, self.lower[1] + cell[1] * res,
                               th + 2 * math.pi * round((pose[2] - th) / (2 * math.pi))])
            poses = np.ascontiguousarray(np.vstack([pose, centre] if first else [centre, pose]))
            if _core.se2_path_clearance(self.truth, poses, self.system, 0.002) < margin + 0.001:
                return False
        return True

    def _cell(self, pose, res: float, heads: int) -> Tuple[int, int, int]:
        c, r = np.rint((pose[:2] - self.lower) / res).astype(int)
        n = self.points(res)
        c, r = int(np.clip(c, 0, n[0] - 1)), int(np.clip(r, 0, n[1] - 1))
        return int(round(pose[2] / (2 * math.pi / heads))) % heads, r, c

    def _masks(self, origin: np.ndarray, res: float, shape) -> Tuple[np.ndarray, np.ndarray]:
        """Grid points inside an obstacle (exact), and points whose cell an obstacle comes near."""
        lower = origin - res / 2
        upper = lower + np.array([shape[1], shape[0]]) * res
        g = _core.rasterize_obstacles(self.truth, [], False, lower, upper, res)
        near = np.zeros(shape, bool)
        cells = np.asarray(g.cells) != 0
        h, w = min(shape[0], cells.shape[0]), min(shape[1], cells.shape[1])
        near[:h, :w] = cells[:h, :w]
        inside = np.zeros(shape, bool)
        for poly in self.truth.polygons:
            v = np.asarray(poly.vertices)
            self._mark(inside, origin, res, v.min(0), v.max(0), lambda p, poly=poly: np.asarray(
                _core.polygon_signed_distance(poly, p)) < 0.0)
        for circ in self.truth.circles:
            c, rad = np.asarray(circ.center, float), float(circ.radius)
            self._mark(inside, origin, res, c - rad, c + rad,
                       lambda p, c=c, rad=rad: np.sum((p - c) ** 2, axis=1) < rad * rad)
        return inside, near | inside

    @staticmethod
    def _mark(mask: np.ndarray, origin, res: float, lo, hi, test) -> None:
        c0, r0 = np.maximum(np.ceil((lo - origin) / res).astype(int), 0)
        c1, r1 = np.minimum(np.floor((hi - origin) / res).astype(int), [mask.shape[1] - 1, mask.shape[0] - 1])
        if c1 < c0 or r1 < r0:
            return
        rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
        p = np.column_stack([origin[0] + cc.ravel() * res, origin[1] + rr.ravel() * res])
        hit = test(np.ascontiguousarray(p))
        mask[rr.ravel()[hit], cc.ravel()[hit]] = True

    def _blocked_kernel(self, th: float, res: float, heads: int, margin: float, pad: int) -> np.ndarray:
        """Grid offsets q (from the cell's centre position) within ``margin`` of the system at EVERY pose of the
        cell (position within res/2 in x and y, heading within π/heads of ``th``): an obstacle point there blocks
        the cell. A translation moves q by at most res·√2/2, so q must lie within m' = margin − res·√2/2 of
        the system at every heading of the cell. Rotations are taken exactly per part: the rectangle's body
        coordinates |x|, |y| of q are maximised over the heading interval separately (the box conditions are
        separable; for m' > 0 the rounded box is replaced by the union of the boxes grown along x or along y),
        each disc by the largest distance of q from the arc its centre sweeps. The union of the parts'
        intersections lies inside the intersection of the union: sound."""
        s = self.system
        a = math.pi / heads
        m = margin - res * math.sqrt(0.5)
        k = np.arange(-pad, pad + 1) * res
        x, y = np.meshgrid(k, k)
        r, psi = np.hypot(x, y), np.arctan2(y, x) - th       # q in polar body coordinates at heading th
        bx, by = r * _max_abs(np.cos, psi, a), r * _max_abs(np.sin, psi, a)
        hl, hw = s.length / 2, s.width / 2
        if m <= 0:
            inside = (bx < hl + m) & (by < hw + m)
        else:
            inside = ((bx < hl + m) & (by < hw)) | ((bx < hl) & (by < hw + m))
        for sup in (s.s1, s.s2):
            # distance² to the disc centre at body angle 0 (sup > 0) or π (sup < 0), largest over the interval
            rel = psi if sup >= 0 else psi + math.pi
            far = r * r + sup * sup - 2.0 * r * abs(sup) * _min_cos(rel, a)
            inside |= np.sqrt(np.maximum(far, 0.0)) < s.robot_radius + m
        return inside

    def _kernel(self, th: float, res: float, offset: float, pad: int, disc_only: bool = False) -> np.ndarray:
        """Grid offsets inside the system at heading ``th`` grown by ``offset`` (< 0: shrunk), (2·pad+1)²;
        ``disc_only``: inside the disc of radius min(L, H)/2 + offset about the centre (in every heading's system)."""
        s = self.system
        k = np.arange(-pad, pad + 1) * res
        x, y = np.meshgrid(k, k)                             # x along columns, y along rows
        if disc_only:
            return np.hypot(x, y) <= min(s.length, s.width) / 2 + offset
        c, sn = math.cos(th), math.sin(th)
        bx, by = c * x + sn * y, -sn * x + c * y             # body frame
        if offset >= 0:
            dx = np.maximum(np.abs(bx) - s.length / 2, 0.0)
            dy = np.maximum(np.abs(by) - s.width / 2, 0.0)
            inside = np.hypot(dx, dy) <= offset
        else:
            inside = (np.abs(bx) <= s.length / 2 + offset) & (np.abs(by) <= s.width / 2 + offset)
        for sup in (s.s1, s.s2):
            inside |= np.hypot(bx - sup, by) <= s.robot_radius + offset
        return inside


def _max_abs(f, psi: np.ndarray, a: float) -> np.ndarray:
    """max |f(u)| over u in [psi − a, psi + a] for f = cos or sin (a < π/2): 1 where the interval holds a peak."""
    peak = 0.0 if f is np.cos else math.pi / 2
    k = np.floor((psi + a - peak) / math.pi)                  # the last peak at or before psi + a
    holds = peak + k * math.pi >= psi - a
    return np.where(holds, 1.0, np.maximum(np.abs(f(psi - a)), np.abs(f(psi + a))))


def _min_cos(psi: np.ndarray, a: float) -> np.ndarray:
    """min cos(u) over u in [psi − a, psi + a] (a < π/2): −1 where the interval holds an odd multiple of π."""
    k = np.floor((psi + a - math.pi) / (2 * math.pi))
    holds = math.pi + k * 2 * math.pi >= psi - a
    return np.where(holds, -1.0, np.minimum(np.cos(psi - a), np.cos(psi + a)))


def _hits(mask: np.ndarray, kernel: np.ndarray) -> np.ndarray:
    """Per grid point: does the kernel centred there cover a true point of ``mask``."""
    signal = optional_module("scipy.signal")
    if not mask.any() or not kernel.any():
        return np.zeros(mask.shape, bool)
    return signal.fftconvolve(mask.astype(np.float32), kernel[::-1, ::-1].astype(np.float32), mode="same") > 0.5


def _cell_path(free: np.ndarray, s, g) -> Optional[np.ndarray]:
    """Fewest-move path of 6-neighbour cells (heading axis 0, periodic) from ``s`` to ``g`` through ``free``."""
    csgraph, sparse = optional_module("scipy.sparse.csgraph"), optional_module("scipy.sparse")
    if not (free[s] and free[g]):
        return None
    ids = np.full(free.shape, -1, np.int64)
    ids[free] = np.arange(int(free.sum()))
    rows, cols = [], []
    for axis in range(3):
        if axis == 0:
            a, b = ids, np.roll(ids, -1, axis=0)
        else:
            sl = [slice(None)] * 3
            sl[axis] = slice(0, -1)
            a = ids[tuple(sl)]
            sl[axis] = slice(1, None)
            b = ids[tuple(sl)]
        both = (a >= 0) & (b >= 0)
        rows.append(a[both])
        cols.append(b[both])
    r, c = np.concatenate(rows), np.concatenate(cols)
    n = int(ids.max()) + 1
    graph = sparse.csr_matrix((np.ones(len(r), np.int8), (r, c)), shape=(n, n))
    _, pred = csgraph.breadth_first_order(graph, int(ids[s]), directed=False, return_predecessors=True)
    node, chain = int(ids[g]), []
    while node >= 0:
        chain.append(node)
        node = int(pred[node]) if node != ids[s] else -1
    if chain[-1] != ids[s]:
        return None
    where = np.argwhere(free)                       # row i of `where` is the cell of id i (C order)
    return where[np.array(chain[::-1])]


def _connected(free: np.ndarray, s, g, structure: np.ndarray, ndimage, full: bool) -> bool:
    """Are cells ``s`` and ``g`` in one component of ``free`` (heading axis 0, periodic)?"""
    labels, count = ndimage.label(free, structure=structure)
    parent = list(range(count + 1))

    def find(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    first, last = labels[0], labels[-1]
    shifts: List[Tuple[int, int]] = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1)] if full else [(0, 0)]
    for dr, dc in shifts:
        a = first[max(dr, 0):first.shape[0] + min(dr, 0), max(dc, 0):first.shape[1] + min(dc, 0)]
        b = last[max(-dr, 0):last.shape[0] + min(-dr, 0), max(-dc, 0):last.shape[1] + min(-dc, 0)]
        both = (a > 0) & (b > 0)
        for x, y in np.unique(np.column_stack([a[both], b[both]]), axis=0) if both.any() else []:
            parent[find(int(x))] = find(int(y))
    ls, lg = int(labels[s]), int(labels[g])
    return ls > 0 and lg > 0 and find(ls) == find(lg)
