hyperspring_planner:
  ros__parameters:
    optimizer.k: 0.5
    optimizer.adaptive.time_budget: 2.0
