// The declared fields of a run's result (common/fields.hpp): the bindings' read-only
// properties and what hyperspring.runs saves and loads both come from these lists, so a
// field added here is bound and saved without another edit.
#pragma once

#include "common/fields.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::fields {

template <>
struct EnumNames<EventKind> {
  static constexpr const char* name = "EventKind";
  static constexpr const char* doc = "What happened at a SimulationEvent.";
  static constexpr std::array<EnumEntry<EventKind>, 18> entries{{
      {EventKind::object_collision, "object_collision", "object clearance fell to <= 0"},
      {EventKind::robot_collision, "robot_collision", "a robot's clearance fell to <= 0"},
      {EventKind::dropped, "dropped", "formation error or joint force past its threshold"},
      {EventKind::goal_reached, "goal_reached", "the robots believe the object is at the goal"},
      {EventKind::timeout, "timeout", "simulated time ran out"},
      {EventKind::stopped, "stopped", "request_stop() or stop_on_collision"},
      {EventKind::emergency_stop, "emergency_stop", "the safety monitor stopped the robots (see safety_log)"},
      {EventKind::aborted, "aborted", "the safety monitor ended the run, object held (see safety_log)"},
      {EventKind::uncertified_slowdown, "uncertified_slowdown",
       "adaptive: a replan certified nothing; the robots follow the best path slowly"},
      {EventKind::uncertified_stop, "uncertified_stop",
       "adaptive: stopped short of the uncertified path's first unclear pose, waiting for a replan"},
      {EventKind::global_replan, "global_replan",
       "a global SE(2) replan on the sensed occupancy gave a new path (value: its length [m])"},
      {EventKind::blocked, "blocked", "the run ends: no certified way on in what was sensed (see outcome_reason)"},
      {EventKind::gave_up, "gave_up", "the run ends: global replanning could not get on (see outcome_reason)"},
      {EventKind::mover_hit, "mover_hit", "the robots or the object moved into a mover (value: approach speed [m/s])"},
      {EventKind::mover_walk_in, "mover_walk_in", "a mover walked into the formation, which stood or moved away"},
      {EventKind::protective_stop, "protective_stop", "a mover inside the protective field stopped the robots"},
      {EventKind::separation_resumed, "separation_resumed", "the protective field was clear long enough: on again"},
      {EventKind::guard_stop, "guard_stop",
       "the newest scans put the followed path in contact during a correction: the robots stop short of it"},
  }};
};

template <>
struct Declared<SimulationEvent> {
  static constexpr const char* name = "SimulationEvent";
  static auto fields() {
    using E = SimulationEvent;
    return std::make_tuple(field("time", &E::time, "s", any, "when"), field("kind", &E::kind, "", any, "what happened"),
                           field("position", &E::position, "m", any, "(2,) witness point or object centre"),
                           field("robot", &E::robot, "", any, "0 or 1 for robot events, else -1"),
                           field("value", &E::value, "", any,
                                 "clearance [m], formation error [m] or force [N] that triggered it"));
  }
};

template <>
struct Declared<ReplanRecord> {
  static constexpr const char* name = "ReplanRecord";
  static auto fields() {
    using R = ReplanRecord;
    return std::make_tuple(
        field("time", &R::time, "s", any, "when"), field("P", &R::P, "m", any, "(M, 2) robot 1's pathway points"),
        field("Q", &R::Q, "m", any, "(M, 2) robot 2's pathway points"),
        field("theta", &R::theta, "rad", any, "(M,) headings"),
        field("obstacle_points", &R::obstacle_points, "", any, "scan points given to the optimiser"),
        field("active_points", &R::active_points, "", any, "points with a push on the final path"),
        field("wall_time", &R::wall_time, "s", any, "optimiser wall time"),
        field("uncertified", &R::uncertified, "", any, "adaptive: nothing certified; followed slowly up to stop_parameter"),
        field("unclear_parameter", &R::unclear_parameter, "points", any,
              "path parameter where the clearance vs the scan is first <= 0 (inf: nowhere)"),
        field("stop_parameter", &R::stop_parameter, "points", any, "path parameter the carrot stops at (inf: no stop)"),
        field("global_plan", &R::global_plan, "", any, "this replan planned the remaining way globally in SE(2)"),
        field("cost", &R::cost, "s", any, "simulated time the correction was charged (controller.latency)"),
        field("applied_time", &R::applied_time, "s", any, "when its path took over from the previous one"),
        field("work", &R::work, "", any, "sum of sweeps x poses x obstacle points over its optimiser calls"),
        field("attempts", &R::attempts, "", any, "optimiser attempts (adaptive)"),
        field("planner_iterations", &R::planner_iterations, "", any, "SE(2) planner iterations of its global replans"));
  }
};

