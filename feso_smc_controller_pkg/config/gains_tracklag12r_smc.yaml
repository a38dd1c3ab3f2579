# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22h/gains_smc_realistic.optuna.db
# trial: 636
# cost: 1.9583456517250013
# cost_terms: {"activity": 0.4144726304555759, "att_max": 0.4809827646191349, "att_rms": 0.2767810213687065, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6608478500536634, "pos_rms": 0.12526138522792032}
# raw_terms: {"activity": 2.0723631522778794, "activity_available": true, "att_max": 3.7160136520242273, "att_rms": 0.9539553311825859, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03304239250268318, "pos_rms": 0.012526138522792035}
# controller: smc
# profile: realistic
# training_set: results/tune22h/c/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 1400
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.3180722483920922, "attitude.c": 1.0842330695562326, "attitude.epsilon": 0.2724848656968948, "attitude.k": 0.9266865667553117, "position.bound.h": 0.49914037683714196, "position.bound.v": 2.1520601567361117, "position.c.h": 2.1440854324794163, "position.c.v": 2.510338539710598, "position.epsilon.h": 1.5122424730463495, "position.epsilon.v": 0.40360691027609025, "position.k.h": 0.3964859009883844, "position.k.v": 0.9397371390326926, "velocity.bound.h": 0.2839564596065635, "velocity.bound.v": 1.018903135913507, "velocity.c.h": 0.2886197991847694, "velocity.c.v": 0.3111745305180341, "velocity.epsilon.h": 1.1207326988662445, "velocity.epsilon.v": 3.587846016269907, "velocity.k.h": 2.021959227167037, "velocity.k.v": 0.4733285246988022}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 1400
# trials_done: 892
# converged: True: best 1.95835 after 892 trials, 1.97015 after 595 (0.599 %)
# tracklag12r: the same study and trial as tracklag11r (the complete set of the converged studies of this training set)
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22h/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag12r
    attitude:
      c: [14.29666, 14.29666, 14.29666]
      epsilon: [0.02808341, 0.02808341, 0.02808341]
      k: [14.58832, 14.58832, 14.58832]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.4683951, -0.3479504, -0.4014819]
      d_upper: [0.4683951, 0.3479504, 0.4014819]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag12r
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
