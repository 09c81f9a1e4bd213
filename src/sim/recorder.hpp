// Private: what a run leaves behind. One time-series row per control step, the
// events (each sets its summary flag), the replan records, and the summary
// extrema; result() assembles the SimulationResult. SimulationResult::hash() (the
// run's fingerprint) lives in recorder.cpp next to what it hashes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::detail {

/// Memory bound of the time series (docs/reliability.md, "Memory"): at most this many
/// rows (33 doubles, 264 B each: ≤ 264 MB). A run that would record more keeps every
/// other row and then records every 2nd control step (then every 4th, ...): the rows'
/// `t` say which steps they are; events, replans and the summary are never decimated.
inline constexpr std::size_t kMaxSeriesRows = 1'000'000;

class Recorder {
 public:
  /// Reserves room for min(`expected_rows`, `max_rows`) time-series rows (max_rows ≥ 2, even).
  explicit Recorder(std::size_t expected_rows, std::size_t max_rows = kMaxSeriesRows);

  /// Appends one time-series row from the state.
  void record(const SimulationState& state);
  /// Appends an event and sets its flag: object_collided, robot_collided, dropped, timed_out or stopped.
  void add_event(const SimulationEvent& event);
  /// Appends a replan record and counts it (replans, optimizer_wall_time).
  void add_replan(ReplanRecord record);

  /// The summary part of the result (flags, extrema, preplanned path); time series stay in the buffers.
  SimulationResult& summary() { return summary_; }
  const SimulationResult& summary() const { return summary_; }
  /// The summary with the time series filled in (time, wall time and contacts are the caller's).
  SimulationResult result() const;
  std::size_t rows() const { return t_.size(); }
  /// From now on each row also records these mover poses (SimulationResult::movers); the
  /// vector must outlive the recorder and keep its size.
  void record_movers(const std::vector<Pose2>* poses) { movers_src_ = poses; }

 private:
  void localization_series(SimulationResult& r) const;
  void decimate();  ///< keeps the even rows and doubles the stride

 private:
  SimulationResult summary_;
  std::vector<double> t_, obj_true_, obj_bel_, obj_ref_, r1t_, r2t_, r1b_, r2b_;
  std::vector<double> clear_, rclear_, form_, force_, loc_rej_, loc_std_;
  const std::vector<Pose2>* movers_src_ = nullptr;
  std::vector<double> movers_;  // 3M per row
  std::size_t max_rows_, calls_ = 0, stride_ = 1;
};

/// Sets r.outcome and r.outcome_reason from how the run ended (its last ending event, the
/// flags): reached, blocked (`replan_reason`), failed (with why) or running.
void classify_outcome(SimulationResult& r, bool finished, const std::string& replan_reason,
                      const ControllerSettings& controller);

}  // namespace hyperspring::detail
