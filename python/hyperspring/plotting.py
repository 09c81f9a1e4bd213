"""Figures of the paper and of runs, with matplotlib's headless Agg backend.

Fig. 3 (hyperellipses for several n against the rectangle), Fig. 4 (|F| against
d, Eq. 4), Fig. 7 (trajectory of the carried object: footprints at intervals,
true and prior obstacles, collisions marked), clearance and formation error over
time for several methods, and an animated GIF of a run (robots, object, laser
hits, current pathway points). Every function returns the saved path(s).
Lengths in metres, time in seconds.
"""
from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle as CirclePatch  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402
from ._core import make_box, registered, HyperellipticPotential, Scene
from ._optional import optional_module

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike

    from ._core import ObstacleSet, Scene
    from .runs import ResultLike
    from .scenario import Scenario

PathLike = Union[str, Path]
#: a figure's scene: a Scenario (its C++ Scene is drawn) or a hyperspring.Scene
SceneLike = Union["Scenario", "Scene"]

_STYLE = {
    "none": {"color": "tab:red", "label": "preplanned path (no avoidance)"},
    "baseline": {"color": "tab:orange", "label": "baseline (compression springs)"},
    "hyperelliptic": {"color": "tab:blue", "label": "hyperelliptic potential (paper)"},
    "adaptive": {"color": "tab:green", "label": "adaptive (sensed coefficients, certified, escalating)"},
    "se2_replan": {"color": "tab:purple", "label": "SE(2) replanning on the sensed map (OMPL)"},
}
_SPARE_COLORS = ("tab:brown", "tab:pink", "tab:olive", "tab:cyan", "tab:gray")
#: A colour and a legend label for every method of the C++ method table: the hand-picked ones
#: above, a spare colour and the registry's doc for any other.
METHOD_STYLE = {m["name"]: _STYLE.get(m["name"], {"color": _SPARE_COLORS[i % len(_SPARE_COLORS)],
                                                 "label": f"{m['name']} ({m['doc']})" if m["doc"] else m["name"]})
                for i, m in enumerate(registered("method"))}

__all__ = [
    "METHOD_STYLE", "DEFAULT_DPI", "FORMATS", "figure_dpi", "draw_robots", "side_by_side", "rectangle_corners", "set_polygons", "side_legend", "plot_hyperellipses",
    "plot_repulsion", "plot_trajectory", "plot_time_series", "draw_obstacles", "animate_run",
]


def rectangle_corners(pose: Sequence[float], length: float, width: float) -> np.ndarray:
    """(4, 2) corners [m] of the L×H rectangle at pose (x, y, θ), counter-clockwise (``hyperspring.make_box``)."""
    x, y, th = (float(v) for v in pose)
    return np.asarray(make_box(np.array([x, y]), float(length), float(width), th).vertices)


#: dots per inch of saved figures (:func:`figure_dpi` changes it for a block)
DEFAULT_DPI = 110
_dpi = [DEFAULT_DPI]
#: the file formats figures are written in (by the file name's suffix)
FORMATS = ("png", "pdf", "svg")


@contextmanager
def figure_dpi(dpi: int) -> Iterator[None]:
    """Figures saved inside the ``with`` block use ``dpi`` (dots per inch; raster output and PDF images)."""
    if not 20 <= int(dpi) <= 1200:
        raise ValueError(f"dpi: expected 20 ... 1200, got {dpi}")
    _dpi.append(int(dpi))
    try:
        yield
    finally:
        _dpi.pop()


def _save(fig: "Figure", path: PathLike, dpi: Optional[int] = None) -> Path:
    """Write ``fig`` (format by the suffix: .png, .pdf, .svg) atomically and close it."""
    path = Path(path)
    fmt = path.suffix.lstrip(".").lower()
    if fmt not in FORMATS:
        raise ValueError(f"{path}: figures are written as {', '.join(FORMATS)}, not {fmt or 'no suffix'!r}")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    fig.savefig(tmp, dpi=dpi or _dpi[-1], bbox_inches="tight", format=fmt)
    plt.close(fig)
    tmp.replace(path)
    return path


