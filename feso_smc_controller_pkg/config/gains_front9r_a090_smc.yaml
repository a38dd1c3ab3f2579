# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_smc_realistic.optuna.db
# trial: 714
# cost: 1.9686727292442248
# cost_terms: {"activity": 0.39435588520436116, "att_max": 0.494691205808693, "att_rms": 0.2910502027338126, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6619691634431195, "pos_rms": 0.12660627205423852}
# raw_terms: {"activity": 1.9717794260218056, "activity_available": true, "att_max": 3.7423407152238894, "att_rms": 0.9830486967604464, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.033098458172155974, "pos_rms": 0.012660627205423852}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 788
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.32211029713791883, "attitude.c": 1.167127432939033, "attitude.epsilon": 0.27826623775679477, "attitude.k": 0.8002707736502404, "position.bound.h": 0.48489006902116527, "position.bound.v": 1.3945041799152489, "position.c.h": 2.09378502983782, "position.c.v": 2.0118858930465735, "position.epsilon.h": 1.094768570806704, "position.epsilon.v": 0.36685778855544193, "position.k.h": 0.2613941870686301, "position.k.v": 1.0138191975780086, "velocity.bound.h": 0.2828512990020177, "velocity.bound.v": 0.950661202222209, "velocity.c.h": 0.28891473454999295, "velocity.c.v": 0.2775086562638742, "velocity.epsilon.h": 0.9891927623440586, "velocity.epsilon.v": 3.493595502463428, "velocity.k.h": 2.13075053026036, "velocity.k.v": 0.5061296274426589}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 714 (not the study's best: trial 636, cost 1.95835) of the 784 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 714, position cost 0.788575 (terms pos_rms + pos_max), activity 1.97178 rad/s, training cost 1.96867
# front_level: activity <= 0.9 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.97498 rad/s; the least position cost of the 784 finished, non-diverged trials of the 788 there
# shipped as gain set front9r_a090 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a090_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a090
    attitude:
      c: [15.38971, 15.38971, 15.38971]
      epsilon: [0.02867926, 0.02867926, 0.02867926]
      k: [12.59822, 12.59822, 12.59822]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.4743416, -0.3523677, -0.4065789]
      d_upper: [0.4743416, 0.3523677, 0.4065789]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a090
    position:
      c: [5.846304, 5.846304, 7.305361]
      epsilon: [0.001575881, 0.001575881, 0.003011761]
      k: [0.07244469, 0.07244469, 0.8020602]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.0006204551, -0.001470709, -0.03373236]
      d_upper: [0.0006204551, 0.001470709, 0.03373236]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.677254, 1.677254, 9.275133]
      epsilon: [0.06178352, 0.06178352, 1.79998]
      k: [3.629616, 3.629616, 4.625412]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.112188, -0.2659271, -5.07179]
      d_upper: [0.112188, 0.2659271, 5.07179]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
