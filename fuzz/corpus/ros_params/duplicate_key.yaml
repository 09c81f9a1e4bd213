hyperspring_planner:
  ros__parameters:
    optimizer.k: 0.5
    optimizer.k: 0.7
