# feso_smc_ro on the optuna6r gains (issue 22, part A): NOT tuned for this structure.
# Every gain is the one of gains_optuna6r_feso_smc_gyro.yaml (the cascade study
# feso_smc_gyro-realistic-cascade_realistic-s7, trial 29, tuned with FULL-order outer loops);
# only the structure differs: observer_order reduced in every loop (x2 measured, only x3
# observed; docs/control.md, "Observer order"), so the outer observers' gain is
# L = (beta3 * zeta^(lambda2 - 1))^(1/3) of the tuned full-order beta3, and the velocity loop's
# measured acceleration is low-passed (acceleration_filter_s, the rule and its measurement in
# docs/control.md). A re-tune of this
# structure (issue 22, part B) replaces this file; it is kept so that the ablation
# (scripts/ablate.py) and the "same gains, other structure" comparison stay reproducible.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: optuna6r
    attitude:
      observer_order: reduced
      c: [16.48211, 16.48211, 16.48211]
      epsilon: [0.0152675, 0.0152675, 0.0152675]
      k: [8.249511, 8.249511, 8.249511]
      b0: [1.15, 0.32, 0.65]
      beta1: [8.77326, 8.77326, 8.77326]
      beta2: [1.814203, 2.56567, 2.56567]
      beta3: [0.4702696, 0.790896, 0.790896]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.07977608, 0.07977608, 0.07977608]
        delta_beta2_scale: [0.01649672, 0.02332989, 0.02332989]
        delta_beta3_scale: [0.004276206, 0.007191693, 0.007191693]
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
    gain_table: optuna6r
    position:
      observer_order: reduced
      c: [0.639762, 0.639762, 0.639762]
      epsilon: [0.01180692, 0.01180692, 0.01180692]
      k: [0.583712, 0.583712, 0.583712]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.569243, 1.569243, 1.569243]
      beta2: [0.08208409, 0.08208409, 0.08208409]
      beta3: [0.004525917, 0.004525917, 0.004525917]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.0180851, 0.0180851, 0.0180851]
        delta_beta2_scale: [0.0009459969, 0.0009459969, 0.0009459969]
        delta_beta3_scale: [5.215997e-05, 5.215997e-05, 5.215997e-05]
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
      acceleration_filter_s: 0.02        # tau = 1/(10 L), L = 5.08 rad/s the velocity observer's gain (docs/control.md)
      c: [1.0569, 1.0569, 1.0569]
      epsilon: [0.04638066, 0.04638066, 0.04638066]
      k: [2.856756, 2.856756, 2.856756]
      b0: [7.21, 9.35, 1.27]
      beta1: [15.24252, 15.24252, 15.24252]
      beta2: [7.744478, 7.744478, 7.744478]
      beta3: [4.147691, 4.147691, 4.147691]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09417994, 0.09417994, 0.09417994]
        delta_beta2_scale: [0.04785131, 0.04785131, 0.04785131]
        delta_beta3_scale: [0.02562761, 0.02562761, 0.02562761]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
