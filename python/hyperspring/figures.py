"""One-call figures of the optimiser alone: :func:`plot_result` (``hyperspring.plot_result``).

Importing this module needs no plotting library; calling :func:`plot_result` needs the
``plot`` extra (matplotlib and Pillow) and raises
:class:`~hyperspring._optional.PlottingUnavailable` with the install hint without it.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, List, Optional, Tuple, Union

import numpy as np

from ._optional import require_plotting

if TYPE_CHECKING:
    from matplotlib.axes import Axes

PathLike = Union[str, Path]

__all__ = ["plot_result"]


def _obstacle_parts(obstacles: Any) -> Tuple[np.ndarray, List[np.ndarray], List[Tuple[np.ndarray, float]]]:
    """(points (M, 2), polygons [(K, 2)], circles [(centre, radius)]) of what ``plot_result`` accepts."""
    from . import _core
    from .plotting import set_polygons

    if isinstance(obstacles, (_core.Obstacles,)):
        polys = [np.asarray(p.vertices, dtype=float) for p in obstacles.polygons]
        circles = [(np.asarray(c.center, dtype=float), float(c.radius)) for c in obstacles.circles]
        return np.asarray(obstacles.points, dtype=float).reshape(-1, 2), polys, circles
    if isinstance(obstacles, _core.ObstacleSet):
        circles = [(np.asarray(c.center, dtype=float), float(c.radius)) for c in obstacles.circles]
        return np.zeros((0, 2)), set_polygons(obstacles), circles
    pts = np.asarray(obstacles, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"plot_result: obstacles must be hyperspring.Obstacles, an ObstacleSet or (M, 2) points "
                         f"[m], got an array of shape {pts.shape}")
    return pts, [], []


def plot_result(result: Any, obstacles: Any, path: Optional[PathLike] = None, *, length: Optional[float] = None,
                width: Optional[float] = None, robot_radius: Optional[float] = None, potential: Any = None,
                preplanned: Any = None, footprints: int = 12, title: Optional[str] = None,
                dpi: Optional[int] = None, ax: Optional["Axes"] = None) -> Optional[Path]:
    """Draw an optimiser result (``SpringPathOptimizer.optimize``'s ``OptimizerResult``) on its obstacles.

    Parameters
    ----------
    result : OptimizerResult
        Its ``object_poses`` (N, 3), ``P`` and ``Q`` (N, 2) [m] are drawn: the object's centre
        line, both robots' pathway points, and footprints with the robots at ``footprints`` poses.
    obstacles : Obstacles, ObstacleSet or array_like (M, 2)
        What the path was optimised against: polygons and circles filled, points as dots [m].
    path : str or Path, optional
        Where to write the figure (.png, .pdf or .svg; the figure is then closed); None: draw
        into ``ax`` (or a new figure) and return None.
    length, width : float, optional
        The object's L × H [m] for its footprints; default: ``potential.length``, ``.width``
        when a ``HyperellipticPotential`` is given, else the footprints are drawn as the bar
        between the two supports.
    robot_radius : float, optional
        Radius of the robot discs [m]; None: the supports are marked without discs.
    preplanned : array_like (N, 2), optional
        Robot 1's preplanned points, drawn dashed for comparison.
    dpi : int, optional
        Dots per inch of the written file (default 110).
    """
    require_plotting("plot_result")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    from matplotlib.figure import Figure

    from . import plotting

    if potential is not None:
        length = potential.length if length is None else length
        width = potential.width if width is None else width
    poses = np.asarray(result.object_poses, dtype=float).reshape(-1, 3)
    P, Q = np.asarray(result.P, dtype=float), np.asarray(result.Q, dtype=float)
    if len(poses) == 0:
        raise ValueError("plot_result: the result has no poses")
    u = np.column_stack([np.cos(poses[:, 2]), np.sin(poses[:, 2])])
    s1 = float(np.median(np.einsum("ij,ij->i", P - poses[:, :2], u)))  # the supports, from P and Q
    s2 = float(np.median(np.einsum("ij,ij->i", Q - poses[:, :2], u)))
    if ax is None:
        _, ax = plt.subplots(figsize=(7.0, 5.0))
    points, polys, circles = _draw_obstacles(ax, obstacles)
    if preplanned is not None:
        pre = np.asarray(preplanned, dtype=float).reshape(-1, 2)
        ax.plot(pre[:, 0], pre[:, 1], "--", color="0.4", lw=1, zorder=3, label="preplanned P")
    ax.plot(P[:, 0], P[:, 1], "o-", color="tab:blue", ms=2.5, lw=1.2, zorder=5, label="robot 1's points P")
    ax.plot(Q[:, 0], Q[:, 1], "o-", color="tab:olive", ms=2.5, lw=1.2, zorder=5, label="robot 2's points Q")
    idx = np.unique(np.linspace(0, len(poses) - 1, max(2, footprints)).round().astype(int))
    for n, i in enumerate(idx):
        label = "object footprint" if n == 0 else None
        if length is not None and width is not None:
            ax.add_patch(Polygon(plotting.rectangle_corners(poses[i], length, width), closed=True, fc="tab:blue",
                                 ec="tab:blue", alpha=0.2, lw=0.8, zorder=3, label=label))
        else:
            ax.plot([P[i, 0], Q[i, 0]], [P[i, 1], Q[i, 1]], "-", color="tab:blue", lw=2.0, alpha=0.5, zorder=3,
                    label="object between the supports" if n == 0 else None)
    plotting.draw_robots(ax, poses[idx], (s1, s2), robot_radius)
    every = np.vstack([poses[:, :2], P, Q] + ([points] if len(points) else []) + [v for v in polys]
                      + [np.vstack([c - r, c + r]) for c, r in circles])
    grow = 0.5 * (length or abs(s2 - s1)) + (robot_radius or 0.0) + 0.2
    lo, hi = every.min(axis=0) - grow, every.max(axis=0) + grow
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set(aspect="equal", xlabel="x [m]", ylabel="y [m]")
    ax.set_title(title if title is not None else f"optimised path: {len(poses)} poses, {int(result.sweeps)} sweeps"
                 f"{', converged' if bool(result.converged) else ''}", fontsize=10)
    plotting.side_legend(ax)
    if path is None:
        return None
    fig = ax.figure
    while not isinstance(fig, Figure):  # a subfigure's axes: write the whole figure
        fig = fig.figure
    return plotting._save(fig, path, dpi)


def _draw_obstacles(ax: "Axes", obstacles: Any) -> Tuple[np.ndarray, List[np.ndarray], List[Tuple[np.ndarray, float]]]:
    """Polygons and circles filled grey, points as red dots; returns what was drawn."""
    from matplotlib.patches import Circle, Polygon

    points, polys, circles = _obstacle_parts(obstacles)
    for i, v in enumerate(polys):
        ax.add_patch(Polygon(v, closed=True, fc="0.55", ec="0.25", lw=0.8, zorder=1,
                             label="obstacle" if i == 0 else None))
    for i, (c, r) in enumerate(circles):
        ax.add_patch(Circle((float(c[0]), float(c[1])), r, fc="0.55", ec="0.25", lw=0.8, zorder=1,
                            label="obstacle" if i == 0 and not polys else None))
    if len(points):
        ax.plot(points[:, 0], points[:, 1], ".", color="tab:red", ms=1.5, zorder=2, label="obstacle points")
    return points, polys, circles
