// Small helpers shared by the simulator-part tests (test_clearance_monitor, test_laser_sensor,
// test_simulator): axis-aligned polygon obstacles and event counts.
#pragma once

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::testing {

/// The axis-aligned rectangle [x0, x1] × [y0, y1] as a counter-clockwise polygon [m].
inline ConvexPolygon axis_box(double x0, double y0, double x1, double y1) {
  ConvexPolygon p;
  p.vertices.resize(4, 2);
  p.vertices << x0, y0, x1, y0, x1, y1, x0, y1;
  return p;
}

/// How many of the run's events are of `kind`.
inline int count_events(const SimulationResult& r, EventKind kind) {
  int n = 0;
  for (const SimulationEvent& e : r.events) n += e.kind == kind ? 1 : 0;
  return n;
}

}  // namespace hyperspring::testing
