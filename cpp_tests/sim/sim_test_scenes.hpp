// Scenes shared by the simulator tests (test_scene, test_laser, test_simulator).
// All dimensions in metres; see docs/simulator.md ("Test scenes") for why each was chosen.
#pragma once

#include "hyperspring/sim/scene.hpp"

namespace hyperspring::testing {

/// Open 12 × 6 m field, no walls, no obstacles; the object goes 3 m along +x.
inline Scene open_scene() {
  Scene s;
  s.workspace.lower = Vector2d(-3.0, -3.0);
  s.workspace.upper = Vector2d(9.0, 3.0);
  s.workspace.walls = false;
  s.start = Pose2(0.0, 0.0, 0.0);
  s.goal = Pose2(3.0, 0.0, 0.0);
  s.optimizer.model = ObstacleModel::none;
  s.laser.beams = 360;
  s.laser.angle_increment = kTwoPi / 360.0;
  s.simulation.timeout = 30.0;
  return s;
}

/// A wall across x ∈ [3.0, 3.3] with a doorway of `door_width` centred at
/// `door_truth` (the truth) and at `door_prior` (the prior map). The preplanned
/// path is the prior map's straight line y = door_prior from (0, door_prior) to (6, door_prior).
inline Scene doorway_scene(double door_truth, double door_prior, double door_width = 1.0) {
  Scene s;
  s.workspace.lower = Vector2d(-1.5, -3.0);
  s.workspace.upper = Vector2d(7.5, 3.0);
  s.workspace.walls = true;
  const auto wall = [&](ObstacleSet& set, double centre) {
    const double lo = centre - door_width / 2.0, hi = centre + door_width / 2.0;
    const double bottom = s.workspace.lower.y(), top = s.workspace.upper.y();
    set.boxes.push_back(BoxObstacle{Vector2d(3.15, (bottom + lo) / 2.0), 0.3, lo - bottom, 0.0});
    set.boxes.push_back(BoxObstacle{Vector2d(3.15, (hi + top) / 2.0), 0.3, top - hi, 0.0});
  };
  wall(s.obstacles, door_truth);
  wall(s.prior_map, door_prior);
  s.start = Pose2(0.0, door_prior, 0.0);
  s.goal = Pose2(6.0, door_prior, 0.0);
  s.simulation.timeout = 60.0;
  return s;
}

}  // namespace hyperspring::testing
