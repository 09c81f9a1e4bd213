"""The sensing an evaluation runs with: ``realistic`` (the default) or ``ideal`` (``--ideal``).

Realistic is the world a user meets (docs/evaluation.md, "Realistic sensing"):

- odometry drift 0.03 m/sqrt(m) and 0.015 rad/sqrt(m) (``localization.drift_xy``, ``drift_theta``)
  and 2 cm laser range noise (``sensor.laser.noise_std``);
- in optimize mode, obstacle points from simulated laser scans of both robots at each preplanned
  pose (occlusion, range limit, noise: :func:`hyperspring.optimize.optimize_scenario` with
  ``sensing="scans"``) instead of the true boundaries;
- in the closed loop, each correction charged its modelled cost in simulated time
  (``controller.latency: modelled`` with the method's calibrated coefficients, below);
- ``adaptive`` certifies with a clearance margin of 0.04 m instead of 0.02 m
  (``method.adaptive.clearance_margin``): the believed pose is off by about 1 cm (σ) and the
  controller's tracking error at the object's far end reaches 2-5 cm in turns, which a 2 cm margin
  does not cover (development seed 101: the corridor_turn collisions it removes, docs/evaluation.md).

A family file that sets one of these keys itself (in ``scenario:`` or as a ``drift_xy`` /
``drift_theta`` / ``laser_noise`` parameter) keeps its own value. Ideal is what evaluations ran
before: no drift, no noise, the true boundaries, corrections free. This module is the one place
that says what each setting means.
"""
from __future__ import annotations

from typing import Any, Dict

SENSINGS = ("realistic", "ideal")
DEFAULT_SENSING = "realistic"

#: drift and noise of the realistic setting: (section path, key) -> value
REALISTIC_KEYS: Dict[tuple, Any] = {
    ("localization", "drift_xy"): 0.03,
    ("localization", "drift_theta"): 0.015,
    ("sensor", "laser", "noise_std"): 0.02,
    ("controller", "latency"): "modelled",
    ("method", "adaptive", "clearance_margin"): 0.04,
}

#: The correction cost model's coefficients per method [s], fitted by benchmarks/correction_cost.py
#: (benchmarks/results/correction_cost.json, "fit"): cost = base + per_work * sum(sweeps * poses *
#: points) + per_attempt * attempts, plus global_base + per_planner_iteration * iterations per
#: global SE(2) replan. tests/test_latency.py checks that they match the committed fit.
LATENCY_COEFFICIENTS: Dict[str, Dict[str, float]] = {
    "hyperelliptic": {"latency_base": 0.000533, "latency_per_work": 1.66e-09, "latency_per_attempt": 0.0},
    "baseline": {"latency_base": 0.000708, "latency_per_work": 9.69e-10, "latency_per_attempt": 0.0},
    "adaptive": {"latency_base": 0.000552, "latency_per_work": 7.66e-08, "latency_per_attempt": 0.0},
    "se2_replan": {"latency_base": 0.00144, "latency_per_work": 0.0, "latency_per_attempt": 0.0},
    "none": {"latency_base": 0.0, "latency_per_work": 0.0, "latency_per_attempt": 0.0},
}
#: the global SE(2) replan's coefficients (the same planner for every method)
GLOBAL_COEFFICIENTS: Dict[str, float] = {"latency_global_base": 0.0293,
                                         "latency_per_planner_iteration": 0.000244}


def check_sensing(sensing: str) -> str:
    """``sensing`` if it is one of :data:`SENSINGS`; ValueError naming the choices otherwise."""
    if sensing not in SENSINGS:
        raise ValueError(f"sensing: expected one of {', '.join(SENSINGS)}, got {sensing!r}")
    return sensing


def apply_sensing(raw: Dict[str, Any], sensing: str) -> None:
    """Writes the realistic drift, noise and latency into a generated scenario dict where it sets none."""
    if check_sensing(sensing) == "ideal":
        return
    for path, value in REALISTIC_KEYS.items():
        node = raw
        for key in path[:-1]:
            nxt = node.get(key)
            if not isinstance(nxt, dict):
                nxt = node[key] = {}
            node = nxt
        node.setdefault(path[-1], value)


def optimize_points(sensing: str) -> str:
    """The ``sensing`` argument of :func:`hyperspring.optimize.optimize_scenario`: ``scans`` or ``truth``."""
    return "truth" if check_sensing(sensing) == "ideal" else "scans"


def latency_coefficients(method: str) -> Dict[str, float]:
    """The cost model's ``controller.latency_*`` coefficients for ``method`` [s]."""
    if method not in LATENCY_COEFFICIENTS:
        raise ValueError(f"no calibrated correction cost for method {method!r} "
                         f"(known: {', '.join(LATENCY_COEFFICIENTS)})")
    return dict(LATENCY_COEFFICIENTS[method], **GLOBAL_COEFFICIENTS)


def apply_latency_coefficients(scene, method: str) -> None:
    """Sets the method's calibrated coefficients on a ``Scene`` whose ``controller.latency`` is modelled
    (a scene with latency none or measured is left as it is). A method the benchmark has not
    calibrated (a registered plug-in) keeps the scene's own coefficients (the C++ defaults are
    hyperelliptic's fit)."""
    c = scene.controller
    if str(getattr(c.latency, "name", c.latency)) != "modelled" or method not in LATENCY_COEFFICIENTS:
        return
    for key, value in latency_coefficients(method).items():
        setattr(c, key, value)
    scene.controller = c
