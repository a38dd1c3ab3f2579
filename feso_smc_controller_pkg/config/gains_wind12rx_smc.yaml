# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_wind_attitude_ulag3_realistic-s0
# storage: sqlite:///results/tune7x/gains_smc_realistic.optuna.db
# trial: 0
# cost: 2.2272003430117615
# cost_terms: {"activity": 0.32443789493749303, "att_max": 0.8881117791886387, "att_rms": 0.4610799490274947, "divergence": 0.0, "limit": 0.0, "pos_max": 0.46551151275015273, "pos_rms": 0.08805920710798225}
# raw_terms: {"activity": 1.6221894746874648, "activity_available": true, "att_max": 3.19875391706499, "att_rms": 0.9455405384360637, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.023275575637507637, "pos_rms": 0.008805920710798226}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_wind_attitude_ulag3_realistic.yaml (sha1 d0aebcc3b61e)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust@disturbance/s0", "train_attitude_wind_steps+attitude_max_weight=1@disturbance/s0", "train_attitude_wind_steps+flapping_time_constant_s=0.1+attitude_max_weight=1@disturbance/s0", "train_attitude_wind_steps+flapping_time_constant_s=0.025+attitude_max_weight=1@disturbance/s0"]
# trials: 1000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.0, "attitude.c": 1.0, "attitude.epsilon": 1.0, "attitude.k": 1.0}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_wind12rv_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 513707f
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 200, at most 1000
# trials_done: 200
# converged: True: best 2.2272 after 200 trials, 2.2272 after 134 (0.000 %)
# shipped as gain set wind12rx by `scripts/tune_study.py ship-cascade` from results/tune7x/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: wind12rx
    attitude:
      c: [14.62032, 14.62032, 14.62032]
      epsilon: [0.02131366, 0.02131366, 0.02131366]
      k: [12.2866, 12.2866, 12.2866]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.9326758, -0.6928444, -0.7994372]
      d_upper: [0.9326758, 0.6928444, 0.7994372]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: wind12rx
    position:
      c: [5.986754, 5.986754, 9.115293]
      epsilon: [0.00217682, 0.00217682, 0.003313457]
      k: [0.109885, 0.109885, 0.7434519]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.0006386895, -0.001513932, -0.05205726]
      d_upper: [0.0006386895, 0.001513932, 0.05205726]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.675542, 1.675542, 10.40034]
      epsilon: [0.06999931, 0.06999931, 1.84854]
      k: [3.444296, 3.444296, 4.32565]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.1126263, -0.2669661, -5.435861]
      d_upper: [0.1126263, 0.2669661, 5.435861]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