# --------------------------------------------------------------------------- Fig. 3, Fig. 4
def plot_hyperellipses(path: PathLike, length: float = 2.0, width: float = 0.4,
                       ns: Iterable[float] = (1, 2, 5, 10)) -> Path:
    """Fig. 3: the hyperellipse (x/a)^2n + (y/b)^2n = 1 (Eqs. 1, 2) for several n against the L×H rectangle.

    Left: the whole object; right: a zoom on one end, where the curves differ.
    """
    ns = list(ns)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), gridspec_kw={"width_ratios": [2.2, 1]})
    t = np.linspace(0, 2 * np.pi, 721)
    cmap = plt.get_cmap("viridis")
    for ax in axes:
        ax.add_patch(Rectangle((-length / 2, -width / 2), length, width, fill=False, lw=2.2, ec="k",
                               label=f"object {length:g} m × {width:g} m"))
        for i, n in enumerate(ns):
            pot = HyperellipticPotential(length, width, n=n)  # semi-axes a, b through the corners (Eq. 2)
            a, b = pot.a, pot.b
            # |cos|^(1/n) parametrisation of the superellipse (x/a)^2n + (y/b)^2n = 1
            x = a * np.sign(np.cos(t)) * np.abs(np.cos(t)) ** (1 / n)
            y = b * np.sign(np.sin(t)) * np.abs(np.sin(t)) ** (1 / n)
            ax.plot(x, y, color=cmap(i / max(1, len(ns) - 1)), lw=1.4, label=f"n = {n:g}")
        ax.set_aspect("equal")
        ax.set_xlabel("object x [m]")
        ax.set_ylabel("object y [m]")
        ax.grid(alpha=0.3)
    a1 = HyperellipticPotential(length, width, n=1).a
    axes[0].set_xlim(-a1 * 1.05, a1 * 1.05)
    axes[0].set_title("Fig. 3: hyperelliptic curves through the corners (Eq. 2)")
    axes[1].set_xlim(length / 2 - 1.2 * width, a1 + 0.05)
    axes[1].set_ylim(-width * 0.9, width * 0.9)
    axes[1].set_title("zoom on the object's end")
    axes[0].legend(loc="upper center", bbox_to_anchor=(0.5, -0.38), ncol=len(ns) + 1, fontsize=8)
    return _save(fig, path)


