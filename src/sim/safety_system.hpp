// Private: fault injection and the safety monitor of the closed loop
// (include/hyperspring/sim/faults.hpp, docs/reliability.md "Fault injection").
// The simulator calls it at fixed points of a control step:
//   begin_step   faults that start or end now (log), an obstacle that appears, a pose jump
//   filter_scan  laser blackout / dropout on every scan the loop takes
//   apply_wheels wheel stall / slowdown after the robot model set its velocities
//   check        the monitor: emergency stop (hold), resume, abort
// Inactive (no faults, monitor off) it is never consulted, so such runs are unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hyperspring/sim/faults.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/sim/laser_scan.hpp"

namespace hyperspring::detail {

class Box2dWorld;
class ClearanceMonitor;
class LaserSensor;

/// What the monitor decided for the next control period.
enum class SafetyAction { go, hold, abort };

class SafetySystem {
 public:
  SafetySystem(const Scene& scene, double dt);
  /// Faults listed or the monitor on: the simulator consults this object.
  bool active() const { return active_; }
  /// The monitor runs (SafetySettings::mode; automatic: when faults are listed).
  bool monitoring() const { return monitoring_; }

  /// Faults starting or ending at `time` are logged; obstacle_appears adds its circle to the
  /// world and the clearance monitor; localization_jump adds its offset to jump().
  void begin_step(double time, const Pose2& object, Box2dWorld& world, ClearanceMonitor& monitor);
  /// Blackout: every beam returns nothing and false is returned (no scan delivered);
  /// dropout: `fraction` of the beams return nothing (a hash of seed, robot, time, beam).
  bool filter_scan(LaserScan& scan) const;
  /// Scales the commanded velocities of a stalled (× 0) or slowed (× fraction) drive; the
  /// robot model then ramps to them within its acceleration limit, as a failing motor would.
  void apply_wheels(double time, std::array<Vector2d, 2>* velocity) const;
  /// Offset added to robot i's believed pose by the localization jumps so far.
  const Pose2& jump(int robot) const { return jump_[static_cast<std::size_t>(robot)]; }

  /// The monitor, once per control period after the physics: `believed` object and robots,
  /// `carrot` the reference pose ahead, `load` the period's largest formation error and joint force as
  /// a fraction of their drop thresholds.
  SafetyAction check(double time, const Box2dWorld& world, const LaserSensor& laser,
                     const std::array<Pose2, 2>& robots_true, const std::array<Pose2, 2>& believed,
                     const Pose2& object_believed, const Pose2& carrot, double load);
  bool holding() const { return holding_; }
  const std::vector<SafetyRecord>& log() const { return log_; }
  /// Why the run was aborted ("" if not).
  const std::string& abort_reason() const { return abort_reason_; }

 private:
  bool in_interval(const FaultSpec& f, double time) const;
  bool applies(const FaultSpec& f, int robot) const { return f.robot < 0 || f.robot == robot; }
  void note(double time, const std::string& what, const std::string& fault, int robot, const std::string& detail);
  /// Distance ahead along `direction` to the first return inside the swept footprint, or +inf.
  double intrusion(const std::vector<Vector2d>& points, const Pose2& object, const std::array<Pose2, 2>& robots,
                   const Vector2d& direction, double reach) const;
  std::string hazard(double time, const Box2dWorld& world, const LaserSensor& laser,
                     const std::array<Pose2, 2>& robots_true, const std::array<Pose2, 2>& believed,
                     const Pose2& object_believed, const Pose2& carrot, double load);

  Scene scene_;
  SafetySettings safety_;
  double dt_;
  bool monitoring_ = false, active_ = false;
  std::vector<char> started_, ended_;
  std::array<Pose2, 2> jump_{{Pose2::Zero(), Pose2::Zero()}};
  std::array<Pose2, 2> last_believed_{{Pose2::Zero(), Pose2::Zero()}};
  Pose2 last_object_ = Pose2::Zero();
  bool have_last_ = false;
  double last_scan_time_ = 0.0;
  mutable std::mt19937_64 rng_;
  bool holding_ = false;
  double hold_since_ = 0.0, clear_since_ = -1.0, held_total_ = 0.0;
  std::string hold_reason_, abort_reason_;
  std::vector<SafetyRecord> log_;
};

}  // namespace hyperspring::detail
