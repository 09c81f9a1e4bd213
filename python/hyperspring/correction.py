"""``correct_path``: one path correction by any method, by name.

A thin front to :class:`SpringPathOptimizer`: the method picks the obstacle model
(``adaptive`` adds the self-check and escalation; its report is in the result's
``attempts``, ``certified_attempt``, ``returned_attempt`` and ``correction_seconds``).
"""
from typing import Optional

from . import _core

__all__ = ["correct_path", "CORRECTION_METHODS"]

# Scenario-file method names and the obstacle models they select (the C++ method table; a
# replanning method corrects nothing and is not one of them).
CORRECTION_METHODS = {m["name"]: m["model"] for m in _core.registered("method") if not m["replans"]}


def _copy_settings(settings):
    fields = {k: getattr(settings, k) for k, v in vars(type(settings)).items()
              if isinstance(v, property) and not k.startswith("_")}
    return _core.OptimizerSettings(**fields)


def correct_path(potential, P, theta, points, method: str = "adaptive", settings: Optional["_core.OptimizerSettings"] = None,
                 rest_lengths_p=None, rest_lengths_q=None) -> "_core.OptimizerResult":
    """Correct robot 1's pathway points ``P`` (N, 2) [m] and headings ``theta`` (N,) [rad] against
    sensed obstacle ``points`` (M, 2) [m] with ``method`` (hyperelliptic, baseline, none, adaptive,
    or any name in ``obstacle_model_names()``), using ``settings`` (an ``OptimizerSettings``; its
    model is replaced by ``method``; not modified). Returns the ``OptimizerResult``: ``object_poses``,
    ``P``, ``Q``, ``theta`` and, for ``adaptive``, what it tried (``attempts``: kind, coefficients,
    clearance, certified, seconds; ``certified_attempt``; ``returned_attempt``).

    Raises ValueError for an unknown method or bad input (named by the optimiser).
    """
    names = _core.obstacle_model_names()
    model = CORRECTION_METHODS.get(method, method)
    if model not in names:
        raise ValueError(f"method must be one of {', '.join(list(CORRECTION_METHODS) + [n for n in names if n not in CORRECTION_METHODS.values()])}, got {method!r}")
    s = _copy_settings(settings) if settings is not None else _core.OptimizerSettings()
    s.model = model
    return _core.SpringPathOptimizer(potential, s).optimize(P, theta, points, rest_lengths_p=rest_lengths_p,
                                                            rest_lengths_q=rest_lengths_q)
