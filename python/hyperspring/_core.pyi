"""
hyperspring C++ core: hyperelliptic potential, spring path optimiser, simulator, planner
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AdaptiveAttempt', 'AdaptiveCandidate', 'AdaptiveSettings', 'BoxObstacle', 'CertificateResult', 'CertificateSettings', 'Circle', 'ControllerSettings', 'ConvexPolygon', 'DifferentialDriveSpec', 'EventKind', 'FaultKind', 'FaultSpec', 'FeasibilityResult', 'FormationCertificateResult', 'FormationControl', 'GlobalReplanSettings', 'HeadingRule', 'HyperellipticPotential', 'IterationOrder', 'LaserScan', 'LaserSettings', 'LatencyModel', 'LocalizationSettings', 'MAX_MAP_PIXELS', 'MapFileNotFoundError', 'MoverKind', 'MoverSpec', 'MoverTrackingSettings', 'NetRepulsion', 'NoPathError', 'Normalization', 'ObjectSpec', 'ObstacleModel', 'ObstacleSet', 'Obstacles', 'OccupancyGrid', 'OdometryDrift', 'OptimizerResult', 'OptimizerSettings', 'PlannerResult', 'PlannerSettings', 'PotentialParams', 'PreplannedPath', 'ProfileFile', 'ReplanRecord', 'RobotSpec', 'SafetyMode', 'SafetyRecord', 'SafetySettings', 'ScenarioError', 'ScenarioFile', 'Scene', 'Se2PlanResult', 'Se2PlannerSettings', 'Se2System', 'SeparationSettings', 'SimulationEvent', 'SimulationResult', 'SimulationSettings', 'SimulationState', 'Simulator', 'SpringPathOptimizer', 'Workspace', 'add_walls', 'arc_length', 'boundary_points', 'certify_formation', 'certify_path', 'declared_classes', 'feasibility_settings', 'feasibility_witness', 'fields', 'grid_from_ros_data', 'inflate', 'load_profile_file', 'load_ros_map', 'load_scenario_file', 'make_box', 'map_image_path', 'map_image_to_grid', 'map_metadata', 'map_pixel_values', 'merge_occupied_boxes', 'merge_occupied_cells', 'obstacle_model_names', 'occupied_boundary_points', 'optimize_batch', 'parse_profile_text', 'parse_scenario_text', 'path_headings', 'plan_path', 'plan_se2', 'polygon_signed_distance', 'rasterize', 'rasterize_obstacles', 'read_pgm', 'rectangle_circle_clearance', 'rectangle_point_clearance', 'rectangle_polygon_clearance', 'registered', 'resample_polyline', 'run_batch', 'scenario_with_profile', 'se2_path_clearance', 'se2_planner_available', 'se2_settings_for', 'se2_system_clearance', 'se2_system_for', 'segment_free', 'sensed_points_along', 'simulate', 'to_obstacles', 'unwrap_angles']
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
class PotentialParams:
    """
    Parameters of the hyperelliptic potential (Eqs. 1-5); keywords set fields. Defaults are the paper's.
    
    Attributes: length, width [m] > 0; n >= 1; B [m] >= 0; 0 < d_max <= d_min; s1, s2, robot_distance
    (optional, [m]); normalization (Normalization). In a Scene, length, width, s1, s2 and
    robot_distance are taken from Scene.object.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def B(self) -> float:
        """
        push coefficient (Eq. 4) [m], >= 0
        """
    @B.setter
    def B(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_max(self) -> float:
        """
        inner bound of d where the push saturates (Eq. 4), > 0
        """
    @d_max.setter
    def d_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_min(self) -> float:
        """
        outer cut-off of d (Eq. 4), > 0; >= d_max
        """
    @d_min.setter
    def d_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length(self) -> float:
        """
        L, object length along its x-axis [m], > 0
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n(self) -> float:
        """
        shape exponent (Eq. 1), >= 1
        """
    @n.setter
    def n(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def normalization(self) -> Normalization:
        """
        how the summed push is normalised
        """
    @normalization.setter
    def normalization(self, arg0: Normalization) -> None:
        ...
    @property
    def robot_distance(self) -> float | None:
        """
        C, used when s1, s2 are None [m], > 0
        """
    @robot_distance.setter
    def robot_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def s1(self) -> float | None:
        """
        support of robot 1, or None [m]
        """
    @s1.setter
    def s1(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def s2(self) -> float | None:
        """
        support of robot 2, or None [m], > s1
        """
    @s2.setter
    def s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def width(self) -> float:
        """
        H, object width [m], > 0
        """
    @width.setter
    def width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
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
    def distance(self, points_local: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Pseudo-distance d = F^(1/2n) - 1 (Eq. 3) of (N, 2) object-local points [m]; (N,), non-dimensional.
        """
    def gradient(self, points_local: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Analytic gradient of F for (N, 2) object-local points; (N, 2) [1/m].
        """
    def lever_share_robot2(self, x_local: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Robot 2's lever-rule share w = (clamp(x, -L/2, L/2) - s1)/C of a push at local x; robot 1's is 1 - w.
        """
    def magnitude(self, d: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Push magnitude |F| (Eq. 4) for (N,) pseudo-distances; (N,) [m].
        """
    def net_repulsion(self, points_world: numpy.typing.ArrayLike, pose: numpy.typing.ArrayLike) -> NetRepulsion:
        """
        Normalised net push, torque and lever-rule split of (N, 2) world points on the object at pose.
        """
    def repulsion(self, points_world: numpy.typing.ArrayLike, pose: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Per-point push on the object (Eq. 5), world frame; (N, 2) [m]. pose = (x, y, theta) of the object's centre.
        """
    def unit_gradient(self, points_local: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Unit outward normal grad F/|grad F| at (N, 2) object-local points; (N, 2). (0, 1) at the exact centre.
        """
    def value(self, points_local: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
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
class ConvexPolygon:
    """
    A convex polygon obstacle, vertices counter-clockwise, world frame.
    
    Parameters
    ----------
    vertices : array_like, shape (K, 2), float64
        K >= 3 finite vertices [m], counter-clockwise, convex (collinear vertices allowed).
        Raises ValueError otherwise.
    """
    def __init__(self, vertices: numpy.typing.ArrayLike) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def vertices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) float64 vertices [m], counter-clockwise (a copy; assign to change).
        """
    @vertices.setter
    def vertices(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class Circle:
    """
    A circular obstacle (a disc), world frame.
    
    Parameters
    ----------
    center : array_like, shape (2,)
        Centre (x, y) [m], finite.
    radius : float
        Radius [m], > 0.
    """
    def __init__(self, center: numpy.typing.ArrayLike, radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) centre [m].
        """
    @center.setter
    def center(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        Radius [m], > 0.
        """
    @radius.setter
    def radius(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Obstacles:
    """
    A set of obstacles of mixed kinds, world frame [m].
    
    Parameters
    ----------
    points : array_like, shape (M, 2), optional
        Obstacle points [m], finite (e.g. laser returns). None: no points.
    polygons : sequence of ConvexPolygon or (K, 2) arrays, optional
        Convex counter-clockwise polygons.
    circles : sequence of Circle or (x, y, radius), optional
        Discs.
    
    Notes
    -----
    The properties return copies: assign a new value to change one.
    """
    def __init__(self, points: numpy.typing.ArrayLike | None = None, polygons: collections.abc.Sequence[ConvexPolygon | numpy.typing.ArrayLike] | None = None, circles: collections.abc.Sequence[Circle | numpy.typing.ArrayLike] | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def circles(self) -> list[Circle]:
        """
        list of Circle (a copy).
        """
    @circles.setter
    def circles(self, arg1: collections.abc.Sequence[Circle | numpy.typing.ArrayLike] | None) -> None:
        ...
    @property
    def points(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (M, 2) float64 obstacle points [m] (a copy).
        """
    @points.setter
    def points(self, arg1: numpy.typing.ArrayLike | None) -> None:
        ...
    @property
    def polygons(self) -> list[ConvexPolygon]:
        """
        list of ConvexPolygon (a copy).
        """
    @polygons.setter
    def polygons(self, arg1: collections.abc.Sequence[ConvexPolygon | numpy.typing.ArrayLike] | None) -> None:
        ...
class CertificateSettings:
    """
    Settings of certify_path.
    
    Parameters
    ----------
    corner_tolerance : float
        Largest motion of any point of the rectangle between two checked poses [m], > 0.
        Anywhere between checks the true clearance is >= min_clearance - corner_tolerance/2.
    max_checks : int
        Upper bound on the poses to check, >= 1; a path needing more raises ValueError.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def corner_tolerance(self) -> float:
        """
        largest motion of any point of the rectangle between two checked poses [m], > 0
        """
    @corner_tolerance.setter
    def corner_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_checks(self) -> int:
        """
        upper bound on the poses to check, >= 1
        """
    @max_checks.setter
    def max_checks(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class CertificateResult:
    """
    Outcome of certify_path (read-only).
    """
    def __repr__(self) -> str:
        ...
    @property
    def checks(self) -> int:
        """
        poses evaluated (given and interpolated)
        """
    @property
    def clearance_lower_bound(self) -> float:
        """
        rigorous lower bound on the clearance over the whole continuous motion [m]
        """
    @property
    def collision_free(self) -> bool:
        """
        PROVEN: clearance_lower_bound > 0
        """
    @property
    def fraction(self) -> float:
        """
        ... at this fraction of that motion, in [0, 1]
        """
    @property
    def min_clearance(self) -> float:
        """
        smallest signed clearance over every checked pose [m]; +inf without obstacles
        """
    @property
    def sampled_collision_free(self) -> bool:
        """
        every pose of the regular sampling is apart (the motion between them unchecked)
        """
    @property
    def segment(self) -> int:
        """
        the worst pose lies between poses[segment] and poses[segment + 1] (0 for one pose)
        """
    @property
    def witness_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) obstacle point closest to (or deepest in) the object there [m]; NaN without obstacles
        """
    @property
    def worst_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) pose (x [m], y [m], theta [rad]) there
        """
class HeadingRule:
    """
    How path_headings derives headings.
    
    Members:
    
      tangent : direction of the path (central differences): the object travels lengthwise
    
      interpolate : start heading to goal heading, linear in arc length
    """
    __members__: typing.ClassVar[dict[str, HeadingRule]]
    interpolate: typing.ClassVar[HeadingRule]
    tangent: typing.ClassVar[HeadingRule]
    @typing.overload
    def __eq__(self, other: HeadingRule) -> bool:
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
    def __ne__(self, other: HeadingRule) -> bool:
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
class AdaptiveCandidate:
    """
    A tuned profile's coefficients for the ``adaptive`` correction to try after its lattice attempts
    (docs/method.md, "Profiles as candidates"); scenario files fill them from
    ``method.adaptive.profiles``. Checked by ``validate`` (through OptimizerSettings): n >= 1,
    B >= 0 [m], d_max > 0, d_min >= d_max, k > 0, iterations in [1, 100000].
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def B(self) -> float:
        """
        push coefficient [m]
        """
    @B.setter
    def B(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_max(self) -> float:
        """
        saturation bound
        """
    @d_max.setter
    def d_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_min(self) -> float:
        """
        cut-off
        """
    @d_min.setter
    def d_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        sweeps allowed
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        """
        spring constant
        """
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def n(self) -> float:
        """
        hyperellipse exponent
        """
    @n.setter
    def n(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        the profile's name (the attempt's profile)
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
class AdaptiveSettings:
    """
    Settings of the ``adaptive`` correction (docs/method.md, "The adaptive correction"); a plain
    struct, every field settable by keyword or from a coefficient profile. Ranges are checked by
    ``validate`` (through OptimizerSettings): robot_radius, clearance_margin >= 0 [m];
    check_tolerance, time_budget [s], B_min [m], intrusion_scale [m], clutter_d_min, shift_step [m],
    rotate_step [rad] > 0; B_max >= B_min; max_attempts, iterations_max >= 1; check_every >= 0;
    uncertified_speed_fraction in (0, 1]; uncertified_stop_distance >= 0 [m] (both read by the
    closed loop only: docs/method.md, "When nothing certifies");
    proximity_power in [0, 8]; bending_k in [0, 10]; lattice_offset, lattice_step [m],
    lattice_turn_step [rad] > 0; lattice_turn in (0, pi/2]; at most 201 offsets, 61 headings
    and 4000 lattice states.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def B_max(self) -> float:
        """
        B at full intrusion [m], > 0; >= B_min
        """
    @B_max.setter
    def B_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def B_min(self) -> float:
        """
        B where the path clears [m], > 0
        """
    @B_min.setter
    def B_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def adapt_coefficients(self) -> bool:
        """
        choose B, d_min, iterations from the scan (the rule)
        """
    @adapt_coefficients.setter
    def adapt_coefficients(self, arg0: bool) -> None:
        ...
    @property
    def bending(self) -> bool:
        """
        three-point (bending) springs on P and theta
        """
    @bending.setter
    def bending(self, arg0: bool) -> None:
        ...
    @property
    def bending_k(self) -> float:
        """
        bending stiffness relative to k, in [0, 10]
        """
    @bending_k.setter
    def bending_k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def candidates(self) -> list[AdaptiveCandidate]:
        """
        hyperelliptic profiles tried in order after the lattice attempts
        """
    @candidates.setter
    def candidates(self, arg0: collections.abc.Sequence[AdaptiveCandidate]) -> None:
        ...
    @property
    def check_every(self) -> int:
        """
        self-check an attempt every this many sweeps (0: after its last sweep only), >= 0
        """
    @check_every.setter
    def check_every(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def check_tolerance(self) -> float:
        """
        self-check's corner tolerance [m], > 0
        """
    @check_tolerance.setter
    def check_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def clearance_margin(self) -> float:
        """
        certified: clearance lower bound > this [m], >= 0
        """
    @clearance_margin.setter
    def clearance_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def clutter_d_min(self) -> float:
        """
        cut-off d_min where returns are near on both sides, > 0
        """
    @clutter_d_min.setter
    def clutter_d_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_exploration(self) -> bool:
        """
        shifted start candidates and witness repairs
        """
    @heading_exploration.setter
    def heading_exploration(self, arg0: bool) -> None:
        ...
    @property
    def intrusion_scale(self) -> float:
        """
        intrusion depth at which B reaches B_max [m], > 0
        """
    @intrusion_scale.setter
    def intrusion_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations_max(self) -> int:
        """
        iteration budget at full intrusion, >= 1
        """
    @iterations_max.setter
    def iterations_max(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lateral_push(self) -> bool:
        """
        keep only the push across the object's axis
        """
    @lateral_push.setter
    def lateral_push(self, arg0: bool) -> None:
        ...
    @property
    def lattice(self) -> bool:
        """
        a start candidate from the offset x heading lattice (dynamic programming)
        """
    @lattice.setter
    def lattice(self, arg0: bool) -> None:
        ...
    @property
    def lattice_offset(self) -> float:
        """
        largest lateral offset of a lattice station [m], > 0
        """
    @lattice_offset.setter
    def lattice_offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lattice_step(self) -> float:
        """
        lattice offset resolution [m], > 0; at most 201 offsets
        """
    @lattice_step.setter
    def lattice_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lattice_turn(self) -> float:
        """
        largest heading change of a lattice station [rad], in (0, 1.570796]
        """
    @lattice_turn.setter
    def lattice_turn(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lattice_turn_step(self) -> float:
        """
        lattice heading resolution [rad], > 0; at most 61 headings, 4000 lattice states
        """
    @lattice_turn_step.setter
    def lattice_turn_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_attempts(self) -> int:
        """
        attempts at most, >= 1
        """
    @max_attempts.setter
    def max_attempts(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def proximity_power(self) -> float:
        """
        p of the proximity weights, in [0, 8]
        """
    @proximity_power.setter
    def proximity_power(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def proximity_weighting(self) -> bool:
        """
        weight pushes by proximity instead of count-averaging
        """
    @proximity_weighting.setter
    def proximity_weighting(self, arg0: bool) -> None:
        ...
    @property
    def robot_radius(self) -> float:
        """
        robot disc radius [m], >= 0
        """
    @robot_radius.setter
    def robot_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rotate_step(self) -> float:
        """
        heading change of a repair [rad], > 0
        """
    @rotate_step.setter
    def rotate_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shift_step(self) -> float:
        """
        lateral shift of the shifted candidates [m], > 0
        """
    @shift_step.setter
    def shift_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def time_budget(self) -> float:
        """
        wall-clock budget of one correction [s], > 0
        """
    @time_budget.setter
    def time_budget(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uncertified_speed_fraction(self) -> float:
        """
        cruise speed x this on an uncertified path (closed loop), in (0, 1]
        """
    @uncertified_speed_fraction.setter
    def uncertified_speed_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def uncertified_stop_distance(self) -> float:
        """
        the carrot stops this far before the first unclear pose (closed loop) [m], >= 0
        """
    @uncertified_stop_distance.setter
    def uncertified_stop_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AdaptiveAttempt:
    """
    One attempt of an adaptive correction.
    """
    def __repr__(self) -> str:
        ...
    @property
    def B(self) -> float:
        """
        push coefficient used [m]
        """
    @property
    def certified(self) -> bool:
        """
        clearance > clearance_margin
        """
    @property
    def clearance(self) -> float:
        """
        certificate lower bound vs the sensed points [m]
        """
    @property
    def d_min(self) -> float:
        """
        cut-off used
        """
    @property
    def iterations(self) -> int:
        """
        sweeps allowed
        """
    @property
    def k(self) -> float:
        """
        spring constant used
        """
    @property
    def kind(self) -> str:
        """
        unchanged, rule, profile, escalated, lattice, lattice_springs, repair or shifted
        """
    @property
    def profile(self) -> str:
        """
        kind profile: the candidate's name
        """
    @property
    def seconds(self) -> float:
        """
        wall time [s]
        """
    @property
    def shift(self) -> float:
        """
        shift of its start candidate [m]
        """
    @property
    def sweeps(self) -> int:
        """
        sweeps made (fewer when an in-attempt self-check certified)
        """
class FormationCertificateResult:
    """
    certify_formation's result: the object's certificate and both robot discs.
    """
    @property
    def clearance_lower_bound(self) -> float:
        """
        lower bound over the continuous motion, object and discs [m]
        """
    @property
    def collision_free(self) -> bool:
        """
        object and discs clear
        """
    @property
    def object(self) -> CertificateResult:
        """
        certify_path of the rectangle
        """
    @property
    def robot(self) -> int:
        """
        worst robot: 1 or 2
        """
    @property
    def robot_clearance(self) -> float:
        """
        smallest disc clearance [m], capped at robot_cap
        """
    @property
    def robot_segment(self) -> int:
        """
        segment of the worst disc pose
        """
class ObstacleModel:
    """
    What pushes the pathway points away from obstacle points.
    
    Members:
    
      hyperelliptic : the paper's hyperelliptic potential (Eqs. 1-5)
    
      compression_spring : the baseline (Motoyashiki et al.): shape-blind compression springs on each robot point
    
      none : springs only
    
      adaptive : adapted coefficients, self-check, escalation
    """
    __members__: typing.ClassVar[dict[str, ObstacleModel]]
    adaptive: typing.ClassVar[ObstacleModel]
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
    
      sweep_major : Gauss-Seidel sweeps over all interior points
    
      point_major : all iterations on point i, then point i + 1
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
    Settings of SpringPathOptimizer. Defaults are the paper's where it gives them (k = 3, 30
    iterations); the model chooses the method, by registered name: hyperelliptic (default),
    compression_spring (baseline), none, adaptive or a plug-in's (obstacle_model_names()); a
    built-in may also be given as its ObstacleModel value.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def adaptive(self) -> AdaptiveSettings:
        """
        the adaptive method's settings (AdaptiveSettings)
        """
    @adaptive.setter
    def adaptive(self, arg0: AdaptiveSettings) -> None:
        ...
    @property
    def baseline_k(self) -> float:
        """
        baseline: spring constant k_c; push = k_c (r0 - r) [m], >= 0
        """
    @baseline_k.setter
    def baseline_k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def baseline_radius(self) -> float:
        """
        baseline: influence radius r0 [m], > 0
        """
    @baseline_radius.setter
    def baseline_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        Newton iterations per pathway point, in [1, 100000]
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def k(self) -> float:
        """
        spring constant (Eq. 6); U = k/2 (l - l0)^2 [m^2], > 0
        """
    @k.setter
    def k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def levenberg(self) -> float:
        """
        Levenberg term added to the spring Hessian, relative to k, > 0
        """
    @levenberg.setter
    def levenberg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_dtheta(self) -> float:
        """
        bound on |dtheta| of one update [rad], > 0
        """
    @max_dtheta.setter
    def max_dtheta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_step(self) -> float:
        """
        bound on |dP| of one update [m], > 0
        """
    @max_step.setter
    def max_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def model(self) -> str:
        """
        the obstacle model, by registered name (plug-ins included): 'hyperelliptic', 'compression_spring', 'none', 'adaptive'
        """
    @model.setter
    def model(self, arg0: str) -> None:
        ...
    @property
    def model_parameters(self) -> dict[str, float]:
        """
        coefficients of a plug-in model, by name; built-in models take none
        """
    @model_parameters.setter
    def model_parameters(self, arg0: collections.abc.Mapping[str, typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def order(self) -> IterationOrder:
        """
        how the iterations are ordered
        """
    @order.setter
    def order(self, arg0: IterationOrder) -> None:
        ...
    @property
    def tolerance(self) -> float:
        """
        converged when a sweep's largest move is below this [m], >= 0
        """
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
        most pushing points at one final pose
        """
    @property
    def attempts(self) -> list[AdaptiveAttempt]:
        """
        adaptive: every attempt, in order (empty otherwise)
        """
    @property
    def budget_exhausted(self) -> bool:
        """
        adaptive: time_budget ended the correction before an attempt certified
        """
    @property
    def certified_attempt(self) -> int:
        """
        adaptive: index of the certified attempt returned, -1 if none
        """
    @property
    def converged(self) -> bool:
        """
        max_move_last_sweep <= tolerance
        """
    @property
    def correction_seconds(self) -> float:
        """
        adaptive: wall time of the whole correction [s]
        """
    @property
    def max_move_last_sweep(self) -> float:
        """
        largest move in the last sweep [m]
        """
    @property
    def min_distance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) smallest distance per final pose: d (hyperelliptic), r [m] (compression_spring), +inf (none)
        """
    @property
    def object_poses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) object centre (x, y) and heading [m, rad]
        """
    @property
    def repulsion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (N, 2) final normalised push per pose, world frame (none: zero) [m]
        """
    @property
    def returned_attempt(self) -> int:
        """
        adaptive: index of the attempt returned, -1 otherwise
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
    def optimize(self, P: numpy.typing.ArrayLike, theta: numpy.typing.ArrayLike, obstacles: numpy.typing.ArrayLike | None = None, *, rest_lengths_p: numpy.typing.ArrayLike | None = None, rest_lengths_q: numpy.typing.ArrayLike | None = None) -> OptimizerResult:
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
        """
        a copy of the validated settings (changing it does not change this optimiser)
        """
class OccupancyGrid:
    """
    Occupancy grid in the world frame (ROS OccupancyGrid semantics).
    
    Cell (r, c) covers [x0 + c*res, x0 + (c+1)*res) x [y0 + r*res, y0 + (r+1)*res);
    row 0 is the lowest y. Values: 0 free, 100 occupied, -1 unknown.
    
    Parameters
    ----------
    cells : (rows, cols) integer or bool array
        Cell values 0 / 100 / -1 (bool: True = occupied). Copied.
    resolution : float
        Cell size [m], > 0.
    origin : (2,) array-like
        World position of cell (0, 0)'s lower-left corner [m].
    """
    kFree: typing.ClassVar[int] = 0
    kOccupied: typing.ClassVar[int] = 100
    kUnknown: typing.ClassVar[int] = -1
    @staticmethod
    def filled(rows: typing.SupportsInt | typing.SupportsIndex, cols: typing.SupportsInt | typing.SupportsIndex, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], value: typing.SupportsInt | typing.SupportsIndex = 0) -> OccupancyGrid:
        """
        A rows x cols grid of cell size resolution [m] with every cell set to value (0, 100 or -1).
        """
    def __init__(self, cells: numpy.typing.ArrayLike, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: numpy.typing.ArrayLike) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def blocked(self, row: typing.SupportsInt | typing.SupportsIndex, col: typing.SupportsInt | typing.SupportsIndex, unknown_is_occupied: bool = True) -> bool:
        """
        True for occupied cells and cells outside the grid; unknown ones too when unknown_is_occupied.
        """
    def cell_center(self, row: typing.SupportsInt | typing.SupportsIndex, col: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) world position of a cell's centre [m].
        """
    def cell_of(self, point: numpy.typing.ArrayLike) -> tuple[int, int]:
        """
        (row, col) of the cell containing a world point [m]; may be out of bounds.
        """
    def extent(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) width and height of the grid [m].
        """
    def in_bounds(self, row: typing.SupportsInt | typing.SupportsIndex, col: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def validate(self) -> None:
        """
        Raises ValueError if the grid is inconsistent.
        """
    @property
    def cells(self) -> numpy.typing.NDArray[numpy.int8]:
        """
        (rows, cols) int8 copy of the cells, row 0 at the lowest y; assign an array of the same shape to change them
        """
    @cells.setter
    def cells(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def cols(self) -> int:
        """
        cells along x
        """
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) world position of cell (0, 0)'s lower-left corner [m]
        """
    @origin.setter
    def origin(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def resolution(self) -> float:
        """
        cell size [m], > 0
        """
    @resolution.setter
    def resolution(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rows(self) -> int:
        """
        cells along y
        """
class NoPathError(RuntimeError):
    pass
class PlannerSettings:
    """
    Settings of plan_path; every field is a keyword.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def clearance(self) -> float:
        """
        inflation radius around blocked cells [m], >= 0
        """
    @clearance.setter
    def clearance(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def diagonal(self) -> bool:
        """
        8-connected (True) or 4-connected search
        """
    @diagonal.setter
    def diagonal(self, arg0: bool) -> None:
        ...
    @property
    def heading_rule(self) -> HeadingRule:
        """
        how headings are derived
        """
    @heading_rule.setter
    def heading_rule(self, arg0: HeadingRule) -> None:
        ...
    @property
    def points(self) -> int:
        """
        N, points of the resampled path, >= 2
        """
    @points.setter
    def points(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def shortcut(self) -> bool:
        """
        line-of-sight shortcutting of the grid path
        """
    @shortcut.setter
    def shortcut(self, arg0: bool) -> None:
        ...
    @property
    def unknown_is_occupied(self) -> bool:
        """
        treat unknown cells as obstacles
        """
    @unknown_is_occupied.setter
    def unknown_is_occupied(self, arg0: bool) -> None:
        ...
class PlannerResult:
    """
    Output of plan_path (read-only; arrays are float64, metres).
    """
    def __repr__(self) -> str:
        ...
    @property
    def expanded(self) -> int:
        """
        A* node expansions
        """
    @property
    def grid_path(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (M, 2) A* cell centres, first and last replaced by the exact start and goal [m]
        """
    @property
    def headings(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) unwrapped headings [rad]
        """
    @property
    def inflated(self) -> OccupancyGrid:
        """
        the grid the search ran on (map inflated by clearance)
        """
    @property
    def length(self) -> float:
        """
        polyline length of path [m]
        """
    @property
    def path(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (N, 2) points equally spaced by arc length, exact ends [m]
        """
    @property
    def path_clear(self) -> bool:
        """
        True when every point and chord of path crosses only free cells of the inflated grid
        """
    @property
    def shortcut(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) after line-of-sight shortcutting [m]
        """
class Workspace:
    """
    Rectangular workspace [m]; with walls, four boxes just outside it are obstacles.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) lower-left corner [m]
        """
    @lower.setter
    def lower(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) upper-right corner [m], > lower
        """
    @upper.setter
    def upper(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def wall_thickness(self) -> float:
        """
        thickness of the walls [m], >= 0.05
        """
    @wall_thickness.setter
    def wall_thickness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def walls(self) -> bool:
        """
        add physical walls around the workspace
        """
    @walls.setter
    def walls(self, arg0: bool) -> None:
        ...
class BoxObstacle:
    """
    A box obstacle: centre (2,) [m], full sizes size_x, size_y [m] > 0, rotation theta [rad].
    """
    def __init__(self, center: numpy.typing.ArrayLike, size_x: typing.SupportsFloat | typing.SupportsIndex, size_y: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) centre [m]
        """
    @center.setter
    def center(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def size_x(self) -> float:
        """
        full size along the box's x-axis [m], > 0
        """
    @size_x.setter
    def size_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def size_y(self) -> float:
        """
        full size along the box's y-axis [m], > 0
        """
    @size_y.setter
    def size_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta(self) -> float:
        """
        rotation about the centre [rad]
        """
    @theta.setter
    def theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ObstacleSet:
    """
    One set of obstacles: boxes, circles, convex polygons and occupancy grids.
    
    The list fields return copies: assign a whole list (``s.boxes = [...]``) or use the add_* methods.
    Occupied grid cells are merged into boxes (merge_occupied_cells).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def add_box(self, center: numpy.typing.ArrayLike, size_x: typing.SupportsFloat | typing.SupportsIndex, size_y: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Appends a box [m, rad].
        """
    def add_circle(self, center: numpy.typing.ArrayLike, radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Appends a circle [m].
        """
    def add_grid(self, grid: OccupancyGrid) -> None:
        """
        Appends an occupancy grid (copied).
        """
    def add_polygon(self, vertices: numpy.typing.ArrayLike) -> None:
        """
        Appends a convex polygon, (K, 2) counter-clockwise vertices [m].
        """
    @property
    def boxes(self) -> list[BoxObstacle]:
        """
        list[BoxObstacle]
        """
    @boxes.setter
    def boxes(self, arg0: collections.abc.Sequence[BoxObstacle]) -> None:
        ...
    @property
    def circles(self) -> list[Circle]:
        """
        list[Circle]
        """
    @circles.setter
    def circles(self, arg0: collections.abc.Sequence[Circle]) -> None:
        ...
    @property
    def grid_unknown_is_occupied(self) -> bool:
        """
        bool: unknown grid cells count as obstacles
        """
    @grid_unknown_is_occupied.setter
    def grid_unknown_is_occupied(self, arg0: bool) -> None:
        ...
    @property
    def grids(self) -> list[OccupancyGrid]:
        """
        list[OccupancyGrid]
        """
    @grids.setter
    def grids(self, arg0: collections.abc.Sequence[OccupancyGrid]) -> None:
        ...
    @property
    def polygons(self) -> list[ConvexPolygon]:
        """
        list[ConvexPolygon] (convex, counter-clockwise; > 8 vertices are split into fans)
        """
    @polygons.setter
    def polygons(self, arg0: collections.abc.Sequence[ConvexPolygon]) -> None:
        ...
class ObjectSpec:
    """
    The carried L x H rectangle and its supports s1 < s2 on its x-axis [m].
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def length(self) -> float:
        """
        L, along the object's x-axis [m], > 0
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        mass of the object [kg], in [0.000001, 1000000000000]
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s1(self) -> float:
        """
        support of robot 1 on the object's x-axis [m], in [-L/2, L/2]
        """
    @s1.setter
    def s1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s2(self) -> float:
        """
        support of robot 2 [m], s1 < s2 <= L/2
        """
    @s2.setter
    def s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> float:
        """
        H [m], > 0
        """
    @width.setter
    def width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DifferentialDriveSpec:
    """
    drive='differential_offset': wheels on one axle, support e ahead of it.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def max_wheel_acceleration(self) -> float:
        """
        bound on each wheel's |d omega/dt| [rad/s^2], > 0
        """
    @max_wheel_acceleration.setter
    def max_wheel_acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_wheel_speed(self) -> float:
        """
        bound on each wheel's |omega| [rad/s], > 0
        """
    @max_wheel_speed.setter
    def max_wheel_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def offset(self) -> float:
        """
        e: support point ahead of the axle [m], > 0
        """
    @offset.setter
    def offset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_base(self) -> float:
        """
        distance between the two wheels [m], > 0
        """
    @wheel_base.setter
    def wheel_base(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wheel_radius(self) -> float:
        """
        wheel radius [m], > 0
        """
    @wheel_radius.setter
    def wheel_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RobotSpec:
    """
    Both robots: omnidirectional discs or off-axle differential drives.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def differential(self) -> DifferentialDriveSpec:
        """
        parameters of drive 'differential_offset'
        """
    @differential.setter
    def differential(self, arg0: DifferentialDriveSpec) -> None:
        ...
    @property
    def drive(self) -> str:
        """
        robot model: 'omni', 'differential_offset'
        """
    @drive.setter
    def drive(self, arg0: str) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        mass of each robot [kg], in [0.000001, 1000000000000]
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_acceleration(self) -> float:
        """
        bound on |dv/dt| [m/s^2], > 0
        """
    @max_acceleration.setter
    def max_acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_speed(self) -> float:
        """
        bound on |v| of the support point [m/s], > 0
        """
    @max_speed.setter
    def max_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        footprint radius [m], > 0
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LaserSettings:
    """
    The laser at each robot's centre (ROS LaserScan conventions). Defaults: the paper's 360 deg,
    1000 beams (0.36 deg), 4.0 m, no noise.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def angle_increment(self) -> float:
        """
        angle between consecutive beams [rad], > 0; (beams - 1) * angle_increment < 2 pi
        """
    @angle_increment.setter
    def angle_increment(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angle_min(self) -> float:
        """
        angle of beam 0, sensor frame [rad]
        """
    @angle_min.setter
    def angle_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def beams(self) -> int:
        """
        number of beams, >= 1
        """
    @beams.setter
    def beams(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def dropout_probability(self) -> float:
        """
        chance of no return per beam, in [0, 1)
        """
    @dropout_probability.setter
    def dropout_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_std(self) -> float:
        """
        std of Gaussian range noise [m], >= 0
        """
    @noise_std.setter
    def noise_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_max(self) -> float:
        """
        longest return; no return is +inf [m], > 0
        """
    @range_max.setter
    def range_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_min(self) -> float:
        """
        closer returns are -inf [m], >= 0; < range_max
        """
    @range_min.setter
    def range_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FormationControl:
    """
    How robot 2's position is known (docs/simulator.md).
    
    Members:
    
      automatic : relative whenever localisation drifts, else independent
    
      independent : each robot its own global estimate
    
      relative : robot 2 = robot 1 + C along the heading measured at the supports, with compliance
    """
    __members__: typing.ClassVar[dict[str, FormationControl]]
    automatic: typing.ClassVar[FormationControl]
    independent: typing.ClassVar[FormationControl]
    relative: typing.ClassVar[FormationControl]
    @typing.overload
    def __eq__(self, other: FormationControl) -> bool:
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
    def __ne__(self, other: FormationControl) -> bool:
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
class LatencyModel:
    """
    What a path correction costs in simulated time (docs/simulator.md).
    
    Members:
    
      none : a correction applies at once, in the control step it started
    
      modelled : the cost model (latency_* coefficients): deterministic
    
      measured : the correction's own wall time (not reproducible)
    """
    __members__: typing.ClassVar[dict[str, LatencyModel]]
    measured: typing.ClassVar[LatencyModel]
    modelled: typing.ClassVar[LatencyModel]
    none: typing.ClassVar[LatencyModel]
    @typing.overload
    def __eq__(self, other: LatencyModel) -> bool:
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
    def __ne__(self, other: LatencyModel) -> bool:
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
class LocalizationSettings:
    """
    Odometry drift (random walk, std sigma*sqrt(distance); zero: exact) and map correction.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def correction_beam_stride(self) -> int:
        """
        registration scan uses every k-th beam, >= 1
        """
    @correction_beam_stride.setter
    def correction_beam_stride(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def correction_max_distance(self) -> float:
        """
        correspondence gate to the prior map [m], > 0
        """
    @correction_max_distance.setter
    def correction_max_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def correction_min_inlier_fraction(self) -> float:
        """
        matched/valid returns below this: map wrong here, in [0, 1]
        """
    @correction_min_inlier_fraction.setter
    def correction_min_inlier_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def correction_min_points(self) -> int:
        """
        fewer matched returns: odometry kept, >= 3
        """
    @correction_min_points.setter
    def correction_min_points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def correction_rate(self) -> float:
        """
        map registrations per second and robot [Hz], > 0; <= controller.control_rate
        """
    @correction_rate.setter
    def correction_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drift_theta(self) -> float:
        """
        odometry drift sigma for theta [rad/sqrt(m)], >= 0
        """
    @drift_theta.setter
    def drift_theta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def drift_xy(self) -> float:
        """
        odometry drift sigma for x and y [m/sqrt(m)], >= 0
        """
    @drift_xy.setter
    def drift_xy(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ekf_gate(self) -> float:
        """
        ekf: chi-square threshold per direction (1 dof), > 0
        """
    @ekf_gate.setter
    def ekf_gate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ekf_gating(self) -> bool:
        """
        ekf: reject registration directions failing the chi-square gate
        """
    @ekf_gating.setter
    def ekf_gating(self, arg0: bool) -> None:
        ...
    @property
    def ekf_laser_odometry(self) -> bool:
        """
        ekf: fuse scan-to-scan motion with the odometry
        """
    @ekf_laser_odometry.setter
    def ekf_laser_odometry(self, arg0: bool) -> None:
        ...
    @property
    def ekf_measurement_floor(self) -> float:
        """
        ekf: smallest registration sigma per direction [m], > 0
        """
    @ekf_measurement_floor.setter
    def ekf_measurement_floor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def model(self) -> str:
        """
        localiser: how the believed pose is formed: 'map_correction', 'open_loop_drift', 'ekf'
        """
    @model.setter
    def model(self, arg0: str) -> None:
        ...
class ControllerSettings:
    """
    Tracking, replanning and goal tolerances (docs/simulator.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def compliance(self) -> float:
        """
        command += compliance * axial support force [m/(s N)], >= 0
        """
    @compliance.setter
    def compliance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def control_rate(self) -> float:
        """
        control steps per second [Hz], > 0; <= simulation.physics_rate
        """
    @control_rate.setter
    def control_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cruise_speed(self) -> float:
        """
        reference speed at the faster robot [m/s], > 0; <= robots.max_speed
        """
    @cruise_speed.setter
    def cruise_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cull_margin(self) -> float:
        """
        extra reach when culling scan points [m], >= 0
        """
    @cull_margin.setter
    def cull_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def formation(self) -> FormationControl:
        """
        how robot 2's position is known
        """
    @formation.setter
    def formation(self, arg0: FormationControl) -> None:
        ...
    @property
    def goal_heading_tolerance(self) -> float:
        """
        believed heading within this of the goal [rad], > 0
        """
    @goal_heading_tolerance.setter
    def goal_heading_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_tolerance(self) -> float:
        """
        believed centre within this of the goal [m], > 0
        """
    @goal_tolerance.setter
    def goal_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        position gain [1/s], > 0
        """
    @kp.setter
    def kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency(self) -> LatencyModel:
        """
        what a correction costs in simulated time
        """
    @latency.setter
    def latency(self, arg0: LatencyModel) -> None:
        ...
    @property
    def latency_base(self) -> float:
        """
        modelled cost of every replan [s], >= 0
        """
    @latency_base.setter
    def latency_base(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_global_base(self) -> float:
        """
        modelled cost of every global SE(2) replan [s], >= 0
        """
    @latency_global_base.setter
    def latency_global_base(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_per_attempt(self) -> float:
        """
        modelled cost per optimiser attempt (adaptive) [s], >= 0
        """
    @latency_per_attempt.setter
    def latency_per_attempt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_per_planner_iteration(self) -> float:
        """
        modelled cost per SE(2) planner iteration [s], >= 0
        """
    @latency_per_planner_iteration.setter
    def latency_per_planner_iteration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def latency_per_work(self) -> float:
        """
        modelled cost per sweep x pose x obstacle point [s], >= 0
        """
    @latency_per_work.setter
    def latency_per_work(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lookahead(self) -> float:
        """
        the reference waits while a robot lags more than this [m], > 0
        """
    @lookahead.setter
    def lookahead(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def point_spacing(self) -> float:
        """
        thin scan points to one per cell of this size (0: all) [m], >= 0
        """
    @point_spacing.setter
    def point_spacing(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relative_heading_noise(self) -> float:
        """
        std of the supports' relative-heading reading [rad], >= 0
        """
    @relative_heading_noise.setter
    def relative_heading_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def replan_rate(self) -> float:
        """
        scans + path corrections per second [Hz], > 0; <= control_rate
        """
    @replan_rate.setter
    def replan_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def warm_start(self) -> bool:
        """
        replan from the last corrected path (true) or the preplanned one (false)
        """
    @warm_start.setter
    def warm_start(self, arg0: bool) -> None:
        ...
class SimulationSettings:
    """
    Physics rate, time limit, drop thresholds.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def max_formation_error(self) -> float:
        """
        drop threshold on | |r1 - r2| - C | [m], > 0
        """
    @max_formation_error.setter
    def max_formation_error(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_joint_force(self) -> float:
        """
        drop threshold on a support's reaction force [N], > 0
        """
    @max_joint_force.setter
    def max_joint_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def physics_rate(self) -> float:
        """
        Box2D steps per second [Hz], > 0; >= controller.control_rate, <= 1000 * controller.control_rate
        """
    @physics_rate.setter
    def physics_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position_iterations(self) -> int:
        """
        Box2D position iterations, in [1, 1000]
        """
    @position_iterations.setter
    def position_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_on_collision(self) -> bool:
        """
        end the run at the first collision
        """
    @stop_on_collision.setter
    def stop_on_collision(self, arg0: bool) -> None:
        ...
    @property
    def timeout(self) -> float:
        """
        simulated time limit [s], > 0; timeout * controller.control_rate <= 1e8
        """
    @timeout.setter
    def timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_iterations(self) -> int:
        """
        Box2D velocity iterations, in [1, 1000]
        """
    @velocity_iterations.setter
    def velocity_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class PreplannedPath:
    """
    The preplanned path of a scene (read-only).
    """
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
    def object_poses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) object centre and heading [m, rad]
        """
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (N,) headings [rad]
        """
class Scene:
    """
    A simulation scene. Every field is a keyword of the constructor and read/write.
    
    Nested settings are returned by reference (``scene.object.length = 2.5`` works); list fields
    of ObstacleSet are copies. ``method`` is an alias of ``optimizer.model``.
    
    Attributes
    ----------
    workspace : Workspace
    obstacles : ObstacleSet
        The truth: what the robots hit and the laser sees.
    prior_map : ObstacleSet
        What the planner believed.
    object : ObjectSpec
    robot : RobotSpec
    start, goal : (3,) float64
        Object centre and heading (x [m], y [m], theta [rad]).
    waypoints : (K, 2) float64
        Via-points of the object's centre [m]; empty: straight line start -> goal.
    path_points : int
        N, points of the resampled preplanned path, >= 2 (paper: 30).
    heading_rule : HeadingRule
    potential : PotentialParams
        n, B, d_max, d_min, normalization (the object gives L, H, s1, s2).
    optimizer : OptimizerSettings
        optimizer.model: a registered obstacle model's name: hyperelliptic, compression_spring,
        none (track the preplanned path), adaptive or a plug-in's.
    laser, localization, controller, simulation : settings
    seed : int
        Seeds every random draw.
    """
    def __copy__(self) -> Scene:
        ...
    def __deepcopy__(self, memo: dict) -> Scene:
        ...
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def potential_params(self) -> PotentialParams:
        """
        The potential with the object's L, H, s1, s2.
        """
    def preplanned_path(self) -> PreplannedPath:
        """
        The preplanned path (waypoints resampled to N points).
        """
    def prior_obstacles(self) -> Obstacles:
        """
        Exact geometry of the prior map, walls included.
        """
    def true_obstacles(self) -> Obstacles:
        """
        Exact geometry of the true obstacles: boxes, polygons, circles, merged grid cells and the walls.
        """
    def validate(self) -> None:
        """
        Raises ValueError naming the first bad field.
        """
    @property
    def controller(self) -> ControllerSettings:
        """
        ControllerSettings
        """
    @controller.setter
    def controller(self, arg0: ControllerSettings) -> None:
        ...
    @property
    def faults(self) -> list[FaultSpec]:
        """
        list of FaultSpec (a copy: assign a new list to change it)
        """
    @faults.setter
    def faults(self, arg0: collections.abc.Sequence[FaultSpec]) -> None:
        ...
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) goal pose of the object
        """
    @goal.setter
    def goal(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def heading_rule(self) -> HeadingRule:
        """
        HeadingRule along the preplanned path
        """
    @heading_rule.setter
    def heading_rule(self, arg0: HeadingRule) -> None:
        ...
    @property
    def laser(self) -> LaserSettings:
        """
        LaserSettings
        """
    @laser.setter
    def laser(self, arg0: LaserSettings) -> None:
        ...
    @property
    def localization(self) -> LocalizationSettings:
        """
        LocalizationSettings
        """
    @localization.setter
    def localization(self, arg0: LocalizationSettings) -> None:
        ...
    @property
    def method(self) -> str:
        """
        alias of optimizer.model
        """
    @method.setter
    def method(self, arg1: str) -> None:
        ...
    @property
    def mover_tracking(self) -> MoverTrackingSettings:
        """
        MoverTrackingSettings
        """
    @mover_tracking.setter
    def mover_tracking(self, arg0: MoverTrackingSettings) -> None:
        ...
    @property
    def movers(self) -> list[MoverSpec]:
        """
        list of MoverSpec, in the truth only (a copy: assign a new list to change it)
        """
    @movers.setter
    def movers(self, arg0: collections.abc.Sequence[MoverSpec]) -> None:
        ...
    @property
    def object(self) -> ObjectSpec:
        """
        ObjectSpec
        """
    @object.setter
    def object(self, arg0: ObjectSpec) -> None:
        ...
    @property
    def obstacles(self) -> ObstacleSet:
        """
        ObstacleSet: the true obstacles
        """
    @obstacles.setter
    def obstacles(self, arg0: ObstacleSet) -> None:
        ...
    @property
    def optimizer(self) -> OptimizerSettings:
        """
        OptimizerSettings (model chooses the method)
        """
    @optimizer.setter
    def optimizer(self, arg0: OptimizerSettings) -> None:
        ...
    @property
    def path_points(self) -> int:
        """
        N, >= 2
        """
    @path_points.setter
    def path_points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def path_poses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) preplanned object poses as given (e.g. plan_se2's); empty: waypoints + heading_rule.
        """
    @path_poses.setter
    def path_poses(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def potential(self) -> PotentialParams:
        """
        PotentialParams
        """
    @potential.setter
    def potential(self, arg0: PotentialParams) -> None:
        ...
    @property
    def prior_map(self) -> ObstacleSet:
        """
        ObstacleSet: the prior map
        """
    @prior_map.setter
    def prior_map(self, arg0: ObstacleSet) -> None:
        ...
    @property
    def replanning(self) -> GlobalReplanSettings:
        """
        GlobalReplanSettings
        """
    @replanning.setter
    def replanning(self, arg0: GlobalReplanSettings) -> None:
        ...
    @property
    def robot(self) -> RobotSpec:
        """
        RobotSpec
        """
    @robot.setter
    def robot(self, arg0: RobotSpec) -> None:
        ...
    @property
    def safety(self) -> SafetySettings:
        """
        SafetySettings
        """
    @safety.setter
    def safety(self, arg0: SafetySettings) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        int >= 0
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def separation(self) -> SeparationSettings:
        """
        SeparationSettings
        """
    @separation.setter
    def separation(self, arg0: SeparationSettings) -> None:
        ...
    @property
    def simulation(self) -> SimulationSettings:
        """
        SimulationSettings
        """
    @simulation.setter
    def simulation(self, arg0: SimulationSettings) -> None:
        ...
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) start pose of the object (x [m], y [m], theta [rad])
        """
    @start.setter
    def start(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) via-points of the object's centre [m]
        """
    @waypoints.setter
    def waypoints(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def workspace(self) -> Workspace:
        """
        Workspace
        """
    @workspace.setter
    def workspace(self, arg0: Workspace) -> None:
        ...
class LaserScan:
    """
    One scan in ROS sensor_msgs/LaserScan conventions (REP 117): beam k at angle_min + k*angle_increment
    in the sensor frame; ranges [m] +inf no return, -inf too close, NaN invalid; valid returns are finite
    with range_min <= r <= range_max. The simulator returns these (Simulator.scan); construct one to hand
    in your own scan: LaserScan(angle_min, angle_max, angle_increment, range_min, range_max, ranges,
    intensities=None, time=0.0, robot=0). angle_max is the last beam's angle, so
    len(ranges) = (angle_max - angle_min) / angle_increment + 1. Bad values raise ValueError naming the field.
    """
    def __init__(self, angle_min: typing.SupportsFloat | typing.SupportsIndex, angle_max: typing.SupportsFloat | typing.SupportsIndex, angle_increment: typing.SupportsFloat | typing.SupportsIndex, range_min: typing.SupportsFloat | typing.SupportsIndex, range_max: typing.SupportsFloat | typing.SupportsIndex, ranges: numpy.typing.ArrayLike, intensities: numpy.typing.ArrayLike | None = None, time: typing.SupportsFloat | typing.SupportsIndex = 0.0, robot: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def points_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) returns placed with pose_believed [m].
        """
    def points_world(self, pose: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) finite returns placed in the world with the sensor pose (x, y, theta) [m].
        """
    def to_points(self, pose: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) world points [m] of the valid returns, beam order, for the sensor pose (x, y, theta).
        """
    def valid_returns(self) -> int:
        """
        number of valid returns (finite, range_min <= r <= range_max)
        """
    @property
    def angle_increment(self) -> float:
        """
        [rad]
        """
    @property
    def angle_max(self) -> float:
        """
        [rad]
        """
    @property
    def angle_min(self) -> float:
        """
        [rad]
        """
    @property
    def intensities(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (beams,) or (0,) float64, device units
        """
    @property
    def pose_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) sensor pose the robot believes
        """
    @property
    def pose_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) sensor pose the beams were cast from
        """
    @property
    def range_max(self) -> float:
        """
        [m]
        """
    @property
    def range_min(self) -> float:
        """
        [m]
        """
    @property
    def ranges(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (beams,) float64 [m]
        """
    @property
    def robot(self) -> int:
        """
        0: robot 1, 1: robot 2
        """
    @property
    def time(self) -> float:
        """
        [s]
        """
class OdometryDrift:
    """
    Random-walk drift of one believed pose (std sigma*sqrt(distance)).
    """
    def __init__(self, settings: LocalizationSettings, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def advance(self, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Adds the drift for a travelled distance [m] >= 0; returns the error (dx, dy, dtheta).
        """
    def believed(self, true_pose: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        true pose + accumulated error
        """
    @property
    def error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) accumulated error
        """
class EventKind:
    """
    What happened at a SimulationEvent.
    
    Members:
    
      object_collision : object clearance fell to <= 0
    
      robot_collision : a robot's clearance fell to <= 0
    
      dropped : formation error or joint force past its threshold
    
      goal_reached : the robots believe the object is at the goal
    
      timeout : simulated time ran out
    
      stopped : request_stop() or stop_on_collision
    
      emergency_stop : the safety monitor stopped the robots (see safety_log)
    
      aborted : the safety monitor ended the run, object held (see safety_log)
    
      uncertified_slowdown : adaptive: a replan certified nothing; the robots follow the best path slowly
    
      uncertified_stop : adaptive: stopped short of the uncertified path's first unclear pose, waiting for a replan
    
      global_replan : a global SE(2) replan on the sensed occupancy gave a new path (value: its length [m])
    
      blocked : the run ends: no certified way on in what was sensed (see outcome_reason)
    
      gave_up : the run ends: global replanning could not get on (see outcome_reason)
    
      mover_hit : the robots or the object moved into a mover (value: approach speed [m/s])
    
      mover_walk_in : a mover walked into the formation, which stood or moved away
    
      protective_stop : a mover inside the protective field stopped the robots
    
      separation_resumed : the protective field was clear long enough: on again
    
      guard_stop : the newest scans put the followed path in contact during a correction: the robots stop short of it
    """
    __members__: typing.ClassVar[dict[str, EventKind]]
    aborted: typing.ClassVar[EventKind]
    blocked: typing.ClassVar[EventKind]
    dropped: typing.ClassVar[EventKind]
    emergency_stop: typing.ClassVar[EventKind]
    gave_up: typing.ClassVar[EventKind]
    global_replan: typing.ClassVar[EventKind]
    goal_reached: typing.ClassVar[EventKind]
    guard_stop: typing.ClassVar[EventKind]
    mover_hit: typing.ClassVar[EventKind]
    mover_walk_in: typing.ClassVar[EventKind]
    object_collision: typing.ClassVar[EventKind]
    protective_stop: typing.ClassVar[EventKind]
    robot_collision: typing.ClassVar[EventKind]
    separation_resumed: typing.ClassVar[EventKind]
    stopped: typing.ClassVar[EventKind]
    timeout: typing.ClassVar[EventKind]
    uncertified_slowdown: typing.ClassVar[EventKind]
    uncertified_stop: typing.ClassVar[EventKind]
    @typing.overload
    def __eq__(self, other: EventKind) -> bool:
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
    def __ne__(self, other: EventKind) -> bool:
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
class SimulationEvent:
    """
    An event: time [s], kind, position (2,) [m], robot (-1: none), value.
    """
    def __repr__(self) -> str:
        ...
    @property
    def kind(self) -> EventKind:
        """
        what happened
        """
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) witness point or object centre [m]
        """
    @property
    def robot(self) -> int:
        """
        0 or 1 for robot events, else -1
        """
    @property
    def time(self) -> float:
        """
        when [s]
        """
    @property
    def value(self) -> float:
        """
        clearance [m], formation error [m] or force [N] that triggered it
        """
class SimulationState:
    """
    Snapshot after a control step (poses (3,) as x [m], y [m], theta [rad]).
    """
    @property
    def clearance(self) -> float:
        """
        smallest exact object clearance in the period [m]
        """
    @property
    def collided(self) -> bool:
        ...
    @property
    def dropped(self) -> bool:
        ...
    @property
    def finished(self) -> bool:
        ...
    @property
    def formation_error(self) -> float:
        """
        [m]
        """
    @property
    def joint_force(self) -> float:
        """
        [N]
        """
    @property
    def localization_rejected(self) -> int:
        """
        robots whose map registration was rejected this period
        """
    @property
    def object_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,)
        """
    @property
    def object_reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) the carrot
        """
    @property
    def object_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,)
        """
    @property
    def progress(self) -> float:
        """
        carrot position on the current path, in points
        """
    @property
    def reached_goal(self) -> bool:
        ...
    @property
    def replans(self) -> int:
        ...
    @property
    def robot1_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,)
        """
    @property
    def robot1_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,)
        """
    @property
    def robot2_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,)
        """
    @property
    def robot2_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,)
        """
    @property
    def robot_clearance(self) -> float:
        """
        [m]
        """
    @property
    def step(self) -> int:
        """
        control steps done
        """
    @property
    def time(self) -> float:
        """
        [s]
        """
class ReplanRecord:
    """
    One path correction.
    """
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (M, 2) robot 1's pathway points [m]
        """
    @property
    def Q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (M, 2) robot 2's pathway points [m]
        """
    @property
    def active_points(self) -> int:
        """
        points with a push on the final path
        """
    @property
    def applied_time(self) -> float:
        """
        when its path took over from the previous one [s]
        """
    @property
    def attempts(self) -> int:
        """
        optimiser attempts (adaptive)
        """
    @property
    def cost(self) -> float:
        """
        simulated time the correction was charged (controller.latency) [s]
        """
    @property
    def global_plan(self) -> bool:
        """
        this replan planned the remaining way globally in SE(2)
        """
    @property
    def obstacle_points(self) -> int:
        """
        scan points given to the optimiser
        """
    @property
    def planner_iterations(self) -> int:
        """
        SE(2) planner iterations of its global replans
        """
    @property
    def stop_parameter(self) -> float:
        """
        path parameter the carrot stops at (inf: no stop) [points]
        """
    @property
    def theta(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (M,) headings [rad]
        """
    @property
    def time(self) -> float:
        """
        when [s]
        """
    @property
    def uncertified(self) -> bool:
        """
        adaptive: nothing certified; followed slowly up to stop_parameter
        """
    @property
    def unclear_parameter(self) -> float:
        """
        path parameter where the clearance vs the scan is first <= 0 (inf: nowhere) [points]
        """
    @property
    def wall_time(self) -> float:
        """
        optimiser wall time [s]
        """
    @property
    def work(self) -> float:
        """
        sum of sweeps x poses x obstacle points over its optimiser calls
        """
class SafetyRecord:
    """
    A fault that began or ended, or a reaction of the safety monitor.
    """
    def __repr__(self) -> str:
        ...
    @property
    def detail(self) -> str:
        """
        text
        """
    @property
    def fault(self) -> str:
        """
        the fault's name, or the reason of a reaction
        """
    @property
    def robot(self) -> int:
        """
        0, 1 or -1
        """
    @property
    def time(self) -> float:
        """
        when [s]
        """
    @property
    def what(self) -> str:
        """
        fault_start, fault_end, emergency_stop, resumed or aborted
        """
class SimulationResult:
    """
    Result of a run. Time series have one row per control step (row 0: t = 0), float64:
    t (T,) [s]; object_true, object_believed, object_reference, robot1_true, robot2_true,
    robot1_believed, robot2_believed (T, 3) [m, m, rad]; clearance, robot_clearance (T,) [m]
    (smallest exact clearance in each period); formation_error (T,) [m]; joint_force (T,) [N].
    """
    def hash(self) -> int:
        """
        FNV-1a 64-bit over the time series, replans and events (wall times excluded).
        """
    def summary(self) -> dict:
        """
        dict of the summary metrics
        """
    @property
    def aborted(self) -> bool:
        """
        the safety monitor ended the run with the object held
        """
    @property
    def clearance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,) smallest exact object clearance in each period [m]
        """
    @property
    def collided(self) -> bool:
        """
        any exact clearance <= 0 (object or robot)
        """
    @property
    def dropped(self) -> bool:
        """
        formation error or joint force past its threshold
        """
    @property
    def events(self) -> list[SimulationEvent]:
        """
        SimulationEvents, in order
        """
    @property
    def final_believed_heading_error(self) -> float:
        """
        |believed heading - goal heading| at the end [rad]
        """
    @property
    def final_believed_position_error(self) -> float:
        """
        |believed centre - goal| at the end [m]
        """
    @property
    def final_localization_covariance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 3]"]:
        """
        (6, 3) robot 1's 3x3 pose covariance (x, y, theta), then robot 2's [m, rad]
        """
    @property
    def final_localization_error(self) -> float:
        """
        |believed - true| object centre at the end [m]
        """
    @property
    def final_localization_heading_error(self) -> float:
        """
        |believed - true| object heading at the end [rad]
        """
    @property
    def formation_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,) largest | |r1 - r2| - C | in each period [m]
        """
    @property
    def gave_way(self) -> int:
        """
        times the carry slowed or stopped for a mover, from full speed
        """
    @property
    def global_replan_wall_time(self) -> float:
        """
        wall time of every global SE(2) plan [s]
        """
    @property
    def global_replans(self) -> int:
        """
        global SE(2) replans that gave a new path
        """
    @property
    def goal_heading_error(self) -> float:
        """
        |true heading - goal heading| at the end [rad]
        """
    @property
    def goal_position_error(self) -> float:
        """
        |true centre - goal| at the end [m]
        """
    @property
    def joint_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,) largest support-joint reaction force in each period [N]
        """
    @property
    def localization_corrections(self) -> int:
        """
        map registrations accepted
        """
    @property
    def localization_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (T, 2) |believed - true| position of robots 1, 2 [m]
        """
    @property
    def localization_gated(self) -> int:
        """
        ekf: registration directions rejected by the gate
        """
    @property
    def localization_laser_odometry(self) -> int:
        """
        ekf: scan-to-keyframe motions fused
        """
    @property
    def localization_model(self) -> str:
        """
        open_loop_drift, map_correction or ekf (what ran)
        """
    @property
    def localization_partial(self) -> int:
        """
        accepted with a direction unobserved
        """
    @property
    def localization_rejected_degenerate(self) -> int:
        """
        rejected: no direction observable
        """
    @property
    def localization_rejected_few_points(self) -> int:
        """
        rejected: too few matched returns
        """
    @property
    def localization_rejected_map_mismatch(self) -> int:
        """
        rejected: the map disagrees with the scan
        """
    @property
    def localization_rejections(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,) map registrations rejected in each period
        """
    @property
    def localization_std(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        """
        (T, 6) believed sigma x, y [m], theta [rad] of robot 1, then robot 2 [m, rad]
        """
    @property
    def localization_unobserved(self) -> int:
        """
        ekf: registration directions left to the odometry
        """
    @property
    def max_formation_error(self) -> float:
        """
        largest formation error of the run [m]
        """
    @property
    def max_joint_force(self) -> float:
        """
        largest joint reaction force of the run [N]
        """
    @property
    def max_localization_error(self) -> float:
        """
        largest robot position error [m]
        """
    @property
    def min_clearance(self) -> float:
        """
        smallest exact object clearance of the run [m]
        """
    @property
    def min_mover_distance(self) -> float:
        """
        smallest mover distance to object or robots [m]
        """
    @property
    def min_person_distance(self) -> float:
        """
        the same, people only [m]
        """
    @property
    def min_robot_clearance(self) -> float:
        """
        smallest exact robot clearance of the run [m]
        """
    @property
    def mover_hits(self) -> int:
        """
        contacts with movers the robots or the object caused
        """
    @property
    def mover_tracks(self) -> int:
        """
        tracks the mover tracker saw move
        """
    @property
    def mover_walk_ins(self) -> int:
        """
        contacts movers caused by walking into the formation
        """
    @property
    def movers(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T*M, 3) movers' true poses; row t*M + j is mover j [m, rad]
        """
    @property
    def object_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) object pose the robots believe [m, rad]
        """
    @property
    def object_collided(self) -> bool:
        """
        the object's clearance fell to <= 0
        """
    @property
    def object_localization_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (T, 2) |believed - true| object centre and heading [m, rad]
        """
    @property
    def object_reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) the carrot [m, rad]
        """
    @property
    def object_robot_contacts(self) -> int:
        """
        Box2D contacts object-robots (filtered: 0)
        """
    @property
    def object_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) object pose in the physics world [m, rad]
        """
    @property
    def optimizer_wall_time(self) -> float:
        """
        optimiser wall time over all replans [s]
        """
    @property
    def outcome(self) -> str:
        """
        'reached', 'blocked', 'failed' or 'running'
        """
    @property
    def outcome_reason(self) -> str:
        """
        why it was blocked or failed ('' when reached)
        """
    @property
    def path_length(self) -> float:
        """
        length travelled by the object's centre [m]
        """
    @property
    def preplanned(self) -> PreplannedPath:
        """
        the preplanned path
        """
    @property
    def preplanned_clearance_prior(self) -> float:
        """
        certified clearance of the preplanned path, prior map [m]
        """
    @property
    def preplanned_clearance_true(self) -> float:
        """
        certified clearance of the preplanned path, truth [m]
        """
    @property
    def protective_stops(self) -> int:
        """
        protective stops for a mover
        """
    @property
    def reached_goal(self) -> bool:
        """
        the true object pose ended within the goal tolerances
        """
    @property
    def real_time_factor(self) -> float:
        """
        simulated time / wall time
        """
    @property
    def relative_formation(self) -> bool:
        """
        robot 2 formed from relative geometry
        """
    @property
    def replan_paths(self) -> list:
        """
        list of (M, 2) arrays: robot 1's pathway points in use after each replan [m]
        """
    @property
    def replan_times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (R,) time of each replan [s]
        """
    @property
    def replan_wall_times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (R,) optimiser wall time [s]
        """
    @property
    def replans(self) -> int:
        """
        path corrections made
        """
    @property
    def replans_log(self) -> list[ReplanRecord]:
        """
        one ReplanRecord per replan, in order
        """
    @property
    def robot1_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) [m, rad]
        """
    @property
    def robot1_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) [m, rad]
        """
    @property
    def robot2_believed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) [m, rad]
        """
    @property
    def robot2_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (T, 3) [m, rad]
        """
    @property
    def robot_clearance(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,) smallest exact robot clearance in each period [m]
        """
    @property
    def robot_collided(self) -> bool:
        """
        a robot's clearance fell to <= 0
        """
    @property
    def safety_log(self) -> list[SafetyRecord]:
        """
        SafetyRecords: faults and the monitor's reactions
        """
    @property
    def stopped(self) -> bool:
        """
        request_stop() or stop_on_collision
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,) time of each control step [s]
        """
    @property
    def time(self) -> float:
        """
        simulated duration [s]
        """
    @property
    def time_stopped(self) -> float:
        """
        time in a protective stop [s]
        """
    @property
    def time_to_goal(self) -> float:
        """
        when the goal was reached (inf: never) [s]
        """
    @property
    def timed_out(self) -> bool:
        """
        simulated time ran out
        """
    @property
    def tracker_replans(self) -> int:
        """
        replans a new or approaching mover track asked for
        """
    @property
    def uncertified_replans(self) -> int:
        """
        adaptive: replans that certified nothing
        """
    @property
    def uncertified_stops(self) -> int:
        """
        adaptive: uncertified_stop events
        """
    @property
    def wall_time(self) -> float:
        """
        wall time of the run [s]
        """
class Simulator:
    """
    The closed-loop simulator of one scene (validated: ValueError names the bad field).
    
    step() advances one control period and returns False once finished; run(callback=None)
    steps to the end, calling callback(state) after every control step (returning a false value other than None, e.g. False,
    numpy.False_ or 0, stops).
    Both release the GIL.
    """
    def __init__(self, scene: Scene) -> None:
        ...
    def command_supports(self, v1: numpy.typing.ArrayLike, v2: numpy.typing.ArrayLike) -> None:
        """
        External control: no replanner or tracker from now on; supports driven at v1, v2 (2,) [m/s], world frame.
        """
    def request_stop(self) -> None:
        """
        End the run at the next step (thread-safe).
        """
    def result(self) -> SimulationResult:
        """
        SimulationResult so far
        """
    def run(self, callback: collections.abc.Callable[[SimulationState], typing.Any] | None = None) -> SimulationResult:
        """
        Runs to the end; returns SimulationResult.
        """
    def scan(self, robot: typing.SupportsInt | typing.SupportsIndex) -> LaserScan:
        """
        LaserScan of robot 0 or 1 now (does not change the run).
        """
    def set_formation_offset(self, offset: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Test hook: command the robots `offset` [m] further apart than C.
        """
    def state(self) -> SimulationState:
        """
        SimulationState after the last step
        """
    def step(self) -> bool:
        """
        One control period; False once finished.
        """
    @property
    def finished(self) -> bool:
        ...
    @property
    def scene(self) -> Scene:
        """
        a copy of the scene
        """
class GlobalReplanSettings:
    """
    Global SE(2) replanning on the sensed occupancy in the closed loop (docs/planner.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def after_uncertified(self) -> int:
        """
        consecutive uncertified replans that trigger it, >= 1
        """
    @after_uncertified.setter
    def after_uncertified(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def cell(self) -> float:
        """
        sensed occupancy cell [m], > 0
        """
    @cell.setter
    def cell(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        adaptive replans globally when its correction certifies no way on
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def every_replan(self) -> bool:
        """
        every replan is an SE(2) replan when the path is blocked (the se2_replan method)
        """
    @every_replan.setter
    def every_replan(self, arg0: bool) -> None:
        ...
    @property
    def explained(self) -> float:
        """
        hit cells this close to the prior map are the map's [m], >= 0
        """
    @explained.setter
    def explained(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        SE(2) planner budget per replan, >= 1
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        clearance the SE(2) path keeps from the sensed occupancy [m], >= 0
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_replans(self) -> int:
        """
        global replans allowed in one run, >= 1
        """
    @max_replans.setter
    def max_replans(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def point_spacing(self) -> float:
        """
        the new path has a point at least every this [m], > 0
        """
    @point_spacing.setter
    def point_spacing(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ScenarioError(ValueError):
    pass
class MapFileNotFoundError(FileNotFoundError):
    pass
class ScenarioFile:
    """
    A scenario file as the C++ loader reads it (docs/scenarios.md).
    
    `scene` holds every setting (defaults from the C++ structs); build_scene(method, quick)
    returns the complete, validated Scene. hyperspring.scenario.Scenario wraps this.
    """
    def build_scene(self, method: str, quick: bool = False, waypoints: numpy.typing.ArrayLike | None = None, realistic: bool = False) -> Scene:
        """
        The complete, validated Scene for `method` (waypoints: given, or waypoints()).
        """
    def planner_grid(self) -> OccupancyGrid:
        """
        rasterize(prior map, workspace, planner resolution)
        """
    def quick_scene_settings(self) -> tuple[LaserSettings, OptimizerSettings, ControllerSettings, SimulationSettings]:
        """
        (laser, optimizer, controller, simulation) with the quick overrides applied
        """
    def realistic_scene_settings(self, quick: bool = False) -> tuple[LaserSettings, LocalizationSettings]:
        """
        (laser, localization) with the realistic overrides applied
        """
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        the file's waypoints, or the A* path on the prior map
        """
    @property
    def base_dir(self) -> str:
        """
        folder relative paths are resolved against
        """
    @property
    def description(self) -> str:
        ...
    @property
    def expected(self) -> dict:
        ...
    @property
    def method(self) -> str:
        """
        method.default
        """
    @property
    def name(self) -> str:
        ...
    @property
    def obstacle_maps(self) -> list:
        """
        [(file, offset)] of scene.obstacles.grids
        """
    @property
    def path_spacing(self) -> float:
        """
        path.spacing [m] between pathway points (0: path.points)
        """
    @property
    def planner(self) -> typing.Any:
        ...
    @property
    def prior_maps(self) -> list:
        """
        [(file, offset)] of scene.prior_map.grids
        """
    @property
    def profile_file(self) -> str:
        """
        method.profile's file ('' if none)
        """
    @property
    def quick(self) -> dict:
        ...
    @property
    def realistic(self) -> dict:
        ...
    @property
    def scene(self) -> Scene:
        """
        the Scene as read (file waypoints; default method's model)
        """
    @property
    def source(self) -> str:
        """
        file name used in messages
        """
class ProfileFile:
    """
    A coefficient profile as the C++ loader reads it (docs/tuning.md).
    
    `coefficients` holds the keys the file gives ({section: {key: value}}); `success` the
    records by name ({"train": {"n", "successes", "rate", "ci95"}, "test": ..., ...}).
    """
    @property
    def coefficients(self) -> dict:
        ...
    @property
    def description(self) -> str:
        ...
    @property
    def file(self) -> str:
        """
        absolute path ('' when parsed from text)
        """
    @property
    def keys(self) -> list[str]:
        """
        the coefficients given, as 'potential.n', ...
        """
    @property
    def method(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def source(self) -> str:
        """
        file name used in messages
        """
    @property
    def success(self) -> dict:
        ...
    @property
    def tuned_on(self) -> dict:
        ...
class Se2System:
    """
    The carried system: L x H rectangle and two robot discs at s1 < s2.
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def length(self) -> float:
        """
        L [m], > 0
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot_radius(self) -> float:
        """
        robot disc radius [m], > 0
        """
    @robot_radius.setter
    def robot_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s1(self) -> float:
        """
        robot 1's support on the object's x-axis [m]
        """
    @s1.setter
    def s1(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s2(self) -> float:
        """
        robot 2's support [m], > s1
        """
    @s2.setter
    def s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> float:
        """
        H [m], > 0
        """
    @width.setter
    def width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Se2PlannerSettings:
    """
    Settings of plan_se2 (keyword arguments set the fields).
    
    planner: 'rrt_connect' (first solution) or 'rrt_star' (spends every iteration, keeps the shortest);
    margin [m] >= 0: clearance of every pose (motions: margin - motion_tolerance/2);
    motion_tolerance [m] > 0; iterations >= 1: the deterministic budget (OMPL termination-condition
    evaluations); time_limit [s] >= 0: optional wall-clock cap (0: none; makes results machine-dependent);
    range [m] >= 0 (0: OMPL's default); goal_tolerance [m] > 0; seed; simplify; points >= 2;
    lower, upper: (2,) bounds of the object's centre [m].
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def goal_tolerance(self) -> float:
        """
        the goal is reached within this [m], > 0
        """
    @goal_tolerance.setter
    def goal_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def iterations(self) -> int:
        """
        deterministic budget (termination-condition evaluations), >= 1
        """
    @iterations.setter
    def iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) lower bound of the object's centre [m]
        """
    @lower.setter
    def lower(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        clearance of every pose (motions: margin - motion_tolerance/2) [m], >= 0
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motion_tolerance(self) -> float:
        """
        smallest step of the motion check [m], > 0
        """
    @motion_tolerance.setter
    def motion_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def planner(self) -> str:
        """
        rrt_connect: first solution; rrt_star: keeps the shortest: 'rrt_connect', 'rrt_star'
        """
    @planner.setter
    def planner(self, arg0: str) -> None:
        ...
    @property
    def points(self) -> int:
        """
        output poses, >= 2
        """
    @points.setter
    def points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def range(self) -> float:
        """
        planner step (0: OMPL's default) [m], >= 0
        """
    @range.setter
    def range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seeds samplers, planner and simplifier
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def simplify(self) -> bool:
        """
        OMPL simplification (seeded)
        """
    @simplify.setter
    def simplify(self, arg0: bool) -> None:
        ...
    @property
    def time_limit(self) -> float:
        """
        wall-clock cap (0: none; machine-dependent) [s], >= 0
        """
    @time_limit.setter
    def time_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) upper bound of the object's centre [m]
        """
    @upper.setter
    def upper(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class Se2PlanResult:
    """
    Outcome of plan_se2 (read-only).
    """
    def __repr__(self) -> str:
        ...
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (points, 2) robot 1's points [m]
        """
    @property
    def Q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (points, 2) robot 2's points [m]
        """
    @property
    def iterations(self) -> int:
        """
        iterations used
        """
    @property
    def length(self) -> float:
        """
        length in |dc| + R|dtheta| [m]
        """
    @property
    def min_clearance(self) -> float:
        """
        smallest clearance at the checked poses of the output's motions [m]
        """
    @property
    def object_poses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (points, 3) poses, continuous theta; empty unless solved
        """
    @property
    def planning_time(self) -> float:
        """
        wall time [s]
        """
    @property
    def raw_path(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (K, 3) the simplified planner path
        """
    @property
    def solved(self) -> bool:
        """
        an exact solution was found
        """
    @property
    def states_checked(self) -> int:
        """
        clearance evaluations
        """
    @property
    def termination(self) -> str:
        """
        'solved', 'iterations' or 'time'
        """
class FeasibilityResult:
    """
    Outcome of feasibility_witness (read-only).
    """
    def __repr__(self) -> str:
        ...
    @property
    def certificate(self) -> CertificateResult:
        """
        CertificateResult of the witness on the truth
        """
    @property
    def found(self) -> bool:
        """
        a certified witness exists
        """
    @property
    def object_poses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (N, 3) the witness; empty unless found
        """
    @property
    def plan(self) -> Se2PlanResult:
        """
        Se2PlanResult
        """
    @property
    def status(self) -> str:
        """
        'certified', 'none found within budget', 'start blocked', 'goal blocked', 'not certified'
        """
    @property
    def system_clearance(self) -> float:
        """
        smallest rectangle/disc clearance, sampled at 2 mm [m]
        """
class FaultKind:
    """
    A fault the closed loop can inject (docs/reliability.md).
    
    Members:
    
      laser_blackout : no scan during the interval
    
      laser_dropout : `fraction` of the beams return nothing
    
      wheel_stall : the drive does not move
    
      wheel_slowdown : the drive reaches `fraction` of the command
    
      localization_jump : believed pose jumps by `offset`
    
      obstacle_appears : a circle appears ahead of the object
    """
    __members__: typing.ClassVar[dict[str, FaultKind]]
    laser_blackout: typing.ClassVar[FaultKind]
    laser_dropout: typing.ClassVar[FaultKind]
    localization_jump: typing.ClassVar[FaultKind]
    obstacle_appears: typing.ClassVar[FaultKind]
    wheel_slowdown: typing.ClassVar[FaultKind]
    wheel_stall: typing.ClassVar[FaultKind]
    @typing.overload
    def __eq__(self, other: FaultKind) -> bool:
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
    def __ne__(self, other: FaultKind) -> bool:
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
class FaultSpec:
    """
    One scheduled fault (a scenario file's faults: entry).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def distance(self) -> float:
        """
        obstacle_appears: gap ahead of the object's front [m], > 0
        """
    @distance.setter
    def distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        interval faults: how long (inf: to the end) [s], > 0
        """
    @duration.setter
    def duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fraction(self) -> float:
        """
        dropout: beams lost, (0, 1]; slowdown: speed factor, [0, 1), in [0, 1]
        """
    @fraction.setter
    def fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> FaultKind:
        """
        the fault
        """
    @kind.setter
    def kind(self, arg0: FaultKind) -> None:
        ...
    @property
    def offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (3,) localization_jump (dx, dy, dtheta) [m, m, rad]
        """
    @offset.setter
    def offset(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        obstacle_appears: circle radius [m], > 0
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def robot(self) -> int:
        """
        0, 1, or -1 for both (a file says 1, 2 or both), in [-1, 1]
        """
    @robot.setter
    def robot(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def start(self) -> float:
        """
        when it begins [s], >= 0
        """
    @start.setter
    def start(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SafetyMode:
    """
    When the safety monitor runs.
    
    Members:
    
      automatic : when the scene lists faults
    
      on : always
    
      off : never
    """
    __members__: typing.ClassVar[dict[str, SafetyMode]]
    automatic: typing.ClassVar[SafetyMode]
    off: typing.ClassVar[SafetyMode]
    on: typing.ClassVar[SafetyMode]
    @typing.overload
    def __eq__(self, other: SafetyMode) -> bool:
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
    def __ne__(self, other: SafetyMode) -> bool:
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
class SafetySettings:
    """
    The safety monitor (docs/reliability.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def abort_after(self) -> float:
        """
        total hold that aborts the run [s], > 0
        """
    @abort_after.setter
    def abort_after(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def blind_time(self) -> float:
        """
        no scan for longer: hold [s], > 0
        """
    @blind_time.setter
    def blind_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def jump_threshold(self) -> float:
        """
        believed move per period that aborts [m], > 0
        """
    @jump_threshold.setter
    def jump_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def margin(self) -> float:
        """
        added to the stopping distance [m], >= 0
        """
    @margin.setter
    def margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mode(self) -> SafetyMode:
        """
        when the monitor runs
        """
    @mode.setter
    def mode(self, arg0: SafetyMode) -> None:
        ...
    @property
    def reaction_time(self) -> float:
        """
        reaction time in the stopping distance [s], >= 0
        """
    @reaction_time.setter
    def reaction_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resume_after(self) -> float:
        """
        a hold ends this long after its reason is gone [s], > 0
        """
    @resume_after.setter
    def resume_after(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MoverKind:
    """
    What a mover is (docs/movers.md).
    
    Members:
    
      person : a disc of `radius`
    
      cart : a box `length` x `width` along its heading
    
      forklift : a box `length` x `width` along its heading
    """
    __members__: typing.ClassVar[dict[str, MoverKind]]
    cart: typing.ClassVar[MoverKind]
    forklift: typing.ClassVar[MoverKind]
    person: typing.ClassVar[MoverKind]
    @typing.overload
    def __eq__(self, other: MoverKind) -> bool:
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
    def __ne__(self, other: MoverKind) -> bool:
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
class MoverSpec:
    """
    One moving obstacle (a scenario file's obstacles.movers entry; docs/movers.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def heading(self) -> float:
        """
        initial heading [rad]
        """
    @heading.setter
    def heading(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> MoverKind:
        """
        person, cart or forklift
        """
    @kind.setter
    def kind(self, arg0: MoverKind) -> None:
        ...
    @property
    def length(self) -> float:
        """
        cart, forklift: box length along the heading [m], > 0
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def loop(self) -> bool:
        """
        after the last waypoint back to start and round again
        """
    @loop.setter
    def loop(self, arg0: bool) -> None:
        ...
    @property
    def model(self) -> str:
        """
        motion model: waypoints, constant_velocity or social_force
        """
    @model.setter
    def model(self, arg0: str) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        person: disc radius [m], > 0
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def relaxation_time(self) -> float:
        """
        social_force: tau [s], > 0
        """
    @relaxation_time.setter
    def relaxation_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def repulsion(self) -> float:
        """
        social_force: A, repulsion of the formation [m/s^2], >= 0
        """
    @repulsion.setter
    def repulsion(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def repulsion_range(self) -> float:
        """
        social_force: B, its decay length [m], > 0
        """
    @repulsion_range.setter
    def repulsion_range(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        walking or driving speed [m/s], in [0, 10]
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        (2,) position at t = 0 [m]
        """
    @start.setter
    def start(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def start_time(self) -> float:
        """
        stands at start until then [s], >= 0
        """
    @start_time.setter
    def start_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_interval(self) -> float:
        """
        constant_velocity: a random turn every this long [s], > 0
        """
    @turn_interval.setter
    def turn_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_std(self) -> float:
        """
        constant_velocity: std of each turn [rad], >= 0
        """
    @turn_std.setter
    def turn_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def waypoints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) points visited after start (waypoints, social_force) [m]
        """
    @waypoints.setter
    def waypoints(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"]) -> None:
        ...
    @property
    def width(self) -> float:
        """
        cart, forklift: box width [m], > 0
        """
    @width.setter
    def width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SeparationSettings:
    """
    Speed and separation monitoring around the formation (docs/movers.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def enabled(self) -> bool:
        """
        monitor when the scene has movers
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def min_speed_fraction(self) -> float:
        """
        smallest speed scale outside the protective field, in [0, 1]
        """
    @min_speed_fraction.setter
    def min_speed_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def protective_distance(self) -> float:
        """
        protective stop at or below this [m], > 0
        """
    @protective_distance.setter
    def protective_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resume_after(self) -> float:
        """
        ... for this long [s], >= 0
        """
    @resume_after.setter
    def resume_after(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def resume_margin(self) -> float:
        """
        resume beyond protective_distance + this [m], >= 0
        """
    @resume_margin.setter
    def resume_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def warning_distance(self) -> float:
        """
        speed scales down below this [m], > 0; > protective_distance
        """
    @warning_distance.setter
    def warning_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MoverTrackingSettings:
    """
    Tracking and prediction of the movers from the scans (docs/movers.md).
    """
    def __init__(self, **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def acceleration_std(self) -> float:
        """
        the filter's white-noise acceleration [m/s^2], > 0
        """
    @acceleration_std.setter
    def acceleration_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def approach_distance(self) -> float:
        """
        ... and that approach nearer than this to the object's centre [m], >= 0
        """
    @approach_distance.setter
    def approach_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def approach_time(self) -> float:
        """
        replan when a time to closest approach is below [s], >= 0
        """
    @approach_time.setter
    def approach_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cluster_distance(self) -> float:
        """
        returns closer than this are one cluster [m], > 0
        """
    @cluster_distance.setter
    def cluster_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def confirm_hits(self) -> int:
        """
        a track is born after this many associated scans, >= 1
        """
    @confirm_hits.setter
    def confirm_hits(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def drop_misses(self) -> int:
        """
        dropped after this many scans in a row without one, >= 1
        """
    @drop_misses.setter
    def drop_misses(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        track when the scene has movers and the method corrects the path
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def gate(self) -> float:
        """
        association gate: Mahalanobis distance cluster to track, > 0
        """
    @gate.setter
    def gate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon(self) -> float:
        """
        predictions reach this far ahead of the replan [s], >= 0
        """
    @horizon.setter
    def horizon(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inflation_sigmas(self) -> float:
        """
        a predicted disc grows by this many position std, >= 0
        """
    @inflation_sigmas.setter
    def inflation_sigmas(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial_speed_std(self) -> float:
        """
        a new track's velocity uncertainty [m/s], > 0
        """
    @initial_speed_std.setter
    def initial_speed_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def map_tolerance(self) -> float:
        """
        a return this close to the prior map is explained [m], > 0
        """
    @map_tolerance.setter
    def map_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_extent(self) -> float:
        """
        wider clusters are structure, not movers [m], > 0
        """
    @max_extent.setter
    def max_extent(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_inflation(self) -> float:
        """
        ... by at most this much [m], >= 0
        """
    @max_inflation.setter
    def max_inflation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def measurement_std(self) -> float:
        """
        a cluster centre's error [m], > 0
        """
    @measurement_std.setter
    def measurement_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_points(self) -> int:
        """
        a cluster has at least this many returns, >= 1
        """
    @min_points.setter
    def min_points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_travel(self) -> float:
        """
        a track is a mover once it moved this far [m], > 0
        """
    @min_travel.setter
    def min_travel(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate(self) -> float:
        """
        tracker scans per second (the replans' scans count too) [Hz], > 0
        """
    @rate.setter
    def rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def retrigger_interval(self) -> float:
        """
        no triggered replan sooner than this after the last [s], >= 0
        """
    @retrigger_interval.setter
    def retrigger_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
def _view_address(points: numpy.typing.ArrayLike) -> int:
    """
    Address of the data the core sees for `points` (testing aid: equals the array's own address when no copy is made).
    """
def add_walls(workspace: Workspace, obstacles: Obstacles) -> Obstacles:
    """
    A copy of `obstacles` with the workspace's four walls (when walls is on) appended as polygons.
    """
def arc_length(polyline: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Arc-length parameter of each vertex.
    
    Parameters
    ----------
    polyline : array_like, shape (N, 2), float64
        N >= 1 finite vertices [m].
    
    Returns
    -------
    ndarray, shape (N,)
        Cumulative length from 0 [m].
    """
def boundary_points(obstacle_set: ObstacleSet, workspace: Workspace, spacing: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
    """
    (M, 2) points every `spacing` [m] on the set's boundaries (grids: occupied_boundary_points; walls' inner faces when workspace.walls). Laser stand-ins for the optimiser-only mode.
    """
def certify_formation(poses: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, s1: typing.SupportsFloat | typing.SupportsIndex, s2: typing.SupportsFloat | typing.SupportsIndex, robot_radius: typing.SupportsFloat | typing.SupportsIndex, obstacles: Obstacles, settings: CertificateSettings = ..., robot_cap: typing.SupportsFloat | typing.SupportsIndex = 0.25) -> FormationCertificateResult:
    """
    Certify the object (length x width [m]) and the robot discs (radius [m] at local x = s1, s2 [m]) along poses (N, 3), motion between poses included. Raises ValueError on bad input.
    """
@typing.overload
def certify_path(poses: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, obstacles: Obstacles, settings: CertificateSettings = ...) -> CertificateResult:
    """
    Certifies a sequence of object poses against obstacles on exact geometry.
    
    Checks every pose and the motion between consecutive ones (x, y and theta interpolated
    linearly, theta NOT wrapped: poses are a continuous sequence), sub-sampled so no point
    of the rectangle moves more than corner_tolerance between checks. Releases the GIL.
    
    Parameters
    ----------
    poses : array_like, shape (N, 3), float64
        N >= 1 object poses (x [m], y [m], theta [rad]) of the rectangle's centre.
    length, width : float
        L along the object's local x and H [m], > 0.
    obstacles : Obstacles
        (first form) the obstacles.
    settings : CertificateSettings
        (first form) tolerance and check budget.
    points : array_like, shape (M, 2), optional
        (keyword form) obstacle points [m].
    polygons : sequence of ConvexPolygon or (K, 2) arrays, optional
        (keyword form) convex polygons.
    circles : sequence of Circle or (x, y, radius), optional
        (keyword form) discs.
    corner_tolerance : float
        (keyword form) [m], > 0.
    
    Returns
    -------
    CertificateResult
        min_clearance [m] (+inf without obstacles); collision_free = clearance_lower_bound > 0
        (proven, motion included; sampled_collision_free: the regularly sampled poses only);
        clearance_lower_bound, where (segment, fraction, worst_pose, witness_point), checks.
    
    Raises
    ------
    ValueError
        Bad shapes, non-finite values, length/width/tolerance <= 0, invalid polygons or circles.
    """
@typing.overload
def certify_path(poses: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, *, points: numpy.typing.ArrayLike | None = None, polygons: collections.abc.Sequence[ConvexPolygon | numpy.typing.ArrayLike] | None = None, circles: collections.abc.Sequence[Circle | numpy.typing.ArrayLike] | None = None, corner_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.002) -> CertificateResult:
    """
    Certifies a sequence of object poses against obstacles on exact geometry.
    
    Checks every pose and the motion between consecutive ones (x, y and theta interpolated
    linearly, theta NOT wrapped: poses are a continuous sequence), sub-sampled so no point
    of the rectangle moves more than corner_tolerance between checks. Releases the GIL.
    
    Parameters
    ----------
    poses : array_like, shape (N, 3), float64
        N >= 1 object poses (x [m], y [m], theta [rad]) of the rectangle's centre.
    length, width : float
        L along the object's local x and H [m], > 0.
    obstacles : Obstacles
        (first form) the obstacles.
    settings : CertificateSettings
        (first form) tolerance and check budget.
    points : array_like, shape (M, 2), optional
        (keyword form) obstacle points [m].
    polygons : sequence of ConvexPolygon or (K, 2) arrays, optional
        (keyword form) convex polygons.
    circles : sequence of Circle or (x, y, radius), optional
        (keyword form) discs.
    corner_tolerance : float
        (keyword form) [m], > 0.
    
    Returns
    -------
    CertificateResult
        min_clearance [m] (+inf without obstacles); collision_free = clearance_lower_bound > 0
        (proven, motion included; sampled_collision_free: the regularly sampled poses only);
        clearance_lower_bound, where (segment, fraction, worst_pose, witness_point), checks.
    
    Raises
    ------
    ValueError
        Bad shapes, non-finite values, length/width/tolerance <= 0, invalid polygons or circles.
    """
def declared_classes() -> list:
    """
    Every class that declares its fields (see fields()), in binding order.
    """
def feasibility_settings() -> Se2PlannerSettings:
    """
    The oracle's default Se2PlannerSettings.
    """
def feasibility_witness(scene: Scene, settings: Se2PlannerSettings = ...) -> FeasibilityResult:
    """
    The feasibility oracle: plan_se2 on the scene's TRUE obstacles (bounds = workspace, points =
    scene.path_points) and certify_path of the result. found/status 'certified', or 'none found
    within budget' (not a proof of infeasibility).
    """
def fields(cls: type) -> list:
    """
    The declared fields of a settings or result class, in order: dicts with name, type, unit, range (text; lo and hi as numbers), rule (one naming other fields), default, doc, key (where a scenario file gives it, when not under its own name in its section) and, for choices, choices.
    """
def grid_from_ros_data(data: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex, resolution: typing.SupportsFloat | typing.SupportsIndex, origin: numpy.typing.ArrayLike, occupied_threshold: typing.SupportsInt | typing.SupportsIndex = 100, free_threshold: typing.SupportsInt | typing.SupportsIndex = 0) -> OccupancyGrid:
    """
    A nav_msgs/OccupancyGrid's flat row-major data (-1, 0..100; row 0 at the origin) as an OccupancyGrid: v >= occupied_threshold -> 100, 0 <= v <= free_threshold -> 0, else -1.
    """
def inflate(grid: OccupancyGrid, radius: typing.SupportsFloat | typing.SupportsIndex, unknown_is_occupied: bool = True) -> OccupancyGrid:
    """
    The grid with every cell whose square comes strictly closer than radius [m] (>= 0) to a blocked cell marked occupied (Euclidean disc dilation).
    """
def load_profile_file(path: str) -> ProfileFile:
    """
    Reads and validates a coefficient profile file.
    """
def load_ros_map(yaml_path: str) -> OccupancyGrid:
    """
    A ROS map_server map (YAML + PGM) as an OccupancyGrid.
    """
def load_scenario_file(path: str) -> ScenarioFile:
    """
    Reads and validates a scenario file.
    """
def make_box(center: numpy.typing.ArrayLike, size_x: typing.SupportsFloat | typing.SupportsIndex, size_y: typing.SupportsFloat | typing.SupportsIndex, theta: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> ConvexPolygon:
    """
    A box as a counter-clockwise ConvexPolygon.
    
    Parameters
    ----------
    center : array_like, shape (2,)
        Centre [m].
    size_x, size_y : float
        Full side lengths along the box's own x and y [m], > 0.
    theta : float
        Rotation about the centre [rad]. For 0 the vertices are exactly center +- size/2.
    """
def map_image_path(yaml_path: str) -> str:
    """
    The image file a map YAML names (checked metadata; resolved against its folder).
    """
def map_image_to_grid(yaml_path: str, image: numpy.ndarray[typing.Any, numpy.dtype[typing.Any]], maxval: typing.SupportsInt | typing.SupportsIndex) -> OccupancyGrid:
    """
    The grid of an already-decoded image (H, W) or (H, W, C) (C: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; row 0 the top) under the map YAML's resolution, origin and mode (nav2 map_io rules).
    """
def map_metadata(yaml_path: str) -> dict:
    """
    A map YAML's checked metadata: image (resolved), resolution, origin (x, y), mode, negate, occupied_thresh, free_thresh.
    """
def map_pixel_values(image: numpy.ndarray[typing.Any, numpy.dtype[typing.Any]], maxval: typing.SupportsInt | typing.SupportsIndex = 255, mode: str = 'trinary', negate: bool = False, occupied_thresh: typing.SupportsFloat | typing.SupportsIndex = 0.65, free_thresh: typing.SupportsFloat | typing.SupportsIndex = 0.25, cells: bool = False) -> numpy.typing.NDArray[numpy.int8]:
    """
    nav2 map_io's occupancy value (0..100, -1 unknown) of every pixel of an image (H, W) or (H, W, C), image row order (no flip); cells=True: our grid's values (0, 100, -1; nav2's 1..99 unknown).
    """
def merge_occupied_boxes(grid: OccupancyGrid, unknown_is_occupied: bool = False) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 4]"]:
    """
    Blocked cells merged greedily into disjoint boxes covering exactly them: (K, 4) float64 (x_min, y_min, x_max, y_max) [m].
    """
def merge_occupied_cells(grid: OccupancyGrid, unknown_is_occupied: bool = False) -> numpy.typing.NDArray[numpy.float64]:
    """
    merge_occupied_boxes as polygons: (K, 4, 2) float64 counter-clockwise box vertices [m], from (x_min, y_min).
    """
def obstacle_model_names() -> list[str]:
    """
    Names of the registered obstacle models (src/method/model_registry.cpp), e.g. 'hyperelliptic'.
    """
def occupied_boundary_points(grid: OccupancyGrid, unknown_is_occupied: bool = False) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
    """
    (M, 2) float64 centres [m] of blocked cells with a non-blocked 8-neighbour, row-major order.
    """
def optimize_batch(optimizer: SpringPathOptimizer, problems: collections.abc.Sequence, *, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> list[OptimizerResult]:
    """
    Optimise many independent problems in parallel (std::threads, GIL released).
    
    Parameters
    ----------
    optimizer : SpringPathOptimizer
        Used for every problem.
    problems : sequence of tuples
        Each (P, theta), (P, theta, obstacles) or (P, theta, obstacles, rest_lengths_p,
        rest_lengths_q), with the shapes, dtypes and units of SpringPathOptimizer.optimize
        (obstacles and rest lengths may be None).
    threads : int
        Worker threads, >= 0; 0 uses one per hardware thread. Never more than problems.
    
    Returns
    -------
    list of OptimizerResult
        results[i] is bit-identical to optimizer.optimize(*problems[i]), whatever `threads`.
    
    Raises
    ------
    ValueError
        For threads < 0 and for the first invalid problem ("problems[i]: ...").
    """
def parse_profile_text(text: str, source: str = '<string>') -> ProfileFile:
    """
    parse_profile: the same from YAML text.
    """
def parse_scenario_text(text: str, source: str = '<string>', base_dir: str = '.') -> ScenarioFile:
    """
    parse_scenario: the same from YAML text.
    """
def path_headings(path: numpy.typing.ArrayLike, rule: HeadingRule = ..., start_heading: typing.SupportsFloat | typing.SupportsIndex | None = None, goal_heading: typing.SupportsFloat | typing.SupportsIndex | None = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Continuous headings along a path.
    
    Parameters
    ----------
    path : array_like, shape (N, 2), float64
        N >= 2 finite points [m], total length > 0.
    rule : HeadingRule
        tangent (default): atan2 of central differences (one-sided at the ends);
        interpolate: start_heading to goal_heading linear in arc length (both required,
        used literally, so their difference sets the turn).
    start_heading, goal_heading : float, optional
        [rad]. With tangent they replace the first (exactly) and last (up to whole turns)
        entries and the sequence is unwrapped around them.
    
    Returns
    -------
    ndarray, shape (N,)
        Headings [rad]; consecutive entries differ by at most pi.
    """
def plan_path(grid: OccupancyGrid, start: numpy.typing.ArrayLike, goal: numpy.typing.ArrayLike, settings: PlannerSettings = ..., start_heading: typing.SupportsFloat | typing.SupportsIndex | None = None, goal_heading: typing.SupportsFloat | typing.SupportsIndex | None = None) -> PlannerResult:
    """
    Plan a path for the object's centre from start to goal on the grid inflated by settings.clearance.
    
    A* (8-connected without corner cutting and octile heuristic, or 4-connected), deterministic ties,
    line-of-sight shortcut (supercover segment tests), resampled to settings.points points equally
    spaced by arc length with the exact start and goal as ends, headings per settings.heading_rule.
    
    Parameters
    ----------
    grid : OccupancyGrid
    start, goal : (2,) array-like
        World points [m], finite, distinct.
    settings : PlannerSettings
    start_heading, goal_heading : float, optional
        Headings [rad] that replace the first / last entries; interpolate needs both.
    
    Returns
    -------
    PlannerResult
    
    Raises
    ------
    ValueError
        Bad input; start or goal outside the grid or blocked after inflation (named).
    NoPathError
        Start and goal are not connected in the inflated grid.
    """
def plan_se2(obstacles: Obstacles, start: numpy.typing.ArrayLike, goal: numpy.typing.ArrayLike, system: Se2System = ..., settings: Se2PlannerSettings = ...) -> Se2PlanResult:
    """
    Plans the carried system (rectangle + both robot discs) in SE(2) with OMPL from start to goal
    (object poses (x, y, theta)) among `obstacles` (polygons and circles). Deterministic for given
    inputs and settings.seed. ValueError naming the field for bad input or a start/goal within the
    margin; RuntimeError when built without OMPL.
    """
def polygon_signed_distance(polygon: ConvexPolygon, points: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    (M,) signed distances [m] of (M, 2) points to a convex polygon: > 0 outside, < 0 inside.
    """
def rasterize(obstacle_set: ObstacleSet, workspace: Workspace, resolution: typing.SupportsFloat | typing.SupportsIndex) -> OccupancyGrid:
    """
    The OccupancyGrid of an ObstacleSet for the global planner.
    
    Its first grid with every other obstacle burnt in, or without a grid a free grid over the
    workspace at `resolution` [m]. A cell is occupied when an obstacle comes within half a cell
    diagonal of its centre; grid_unknown_is_occupied marks unknown cells occupied.
    """
def rasterize_obstacles(shapes: Obstacles, maps: collections.abc.Sequence[OccupancyGrid], unknown_is_occupied: bool, lower: numpy.typing.ArrayLike, upper: numpy.typing.ArrayLike, resolution: typing.SupportsFloat | typing.SupportsIndex) -> OccupancyGrid:
    """
    rasterize on exact shapes (polygons, circles) and grids (see occupancy_grid.hpp).
    """
def read_pgm(path: str) -> tuple[numpy.typing.NDArray[numpy.uint16], int]:
    """
    (image (H, W) uint16, row 0 the top; maxval) of a P5 or P2 PGM.
    """
def rectangle_circle_clearance(pose: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, circle: Circle | numpy.typing.ArrayLike) -> float:
    """
    Signed clearance between the rectangle and a circle [m]: the centre's point clearance minus the radius.
    
    Parameters
    ----------
    pose : array_like, shape (3,)
        (x [m], y [m], theta [rad]).
    length, width : float
        L and H [m], > 0.
    circle : Circle or array_like (x, y, radius)
        The disc [m].
    """
def rectangle_point_clearance(pose: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, point: numpy.typing.ArrayLike) -> float:
    """
    Signed clearance between the rectangle and a point [m].
    
    Parameters
    ----------
    pose : array_like, shape (3,)
        Rectangle centre and heading (x [m], y [m], theta [rad]).
    length, width : float
        L along the rectangle's local x and H [m], > 0.
    point : array_like, shape (2,)
        Obstacle point [m].
    
    Returns
    -------
    float
        Distance when outside, -(distance to the nearest edge) inside, 0 on the boundary [m].
    """
def rectangle_polygon_clearance(pose: numpy.typing.ArrayLike, length: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, polygon: ConvexPolygon | numpy.typing.ArrayLike) -> float:
    """
    Signed clearance between the rectangle and a convex polygon [m].
    
    Parameters
    ----------
    pose : array_like, shape (3,)
        (x [m], y [m], theta [rad]).
    length, width : float
        L and H [m], > 0.
    polygon : ConvexPolygon or array_like, shape (K, 2)
        Convex counter-clockwise polygon [m].
    
    Returns
    -------
    float
        Distance when apart, minus the separating-axis penetration depth when overlapping [m].
    """
def registered(kind: str) -> list:
    """
    The registered entries of one C++ extension point, in registration order.
    
    kind : {"obstacle_model", "method", "robot_model", "motion_model", "localizer", "se2_planner"}
    
    Each entry is a dict with name and doc. Obstacle models add builtin (False for a plug-in)
    and parameters (the model_parameters keys it reads); methods (as scenario files and the CLI
    name them) add model (their obstacle model), sections (the `method:` coefficient sections a
    profile for them may give) and replans (True for a method that replans in closed loop).
    Raises ValueError for another kind.
    """
def resample_polyline(polyline: numpy.typing.ArrayLike, count: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
    """
    Points equally spaced by arc length along a polyline.
    
    Parameters
    ----------
    polyline : array_like, shape (N, 2), float64
        N >= 2 finite vertices [m], total length > 0; repeated vertices are fine.
    count : int
        Number of output points, >= 2.
    
    Returns
    -------
    ndarray, shape (count, 2)
        Resampled points [m]; the first and last equal the polyline's ends bit for bit.
    """
def run_batch(scenes: collections.abc.Sequence[Scene], *, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> list[SimulationResult]:
    """
    Simulate many scenes in parallel (std::threads, GIL released), no callback.
    
    Parameters
    ----------
    scenes : list of Scene
    threads : int
        Worker threads, >= 0; 0 uses one per hardware thread. Never more than scenes.
    
    Returns
    -------
    list of SimulationResult
        results[i] equals simulate(scenes[i]) (same hash()), whatever `threads`.
    
    Raises
    ------
    ValueError
        For threads < 0 and for the first invalid scene ("scenes[i]: ..."), before any run starts.
    """
def scenario_with_profile(scenario: ScenarioFile, profile: ProfileFile) -> ScenarioFile:
    """
    A copy of a ScenarioFile with the profile's coefficients and method (the CLI's --profile).
    """
def se2_path_clearance(obstacles: Obstacles, poses: numpy.typing.ArrayLike, system: Se2System = ..., tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.002) -> float:
    """
    Smallest system clearance [m] over poses (N, 3), sampled so no point moves more than tolerance.
    """
def se2_planner_available() -> bool:
    """
    True when hyperspring was built with OMPL.
    """
def se2_settings_for(scene: Scene, base: Se2PlannerSettings = ...) -> Se2PlannerSettings:
    """
    base with bounds = the scene's workspace and points = scene.path_points.
    """
def se2_system_clearance(obstacles: Obstacles, pose: numpy.typing.ArrayLike, system: Se2System = ...) -> float:
    """
    Exact clearance [m] of the rectangle and both discs at pose (the smallest).
    """
def se2_system_for(scene: Scene) -> Se2System:
    """
    The Se2System of a Scene.
    """
def segment_free(grid: OccupancyGrid, a: numpy.typing.ArrayLike, b: numpy.typing.ArrayLike, unknown_is_occupied: bool = True) -> bool:
    """
    True when every cell the segment a -> b [m] passes through (supercover) is in bounds and not blocked.
    """
def sensed_points_along(scene: Scene, object_poses: numpy.typing.ArrayLike, seed: typing.SupportsInt | typing.SupportsIndex, spacing: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
    """
    (M, 2) returns [m] of laser scans of both robots (robot 1 first) at each object pose (N, 3), cast like the simulator's lasers (true obstacles and walls, occlusion, range limit, the scene's laser noise and dropouts drawn from seed), thinned to one per spacing x spacing cell [m] (0: all).
    """
def simulate(scene: Scene, callback: collections.abc.Callable[[SimulationState], typing.Any] | None = None) -> SimulationResult:
    """
    Simulator(scene).run(callback).
    """
def to_obstacles(obstacle_set: ObstacleSet) -> Obstacles:
    """
    Exact geometry of an ObstacleSet (boxes and merged grid cells as polygons), no walls.
    """
def unwrap_angles(angles: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Shifts angles by whole turns so consecutive entries differ by at most pi.
    
    Parameters
    ----------
    angles : array_like, shape (N,), float64
        Finite angles [rad].
    
    Returns
    -------
    ndarray, shape (N,)
        Unwrapped angles [rad]; the first entry is unchanged.
    """
MAX_MAP_PIXELS: int = 100000000
__version__: str = '0.1.0'
