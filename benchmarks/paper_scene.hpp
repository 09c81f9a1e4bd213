// The paper scene (scenarios/paper.yaml) rebuilt in C++ for the benchmark programs
// (bench_simulator, bench_adaptive), so that they need no scenario reader.
#pragma once

#include "hyperspring/sim/scene.hpp"

namespace hyperspring::bench {

/// scenarios/paper.yaml as it was when this benchmark was written: 9 × 9 m workspace without walls, a 45° passage
/// between two pallet stacks (the lower-right one mapped 0.70 m too far away), clutter, an
/// L = 2.0 m, H = 0.4 m object with C = 1.5 m, start (0, 0, 45°), goal (6, 6, 45°).
inline Scene paper_scene() {
  Scene s;
  const double q = kPi / 4;
  s.obstacles.boxes = {{Vector2d(2.0808, 3.9192), 1.2, 1.0, q},
                       {Vector2d(3.4243, 2.5757), 1.2, 1.0, q},
                       {Vector2d(5.6, 1.2), 1.2, 0.8, 0.0},
                       {Vector2d(0.6, 5.8), 0.8, 1.4, 0.0}};
  s.obstacles.circles = {{Vector2d(1.0, 3.0), 0.35}, {Vector2d(6.2, 3.6), 0.3}};
  s.prior_map = s.obstacles;
  s.prior_map.boxes[1].center += Vector2d(0.4950, -0.4950);
  s.workspace.walls = false;
  s.object.length = 2.0;
  s.object.width = 0.4;
  s.object.mass = 10.0;
  s.object.s1 = -0.75;
  s.object.s2 = 0.75;
  s.start = Pose2(0.0, 0.0, q);
  s.goal = Pose2(6.0, 6.0, q);
  s.path_points = 30;
  s.heading_rule = HeadingRule::interpolate;
  s.simulation.timeout = 60.0;
  return s;
}

}  // namespace hyperspring::bench
