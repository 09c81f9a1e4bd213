"""The figures the command line writes: runs (trajectory, time series, GIF), the demo, `optimize`.

Each step that can take a while says so on stderr (:func:`step`). Figures go in the format
(png, pdf, svg) and at the dpi the command was given; matplotlib is imported only here, when
figures are drawn.
"""
from __future__ import annotations

import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, Iterator, List, Mapping, Optional

import numpy as np

from .optimize import OptimizeOutcome, pose_clearances

if TYPE_CHECKING:
    from .runs import ResultLike
    from .scenario import Scenario

GIF_SIZE, GIF_SIZE_QUICK = 640, 420  #: default GIF side [px]


def _log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def gif_px(size: Optional[int], quick: bool) -> int:
    """The GIF's side [px]: ``size``, else the default (smaller under --quick); 100 ... 4000."""
    px = size if size is not None else (GIF_SIZE_QUICK if quick else GIF_SIZE)
    if not 100 <= px <= 4000:
        raise ValueError(f"--gif-size: expected 100 ... 4000 pixels, got {px}")
    return px


def collision_points(result: "ResultLike") -> np.ndarray:
    """(K, 2) positions [m] of the run's object collisions."""
    from ._core import EventKind

    pts = [e.position for e in result.events if e.kind == EventKind.object_collision]
    return np.asarray(pts, dtype=float).reshape(-1, 2)


def status(result: "ResultLike") -> str:
    """The run's outcome in words (collided or not, dropped, goal reached or not)."""
    s = "collided" if result.collided else "no collision"
    s += ", dropped" if result.dropped else ""
    why = f" ({result.outcome}: {result.outcome_reason})" if getattr(result, "outcome_reason", "") else ""
    return s + (", reached goal" if result.reached_goal else ", goal NOT reached") + why


def write_run_figures(out: Path, scenario: "Scenario", result: "ResultLike", method: str, gif: bool = False,
                      quick: bool = False, gif_size: Optional[int] = None, fmt: str = "png",
                      dpi: Optional[int] = None) -> List[Path]:
    """Trajectory (Fig. 7 style) and time-series figures of one run (``fmt``: png, pdf or svg, at ``dpi``);
    optionally the GIF (``gif_size`` px). Each step that can take a while says so on stderr."""
    import matplotlib.pyplot as plt

    from . import plotting

    files = []
    with step("drawing the figures"), plotting.figure_dpi(dpi or plotting.DEFAULT_DPI):
        fig, ax = plt.subplots(figsize=(6.4, 6.4))
        what = status(result)
        plotting.plot_trajectory(ax, scenario, result.object_true, method=method, clearance=result.clearance,
                                 planned=result.preplanned.object_poses, collisions=collision_points(result),
                                 title=f"{scenario.name}, {plotting.METHOD_STYLE[method]['label']}\n"
                                       f"{what}; min clearance {result.min_clearance:+.3f} m")
        files.append(plotting._save(fig, out / f"trajectory_{method}.{fmt}"))
        files.append(plotting.plot_time_series(out / f"time_series_{method}.{fmt}", {method: series(result)},
                                                scenario.simulation["max_formation_error"]))
    if gif:
        files.append(_gif(out / f"run_{method}.gif", scenario, result, method, quick, gif_size))
    return files


@contextmanager
def step(what: str) -> Iterator[None]:
    """Says ``what`` is being done on stderr, and how long it took once it took more than a second."""
    _log(f"  {what} ...")
    t0 = time.perf_counter()
    yield
    took = time.perf_counter() - t0
    if took > 1.0:
        _log(f"  {what}: done in {took:.1f} s")


def _gif(path: Path, sc: "Scenario", result: "ResultLike", method: str, quick: bool,
         gif_size: Optional[int]) -> Path:
    from . import plotting

    frames, px = (60 if quick else 120), gif_px(gif_size, quick)
    with step(f"rendering the animated GIF ({frames} frames, {px} px; --no-gif or no --gif skips it)"):
        return plotting.animate_run(path, sc, result, method=method, max_frames=frames, size=px)


def series(result: "ResultLike") -> Dict[str, np.ndarray]:
    return {"t": result.t, "clearance": result.clearance, "formation_error": result.formation_error}


def demo_figures(out: Path, sc: "Scenario", results: Mapping[str, "ResultLike"], gif: bool, quick: bool,
                 gif_size: Optional[int] = None, fmt: str = "png", dpi: Optional[int] = None) -> None:
    import matplotlib.pyplot as plt

    from . import plotting

    with step("drawing the figures"), plotting.figure_dpi(dpi or plotting.DEFAULT_DPI):
        plotting.plot_hyperellipses(out / f"fig3_hyperellipses.{fmt}", sc.object["length"], sc.object["width"])
        plotting.plot_repulsion(out / f"fig4_repulsion.{fmt}", sc.potential["B"], sc.potential["d_max"],
                                sc.potential["d_min"])
        for m, name, label in (("none", "fig7a_preplanned", "Fig. 7(a): preplanned path"),
                               ("hyperelliptic", "fig7b_hyperelliptic", "Fig. 7(b): with the proposed method"),
                               ("baseline", "fig7c_baseline", "baseline: compression springs")):
            r = results[m]
            fig, ax = plt.subplots(figsize=(6.4, 6.4))
            plotting.plot_trajectory(ax, sc, r.object_true, method=m, clearance=r.clearance,
                                     planned=r.preplanned.object_poses, collisions=collision_points(r),
                                     title=f"{label}\n{status(r)}; min clearance {r.min_clearance:+.3f} m (exact)")
            plotting._save(fig, out / f"{name}.{fmt}")
        plotting.plot_time_series(out / f"time_series.{fmt}", {m: series(r) for m, r in results.items()},
                                  sc.simulation["max_formation_error"])
    if gif:
        _gif(out / "run_hyperelliptic.gif", sc, results["hyperelliptic"], "hyperelliptic", quick, gif_size)


def optimize_figure(path: Path, sc: "Scenario", r: OptimizeOutcome) -> None:
    from . import plotting

    fig, axes = plotting.side_by_side(sc, 2, focus=np.vstack([r.preplanned[:, :2], r.optimized[:, :2]]))
    for ax, poses, cert, label, meth in ((axes[0], r.preplanned, r.certificate_preplanned, "preplanned path", "none"),
                                         (axes[1], r.optimized, r.certificate, f"optimised ({r.method})", r.method)):
        plotting.plot_trajectory(ax, sc, poses, method=meth, footprints=len(poses),
                                 clearance=pose_clearances(sc, poses),
                                 planned=r.preplanned if meth != "none" else None,
                                 title=f"{sc.name}: {label}\ncertified min clearance {cert.min_clearance:+.3f} m "
                                       f"({'collision-free' if cert.collision_free else 'COLLISION'})",
                                 show_legend=False)
        ax.plot(r.points[:, 0], r.points[:, 1], ".", color="tab:red", ms=1, zorder=3,
                label="obstacle points given to the optimiser")
        plotting.side_legend(ax)
    plotting._save(fig, path)


def plotting_dpi(dpi: int) -> Any:
    """The plotting module's ``figure_dpi(dpi)`` block (matplotlib is imported only when figures are drawn)."""
    from . import plotting

    return plotting.figure_dpi(dpi)
