# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_smc_realistic.optuna.db
# trial: 70
# cost: 2.104443728548827
# cost_terms: {"activity": 0.2715513436593128, "att_max": 0.6769478397163015, "att_rms": 0.4138361555737089, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6392864438863451, "pos_rms": 0.10282194571315818}
# raw_terms: {"activity": 1.357756718296564, "activity_available": true, "att_max": 4.172922752788619, "att_rms": 1.2283534754942016, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03196432219431726, "pos_rms": 0.010282194571315817}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 276
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.6274311244163882, "attitude.c": 1.496134929746959, "attitude.epsilon": 0.7657652590749485, "attitude.k": 0.3722743809870938, "position.bound.h": 2.9731609386930393, "position.bound.v": 1.2920689653230728, "position.c.h": 1.4641097037643196, "position.c.v": 1.9196117488282403, "position.epsilon.h": 1.6062314655773455, "position.epsilon.v": 0.6457338462073885, "position.k.h": 2.1266057780588175, "position.k.v": 0.5617337690710195, "velocity.bound.h": 0.6293165861577842, "velocity.bound.v": 0.8058480168952955, "velocity.c.h": 1.2556590828609744, "velocity.c.v": 0.3790275936804259, "velocity.epsilon.h": 2.092817737525531, "velocity.epsilon.v": 0.652939223830894, "velocity.k.h": 0.4411777383489796, "velocity.k.v": 1.231177074889018}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 70 (not the study's best: trial 241, cost 1.81715) of the 276 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 70, position cost 0.742108 (terms pos_rms + pos_max), activity 1.35776 rad/s, training cost 2.10444
# front_level: activity <= 0.9 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.44115 rad/s; the least position cost of the 276 finished, non-diverged trials of the 276 there
# shipped as gain set front10r_a090 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a090_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front10r_a090
    attitude:
      c: [19.72799, 19.72799, 19.72799]
      epsilon: [0.07892291, 0.07892291, 0.07892291]
      k: [5.860511, 5.860511, 5.860511]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.9239588, -0.6863689, -0.7919655]
      d_upper: [0.9239588, 0.6863689, 0.7919655]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front10r_a090
    position:
      c: [4.088113, 4.088113, 6.970304]
      epsilon: [0.002312114, 0.002312114, 0.005301226]
      k: [0.589383, 0.589383, 0.444403]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.003804394, -0.009017829, -0.0312545]
      d_upper: [0.003804394, 0.009017829, 0.0312545]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      c: [7.289554, 7.289554, 12.66819]
      epsilon: [0.1307143, 0.1307143, 0.3364091]
      k: [0.751522, 0.751522, 11.25147]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.2496073, -0.5916619, -4.29921]
      d_upper: [0.2496073, 0.5916619, 4.29921]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
