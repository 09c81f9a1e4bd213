hyperspring_planner:
  ros__parameters:
    optimizer:
      iterations: 2.5
