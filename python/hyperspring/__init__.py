"""hyperspring: obstacle avoidance for two-robot cooperative transport of a long
object by a hyperelliptic potential and a virtual spring method.

The compiled core lives in :mod:`hyperspring._core`; everything public is
re-exported here. SI units throughout: metres, radians, seconds.
"""
from . import _core
from ._core import *  # noqa: F401,F403

__version__ = _core.__version__
from .correction import correct_path  # noqa: E402

__all__ = [name for name in dir(_core) if not name.startswith("_")] + ["correct_path"]
from .figures import plot_result as plot_result  # noqa: E402
