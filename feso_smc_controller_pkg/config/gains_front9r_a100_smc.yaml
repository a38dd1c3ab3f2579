# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_smc_realistic.optuna.db
# trial: 26
# cost: 2.7987853567085397
# cost_terms: {"activity": 0.4192862044885523, "att_max": 1.0213052988812237, "att_rms": 0.6162804368952453, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6432468261202321, "pos_rms": 0.09866659032328612}
# raw_terms: {"activity": 2.096431022442762, "activity_available": true, "att_max": 6.694025095565736, "att_rms": 1.9918593634199797, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.0321623413060116, "pos_rms": 0.009866659032328614}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 788
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.5718049853397563, "attitude.c": 0.842968386321864, "attitude.epsilon": 3.1064909153047813, "attitude.k": 0.4020238906398559, "position.bound.h": 2.8791003961489445, "position.bound.v": 3.1609088265647687, "position.c.h": 1.1283699128618474, "position.c.v": 1.1742554108556988, "position.epsilon.h": 1.0676254677730879, "position.epsilon.v": 0.5421531154864822, "position.k.h": 3.452193208348903, "position.k.v": 1.5118781137772745, "velocity.bound.h": 1.1994049301316425, "velocity.bound.v": 1.102391939138255, "velocity.c.h": 1.9604517562995836, "velocity.c.v": 0.2890807432672452, "velocity.epsilon.h": 3.134950207569572, "velocity.epsilon.v": 0.4250175189447731, "velocity.k.h": 0.5213932511552364, "velocity.k.v": 0.9082951739366344}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 26 (not the study's best: trial 636, cost 1.95835) of the 784 finished trials, written at 2026-12-25 03:36 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 26, position cost 0.741913 (terms pos_rms + pos_max), activity 2.09643 rad/s, training cost 2.79879
# front_level: activity <= 1 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 2.19443 rad/s; the least position cost of the 784 finished, non-diverged trials of the 788 there
# shipped as gain set front9r_a100 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a100_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a100
    attitude:
      c: [11.11536, 11.11536, 11.11536]
      epsilon: [0.3201677, 0.3201677, 0.3201677]
      k: [6.328841, 6.328841, 6.328841]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.8420435, -0.6255175, -0.7217523]
      d_upper: [0.8420435, 0.6255175, 0.7217523]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front9r_a100
    position:
      c: [3.150655, 3.150655, 4.26384]
      epsilon: [0.001536809, 0.001536809, 0.004450868]
      k: [0.956766, 0.956766, 1.196088]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.003684036, -0.008732536, -0.0764608]
      d_upper: [0.003684036, 0.008732536, 0.0764608]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [11.38113, 11.38113, 9.661905]
      epsilon: [0.1958044, 0.1958044, 0.2189787]
      k: [0.8881647, 0.8881647, 8.300718]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.4757227, -1.127639, -5.881275]
      d_upper: [0.4757227, 1.127639, 5.881275]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
