# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_smc_realistic.optuna.db
# trial: 48
# cost: 2.005194574008102
# cost_terms: {"activity": 0.30811679564339345, "att_max": 0.6047405538436955, "att_rms": 0.3657221814320979, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6298411622033904, "pos_rms": 0.09677388088552455}
# raw_terms: {"activity": 1.5405839782169675, "activity_available": true, "att_max": 3.8540663704109885, "att_rms": 1.0563345503541846, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.031492058110169516, "pos_rms": 0.009677388088552457}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 276
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.6883051142006622, "attitude.c": 1.3830849788401203, "attitude.epsilon": 1.8004466359372713, "attitude.k": 0.46679410672992544, "position.bound.h": 3.7166175009701057, "position.bound.v": 2.3778874188319854, "position.c.h": 0.8390723746397192, "position.c.v": 1.9315624713673798, "position.epsilon.h": 1.4328151880945341, "position.epsilon.v": 0.5611098592333819, "position.k.h": 3.738852880293577, "position.k.v": 0.7446027085077549, "velocity.bound.h": 0.816404348337847, "velocity.bound.v": 1.1215456612168944, "velocity.c.h": 1.0864823708568498, "velocity.c.v": 0.3518602429712534, "velocity.epsilon.h": 2.5203770541948995, "velocity.epsilon.v": 0.3188438580767247, "velocity.k.h": 0.6399697428041726, "velocity.k.v": 0.8743622550841372}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 48 (not the study's best: trial 241, cost 1.81715) of the 276 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 48, position cost 0.726615 (terms pos_rms + pos_max), activity 1.54058 rad/s, training cost 2.00519
# front_level: activity <= 1 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.60127 rad/s; the least position cost of the 276 finished, non-diverged trials of the 276 there
# shipped as gain set front10r_a100 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a100_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front10r_a100
    attitude:
      c: [18.23732, 18.23732, 18.23732]
      epsilon: [0.1855614, 0.1855614, 0.1855614]
      k: [7.348483, 7.348483, 7.348483]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-1.013602, -0.7529611, -0.8688028]
      d_upper: [1.013602, 0.7529611, 0.8688028]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front10r_a100
    position:
      c: [2.342873, 2.342873, 7.013698]
      epsilon: [0.002062487, 0.002062487, 0.004606496]
      k: [1.036213, 1.036213, 0.5890757]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.004755706, -0.01127279, -0.05751991]
      d_upper: [0.004755706, 0.01127279, 0.05751991]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      c: [6.307422, 6.307422, 11.76018]
      epsilon: [0.157419, 0.157419, 0.1642756]
      k: [1.090153, 1.090153, 7.990612]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.3238123, -0.7675554, -5.983461]
      d_upper: [0.3238123, 0.7675554, 5.983461]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
