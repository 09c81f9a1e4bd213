// The declared fields of the fault schedule and the safety monitor (common/fields.hpp).
// Ranges are the ones Scene::validate checks (sim/fault_validation.cpp).
#pragma once

#include "common/fields.hpp"
#include "hyperspring/sim/faults.hpp"

namespace hyperspring::fields {

template <>
struct EnumNames<FaultKind> {
  static constexpr const char* name = "FaultKind";
  static constexpr const char* doc = "A fault the closed loop can inject (docs/reliability.md).";
  static constexpr std::array<EnumEntry<FaultKind>, 6> entries{{
      {FaultKind::laser_blackout, "laser_blackout", "no scan during the interval"},
      {FaultKind::laser_dropout, "laser_dropout", "`fraction` of the beams return nothing"},
      {FaultKind::wheel_stall, "wheel_stall", "the drive does not move"},
      {FaultKind::wheel_slowdown, "wheel_slowdown", "the drive reaches `fraction` of the command"},
      {FaultKind::localization_jump, "localization_jump", "believed pose jumps by `offset`"},
      {FaultKind::obstacle_appears, "obstacle_appears", "a circle appears ahead of the object"},
  }};
};

template <>
struct EnumNames<SafetyMode> {
  static constexpr const char* name = "SafetyMode";
  static constexpr const char* doc = "When the safety monitor runs.";
  static constexpr std::array<EnumEntry<SafetyMode>, 3> entries{{
      {SafetyMode::automatic, "automatic", "when the scene lists faults"},
      {SafetyMode::on, "on", "always"},
      {SafetyMode::off, "off", "never"},
  }};
};

template <>
struct Declared<FaultSpec> {
  static constexpr const char* name = "FaultSpec";
  static auto fields() {
    using F = FaultSpec;
    return std::make_tuple(
        field("kind", &F::kind, "", any, "the fault"), field("start", &F::start, "s", non_negative, "when it begins"),
        field("duration", &F::duration, "s", positive, "interval faults: how long (inf: to the end)"),
        field("robot", &F::robot, "", closed(-1, 1), "0, 1, or -1 for both (a file says 1, 2 or both)"),
        field("fraction", &F::fraction, "", closed(0, 1), "dropout: beams lost, (0, 1]; slowdown: speed factor, [0, 1)"),
        field("offset", &F::offset, "m, m, rad", any, "(3,) localization_jump (dx, dy, dtheta)"),
        field("distance", &F::distance, "m", positive, "obstacle_appears: gap ahead of the object's front"),
        field("radius", &F::radius, "m", positive, "obstacle_appears: circle radius"));
  }
};

template <>
struct Declared<SafetySettings> {
  static constexpr const char* name = "SafetySettings";
  static auto fields() {
    using S = SafetySettings;
    return std::make_tuple(
        field("mode", &S::mode, "", any, "when the monitor runs"),
        field("margin", &S::margin, "m", non_negative, "added to the stopping distance"),
        field("reaction_time", &S::reaction_time, "s", non_negative, "reaction time in the stopping distance"),
        field("blind_time", &S::blind_time, "s", positive, "no scan for longer: hold"),
        field("jump_threshold", &S::jump_threshold, "m", positive, "believed move per period that aborts"),
        field("resume_after", &S::resume_after, "s", positive, "a hold ends this long after its reason is gone"),
        field("abort_after", &S::abort_after, "s", positive, "total hold that aborts the run"));
  }
};

}  // namespace hyperspring::fields
