// Fault injection in the closed loop (docs/reliability.md "Fault injection"):
// faults a scene can schedule (a scenario file's `faults:` list) and the safety
// monitor that reacts to them (`safety:`). With no faults and the monitor off (the
// default) a run is bit-identical to one without this header.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "hyperspring/types.hpp"

namespace hyperspring {

enum class FaultKind {
  laser_blackout,     ///< the robot's laser delivers no scan during [start, start + duration)
  laser_dropout,      ///< the laser loses `fraction` of its beams (returns nothing) during the interval
  wheel_stall,        ///< the robot's drive does not move (speed × 0) during the interval
  wheel_slowdown,     ///< the robot's drive reaches only `fraction` of the commanded speed during the interval
  localization_jump,  ///< at `start` the robot's believed pose jumps by `offset` (a kidnapped robot)
  obstacle_appears,   ///< at `start` a circle of `radius` appears `distance` ahead of the object's front
};

/// Name as in the scenario file ("laser_blackout", ...).
const char* fault_name(FaultKind kind);

struct FaultSpec {
  FaultKind kind = FaultKind::laser_blackout;
  double start = 0.0;  ///< [s], ≥ 0
  /// [s], > 0 (+inf: until the end of the run); interval faults only.
  double duration = std::numeric_limits<double>::infinity();
  int robot = -1;  ///< 0 or 1; −1 both (laser and wheel faults); ignored by obstacle_appears
  /// laser_dropout: fraction of beams lost, in (0, 1]; wheel_slowdown: speed factor, in [0, 1).
  double fraction = 0.9;
  Pose2 offset = Pose2::Zero();  ///< localization_jump: (dx, dy, dθ) added to the believed pose [m, m, rad]
  double distance = 0.5;  ///< obstacle_appears: gap from the object's front to the circle [m], > 0
  double radius = 0.15;   ///< obstacle_appears: circle radius [m], > 0
};

/// When the safety monitor runs: automatic (when the scene lists faults), always, or never.
enum class SafetyMode { automatic, on, off };

/// The safety monitor (docs/reliability.md): checked every control period.
struct SafetySettings {
  /// automatic: on when the scene lists faults, so fault-free runs are unchanged (bit-identical).
  SafetyMode mode = SafetyMode::automatic;
  /// Emergency stop when a sensed return is within the stopping distance v²/(2a) + v·reaction_time
  /// + margin of the object or a robot, ahead of its motion.
  double margin = 0.10;          ///< [m], ≥ 0
  double reaction_time = 0.10;   ///< [s], ≥ 0
  double blind_time = 0.5;       ///< no scan from either laser for longer than this: hold [s], > 0
  double jump_threshold = 0.25;  ///< believed pose moved more than this in one control period: abort [m], > 0
  // A formation error or joint force above 40 % of its drop threshold also holds (fixed).
  double resume_after = 1.0;     ///< hold ends after this long with the reason gone [s], > 0
  double abort_after = 8.0;      ///< a hold longer than this ends the run (aborted) [s], > 0
};

/// One entry of SimulationResult::safety_log: a fault that began or ended, or a reaction.
struct SafetyRecord {
  double time = 0.0;  ///< [s]
  std::string what;   ///< "fault_start", "fault_end", "emergency_stop", "hold", "resumed", "aborted"
  std::string fault;  ///< fault name for fault entries; the reason for reactions
  int robot = -1;     ///< 0, 1 or −1
  std::string detail; ///< human-readable text
};

}  // namespace hyperspring
