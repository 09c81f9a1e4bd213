// The declared fields of the movers and of speed and separation monitoring
// (common/fields.hpp). Ranges are the ones Scene::validate checks (sim/mover_validation.cpp).
#pragma once

#include "common/fields.hpp"
#include "hyperspring/sim/movers.hpp"

namespace hyperspring::fields {

template <>
struct EnumNames<MoverKind> {
  static constexpr const char* name = "MoverKind";
  static constexpr const char* doc = "What a mover is (docs/movers.md).";
  static constexpr std::array<EnumEntry<MoverKind>, 3> entries{{
      {MoverKind::person, "person", "a disc of `radius`"},
      {MoverKind::cart, "cart", "a box `length` x `width` along its heading"},
      {MoverKind::forklift, "forklift", "a box `length` x `width` along its heading"},
  }};
};

template <>
struct Declared<MoverSpec> {
  static constexpr const char* name = "MoverSpec";
  static auto fields() {
    using M = MoverSpec;
    return std::make_tuple(
        field("kind", &M::kind, "", any, "person, cart or forklift"),
        field("model", &M::model, "", any, "motion model: waypoints, constant_velocity or social_force"),
        field("start", &M::start, "m", any, "(2,) position at t = 0"),
        field("heading", &M::heading, "rad", any, "initial heading").as_angle(),
        field("radius", &M::radius, "m", positive, "person: disc radius"),
        field("length", &M::length, "m", positive, "cart, forklift: box length along the heading"),
        field("width", &M::width, "m", positive, "cart, forklift: box width"),
        field("speed", &M::speed, "m/s", closed(0, 10), "walking or driving speed"),
        field("start_time", &M::start_time, "s", non_negative, "stands at start until then"),
        field("waypoints", &M::waypoints, "m", any, "(K, 2) points visited after start (waypoints, social_force)"),
        field("loop", &M::loop, "", any, "after the last waypoint back to start and round again"),
        field("turn_interval", &M::turn_interval, "s", positive, "constant_velocity: a random turn every this long"),
        field("turn_std", &M::turn_std, "rad", non_negative, "constant_velocity: std of each turn").as_angle(),
        field("relaxation_time", &M::relaxation_time, "s", positive, "social_force: tau"),
        field("repulsion", &M::repulsion, "m/s^2", non_negative, "social_force: A, repulsion of the formation"),
        field("repulsion_range", &M::repulsion_range, "m", positive, "social_force: B, its decay length"));
  }
};

template <>
struct Declared<SeparationSettings> {
  static constexpr const char* name = "SeparationSettings";
  static auto fields() {
    using S = SeparationSettings;
    return std::make_tuple(
        field("enabled", &S::enabled, "", any, "monitor when the scene has movers"),
        field("warning_distance", &S::warning_distance, "m", positive, "speed scales down below this")
            .with_rule("> protective_distance"),
        field("protective_distance", &S::protective_distance, "m", positive, "protective stop at or below this"),
        field("resume_margin", &S::resume_margin, "m", non_negative, "resume beyond protective_distance + this"),
        field("resume_after", &S::resume_after, "s", non_negative, "... for this long"),
        field("min_speed_fraction", &S::min_speed_fraction, "", closed(0, 1),
              "smallest speed scale outside the protective field"));
  }
};

template <>
struct Declared<MoverTrackingSettings> {
  static constexpr const char* name = "MoverTrackingSettings";
  static auto fields() {
    using T = MoverTrackingSettings;
    return std::make_tuple(
        field("enabled", &T::enabled, "", any, "track when the scene has movers and the method corrects the path"),
        field("rate", &T::rate, "Hz", positive, "tracker scans per second (the replans' scans count too)"),
        field("map_tolerance", &T::map_tolerance, "m", positive, "a return this close to the prior map is explained"),
        field("cluster_distance", &T::cluster_distance, "m", positive, "returns closer than this are one cluster"),
        field("min_points", &T::min_points, "", at_least(1), "a cluster has at least this many returns"),
        field("max_extent", &T::max_extent, "m", positive, "wider clusters are structure, not movers"),
        field("gate", &T::gate, "", positive, "association gate: Mahalanobis distance cluster to track"),
        field("confirm_hits", &T::confirm_hits, "", at_least(1), "a track is born after this many associated scans"),
        field("drop_misses", &T::drop_misses, "", at_least(1), "dropped after this many scans in a row without one"),
        field("acceleration_std", &T::acceleration_std, "m/s^2", positive, "the filter's white-noise acceleration"),
        field("measurement_std", &T::measurement_std, "m", positive, "a cluster centre's error"),
        field("initial_speed_std", &T::initial_speed_std, "m/s", positive, "a new track's velocity uncertainty"),
        field("min_travel", &T::min_travel, "m", positive, "a track is a mover once it moved this far"),
        field("horizon", &T::horizon, "s", non_negative, "predictions reach this far ahead of the replan"),
        field("inflation_sigmas", &T::inflation_sigmas, "", non_negative,
              "a predicted disc grows by this many position std"),
        field("max_inflation", &T::max_inflation, "m", non_negative, "... by at most this much"),
        field("approach_time", &T::approach_time, "s", non_negative, "replan when a time to closest approach is below"),
        field("approach_distance", &T::approach_distance, "m", non_negative,
              "... and that approach nearer than this to the object's centre"),
        field("retrigger_interval", &T::retrigger_interval, "s", non_negative,
              "no triggered replan sooner than this after the last"));
  }
};

}  // namespace hyperspring::fields
