"""
hyperspring C++ core: hyperelliptic potential, spring path optimiser, simulator, planner
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['HyperellipticPotential', 'IterationOrder', 'NetRepulsion', 'Normalization', 'ObstacleModel', 'OptimizerResult', 'OptimizerSettings', 'SpringPathOptimizer']
class Normalization:
    """
    How the summed push of the obstacle points is normalised.
    
    Members:
    
      active : divide by the points with d <= d_min (default)
    
      all_points : divide by every obstacle point (the paper's literal text)
    
      sum : no division
    """
    __members__: typing.ClassVar[dict[str, Normalization]]
    active: typing.ClassVar[Normalization]
    all_points: typing.ClassVar[Normalization]
    sum: typing.ClassVar[Normalization]
    @typing.overload
    def __eq__(self, other: Normalization) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Normalization) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class NetRepulsion:
    """
    Normalised net push of a set of obstacle points on the object.
    """
    def __repr__(self) -> str:
        ...
    @property
    def active(self) -> int:
        """
        number of points with d <= d_min
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) normalised total push, world frame [m]
        """
    @property
    def min_distance(self) -> float:
        """
        smallest pseudo-distance d (+inf for no points)
        """
    @property
    def support_forces(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        (2, 2) lever-rule shares, world frame [m]: row 0 robot 1, row 1 robot 2
        """
    @property
    def torque(self) -> float:
        """
        moment about the centre [m^2], counter-clockwise positive
        """