def plot_repulsion(path: PathLike, B: float = 0.020, d_max: float = 1.0, d_min: float = 1.25) -> Path:
    """Fig. 4: magnitude of the push |F| against the pseudo-distance d (Eq. 4)."""
    pot = HyperellipticPotential(2.0, 0.4, B=B, d_max=d_max, d_min=d_min)
    d = np.linspace(-0.2, d_min * 1.4, 800)
    f = np.asarray(pot.magnitude(d)) * 1000.0
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.plot(d, f, lw=2, color="tab:blue", label=f"|F|, B = {B * 1000:g} mm")
    ax.axvline(d_max, ls="--", color="gray", lw=1)
    ax.axvline(d_min, ls=":", color="gray", lw=1)
    ax.axvline(0.0, ls="-", color="k", lw=0.8)
    top = B / d_max ** 3 * 1000
    ax.annotate("d_max: push saturates\nat B/d_max³", (d_max, top), xytext=(d_max - 0.95, top * 0.55),
                arrowprops={"arrowstyle": "->", "color": "gray"}, fontsize=8)
    ax.annotate("d_min: cut-off", (d_min, B / d_min ** 3 * 1000), xytext=(d_min + 0.05, top * 0.8),
                arrowprops={"arrowstyle": "->", "color": "gray"}, fontsize=8)
    ax.text(0.02, top * 0.35, "object\nboundary\n(d = 0)", fontsize=8)
    ax.set_xlabel("pseudo-distance d (Eq. 3) [–]")
    ax.set_ylabel("|F| [mm per update]")
    ax.set_ylim(0, top * 1.15)
    ax.set_title("Fig. 4: repulsion magnitude (Eq. 4)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    return _save(fig, path)


# --------------------------------------------------------------------------- scenes
def set_polygons(obstacles: "ObstacleSet") -> List[np.ndarray]:
    """Boxes (by ``hyperspring.make_box``) and convex polygons of a C++ ``ObstacleSet`` as (K, 2)
    counter-clockwise vertex arrays [m]; circles and grids excluded."""
    boxes = [np.asarray(make_box(np.asarray(b.center, dtype=float), b.size_x, b.size_y, b.theta).vertices)
             for b in obstacles.boxes]
    return boxes + [np.asarray(p.vertices) for p in obstacles.polygons]


def _scene(scenario: SceneLike) -> "Scene":
    """The C++ ``Scene`` a figure draws (the one place that owns obstacles, workspace and sizes)."""
    return scenario if isinstance(scenario, Scene) else scenario.scene()


def _draw_set(ax: "Axes", obstacles: "ObstacleSet", label: str, **style: Any) -> None:
    first = True
    for v in set_polygons(obstacles):
        ax.add_patch(PolygonPatch(v, closed=True, label=label if first else None, **style))
        first = False
    for c in obstacles.circles:
        ax.add_patch(CirclePatch(tuple(np.asarray(c.center, dtype=float)), c.radius, label=label if first else None,
                                 **style))
        first = False


def draw_obstacles(ax: "Axes", scenario: SceneLike, show_prior: bool = True, map_alpha: float = 0.8) -> None:
    """True obstacles (filled grey), prior-map obstacles (dashed outline), maps as images, walls.

    ``scenario`` is a :class:`~hyperspring.scenario.Scenario` or a ``hyperspring.Scene``; what is
    drawn is read from the C++ scene.
    """
    scene = _scene(scenario)
    for g in scene.obstacles.grids:
        cells = np.array(g.cells)
        img = np.where(cells == 100, 0.25, np.where(cells == -1, 0.75, 1.0))
        o = np.asarray(g.origin, dtype=float)
        ax.imshow(img, origin="lower", cmap="gray", vmin=0, vmax=1, alpha=map_alpha, interpolation="nearest",
                  extent=(o[0], o[0] + g.cols * g.resolution, o[1], o[1] + g.rows * g.resolution), zorder=0)
    _draw_set(ax, scene.obstacles, "true obstacle", fc="0.55", ec="0.25", lw=0.8, zorder=1)
    if show_prior:
        _draw_set(ax, scene.prior_map, "prior map", fill=False, ec="tab:purple", ls="--", lw=1.3, zorder=2)
    ws = scene.workspace
    (x0, y0), (x1, y1) = np.asarray(ws.lower, dtype=float), np.asarray(ws.upper, dtype=float)
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="k", lw=2.5 if ws.walls else 0.8,
                           ls="-" if ws.walls else ":", zorder=2))


def view_limits(scenario: SceneLike, focus: Optional["ArrayLike"] = None,
                margin: float = 0.3) -> Tuple[Tuple[float, float], Tuple[float, float]]:
    """The (x, y) limits [m] of a scene panel: the workspace, or, for a scene on a map
    (occupancy grids) with ``focus`` points (K, ≥2) [m], their bounding box grown by the
    object's length + 1 m on each side (whole map cells, clipped to the workspace), so that a
    path through a large map is not a thin line in its corner; when that view would still show
    35 % of the workspace or more, the whole workspace is shown (nothing of a small map is cut)."""
    scene = _scene(scenario)
    ws = scene.workspace
    (x0, y0), (x1, y1) = np.asarray(ws.lower, dtype=float), np.asarray(ws.upper, dtype=float)
    pts = None if focus is None else np.asarray(focus, dtype=float).reshape(-1, np.shape(focus)[-1])[:, :2]
    if len(scene.obstacles.grids) and pts is not None and len(pts):
        grow = scene.object.length + 1.0
        cell = min(g.resolution for g in scene.obstacles.grids)
        lo = np.floor((pts.min(axis=0) - grow) / cell) * cell  # whole cells: none is cut in half
        hi = np.ceil((pts.max(axis=0) + grow) / cell) * cell
        zx0, zy0, zx1, zy1 = max(x0, lo[0]), max(y0, lo[1]), min(x1, hi[0]), min(y1, hi[1])
        if (zx1 - zx0) * (zy1 - zy0) < 0.35 * (x1 - x0) * (y1 - y0):  # a small map is shown whole
            x0, y0, x1, y1 = zx0, zy0, zx1, zy1
    return (float(x0 - margin), float(x1 + margin)), (float(y0 - margin), float(y1 + margin))


