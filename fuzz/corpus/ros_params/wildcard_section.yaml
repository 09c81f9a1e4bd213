/**:
  ros__parameters:
    potential:
      B: 0.02
      d_max: 1.0
      d_min: 1.25
      length: 2.0
      n: 10.0
      width: 0.4
    use_sim_time: true
