hyperspring_planner:
  ros__parameters:
    controller:
      warm_start: false
