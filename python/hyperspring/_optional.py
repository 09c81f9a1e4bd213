"""Optional dependencies, imported when first used, never with ``import hyperspring``.

``import hyperspring`` and every command that does not draw, evaluate, tune or write bags
need only NumPy and PyYAML. :func:`optional_module` imports an optional module (pandas,
Dask, Optuna, matplotlib, Pillow, mcap) where it is used, and names the extra that
installs it when it is missing. Figures and GIFs need matplotlib and Pillow, installed by
``pip install 'hyperspring[plot]'``; asking for a figure without them raises
:class:`PlottingUnavailable`, an ImportError whose message names what was asked,
what is missing and the install command.

The other extras (``eval``, ``tune``, ``ros``) work the same way: :func:`missing_extra`
turns the ImportError of a module an extra provides into the one-line message the command
line prints (``... needs pandas: pip install 'hyperspring[eval]'``) before exiting 2.
"""
from __future__ import annotations

import importlib
from types import ModuleType
from typing import Dict, List, Optional

from .interrupts import interrupted

PLOT_MODULES = ("matplotlib", "PIL")
PLOT_HINT = "pip install 'hyperspring[plot]'"
#: the extra of pyproject.toml that installs each optional top-level module
EXTRAS: Dict[str, str] = {"matplotlib": "plot", "PIL": "plot", "dask": "eval", "distributed": "eval", "pandas": "eval",
                          "pyarrow": "eval", "scipy": "eval", "optuna": "tune", "sqlalchemy": "tune", "alembic": "tune", "mcap": "ros",
                          "mcap_ros2": "ros"}
EXTRA_OF = EXTRAS
#: commands whose whole work needs one extra (a module of it missing names that extra)
COMMAND_EXTRA = {"evaluate": "eval", "report": "eval", "tune": "tune"}

__all__ = ["EXTRAS", "optional_module", "PLOT_MODULES", "PLOT_HINT", "EXTRA_OF", "COMMAND_EXTRA", "extra_hint", "missing_extra", "PlottingUnavailable", "missing_plot_modules", "plotting_available",
           "require_plotting"]


class PlottingUnavailable(ImportError):
    """A figure was asked for, but matplotlib or Pillow is not installed."""


def missing_plot_modules() -> List[str]:
    """The plotting modules that cannot be imported (empty when figures can be drawn)."""
    missing = []
    for name in PLOT_MODULES:
        try:
            importlib.import_module(name)
        except ImportError:
            if interrupted():  # Ctrl-C broke the import (an extension's init turns it into ImportError)
                raise KeyboardInterrupt from None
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
        raise ImportError(f"{name} is needed here and cannot be imported{hint}: {e}",
                          name=e.name or name.split(".")[0]) from None
def extra_hint(extra: str) -> str:
    """The install command of an extra: ``pip install 'hyperspring[EXTRA]'``."""
    return f"pip install 'hyperspring[{extra}]'"


def missing_extra(error: ImportError, command: str) -> Optional[str]:
    """The one-line message for an optional module missing in ``command``, or None (not an extra's module).

    A missing module that several extras provide (pandas is in ``eval`` and ``tune``) names the
    command's own extra (:data:`COMMAND_EXTRA`).
    """
    if isinstance(error, PlottingUnavailable):
        return str(error)
    top = (error.name or "").split(".")[0]
    if top not in EXTRA_OF:
        return None
    extra = EXTRA_OF[top]
    if extra in ("eval", "tune") and command in COMMAND_EXTRA:
        extra = COMMAND_EXTRA[command]
    shown = "Pillow" if top == "PIL" else top
    return f"hyperspring {command} needs {shown}, which is not installed: {extra_hint(extra)}"
