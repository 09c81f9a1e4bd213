hyperspring_planner:
  ros__parameters:
    optimizer:
      k: .nan
