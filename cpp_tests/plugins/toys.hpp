// Toy plug-ins registered from the test tree, each in its own file with one registration line:
// what a user adding an obstacle model, a robot model or a localiser writes (docs/architecture.md,
// "Extending"). Their counters let the tests see that a run went through them.
#pragma once

#include <atomic>

namespace toys {

/// Robot model "toy_omni" (toy_robot_model.cpp): the omni disc, counting its physics steps.
extern std::atomic<long> toy_robot_steps;
/// Obstacle model "toy_shift" (toy_obstacle_model.cpp): pushes robot 1 by +y `gain` [m] per
/// update (model_parameters "gain", default 0.01), counting its pushes.
extern std::atomic<long> toy_obstacle_pushes;
/// Localiser "toy_counting" (toy_localizer.cpp): open-loop drift, counting its odometry updates.
extern std::atomic<long> toy_localizer_advances;
/// SE(2) planner "toy_rrt" (ompl/toy_se2_planner.cpp, with OMPL only): plain RRT, counting how often it is made.
extern std::atomic<long> toy_se2_planners_made;

}  // namespace toys
