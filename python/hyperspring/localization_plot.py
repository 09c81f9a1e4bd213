"""The localisation error of a run over time, one figure. Headless (Agg).

    from hyperspring.localization_plot import plot_localization_error
    plot_localization_error(result, "loc.png", goal_tolerance=0.05)
"""
from __future__ import annotations

from pathlib import Path
from typing import Optional, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .safe_io import save_figure  # noqa: E402


def plot_localization_error(result, path: Union[str, Path], goal_tolerance: Optional[float] = None,
                            title: str = "localisation error") -> Path:
    """Robots' |believed - true| position [mm] and the object's heading error [mrad] over t,
    with the rejected map registrations marked. Returns the path written."""
    t = np.asarray(result.t)
    e = 1e3 * np.asarray(result.localization_error)
    obj = np.asarray(result.object_localization_error)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(7.0, 4.6), sharex=True)
    ax.plot(t, e[:, 0], lw=1.0, label="robot 1")
    ax.plot(t, e[:, 1], lw=1.0, label="robot 2")
    ax.plot(t, 1e3 * obj[:, 0], lw=1.2, color="k", label="object centre")
    rejected = np.asarray(result.localization_rejections) > 0
    if rejected.any():
        ax.plot(t[rejected], np.zeros(int(rejected.sum())), "|", color="tab:red", ms=8, label="registration rejected")
    if goal_tolerance is not None:
        ax.axhline(1e3 * goal_tolerance, color="0.5", ls="--", lw=0.8, label="goal tolerance")
    ax.set_ylabel("position error [mm]")
    ax.set_title(f"{title} ({result.localization_model})")
    ax.legend(fontsize=7, loc="upper left")
    bx.plot(t, 1e3 * obj[:, 1], lw=1.0, color="k")
    bx.set_ylabel("heading error [mrad]")
    bx.set_xlabel("t [s]")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path
