# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_conv_realistic-s0
# storage: sqlite:////work/main/results/tune13/gains_smc_realistic.optuna.db
# trial: 493
# cost: 1.966636870685038
# cost_terms: {"activity": 0.49783661603726764, "att_max": 0.45772850062916787, "att_rms": 0.24110426827356335, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6647415140593108, "pos_rms": 0.10522597168572848}
# raw_terms: {"activity": 2.489183080186338, "activity_available": true, "att_max": 3.6216796733758123, "att_rms": 0.7920584664884242, "diverged_runs": 0, "limit": 0.00015300657928290918, "pos_max": 0.03323707570296554, "pos_rms": 0.010522597168572848}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_conv_realistic.yaml (sha1 052fa22d3a26)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.596365493399324, "attitude.c": 1.0120397586745142, "attitude.epsilon": 0.8561976433916209, "attitude.k": 1.0168053701157858, "position.bound.h": 0.862426178293456, "position.bound.v": 0.7961029551674076, "position.c.h": 0.7634325665252143, "position.c.v": 1.3275751485216578, "position.epsilon.h": 0.5825137752575832, "position.epsilon.v": 2.4057226904832216, "position.k.h": 1.9763135033497052, "position.k.v": 0.46233101970977264, "velocity.bound.h": 1.1677173780302337, "velocity.bound.v": 0.8021352055021677, "velocity.c.h": 2.0828188235509226, "velocity.c.v": 2.0607901422379147, "velocity.epsilon.h": 0.765432330824017, "velocity.epsilon.v": 2.733742284201599, "velocity.k.h": 0.6609523113037182, "velocity.k.v": 0.4712500912470064}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 05f1e5e-dirty
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 500
# converged: True: best 1.96664 after 500 trials, 1.98449 after 334 (0.900 %)
# shipped as gain set conv13r by `scripts/tune_study.py ship-cascade` from results/tune13/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: conv13r
    attitude:
      c: [14.46879, 14.46879, 14.46879]
      epsilon: [0.02404495, 0.02404495, 0.02404495]
      k: [14.83348, 14.83348, 14.83348]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.7477298, -0.555456, -0.6409119]
      d_upper: [0.7477298, 0.555456, 0.6409119]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: conv13r
    position:
      c: [4.570483, 4.570483, 12.10124]
      epsilon: [0.001268028, 0.001268028, 0.007971259]
      k: [0.2171672, 0.2171672, 0.3437209]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.0005508225, -0.001305655, -0.04144294]
      d_upper: [0.0005508225, 0.001305655, 0.04144294]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [3.48985, 3.48985, 21.43292]
      epsilon: [0.05357974, 0.05357974, 5.053432]
      k: [2.276515, 2.276515, 2.038463]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.1315157, -0.311741, -4.360295]
      d_upper: [0.1315157, 0.311741, 4.360295]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
