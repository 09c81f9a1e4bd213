// Scenes shared by the simulator tests (test_scene, test_laser, test_simulator). The doorway is
// scenarios/doorway.yaml (the one doorway), read with hyperspring::io.
// All dimensions in metres; see docs/simulator.md ("Test scenes") for why each was chosen.
#pragma once

#include <string>

#include "hyperspring/io/scenario.hpp"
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

/// The one doorway: scenarios/doorway.yaml as hyperspring::io loads it (a wall at x = 3 m,
/// 0.2 m thick, across the workspace y in [-1, 5]; a 1.0 m door at y in [1.9, 2.9]; the
/// prior map puts it 0.40 m lower, on the straight preplanned path y = 2 m), hyperelliptic.
inline Scene doorway_scene() {
  return io::load_scenario(std::string(HYPERSPRING_SCENARIO_DIR) + "/doorway.yaml").build_scene("hyperelliptic");
}

/// The file's wall with its door re-cut: `door_width` wide, centred `door_truth` above the path
/// (the truth) and `door_prior` above it (the prior map). (0.4, 0.0, 1.0) is the file's scene itself.
inline Scene doorway_scene(double door_truth, double door_prior, double door_width = 1.0) {
  Scene s = doorway_scene();
  if (door_truth == 0.4 && door_prior == 0.0 && door_width == 1.0) return s;
  const double x = s.obstacles.boxes[0].center.x(), t = s.obstacles.boxes[0].size_x;
  const double bottom = s.workspace.lower.y(), top = s.workspace.upper.y(), path = s.start.y();
  const auto cut = [&](ObstacleSet& set, double centre) {
    const double lo = path + centre - door_width / 2.0, hi = path + centre + door_width / 2.0;
    set.boxes = {BoxObstacle{Vector2d(x, (bottom + lo) / 2.0), t, lo - bottom, 0.0},
                 BoxObstacle{Vector2d(x, (hi + top) / 2.0), t, top - hi, 0.0}};
  };
  cut(s.obstacles, door_truth);
  cut(s.prior_map, door_prior);
  s.validate();
  return s;
}

}  // namespace hyperspring::testing
