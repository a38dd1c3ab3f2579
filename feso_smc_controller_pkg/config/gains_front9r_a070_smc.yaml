# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_smc_realistic.optuna.db
# trial: 2
# cost: 4.506566947482936
# cost_terms: {"activity": 0.30531680867148087, "att_max": 1.341521399844951, "att_rms": 0.8323339136356798, "divergence": 0.0, "limit": 0.0, "pos_max": 1.8453291810715446, "pos_rms": 0.18206564425928}
# raw_terms: {"activity": 1.526584043357404, "activity_available": true, "att_max": 6.540983320439617, "att_rms": 2.108440974720259, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.09226645905357721, "pos_rms": 0.018206564425928003}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 788
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.8358347066137586, "attitude.c": 0.8373946514680489, "attitude.epsilon": 1.147623894382354, "attitude.k": 0.268632344543153, "position.bound.h": 2.613976083741844, "position.bound.v": 0.3117760274213383, "position.c.h": 0.36307003755073236, "position.c.v": 1.0383641539322905, "position.epsilon.h": 2.668263548105351, "position.epsilon.v": 0.9841481053593889, "position.k.h": 0.4168960079512868, "position.k.v": 2.2058590235975886, "velocity.bound.h": 1.3991351540333743, "velocity.bound.v": 1.0841530053838366, "velocity.c.h": 0.8018871964133122, "velocity.c.v": 0.6247449691744135, "velocity.epsilon.h": 0.5737995312695167, "velocity.epsilon.v": 0.5238802939686513, "velocity.k.h": 0.440921745835998, "velocity.k.v": 1.3919273036992346}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 2 (not the study's best: trial 636, cost 1.95835) of the 784 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 2, position cost 2.02739 (terms pos_rms + pos_max), activity 1.52658 rad/s, training cost 4.50657
# front_level: activity <= 0.7 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.5361 rad/s; the least position cost of the 784 finished, non-diverged trials of the 788 there
# shipped as gain set front9r_a070 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a070_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a070
    attitude:
      c: [11.04186, 11.04186, 11.04186]
      epsilon: [0.1182788, 0.1182788, 0.1182788]
      k: [4.228931, 4.228931, 4.228931]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-1.230855, -0.9143488, -1.05502]
      d_upper: [1.230855, 0.9143488, 1.05502]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a070
    position:
      c: [1.013771, 1.013771, 3.770405]
      epsilon: [0.003840872, 0.003840872, 0.008079477]
      k: [0.1155416, 0.1155416, 1.745116]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.003344789, -0.007928393, -0.007541706]
      d_upper: [0.003344789, 0.007928393, 0.007541706]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [4.655245, 4.655245, 20.88076]
      epsilon: [0.03583867, 0.03583867, 0.269915]
      k: [0.7510859, 0.7510859, 12.72053]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.5549422, -1.315419, -5.78397]
      d_upper: [0.5549422, 1.315419, 5.78397]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
