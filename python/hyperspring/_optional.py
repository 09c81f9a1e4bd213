"""Optional dependencies, imported when first used, never with ``import hyperspring``.

``import hyperspring`` and every command that does not draw, evaluate, tune or write bags
need only NumPy and PyYAML. :func:`optional_module` imports an optional module (pandas,
Dask, Optuna, matplotlib, Pillow, mcap) where it is used, and names the extra that
installs it when it is missing. Figures and GIFs need matplotlib and Pillow, installed by
``pip install 'hyperspring[plot]'``; asking for a figure without them raises
:class:`PlottingUnavailable`, an ImportError whose message names what was asked,
what is missing and the install command.
"""
from __future__ import annotations

import importlib
from types import ModuleType
from typing import Dict, List

PLOT_MODULES = ("matplotlib", "PIL")
PLOT_HINT = "pip install 'hyperspring[plot]'"
#: the extra of pyproject.toml that installs each optional top-level module
EXTRAS: Dict[str, str] = {"matplotlib": "plot", "PIL": "plot", "pandas": "eval", "pyarrow": "eval", "dask": "eval",
                          "distributed": "eval", "optuna": "tune", "mcap": "ros", "mcap_ros2": "ros"}

__all__ = ["EXTRAS", "PLOT_MODULES", "PLOT_HINT", "PlottingUnavailable", "missing_plot_modules", "optional_module",
           "plotting_available", "require_plotting"]


class PlottingUnavailable(ImportError):
    """A figure was asked for, but matplotlib or Pillow is not installed."""


def missing_plot_modules() -> List[str]:
    """The plotting modules that cannot be imported (empty when figures can be drawn)."""
    missing = []
    for name in PLOT_MODULES:
        try:
            importlib.import_module(name)
        except ImportError:
            missing.append("Pillow" if name == "PIL" else name)
    return missing


def plotting_available() -> bool:
    """Whether matplotlib and Pillow can be imported."""
    return not missing_plot_modules()


def require_plotting(what: str) -> None:
    """Raise :class:`PlottingUnavailable` naming ``what`` unless matplotlib and Pillow are importable."""
    missing = missing_plot_modules()
    if missing:
        raise PlottingUnavailable(f"{what} draws figures, which needs {' and '.join(missing)} (not installed): "
                                  f"{PLOT_HINT}")


def optional_module(name: str) -> ModuleType:
    """The optional module ``name`` (e.g. ``"pandas"``, ``"dask.distributed"``, ``"matplotlib.pyplot"``); an
    ImportError naming the module and the extra that installs it when it cannot be imported."""
    try:
        return importlib.import_module(name)
    except ImportError as e:
        extra = EXTRAS.get(name.split(".")[0])
        hint = f" (pip install 'hyperspring[{extra}]')" if extra else ""
        raise ImportError(f"{name} is needed here and cannot be imported{hint}: {e}") from None
