# gain set tracklag6rj (issue 22 D): the tracklag6r feso_smc_ro gains, untuned, with the
# velocity loop's jerk feed-forward on (velocity.jerk_feed_forward, docs/control.md "Jerk
# feed-forward"): the structural change alone, and the base (trial 0) of the tracklag7r study.
# from gains_tracklag6r_feso_smc_ro.yaml, whose study was:
# study: feso_smc_ro-realistic-track_lag_realistic-s0
# trial: 213
# cost: 4.496184431168817
# trials: 268
# converged: False: best 4.49618 after 268 trials, 4.56451 after 179 (1.497 %)
# cut: stopped by hand at 2026-12-24 16:13 UTC (the session's deadline for studies, load 20-26 on this 2-core machine) before the 400-trial minimum of the stop rule above; its converged line judges the trials done (docs/results.md, issue 22 C)
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag6rj
    attitude:
      observer_order: reduced
      c: [24.15871, 24.15871, 24.15871]
      epsilon: [0.01716178, 0.01716178, 0.01716178]
      k: [5.696192, 5.696192, 5.696192]
      b0: [1.15, 0.32, 0.65]
      beta1: [4.125115, 4.125115, 4.125115]
      beta2: [0.4010846, 0.5672192, 0.5672192]
      beta3: [0.04888458, 0.08221377, 0.08221377]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.05323952, 0.05323952, 0.05323952]
        delta_beta2_scale: [0.005176475, 0.007320645, 0.007320645]
        delta_beta3_scale: [0.0006309138, 0.001061066, 0.001061066]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag6rj
    position:
      observer_order: reduced
      c: [0.901952, 0.901952, 0.6879184]
      epsilon: [0.009144974, 0.009144974, 0.05553713]
      k: [0.2697155, 0.2697155, 0.5277011]
      b0: [2.41, 0.79, 0.92]
      beta1: [3.574032, 3.574032, 2.291345]
      beta2: [0.4257899, 0.4257899, 0.1750087]
      beta3: [0.05347013, 0.05347013, 0.01408988]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05003469, 0.05003469, 0.07923728]
        delta_beta2_scale: [0.00596085, 0.00596085, 0.006051995]
        delta_beta3_scale: [0.0007485553, 0.0007485553, 0.0004872438]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      observer_order: reduced
      acceleration_filter_s: 0.02
      jerk_feed_forward: true
      c: [3.179408, 3.179408, 1.125437]
      epsilon: [0.07464647, 0.07464647, 0.07978421]
      k: [1.874067, 1.874067, 4.520693]
      b0: [7.21, 9.35, 1.27]
      beta1: [13.42179, 13.42179, 7.288774]
      beta2: [6.004813, 6.004813, 1.770873]
      beta3: [2.831832, 2.831832, 0.453523]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.03337074, 0.03337074, 0.1524433]
        delta_beta2_scale: [0.01492984, 0.01492984, 0.03703746]
        delta_beta3_scale: [0.007040815, 0.007040815, 0.009485348]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