def _scene_axes(ax: "Axes", scenario: SceneLike, margin: float = 0.3, focus: Optional["ArrayLike"] = None) -> None:
    xlim, ylim = view_limits(scenario, focus, margin)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def _draw_object(ax: "Axes", pose: Sequence[float], size: Tuple[float, float], color: str, alpha: float = 0.35,
                 lw: float = 0.8, label: Optional[str] = None, zorder: int = 3) -> None:
    L, H = size
    ax.add_patch(PolygonPatch(rectangle_corners(pose, L, H), closed=True, fc=color, ec=color, alpha=alpha, lw=lw,
                              zorder=zorder, label=label))


def side_by_side(scenario: SceneLike, count: int, focus: Optional["ArrayLike"] = None) -> Tuple["Figure", np.ndarray]:
    """A figure with `count` scene panels: side by side for squarish scenes,
    stacked for wide ones, with room on the right of each for its legend. The shape is that
    of the drawn view (:func:`view_limits`: a map scene zoomed to the ``focus`` points)."""
    (x0, x1), (y0, y1) = view_limits(scenario, focus)
    aspect = float((x1 - x0) / max(y1 - y0, 1e-9))
    if aspect > 1.6:
        fig, axes = plt.subplots(count, 1, figsize=(10, count * max(2.6, 8.0 / aspect)), gridspec_kw={"hspace": 0.7})
    else:
        fig, axes = plt.subplots(1, count, figsize=(6.6 * count, 5.6), gridspec_kw={"wspace": 0.75})
    return fig, np.atleast_1d(axes)


def draw_robots(ax: "Axes", poses: "ArrayLike", supports: Tuple[float, float], radius: Optional[float],
                label: bool = True) -> None:
    """The two robots under the object at each pose (K, 3): discs of ``radius`` [m] centred on the
    supports (local x = s1, s2 [m], where the object rests; None: supports only) and the supports as +."""
    p = np.asarray(poses, dtype=float).reshape(-1, 3)
    u = np.column_stack([np.cos(p[:, 2]), np.sin(p[:, 2])])
    for k, (s, colour) in enumerate(zip(supports, ("0.15", "0.45"))):
        xy = p[:, :2] + s * u
        if radius is not None:
            for i, c in enumerate(xy):
                ax.add_patch(CirclePatch(tuple(c), radius, fill=False, ec=colour, lw=0.9, zorder=4,
                                         label=f"robot {k + 1}" if label and i == 0 else None))
        ax.plot(xy[:, 0], xy[:, 1], "+", color=colour, ms=5, mew=1.0, zorder=5,
                label="supports" if label and k == 0 else None)


