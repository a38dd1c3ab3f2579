# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/late_smc.optuna.db
# trial: 11
# cost: 13.590787344266985
# cost_terms: {"activity": 0.21536379189944685, "att_max": 1.9406230909426319, "att_rms": 1.2635704964023455, "divergence": 0.0, "limit": 0.0, "pos_max": 9.044614272371426, "pos_rms": 1.1266156926511357}
# raw_terms: {"activity": 1.0768189594972342, "activity_available": true, "att_max": 18.66111929583777, "att_rms": 6.262895360397368, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.4522307136185713, "pos_rms": 0.11266156926511357}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 892
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.8657241750229836, "attitude.c": 0.4121035382476335, "attitude.epsilon": 0.9030477039932489, "attitude.k": 0.26387031536454353, "position.bound.h": 0.6010134767282592, "position.bound.v": 0.3873337786539373, "position.c.h": 2.980628726097387, "position.c.v": 2.69188539256322, "position.epsilon.h": 0.26460907593488125, "position.epsilon.v": 0.3455458541883252, "position.k.h": 0.39511553349674783, "position.k.v": 1.4432648357291489, "velocity.bound.h": 1.8919289113661486, "velocity.bound.v": 0.3379646568309735, "velocity.c.h": 0.8015222186390258, "velocity.c.v": 0.960400721610953, "velocity.epsilon.h": 3.403989553094421, "velocity.epsilon.v": 2.644839832412252, "velocity.k.h": 0.25901781943940483, "velocity.k.v": 0.9655925360121826}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2a1e542
# search_space_rule: per_axis_filter
# exported: trial 11 (not the study's best: trial 636, cost 1.95835) of the 892 finished trials, written at 2026-12-25 04:31 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 11, position cost 10.1712 (terms pos_rms + pos_max), activity 1.07682 rad/s, training cost 13.5908
# front_level: activity <= 0.55 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/late_smc.optuna.db) = 1.20693 rad/s; the least position cost of the 892 finished, non-diverged trials of the 892 there
# shipped as gain set front9rl_a055 by `scripts/tune_study.py ship-cascade` from results/front22h/expl/gains_front9rl_a055_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9rl_a055
    attitude:
      c: [5.433985, 5.433985, 5.433985]
      epsilon: [0.0930718, 0.0930718, 0.0930718]
      k: [4.153965, 4.153965, 4.153965]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-2.747477, -2.040981, -2.354982]
      d_upper: [2.747477, 2.040981, 2.354982]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9rl_a055
    position:
      c: [8.322565, 8.322565, 9.774508]
      epsilon: [0.0003808955, 0.0003808955, 0.002836798]
      k: [0.1095052, 0.1095052, 1.141807]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.0007690442, -0.001822921, -0.00936941]
      d_upper: [0.0007690442, 0.001822921, 0.00936941]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [4.653126, 4.653126, 32.09934]
      epsilon: [0.2126081, 0.2126081, 1.362682]
      k: [0.4412226, 0.4412226, 8.824346]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.7504001, -1.778727, -1.803046]
      d_upper: [0.7504001, 1.778727, 1.803046]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
