hyperspring_planner:
  ros__parameters:
    potential:
      length: 2.0
      width: 0.4
      n: 10.0
      B: 0.02
      d_max: 1.0
      d_min: 1.25
      s1: -0.75
      s2: 0.75
      normalization: active
    optimizer:
      k: 3.0
      iterations: 30
      order: sweep_major
      model: hyperelliptic
      model_name: ''
      levenberg: 0.001
      max_step: 0.05
      max_dtheta: 0.1
      tolerance: 1.0e-06
      baseline_radius: 0.6
      baseline_k: 0.05
      adaptive:
        robot_radius: 0.2
        clearance_margin: 0.02
        check_tolerance: 0.01
        time_budget: 5.0
        max_attempts: 24
        check_every: 30
        adapt_coefficients: true
        B_min: 0.02
        B_max: 0.08
        intrusion_scale: 0.15
        clutter_d_min: 0.8
        iterations_max: 120
        proximity_weighting: true
        proximity_power: 2.0
        lateral_push: true
        bending: true
        bending_k: 0.3
        heading_exploration: true
        shift_step: 0.25
        rotate_step: 0.35
        lattice: true
        lattice_offset: 0.6
        lattice_step: 0.05
        lattice_turn: 0.6
        lattice_turn_step: 0.1
        uncertified_speed_fraction: 0.3
        uncertified_stop_distance: 0.1
    controller:
      control_rate: 20.0
      replan_rate: 1.0
      cruise_speed: 0.4
      kp: 2.0
      lookahead: 0.15
      goal_tolerance: 0.05
      goal_heading_tolerance: 0.05
      cull_margin: 0.1
      point_spacing: 0.03
      warm_start: true
      formation: automatic
      relative_heading_noise: 0.002
      compliance: 0.0001
