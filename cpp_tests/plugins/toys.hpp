// Toy plug-ins registered from the test tree, each in its own file with one registration line:
// what a user adding an obstacle model or a robot model writes (docs/architecture.md,
// "Extending"). Their counters let the tests see that a run went through them.
#pragma once

#include <atomic>

namespace toys {

/// Robot model "toy_omni" (toy_robot_model.cpp): the omni disc, counting its physics steps.
extern std::atomic<long> toy_robot_steps;
/// Obstacle model "toy_shift" (toy_obstacle_model.cpp): pushes robot 1 by +y `gain` [m] per
/// update (model_parameters "gain", default 0.01), counting its pushes.
extern std::atomic<long> toy_obstacle_pushes;

}  // namespace toys