def _draw_footprints(ax: "Axes", poses: np.ndarray, size: Tuple[float, float], color: str, footprints: int,
                     clearance: Optional[np.ndarray], supports: Tuple[float, float] = (0.0, 0.0),
                     robot_radius: Optional[float] = None) -> None:
    idx = np.unique(np.linspace(0, len(poses) - 1, max(2, footprints)).round().astype(int))
    hit_drawn = ok_drawn = False
    for i in idx:
        bad = clearance is not None and clearance[i] <= 0
        lab = None
        if bad and not hit_drawn:
            lab, hit_drawn = "object footprint in collision", True
        elif not bad and not ok_drawn:
            lab, ok_drawn = "object footprint", True
        _draw_object(ax, poses[i], size, "tab:red" if bad else color, alpha=0.45 if bad else 0.25, label=lab)
    draw_robots(ax, poses[idx], supports, robot_radius)
    if clearance is not None and np.any(clearance <= 0):
        # every colliding pose, thinly, so that no contact hides between footprints
        for i in np.flatnonzero(clearance <= 0)[:: max(1, int(np.sum(clearance <= 0) // 25))]:
            _draw_object(ax, poses[i], size, "tab:red", alpha=0.08, lw=0.3)


def plot_trajectory(ax: "Axes", scenario: SceneLike, object_poses: np.ndarray, *, method: str, title: str,
                    clearance: Optional[np.ndarray] = None, footprints: int = 14,
                    planned: Optional[np.ndarray] = None, collisions: Optional[np.ndarray] = None,
                    show_legend: bool = True) -> None:
    """Fig. 7: the carried object along a trajectory, the two robots at its footprints.

    Parameters
    ----------
    object_poses : (T, 3) float64
        Object centre and heading [m, m, rad] over time (or along a path).
    clearance : (T,) float64, optional
        Exact clearance at each pose [m]; footprints with clearance ≤ 0 are drawn red.
    planned : (N, 3) float64, optional
        The preplanned object poses, drawn as a dashed centre line.
    collisions : (K, 2) float64, optional
        Contact points to mark with crosses [m].
    """
    style = METHOD_STYLE.get(method, {"color": "tab:green", "label": method})
    scene = _scene(scenario)
    draw_obstacles(ax, scene)
    poses = np.asarray(object_poses, dtype=float)
    if planned is not None:
        ax.plot(planned[:, 0], planned[:, 1], "--", color="0.4", lw=1, label="preplanned centre path", zorder=4)
    ax.plot(poses[:, 0], poses[:, 1], "-", color=style["color"], lw=1.8, label="object centre", zorder=5)
    clr = None if clearance is None else np.asarray(clearance, dtype=float)
    _draw_footprints(ax, poses, (scene.object.length, scene.object.width), style["color"], footprints, clr,
                     (scene.object.s1, scene.object.s2), scene.robot.radius)
    if collisions is not None and len(collisions):
        ax.plot(collisions[:, 0], collisions[:, 1], "x", color="red", ms=9, mew=2.2, label="collision", zorder=7)
    start, goal = np.asarray(scene.start, dtype=float), np.asarray(scene.goal, dtype=float)
    ax.plot(start[0], start[1], "o", color="k", ms=6, zorder=6, label="start")
    ax.plot(goal[0], goal[1], "*", color="k", ms=11, zorder=6, label="goal")
    focus = [poses[:, :2], start[None, :2], goal[None, :2]]
    if planned is not None:
        focus.append(np.asarray(planned, dtype=float)[:, :2])
    _scene_axes(ax, scene, focus=np.vstack(focus))
    ax.set_title(title, fontsize=10)
    if show_legend:
        side_legend(ax)


def side_legend(ax: "Axes") -> None:
    """The legend of a scene panel, to the right of it (call again after adding artists). Point
    markers drawn tiny on the map (obstacle points, laser hits) get a visible size in the legend."""
    leg = ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), ncol=1, fontsize=8, framealpha=0.85,
                    borderaxespad=0.0)
    for handle in getattr(leg, "legend_handles", []):
        if isinstance(handle, Line2D) and handle.get_marker() not in (None, "None", "") and handle.get_markersize() < 4:
            handle.set_markersize(6)


def plot_time_series(path: PathLike, series: Mapping[str, Mapping[str, np.ndarray]],
                     max_formation_error: Optional[float] = None) -> Path:
    """Clearance and formation error over time, side by side, one line per method.

    series: method -> {"t": (T,), "clearance": (T,), "formation_error": (T,)} [s, m, m].
    """
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 3.8))
    for m, s in series.items():
        st = METHOD_STYLE.get(m, {"color": None, "label": m})
        clr = np.asarray(s["clearance"], dtype=float)
        a1.plot(s["t"], np.minimum(clr, 5.0), color=st["color"], lw=1.5, label=st["label"])
        a2.plot(s["t"], np.asarray(s["formation_error"]) * 1000.0, color=st["color"], lw=1.5, label=st["label"])
    a1.axhline(0.0, color="k", lw=0.9)
    a1.set_xlabel("time [s]")
    a1.set_ylabel("object clearance (exact) [m]")
    a1.set_title("clearance to the true obstacles (≤ 0: collision)", fontsize=10)
    a2.set_xlabel("time [s]")
    a2.set_ylabel("formation error | |r1 − r2| − C | [mm]")
    a2.set_title("formation error", fontsize=10)
    _formation_scale(a2, [np.asarray(s["formation_error"], dtype=float) for s in series.values()],
                     max_formation_error)
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    return _save(fig, path)


