# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_conv_realistic-s0
# storage: sqlite:///results/tune13/gains_feso_smc_ro_realistic.optuna.db
# trial: 118
# cost: 1.757807401105293
# cost_terms: {"activity": 0.19784717773129698, "att_max": 0.4706456169493945, "att_rms": 0.2992603677466379, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6788969623892299, "pos_rms": 0.11115727628873398}
# raw_terms: {"activity": 0.9892358886564849, "activity_available": true, "att_max": 5.417606944535517, "att_rms": 1.2694862782926497, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03394484811946149, "pos_rms": 0.011115727628873397}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_conv_realistic.yaml (sha1 052fa22d3a26)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 400
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.3232689245951318, "attitude.epsilon": 0.6359757702501135, "attitude.fuzzy": 0.28841020411163665, "attitude.k": 1.8051113737908664, "attitude.observer": 0.8187225712297561, "position.c.h": 1.0777944036514735, "position.c.v": 0.3799268293175932, "position.epsilon.h": 0.48167528089139144, "position.epsilon.v": 3.204856554198255, "position.fuzzy.h": 0.5935051198342877, "position.fuzzy.v": 2.692626225975319, "position.k.h": 1.051628032422447, "position.k.v": 1.3514890070084618, "position.observer.h": 0.33468413080021686, "position.observer.v": 0.6321905522835939, "velocity.acceleration_filter": 1.6803835911491223, "velocity.c.h": 0.940909112512583, "velocity.c.v": 0.4690599634563839, "velocity.epsilon.h": 0.3817896529528327, "velocity.epsilon.v": 3.011062436330794, "velocity.fuzzy.h": 3.056653902878637, "velocity.fuzzy.v": 0.29001506868339705, "velocity.k.h": 2.1802494585757506, "velocity.k.v": 0.5038407181703102, "velocity.observer.h": 1.3270364940284636, "velocity.observer.v": 1.7145571435160958}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 05f1e5e-dirty
# search_space_rule: per_axis_filter
# exported: trial 118 (not the study's best: trial 323, cost 1.57201) of the 400 finished trials, written at 2026-12-25 10:05 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 118, position cost 0.790054 (terms pos_rms + pos_max), activity 0.989236 rad/s, training cost 1.75781
# front_level: activity <= 0.4 x the training activity of smc's best trial 493 (2.489 rad/s, study 'smc-realistic-track_lag_judged_active_conv_realistic-s0' in results/tune13/gains_smc_realistic.optuna.db) = 0.995673 rad/s; the least position cost of the 400 finished, non-diverged trials of the 400 there
# shipped as gain set front13r_a040 by `scripts/tune_study.py ship-cascade` from results/front13/gains_front13r_a040_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front13r_a040
    attitude:
      observer_order: reduced
      c: [3.732676, 3.732676, 3.732676]
      epsilon: [0.004905318, 0.004905318, 0.004905318]
      k: [14.90131, 14.90131, 14.90131]
      b0: [1.15, 0.32, 0.65]
      beta1: [14.42588, 14.42588, 14.42588]
      beta2: [4.905114, 6.936876, 6.936876]
      beta3: [2.090699, 3.516123, 3.516123]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.02398732, 0.02398732, 0.02398732]
        delta_beta2_scale: [0.008156206, 0.01153463, 0.01153463]
        delta_beta3_scale: [0.003476407, 0.005846597, 0.005846597]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front13r_a040
    position:
      observer_order: reduced
      c: [1.967605, 1.967605, 0.1111466]
      epsilon: [0.0127636, 0.0127636, 0.07262586]
      k: [1.364348, 1.364348, 0.3390982]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.3213146, 0.3213146, 11.05346]
      beta2: [0.003441436, 0.003441436, 4.072633]
      beta3: [3.885328e-05, 3.885328e-05, 1.581724]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01374675, 0.01374675, 0.06405626]
        delta_beta2_scale: [0.0001472343, 0.0001472343, 0.02360144]
        delta_beta3_scale: [1.662253e-06, 1.662253e-06, 0.0091663]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      observer_order: reduced
      acceleration_filter_s: 0.02936931
      jerk_feed_forward: true
      c: [0.8071634, 0.8071634, 6.060541]
      epsilon: [0.02831267, 0.02831267, 0.6882316]
      k: [1.343631, 1.343631, 7.244121]
      b0: [7.21, 9.35, 1.27]
      beta1: [37.96565, 37.96565, 4.533918]
      beta2: [48.04637, 48.04637, 0.6852138]
      beta3: [64.09277, 64.09277, 0.1091584]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.4171657, 0.4171657, 0.0943696]
        delta_beta2_scale: [0.5279324, 0.5279324, 0.01426213]
        delta_beta3_scale: [0.7042494, 0.7042494, 0.002272038]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