template <>
struct Declared<PreplannedPath> {
  static constexpr const char* name = "PreplannedPath";
  static auto fields() {
    using P = PreplannedPath;
    return std::make_tuple(field("object_poses", &P::object_poses, "m, rad", any, "(N, 3) object centre and heading"),
                           field("P", &P::P, "m", any, "(N, 2) robot 1's pathway points"),
                           field("Q", &P::Q, "m", any, "(N, 2) robot 2's pathway points"),
                           field("theta", &P::theta, "rad", any, "(N,) headings"));
  }
};

template <>
struct Declared<SafetyRecord> {
  static constexpr const char* name = "SafetyRecord";
  static auto fields() {
    using S = SafetyRecord;
    return std::make_tuple(field("time", &S::time, "s", any, "when"),
                           field("what", &S::what, "", any, "fault_start, fault_end, emergency_stop, resumed or aborted"),
                           field("fault", &S::fault, "", any, "the fault's name, or the reason of a reaction"),
                           field("robot", &S::robot, "", any, "0, 1 or -1"), field("detail", &S::detail, "", any, "text"));
  }
};

template <>
struct Declared<SimulationResult> {
  static constexpr const char* name = "SimulationResult";
  static auto series() {
    using R = SimulationResult;
    return std::make_tuple(
        field("t", &R::t, "s", any, "(T,) time of each control step"),
        field("object_true", &R::object_true, "m, rad", any, "(T, 3) object pose in the physics world"),
        field("object_believed", &R::object_believed, "m, rad", any, "(T, 3) object pose the robots believe"),
        field("object_reference", &R::object_reference, "m, rad", any, "(T, 3) the carrot"),
        field("robot1_true", &R::robot1_true, "m, rad", any, "(T, 3)"),
        field("robot2_true", &R::robot2_true, "m, rad", any, "(T, 3)"),
        field("robot1_believed", &R::robot1_believed, "m, rad", any, "(T, 3)"),
        field("robot2_believed", &R::robot2_believed, "m, rad", any, "(T, 3)"),
        field("clearance", &R::clearance, "m", any, "(T,) smallest exact object clearance in each period"),
        field("robot_clearance", &R::robot_clearance, "m", any, "(T,) smallest exact robot clearance in each period"),
        field("formation_error", &R::formation_error, "m", any, "(T,) largest | |r1 - r2| - C | in each period"),
        field("joint_force", &R::joint_force, "N", any, "(T,) largest support-joint reaction force in each period"));
  }
  static auto summary() {
    using R = SimulationResult;
    return std::make_tuple(
        field("reached_goal", &R::reached_goal, "", any, "the true object pose ended within the goal tolerances"),
        field("collided", &R::collided, "", any, "any exact clearance <= 0 (object or robot)"),
        field("object_collided", &R::object_collided, "", any, "the object's clearance fell to <= 0"),
        field("robot_collided", &R::robot_collided, "", any, "a robot's clearance fell to <= 0"),
        field("dropped", &R::dropped, "", any, "formation error or joint force past its threshold"),
        field("timed_out", &R::timed_out, "", any, "simulated time ran out"),
        field("stopped", &R::stopped, "", any, "request_stop() or stop_on_collision"),
        field("aborted", &R::aborted, "", any, "the safety monitor ended the run with the object held"),
        field("time", &R::time, "s", any, "simulated duration"),
        field("path_length", &R::path_length, "m", any, "length travelled by the object's centre"),
        field("min_clearance", &R::min_clearance, "m", any, "smallest exact object clearance of the run"),
        field("min_robot_clearance", &R::min_robot_clearance, "m", any, "smallest exact robot clearance of the run"),
        field("max_formation_error", &R::max_formation_error, "m", any, "largest formation error of the run"),
        field("max_joint_force", &R::max_joint_force, "N", any, "largest joint reaction force of the run"),
        field("goal_position_error", &R::goal_position_error, "m", any, "|true centre - goal| at the end"),
        field("goal_heading_error", &R::goal_heading_error, "rad", any, "|true heading - goal heading| at the end"),
        field("preplanned_clearance_prior", &R::preplanned_clearance_prior, "m", any,
              "certified clearance of the preplanned path, prior map"),
        field("preplanned_clearance_true", &R::preplanned_clearance_true, "m", any,
              "certified clearance of the preplanned path, truth"),
        field("replans", &R::replans, "", any, "path corrections made"),
        field("uncertified_replans", &R::uncertified_replans, "", any, "adaptive: replans that certified nothing"),
        field("uncertified_stops", &R::uncertified_stops, "", any, "adaptive: uncertified_stop events"),
        field("object_robot_contacts", &R::object_robot_contacts, "", any, "Box2D contacts object-robots (filtered: 0)"),
        field("wall_time", &R::wall_time, "s", any, "wall time of the run"),
        field("optimizer_wall_time", &R::optimizer_wall_time, "s", any, "optimiser wall time over all replans"),
        field("real_time_factor", &R::real_time_factor, "", any, "simulated time / wall time"),
        field("outcome", &R::outcome, "", any, "'reached', 'blocked', 'failed' or 'running'"),
        field("outcome_reason", &R::outcome_reason, "", any, "why it was blocked or failed ('' when reached)"),
        field("global_replans", &R::global_replans, "", any, "global SE(2) replans that gave a new path"),
        field("global_replan_wall_time", &R::global_replan_wall_time, "s", any, "wall time of every global SE(2) plan"),
        field("mover_hits", &R::mover_hits, "", any, "contacts with movers the robots or the object caused"),
        field("mover_walk_ins", &R::mover_walk_ins, "", any, "contacts movers caused by walking into the formation"),
        field("protective_stops", &R::protective_stops, "", any, "protective stops for a mover"),
        field("gave_way", &R::gave_way, "", any, "times the carry slowed or stopped for a mover, from full speed"),
        field("time_stopped", &R::time_stopped, "s", any, "time in a protective stop"),
        field("min_mover_distance", &R::min_mover_distance, "m", any, "smallest mover distance to object or robots"),
        field("min_person_distance", &R::min_person_distance, "m", any, "the same, people only"),
        field("time_to_goal", &R::time_to_goal, "s", any, "when the goal was reached (inf: never)"),
        field("mover_tracks", &R::mover_tracks, "", any, "tracks the mover tracker saw move"),
        field("tracker_replans", &R::tracker_replans, "", any, "replans a new or approaching mover track asked for"),
        field("movers", &R::movers, "m, rad", any, "(T*M, 3) movers' true poses; row t*M + j is mover j"));
  }
  static auto localization() {
    using R = SimulationResult;
    return std::make_tuple(
        field("localization_error", &R::localization_error, "m", any, "(T, 2) |believed - true| position of robots 1, 2"),
        field("object_localization_error", &R::object_localization_error, "m, rad", any,
              "(T, 2) |believed - true| object centre and heading"),
        field("localization_rejections", &R::localization_rejections, "", any,
              "(T,) map registrations rejected in each period"),
        field("final_believed_position_error", &R::final_believed_position_error, "m", any,
              "|believed centre - goal| at the end"),
        field("final_believed_heading_error", &R::final_believed_heading_error, "rad", any,
              "|believed heading - goal heading| at the end"),
        field("final_localization_error", &R::final_localization_error, "m", any,
              "|believed - true| object centre at the end"),
        field("final_localization_heading_error", &R::final_localization_heading_error, "rad", any,
              "|believed - true| object heading at the end"),
        field("max_localization_error", &R::max_localization_error, "m", any, "largest robot position error"),
        field("localization_corrections", &R::localization_corrections, "", any, "map registrations accepted"),
        field("localization_partial", &R::localization_partial, "", any, "accepted with a direction unobserved"),
        field("localization_rejected_few_points", &R::localization_rejected_few_points, "", any,
              "rejected: too few matched returns"),
        field("localization_rejected_map_mismatch", &R::localization_rejected_map_mismatch, "", any,
              "rejected: the map disagrees with the scan"),
        field("localization_rejected_degenerate", &R::localization_rejected_degenerate, "", any,
              "rejected: no direction observable"),
        field("localization_gated", &R::localization_gated, "", any, "ekf: registration directions rejected by the gate"),
        field("localization_unobserved", &R::localization_unobserved, "", any,
              "ekf: registration directions left to the odometry"),
        field("localization_laser_odometry", &R::localization_laser_odometry, "", any, "ekf: scan-to-keyframe motions fused"),
        field("localization_std", &R::localization_std, "m, rad", any,
              "(T, 6) believed sigma x, y [m], theta [rad] of robot 1, then robot 2"),
        field("final_localization_covariance", &R::final_localization_covariance, "m, rad", any,
              "(6, 3) robot 1's 3x3 pose covariance (x, y, theta), then robot 2's"),
        field("localization_model", &R::localization_model, "", any, "open_loop_drift, map_correction or ekf (what ran)"),
        field("relative_formation", &R::relative_formation, "", any, "robot 2 formed from relative geometry"));
  }
  static auto fields() {
    using R = SimulationResult;
    return std::tuple_cat(series(), std::make_tuple(
        field("preplanned", &R::preplanned, "", any, "the preplanned path"),
        field("replans_log", &R::replans_log, "", any, "one ReplanRecord per replan, in order"),
        field("events", &R::events, "", any, "SimulationEvents, in order"),
        field("safety_log", &R::safety_log, "", any, "SafetyRecords: faults and the monitor's reactions")),
        summary(), localization());
  }
};

}  // namespace hyperspring::fields