def _formation_scale(ax: "Axes", errors: Sequence[np.ndarray], threshold: Optional[float]) -> None:
    """Scale the formation-error panel [mm] to the data; the drop threshold is drawn only when it is
    within twice the data's range, and is always named in the title."""
    finite = [e[np.isfinite(e)] for e in errors]
    peak = max([float(np.max(e)) for e in finite if len(e)] + [0.0]) * 1000.0
    top = max(peak * 1.15, 1e-4)  # [mm]; 0.1 µm at least, so that an all-zero series still has an axis
    if threshold is not None:
        thr = threshold * 1000.0
        if thr <= 2.0 * top:
            ax.axhline(thr, color="gray", ls="--", lw=1, label=f"drop threshold {thr:g} mm")
            top = max(top, thr * 1.1)
        ax.set_title(f"formation error (peak {peak:.3g} mm; drop threshold {thr:g} mm"
                     f"{', off the scale' if thr > top else ''})", fontsize=10)
    ax.set_ylim(0.0, top)


# --------------------------------------------------------------------------- animation
def _mover_patches(ax: "Axes", scene: "Scene") -> List[Any]:
    """One patch per mover (people discs, carts and forklifts boxes), placed by _place_movers."""
    patches: List[Any] = []
    for k, m in enumerate(scene.movers):
        person = m.kind.name == "person"
        p = CirclePatch((0.0, 0.0), m.radius, fc="tab:purple", ec="k", alpha=0.7, zorder=6) if person else \
            PolygonPatch(rectangle_corners((0.0, 0.0, 0.0), m.length, m.width), closed=True, fc="tab:orange",
                         ec="k", alpha=0.7, zorder=6)
        if k == 0:
            p.set_label("movers")
        ax.add_patch(p)
        patches.append(p)
    return patches


def _place_movers(patches: List[Any], scene: "Scene", poses: np.ndarray) -> None:
    """Moves each mover's patch to its pose (poses: M×3)."""
    for p, m, pose in zip(patches, scene.movers, poses):
        if m.kind.name == "person":
            p.center = (float(pose[0]), float(pose[1]))
        else:
            p.set_xy(rectangle_corners(pose, m.length, m.width))


