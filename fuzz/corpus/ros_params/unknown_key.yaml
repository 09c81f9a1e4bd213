hyperspring_planner:
  ros__parameters:
    optimizer.not_a_field: 1
