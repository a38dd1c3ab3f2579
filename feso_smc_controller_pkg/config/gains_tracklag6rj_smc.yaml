# gain set tracklag6rj (issue 22 D): a copy of gains_tracklag6r_smc.yaml (the SMC's structure is
# unchanged), the base (trial 0) of its tracklag7r study on the same training set.
# from gains_tracklag6r_smc.yaml, whose study was:
# study: smc-realistic-track_lag_realistic-s0
# trial: 235
# cost: 3.5451504981642716
# trials: 272
# converged: True: best 3.54515 after 272 trials, 3.57423 after 182 (0.814 %)
# cut: stopped by hand at 2026-12-24 16:13 UTC (the session's deadline for studies, load 20-26 on this 2-core machine) before the 400-trial minimum of the stop rule above; its converged line judges the trials done (docs/results.md, issue 22 C)
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag6rj
    attitude:
      c: [16.08483, 16.08483, 16.08483]
      epsilon: [0.01002216, 0.01002216, 0.01002216]
      k: [12.55564, 12.55564, 12.55564]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-2.628004, -1.952231, -2.252576]
      d_upper: [2.628004, 1.952231, 2.252576]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag6rj
    position:
      c: [0.2151325, 0.2151325, 1.505701]
      epsilon: [0.003467483, 0.003467483, 0.005295286]
      k: [0.1480391, 0.1480391, 1.085197]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.01141419, -0.02705588, -0.05023318]
      d_upper: [0.01141419, 0.02705588, 0.05023318]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [7.799242, 7.799242, 5.822456]
      epsilon: [0.06103396, 0.06103396, 0.2659788]
      k: [3.359239, 3.359239, 13.62003]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.4083981, -0.9680546, -19.86569]
      d_upper: [0.4083981, 0.9680546, 19.86569]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
