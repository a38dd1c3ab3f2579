# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_gusts_realistic-s0
# storage: sqlite:////work/main/results/tune14/gains_smc_realistic.optuna.db
# trial: 335
# cost: 1.7949220962651915
# cost_terms: {"activity": 0.5016356667473854, "att_max": 0.3748537056030488, "att_rms": 0.20561757698641775, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6095463257667988, "pos_rms": 0.10326882116154054}
# raw_terms: {"activity": 2.5081783337369266, "activity_available": true, "att_max": 3.7075040054742305, "att_rms": 0.7927733425143455, "diverged_runs": 0, "limit": 7.933674481336031e-05, "pos_max": 0.030477316288339943, "pos_rms": 0.010326882116154052}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_gusts_realistic.yaml (sha1 c4c6430d16db)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_gust_train+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_gust_train+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.4824668376617225, "attitude.c": 0.9033022522585319, "attitude.epsilon": 1.4091447235329706, "attitude.k": 1.001327596047896, "position.bound.h": 1.1977307348791604, "position.bound.v": 0.5699059813405029, "position.c.h": 0.6296794029087579, "position.c.v": 1.366249700809009, "position.epsilon.h": 0.6205489713629682, "position.epsilon.v": 3.3216068125112597, "position.k.h": 2.061676458463164, "position.k.v": 0.25676104550099027, "velocity.bound.h": 2.2279344003332935, "velocity.bound.v": 1.1572013949181381, "velocity.c.h": 1.6295148132011648, "velocity.c.v": 2.0017370303622886, "velocity.epsilon.h": 0.5861699680354249, "velocity.epsilon.v": 2.026101457100726, "velocity.k.h": 1.0460182031410485, "velocity.k.v": 1.0316848458265087}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2f3e42a
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 400
# converged: True: best 1.79492 after 400 trials, 1.80257 after 267 (0.424 %)
# shipped as gain set conv14r by `scripts/tune_study.py ship-cascade` from results/tune14/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: conv14r
    attitude:
      c: [12.91421, 12.91421, 12.91421]
      epsilon: [0.03957359, 0.03957359, 0.03957359]
      k: [14.60769, 14.60769, 14.60769]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.6943802, -0.5158249, -0.5951836]
      d_upper: [0.6943802, 0.5158249, 0.5951836]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: conv14r
    position:
      c: [3.769736, 3.769736, 12.45377]
      epsilon: [0.001350823, 0.001350823, 0.011006]
      k: [0.2265473, 0.2265473, 0.1908895]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.000764978, -0.001813283, -0.02966774]
      d_upper: [0.000764978, 0.001813283, 0.02966774]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.730321, 2.730321, 20.81875]
      epsilon: [0.04103149, 0.04103149, 3.74533]
      k: [3.602796, 3.602796, 4.462708]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.250924, -0.594783, -6.290386]
      d_upper: [0.250924, 0.594783, 6.290386]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
