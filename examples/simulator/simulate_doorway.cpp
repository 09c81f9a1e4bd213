// The closed loop on the doorway scenario with the simulator component
// (hyperspring::simulator, find_package(hyperspring COMPONENTS simulator)): Box2D
// physics, 360° lasers, replanning with the hyperelliptic method, path tracking.
//
// Usage: example_simulate_doorway [scenario.yaml]   (default: the repository's scenarios/doorway.yaml)
// Exit 0 when the object reaches the goal without a collision or a drop (as the scenario
// expects for this method), 1 otherwise, 2 on a bad scenario file.
#include <cstdio>

#include "hyperspring/hyperspring.hpp"

#ifndef HYPERSPRING_EXAMPLE_SCENARIO
#define HYPERSPRING_EXAMPLE_SCENARIO "scenarios/doorway.yaml"
#endif

using namespace hyperspring;

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : HYPERSPRING_EXAMPLE_SCENARIO;
  Scene scene;
  try {
    scene = io::load_scenario(path).build_scene("hyperelliptic");
  } catch (const io::ScenarioError& e) {
    std::fprintf(stderr, "example_simulate_doorway: %s\n", e.what());
    return 2;
  }
  const SimulationResult r = simulate(scene);
  std::printf("%s: reached goal %s, collided %s, min clearance %+.3f m, %.1f s simulated in %.3f s wall\n", path,
              r.reached_goal ? "yes" : "no", r.collided ? "yes" : "no", r.min_clearance, r.time, r.wall_time);
  return r.reached_goal && !r.collided && !r.dropped ? 0 : 1;
}
