"""The closed-loop simulator and its scene model: the scene and its settings, the simulator, its
results and events, fault injection and the feasibility oracle (C++ ``hyperspring/sim``)."""
from ._core import (BoxObstacle, ControllerSettings, DifferentialDriveSpec, EventKind, FaultKind, FaultSpec,
                    GlobalReplanSettings,
                    FeasibilityResult, FormationControl, LaserScan, LaserSettings, LatencyModel,
                    LocalizationSettings, MoverKind, MoverSpec, MoverTrackingSettings, ObjectSpec, ObstacleSet,
                    OdometryDrift, PreplannedPath,
                    ReplanRecord, RobotSpec, SafetyMode, SafetyRecord, SafetySettings, Scene, SeparationSettings,
                    SimulationEvent, SimulationResult,
                    SimulationSettings, SimulationState, Simulator, Workspace, add_walls, boundary_points,
                    feasibility_settings, feasibility_witness, run_batch, se2_settings_for, se2_system_for,
                    sensed_points_along, simulate)

__all__ = ["BoxObstacle", "ControllerSettings", "DifferentialDriveSpec", "EventKind", "FaultKind", "FaultSpec",
           "GlobalReplanSettings",
           "FeasibilityResult", "FormationControl", "LaserScan", "LaserSettings", "LatencyModel",
           "LocalizationSettings", "MoverKind", "MoverSpec", "MoverTrackingSettings", "ObjectSpec", "ObstacleSet",
           "OdometryDrift",
           "PreplannedPath", "ReplanRecord", "RobotSpec", "SafetyMode", "SafetyRecord", "SafetySettings", "Scene",
           "SeparationSettings", "SimulationEvent", "SimulationResult",
           "SimulationSettings", "SimulationState", "Simulator", "Workspace", "add_walls", "boundary_points",
           "feasibility_settings", "feasibility_witness", "run_batch", "se2_settings_for", "se2_system_for",
           "sensed_points_along", "simulate"]