def animate_run(path: PathLike, scenario: SceneLike, result: "ResultLike", *, method: str = "",
                max_frames: int = 120, fps: int = 10, size: int = 640) -> Path:
    """An animated GIF of a simulated run: robots, object, movers, laser hits, current pathway points.

    ``size``: the GIF's width and height [px] (the legend and labels scale with it; at the
    default 640 px they are set in 8-point type on a 6.4-inch figure at 100 dpi).

    ``result`` is a ``SimulationResult`` (or a :class:`~hyperspring.runs.SavedResult`)
    with the time series, ``replans_log`` and, optionally, scans (``scan_times``,
    ``scan_points``) kept by :func:`hyperspring.runs.run_scenario` with ``record_scans``.
    """
    PillowWriter = optional_module("matplotlib.animation").PillowWriter

    t = np.asarray(result.t)
    obj = np.asarray(result.object_true)
    r1 = np.asarray(result.robot1_true)
    r2 = np.asarray(result.robot2_true)
    clr = np.asarray(result.clearance)
    frames = np.unique(np.linspace(0, len(t) - 1, min(max_frames, len(t))).round().astype(int))
    replan_t = np.array([r.time for r in result.replans_log]) if len(result.replans_log) else np.zeros(0)
    scan_t = np.asarray(getattr(result, "scan_times", np.zeros(0)))
    scan_pts = list(getattr(result, "scan_points", []))
    pre = result.preplanned

    scene = _scene(scenario)
    if not 100 <= size <= 4000:
        raise ValueError(f"animate_run: size must be 100 ... 4000 px, got {size}")
    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    dpi = size / 6.4
    draw_obstacles(ax, scene)
    ax.plot(np.asarray(pre.object_poses)[:, 0], np.asarray(pre.object_poses)[:, 1], "--", color="0.5", lw=0.8,
            label="preplanned centre path")
    _scene_axes(ax, scene, focus=np.vstack([obj[:, :2], np.asarray(pre.object_poses)[:, :2]]))
    style = METHOD_STYLE.get(method, {"color": "tab:green", "label": method})
    L, H = scene.object.length, scene.object.width
    body = PolygonPatch(rectangle_corners(obj[0], L, H), closed=True, fc=style["color"], ec="k", alpha=0.6, zorder=5)
    ax.add_patch(body)
    rad = scene.robot.radius
    rob = [CirclePatch((float(r[0, 0]), float(r[0, 1])), rad, fc="0.2", ec="k", zorder=6) for r in (r1, r2)]
    for c in rob:
        ax.add_patch(c)
    movers = _mover_patches(ax, scene)
    mover_poses = np.asarray(getattr(result, "movers", np.zeros((0, 3)))).reshape(len(t), len(movers), 3) \
        if movers else np.zeros((len(t), 0, 3))
    (hits,) = ax.plot([], [], ".", color="tab:red", ms=2, label="laser hits", zorder=4)
    (pp,) = ax.plot([], [], "o-", color="tab:green", ms=2.5, lw=0.8, label="current pathway points (P)", zorder=7)
    (qq,) = ax.plot([], [], "o-", color="tab:olive", ms=2.5, lw=0.8, label="current pathway points (Q)", zorder=7)
    (trail,) = ax.plot([], [], "-", color=style["color"], lw=1.2, zorder=4)
    txt = ax.text(0.02, 0.02, "", transform=ax.transAxes, fontsize=8, va="bottom",
                  bbox={"fc": "white", "alpha": 0.8, "lw": 0})
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=3, fontsize=8, framealpha=0.9, markerscale=2.5)
    ax.set_title(f"{getattr(scenario, 'name', 'scene')}: {style['label']}", fontsize=10)
    fig.subplots_adjust(left=0.1, right=0.97, top=0.93, bottom=0.2)

    writer = PillowWriter(fps=fps)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with writer.saving(fig, str(path), dpi):  # the figure is 6.4 in square: size × size px
        for i in frames:
            body.set_xy(rectangle_corners(obj[i], L, H))
            body.set_facecolor("tab:red" if clr[i] <= 0 else style["color"])
            rob[0].center = tuple(r1[i, :2])
            rob[1].center = tuple(r2[i, :2])
            _place_movers(movers, scene, mover_poses[i])
            trail.set_data(obj[: i + 1, 0], obj[: i + 1, 1])
            k = np.searchsorted(replan_t, t[i], side="right") - 1
            if k >= 0:
                rec = result.replans_log[k]
                pp.set_data(np.asarray(rec.P)[:, 0], np.asarray(rec.P)[:, 1])
                qq.set_data(np.asarray(rec.Q)[:, 0], np.asarray(rec.Q)[:, 1])
            j = np.searchsorted(scan_t, t[i], side="right") - 1
            if j >= 0 and scan_pts:
                sp = np.asarray(scan_pts[j])
                hits.set_data(sp[:, 0], sp[:, 1])
            txt.set_text(f"t = {t[i]:5.1f} s   clearance = {clr[i]:+.3f} m")
            writer.grab_frame()
    plt.close(fig)
    return path
