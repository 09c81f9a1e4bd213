"""The path optimiser alone (no physics), with the exact collision certificate.

:func:`optimize_scenario` runs the scenario's ``SpringPathOptimizer`` once on its
preplanned path against obstacle points (by default sampled from the true
obstacles' boundaries within laser range of the robots; with ``sensing="scans"``
the returns of simulated laser scans of both robots along the path) and certifies the
preplanned and the optimised path on the exact true geometry. It backs
``hyperspring optimize`` and ``scripts/results_table.py``. SI units: metres, radians.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any, Dict, Optional, Union

import numpy as np

from . import _core
from .scenario import Scenario, exact_obstacles, obstacle_boundary_points

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["OptimizeOutcome", "optimize_scenario", "points_within_range", "read_points", "pose_clearances",
           "certificate_dict", "path_from_poses", "SENSING_CHOICES", "sensed_points"]

#: where optimize_scenario's obstacle points come from when none are given
SENSING_CHOICES = ("truth", "scans")


@dataclass
class OptimizeOutcome:
    """What :func:`optimize_scenario` returns.

    Attributes
    ----------
    method : str
        The obstacle model used ("hyperelliptic", "baseline" or "none").
    preplanned, optimized : (N, 3) float64
        Object poses (x [m], y [m], theta [rad]) before and after the optimisation.
    P, Q : (N, 2) float64
        Both robots' optimised pathway points [m].
    points : (M, 2) float64
        The obstacle points given to the optimiser [m].
    result : OptimizerResult
        The optimiser's own result (updates, sweeps, diagnostics).
    certificate_preplanned, certificate : CertificateResult
        Exact certificates of the preplanned and the optimised path against the truth (walls included).
    """

    method: str
    preplanned: "NDArray[np.float64]"
    optimized: "NDArray[np.float64]"
    P: "NDArray[np.float64]"
    Q: "NDArray[np.float64]"
    points: "NDArray[np.float64]"
    result: _core.OptimizerResult
    certificate_preplanned: _core.CertificateResult
    certificate: _core.CertificateResult


def _truth(sc: Scenario) -> _core.Obstacles:
    # The exact true obstacles with the walls. Built by scenario.exact_obstacles today; when the
    # scene model binds its own obstacle sets with walls, this is the one line to change.
    return exact_obstacles(sc.obstacles, sc.workspace)


def points_within_range(points: "ArrayLike", robots: "ArrayLike", rng: float) -> "NDArray[np.float64]":
    """The points (M, 2) [m] within ``rng`` [m] of any of the robot positions (K, 2) [m]."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    rob = np.asarray(robots, dtype=float).reshape(-1, 2)
    near = np.zeros(len(pts), dtype=bool)
    for chunk in np.array_split(np.arange(len(pts)), max(1, len(pts) // 20000)):
        dd = np.min(np.linalg.norm(pts[chunk, None, :] - rob[None, :, :], axis=2), axis=1)
        near[chunk] = dd <= rng
    return np.ascontiguousarray(pts[near])


def sensed_points(sc: Scenario, pre, seed: Optional[int] = None, spacing: float = 0.02,
                  method: Optional[str] = None) -> "NDArray[np.float64]":
    """Obstacle points [m] from laser scans of both robots at each pose of ``pre`` (its ``object_poses``):
    the scenario's laser (beams, range limit, noise, dropouts) cast against the true obstacles and walls
    (occlusion), noise drawn from ``seed`` (default: the scenario's), thinned to one per ``spacing`` cell."""
    scene = sc.scene(method)
    return np.ascontiguousarray(_core.sensed_points_along(scene, np.ascontiguousarray(pre.object_poses),
                                                          int(scene.seed if seed is None else seed), spacing))


def optimize_scenario(sc: Scenario, method: Optional[str] = None, points: Optional["ArrayLike"] = None,
                      spacing: float = 0.02, object_poses: Optional["ArrayLike"] = None, sensing: str = "truth",
                      seed: Optional[int] = None) -> OptimizeOutcome:
    """Optimise the scenario's preplanned path once and certify it (no physics).

    Parameters
    ----------
    sc : Scenario
    method : {"hyperelliptic", "baseline", "none", "adaptive"}, optional
        The obstacle model; default: the scenario's ``method.default``.
    points : array_like, shape (M, 2), optional
        Obstacle points [m], world frame. Default: the true obstacles' boundaries (and the
        walls) sampled every ``spacing`` [m], kept within the laser's ``range_max`` of either
        robot's preplanned pathway points (the lasers sit at the robots' centres).
    spacing : float
        Spacing of the sampled boundary points [m] (``scans``: the returns are thinned to one per cell of it).
    object_poses : array_like, shape (N, 3), optional
        Another path to optimise instead of the scenario's preplanned one: object centre poses
        (x [m], y [m], theta [rad]), e.g. a recorded nav_msgs/Path (``hyperspring optimize --bag``).
    sensing : {"truth", "scans"}
        Where the default points come from: ``truth`` (above) or ``scans``, the returns of simulated
        laser scans of both robots at each pose of the path (:func:`sensed_points`: occlusion, range
        limit, the scenario's laser noise and dropouts). Ignored when ``points`` are given.
    seed : int, optional
        Seed of the scans' noise and dropouts (default: the scenario's ``seed``).

    Returns
    -------
    OptimizeOutcome
    """
    m = method or sc.method
    if m == "se2_replan":
        raise ValueError("method se2_replan replans in the closed loop (hyperspring run); it has no one-shot correction")
    if sensing not in SENSING_CHOICES:
        raise ValueError(f"sensing: expected one of {', '.join(SENSING_CHOICES)}, got {sensing!r}")
    pre = sc.preplanned() if object_poses is None else path_from_poses(sc, object_poses)
    if points is None and sensing == "scans":
        pts = sensed_points(sc, pre, seed, spacing, m)
    elif points is None:
        sampled = obstacle_boundary_points(sc.obstacles, sc.workspace, spacing)
        pts = points_within_range(sampled, np.vstack([np.asarray(pre.P), np.asarray(pre.Q)]), sc.laser["range_max"])
    else:
        pts = np.ascontiguousarray(np.asarray(points, dtype=np.float64).reshape(-1, 2))
    opt = _core.SpringPathOptimizer(sc.potential_object(), sc.optimizer_settings(m))
    res = opt.optimize(np.ascontiguousarray(pre.P), np.ascontiguousarray(pre.theta), pts)
    truth = _truth(sc)
    L, H = sc.object["length"], sc.object["width"]
    cert_pre = _core.certify_path(np.ascontiguousarray(pre.object_poses), L, H, truth)
    cert_opt = _core.certify_path(np.ascontiguousarray(res.object_poses), L, H, truth)
    return OptimizeOutcome(method=m, preplanned=np.asarray(pre.object_poses), optimized=np.asarray(res.object_poses),
                           P=np.asarray(res.P), Q=np.asarray(res.Q), points=pts, result=res,
                           certificate_preplanned=cert_pre, certificate=cert_opt)


def path_from_poses(sc: Scenario, object_poses: "ArrayLike") -> SimpleNamespace:
    """A preplanned-path namespace (object_poses, P, Q, theta) of object centre poses (N, 3):
    headings unwrapped, robots at the scenario's supports s1, s2 along the object's axis."""
    poses = np.array(object_poses, dtype=np.float64).reshape(-1, 3)
    if len(poses) < 2 or not np.all(np.isfinite(poses)):
        raise ValueError(f"object_poses must be (N, 3) finite poses with N >= 2, got shape {poses.shape}")
    poses[:, 2] = np.unwrap(poses[:, 2])
    axis = np.column_stack([np.cos(poses[:, 2]), np.sin(poses[:, 2])])
    s1, s2 = sc.supports
    return SimpleNamespace(object_poses=poses, P=np.ascontiguousarray(poses[:, :2] + s1 * axis),
                           Q=np.ascontiguousarray(poses[:, :2] + s2 * axis), theta=np.ascontiguousarray(poses[:, 2]))


def pose_clearances(sc: Scenario, poses: "ArrayLike") -> "NDArray[np.float64]":
    """Exact clearance [m] of the object at each pose (N, 3) against the scenario's truth (walls included)."""
    truth = _truth(sc)
    L, H = sc.object["length"], sc.object["width"]
    arr = np.asarray(poses, dtype=float).reshape(-1, 3)
    return np.array([_core.certify_path(np.ascontiguousarray(p[None, :]), L, H, truth).min_clearance for p in arr])


#: the most obstacle points a points file or bag may give (docs/reliability.md, "Limits")
MAX_OBSTACLE_POINTS = 2_000_000


def read_points(path: Union[str, Path]) -> "NDArray[np.float64]":
    """Obstacle points from a .csv (x,y per row, '#' comments) or .npy (M×2) file [m].

    Raises FileNotFoundError for a missing file and ValueError for one that is not M×2 finite numbers,
    not a regular file, or holds more than :data:`MAX_OBSTACLE_POINTS` points.
    """
    from .safe_io import MAX_TEXT_BYTES, regular_file_problem

    p = Path(path)
    problem = regular_file_problem(p)
    if problem == "does not exist":
        raise FileNotFoundError(f"points file {str(p)!r} does not exist")
    if problem:
        raise ValueError(f"points file {str(p)!r} {problem}")
    if p.stat().st_size > MAX_TEXT_BYTES:
        raise ValueError(f"{p}: points file of {p.stat().st_size} bytes is over the limit of {MAX_TEXT_BYTES} bytes")
    if p.suffix == ".npy":
        pts = np.load(p, allow_pickle=False)
    else:
        pts = np.loadtxt(p, delimiter=",", comments="#", ndmin=2)
    pts = np.asarray(pts, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or not np.all(np.isfinite(pts)):
        raise ValueError(f"{p}: expected M×2 finite obstacle points (x, y), got shape {pts.shape}")
    if len(pts) > MAX_OBSTACLE_POINTS:
        raise ValueError(f"{p}: {len(pts)} obstacle points, over the limit of {MAX_OBSTACLE_POINTS}")
    return np.ascontiguousarray(pts)


def certificate_dict(c: _core.CertificateResult) -> Dict[str, Any]:
    """A ``CertificateResult`` as plain JSON-ready values."""
    return {"collision_free": bool(c.collision_free), "sampled_collision_free": bool(c.sampled_collision_free),
            "clearance_lower_bound": float(c.clearance_lower_bound), "min_clearance": float(c.min_clearance),
            "segment": int(c.segment), "fraction": float(c.fraction),
            "worst_pose": [float(x) for x in np.asarray(c.worst_pose)],
            "witness_point": [float(x) for x in np.asarray(c.witness_point)], "checks": int(c.checks)}