class HyperellipticPotential:
    """
    Hyperelliptic approximation of the carried L x H rectangle and its repulsion (Eqs. 1-5).
    
    Parameters
    ----------
    length, width : float
        L and H of the object [m], > 0.
    n : float
        Shape exponent (Eq. 1), >= 1. Paper: 10.
    B : float
        Push coefficient (Eq. 4) [m], >= 0. Paper: 0.020 m (20 mm).
    d_max, d_min : float
        Saturation bound and cut-off of the pseudo-distance (Eq. 4), 0 < d_max <= d_min. Paper: 1, 1.25.
    robot_distance : float, optional
        C [m]; supports at -C/2 and +C/2 unless s1, s2 are given. Default: L/2.
    s1, s2 : float, optional
        Support positions of robots 1 and 2 on the object's x-axis [m], s1 < s2, within [-L/2, L/2].
    normalization : Normalization
        How net_repulsion normalises the summed push. Default Normalization.active.
    """
    def __init__(self, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, *, n: typing.SupportsFloat | typing.SupportsIndex = 10.0, B: typing.SupportsFloat | typing.SupportsIndex = 0.02, d_max: typing.SupportsFloat | typing.SupportsIndex = 1.0, d_min: typing.SupportsFloat | typing.SupportsIndex = 1.25, robot_distance: typing.SupportsFloat | typing.SupportsIndex | None = None, s1: typing.SupportsFloat | typing.SupportsIndex | None = None, s2: typing.SupportsFloat | typing.SupportsIndex | None = None, normalization: Normalization = ...) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def distance(self, points_local: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Pseudo-distance d = F^(1/2n) - 1 (Eq. 3) of (N, 2) object-local points [m]; (N,), non-dimensional.
        """
    def gradient(self, points_local: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Analytic gradient of F for (N, 2) object-local points; (N, 2) [1/m].
        """
    def lever_share_robot2(self, x_local: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Robot 2's lever-rule share w = (clamp(x, -L/2, L/2) - s1)/C of a push at local x; robot 1's is 1 - w.
        """
    def magnitude(self, d: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Push magnitude |F| (Eq. 4) for (N,) pseudo-distances; (N,) [m].
        """
    def net_repulsion(self, points_world: typing.Any, pose: typing.Any) -> NetRepulsion:
        """
        Normalised net push, torque and lever-rule split of (N, 2) world points on the object at pose.
        """
    def repulsion(self, points_world: typing.Any, pose: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Per-point push on the object (Eq. 5), world frame; (N, 2) [m]. pose = (x, y, theta) of the object's centre.
        """
    def unit_gradient(self, points_local: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Unit outward normal grad F/|grad F| at (N, 2) object-local points; (N, 2). (0, 1) at the exact centre.
        """
    def value(self, points_local: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        F = (x/a)^2n + (y/b)^2n (Eq. 1) for (N, 2) object-local points [m]; (N,). Overflows for far points.
        """
    @property
    def B(self) -> float:
        """
        push coefficient [m]
        """
    @property
    def a(self) -> float:
        """
        semi-axis along x, (L/2) 2^(1/2n) [m] (Eq. 2)
        """
    @property
    def b(self) -> float:
        """
        semi-axis along y, (H/2) 2^(1/2n) [m] (Eq. 2)
        """
    @property
    def d_max(self) -> float:
        """
        saturation bound of d
        """
    @property
    def d_min(self) -> float:
        """
        cut-off of d
        """
    @property
    def length(self) -> float:
        """
        L [m]
        """
    @property
    def n(self) -> float:
        """
        shape exponent
        """
    @property
    def normalization(self) -> Normalization:
        """
        normalisation mode
        """
    @property
    def robot_distance(self) -> float:
        """
        C = s2 - s1 [m]
        """
    @property
    def s1(self) -> float:
        """
        robot 1's support on the x-axis [m]
        """
    @property
    def s2(self) -> float:
        """
        robot 2's support on the x-axis [m]
        """
    @property
    def width(self) -> float:
        """
        H [m]
        """
class ObstacleModel:
    """
    What pushes the pathway points away from obstacle points.
    
    Members:
    
      hyperelliptic : the paper's hyperelliptic potential (Eqs. 1-5)
    
      compression_spring : the baseline (Motoyashiki et al.): shape-blind compression springs on each robot point
    
      none : springs only
    """
    __members__: typing.ClassVar[dict[str, ObstacleModel]]
    compression_spring: typing.ClassVar[ObstacleModel]
    hyperelliptic: typing.ClassVar[ObstacleModel]
    none: typing.ClassVar[ObstacleModel]
    @typing.overload
    def __eq__(self, other: ObstacleModel) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ObstacleModel) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class IterationOrder:
    """
    How the Newton iterations are ordered over the pathway points.
    
    Members:
    
      point_major : all iterations on point i, then point i + 1
    
      sweep_major : Gauss-Seidel sweeps over all interior points
    """
    __members__: typing.ClassVar[dict[str, IterationOrder]]
    point_major: typing.ClassVar[IterationOrder]
    sweep_major: typing.ClassVar[IterationOrder]
    @typing.overload
    def __eq__(self, other: IterationOrder) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: IterationOrder) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class OptimizerSettings:
    """
    Settings of SpringPathOptimizer. Defaults are the paper's where it gives them.
    
    Attributes
    ----------
    k : float
        Spring constant (Eq. 6), > 0, non-dimensional (U = k/2 (l - l0)^2 in m^2). Paper: 3.
    iterations : int
        Newton iterations per pathway point, >= 1. Paper: 30.
    order : IterationOrder
        sweep_major (default) or point_major.
    model : ObstacleModel
        hyperelliptic (default), compression_spring (baseline) or none.
    levenberg : float
        Levenberg term relative to k added to the spring Hessian, > 0.
    max_step : float
        Bound on |dP| of one update [m], > 0.
    max_dtheta : float
        Bound on |dtheta| of one update [rad], > 0.
    tolerance : float
        Converged when the largest move of a sweep is <= tolerance [m], >= 0.
    baseline_radius, baseline_k : float
        The baseline's influence radius r0 [m] > 0 and spring constant k_c >= 0 (push = k_c (r0 - r) [m]).
    """
    model: ObstacleModel
    order: IterationOrder
    def __init__(self, *, k: typing.SupportsFloat | typing.SupportsIndex = 3.0, iterations: typing.SupportsInt | typing.SupportsIndex = 30, order: IterationOrder = ..., model: ObstacleModel = ..., levenberg: typing.SupportsFloat | typing.SupportsIndex = 0.001, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, max_dtheta: typing.SupportsFloat | typing.SupportsIndex = 0.1, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06, baseline_radius: typing.SupportsFloat | typing.SupportsIndex = 0.6, baseline_k: typing.SupportsFloat | typing.SupportsIndex = 0.05) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def baseline_k(self) -> float:
        ...
    @baseline_k.setter
    def baseline_k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def baseline_radius(self) -> float:
        ...
    @baseline_radius.setter
    def baseline_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        ...
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        ...
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def levenberg(self) -> float:
        ...
    @levenberg.setter
    def levenberg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_dtheta(self) -> float:
        ...
    @max_dtheta.setter
    def max_dtheta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_step(self) -> float:
        ...
    @max_step.setter
    def max_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        ...
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class OptimizerResult:
    """
    Result of SpringPathOptimizer.optimize.
    """
    def __repr__(self) -> str:
        ...
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (N, 2) robot 1's pathway points [m]
        """
    @property
    def Q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (N, 2) robot 2's pathway points [m]
        """
    @property
    def active_points(self) -> int:
        """
        most points with d <= d_min at one final pose
        """
    @property
    def converged(self) -> bool:
        """
        max_move_last_sweep <= tolerance
        """
    @property
    def max_move_last_sweep(self) -> float:
        """
        largest move in the last sweep [m]
        """
    @property
    def min_distance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) smallest pseudo-distance d per final pose
        """
    @property
    def object_poses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) object centre (x, y) [m] and heading [rad]
        """
    @property
    def repulsion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (N, 2) final normalised push per pose, world [m]
        """
    @property
    def smallest_distance(self) -> float:
        """
        min of min_distance
        """
    @property
    def spring_energy(self) -> float:
        """
        final spring energy of P and Q [m^2]
        """
    @property
    def sweeps(self) -> int:
        """
        sweeps made
        """
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) object headings, continuous [rad]
        """
    @property
    def updates(self) -> int:
        """
        point updates made
        """
class SpringPathOptimizer:
    """
    The paper's virtual-spring path optimiser (Eqs. 6-9) with the hyperelliptic push (Eqs. 1-5).
    
    Parameters
    ----------
    potential : HyperellipticPotential
        Fixes the object (L, H), the supports s1 < s2 (C = s2 - s1) and Eqs. 1-5.
    settings : OptimizerSettings
    """
    def __init__(self, potential: HyperellipticPotential, settings: OptimizerSettings = ...) -> None:
        ...
    def optimize(self, P: typing.Any, theta: typing.Any, obstacles: typing.Any = None, *, rest_lengths_p: typing.Any = None, rest_lengths_q: typing.Any = None) -> OptimizerResult:
        """
        Optimise robot 1's pathway points and the object headings against obstacle points.
        
        Parameters
        ----------
        P : (N, 2) float64 array
            Robot 1's preplanned pathway points [m], N >= 2. P[0] and P[-1] stay fixed.
        theta : (N,) float64 array
            Object headings [rad], continuous; theta[0] and theta[-1] stay fixed.
        obstacles : (M, 2) float64 array, optional
            Obstacle points in the world frame [m]; M may be 0.
        rest_lengths_p, rest_lengths_q : (N - 1,) float64 arrays, optional
            Spring rest lengths of robot 1's and robot 2's segments [m]; default: those of the given path.
        
        Returns
        -------
        OptimizerResult
        """
    @property
    def potential(self) -> HyperellipticPotential:
        ...
    @property
    def settings(self) -> OptimizerSettings:
        ...
def _view_address(points: typing.Any) -> int:
    """
    Address of the data the core sees for `points` (testing aid: equals the array's own address when no copy is made).
    """
__version__: str = '0.1.0'
