"""hyperspring: obstacle avoidance for two-robot cooperative transport of a long
object by a hyperelliptic potential and a virtual spring method.

The top level holds what a user calls: load a scenario, run it in the closed loop,
optimise its path, correct or certify a path, plan, and the main settings and result
types. The rest lives in named submodules: :mod:`hyperspring.geometry`,
:mod:`hyperspring.method`, :mod:`hyperspring.planning`, :mod:`hyperspring.sim`,
:mod:`hyperspring.io`, :mod:`hyperspring.maps`, :mod:`hyperspring.scenario`,
:mod:`hyperspring.runs`. SI units throughout: metres, radians, seconds.
"""
from . import interrupts as _interrupts

_interrupts.install_early()  # the command line only: Ctrl-C during the imports below is one line, exit 130

from . import _core, geometry, io, maps, method, planning, sim  # noqa: E402
from ._core import (AdaptiveSettings, CertificateResult, CertificateSettings, Circle, ConvexPolygon,
                    HyperellipticPotential, ObstacleSet, Obstacles, OccupancyGrid, OptimizerResult,
                    OptimizerSettings, PlannerSettings, PotentialParams, ScenarioError, Scene, Se2PlannerSettings,
                    SimulationResult, Simulator, SpringPathOptimizer, Workspace, certify_path, make_box, plan_path,
                    plan_se2)
from .correction import correct_path
from .figures import plot_result
from .optimize import OptimizeOutcome, optimize_scenario
from .runs import run_scenario
from .scenario import Scenario, load_scenario, parse_scenario

__version__: str = _core.__version__

__all__ = ["AdaptiveSettings", "CertificateResult", "CertificateSettings", "Circle", "ConvexPolygon",
           "HyperellipticPotential", "ObstacleSet", "Obstacles", "OccupancyGrid", "OptimizeOutcome",
           "OptimizerResult", "OptimizerSettings", "PlannerSettings", "PotentialParams", "Scenario", "ScenarioError",
           "Scene", "Se2PlannerSettings", "SimulationResult", "Simulator", "SpringPathOptimizer", "Workspace",
           "__version__", "certify_path", "correct_path", "geometry", "io", "load_scenario", "make_box", "maps",
           "method", "optimize_scenario", "parse_scenario", "plan_path", "plan_se2", "plot_result", "planning",
           "run_scenario", "sim"]
