# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_smc_realistic.optuna.db
# trial: 210
# cost: 2.305163435207702
# cost_terms: {"activity": 0.34222595466561817, "att_max": 0.6955226421276054, "att_rms": 0.431490318204437, "divergence": 0.0, "limit": 0.0, "pos_max": 0.7091927905045622, "pos_rms": 0.12673172970547916}
# raw_terms: {"activity": 1.7111297733280908, "activity_available": true, "att_max": 4.589645219336713, "att_rms": 1.3480430541853228, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.035459639525228105, "pos_rms": 0.012673172970547916}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 788
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.4358300979616329, "attitude.c": 0.6935220088418244, "attitude.epsilon": 0.3154545939744042, "attitude.k": 0.8046782187061761, "position.bound.h": 0.3130914011111507, "position.bound.v": 1.6517185789327242, "position.c.h": 1.455340341002348, "position.c.v": 2.1802895574860197, "position.epsilon.h": 2.1311573653653784, "position.epsilon.v": 0.25467071558010396, "position.k.h": 0.3029559186395435, "position.k.v": 0.8158154947285571, "velocity.bound.h": 0.4759907564092011, "velocity.bound.v": 1.0142617774651077, "velocity.c.h": 0.46385280505583726, "velocity.c.v": 0.263806410565294, "velocity.epsilon.h": 0.930800861206271, "velocity.epsilon.v": 3.847343448531513, "velocity.k.h": 2.2231973935381117, "velocity.k.v": 0.3521086022150899}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 210 (not the study's best: trial 636, cost 1.95835) of the 784 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 210, position cost 0.835925 (terms pos_rms + pos_max), activity 1.71113 rad/s, training cost 2.30516
# front_level: activity <= 0.8 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.75554 rad/s; the least position cost of the 784 finished, non-diverged trials of the 788 there
# shipped as gain set front9r_a080 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a080_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a080
    attitude:
      c: [9.14476, 9.14476, 9.14476]
      epsilon: [0.03251204, 0.03251204, 0.03251204]
      k: [12.66761, 12.66761, 12.66761]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.641806, -0.4767698, -0.55012]
      d_upper: [0.641806, 0.4767698, 0.55012]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a080
    position:
      c: [4.063627, 4.063627, 7.916852]
      epsilon: [0.003067726, 0.003067726, 0.002090749]
      k: [0.08396341, 0.08396341, 0.6454141]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.0004006252, -0.0009496306, -0.03995425]
      d_upper: [0.0004006252, 0.0009496306, 0.03995425]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.692833, 2.692833, 8.817165]
      epsilon: [0.05813644, 0.05813644, 1.982239]
      k: [3.787094, 3.787094, 3.217846]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.1887933, -0.4475102, -5.4111]
      d_upper: [0.1887933, 0.4475102, 5.4111]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
