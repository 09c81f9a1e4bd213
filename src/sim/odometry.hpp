// Private: the localisation of the two robots. Each robot's believed pose is its
// true pose plus an OdometryDrift error (public class, simulator.hpp) that grows
// with the distance the robot travelled, drawn from the robot's own random
// stream (random_streams.hpp). Both localisation models
// (localizer.hpp: open-loop drift, map correction) own one Odometry; the
// simulator talks to the Localizer only.
#pragma once

#include <array>
#include <cstdint>

#include "hyperspring/sim/simulator.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

class Odometry {
 public:
  /// Streams Stream::drift_robot1/2 of `seed`.
  Odometry(const LocalizationSettings& settings, std::uint64_t seed);
  /// Believed pose of robot i (0 or 1) given its true pose.
  Pose2 believed(int robot, const Pose2& true_pose) const {
    return drift_[static_cast<std::size_t>(robot)].believed(true_pose);
  }
  /// After a control period: robot i travelled distance[i] [m] (≥ 0). Robot 1 draws first.
  void advance(const std::array<double, 2>& distance);
  const Pose2& error(int robot) const { return drift_[static_cast<std::size_t>(robot)].error(); }

 private:
  std::array<OdometryDrift, 2> drift_;
};

}  // namespace hyperspring::detail
