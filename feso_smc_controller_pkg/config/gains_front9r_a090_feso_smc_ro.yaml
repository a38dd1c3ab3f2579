# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 508
# cost: 1.691141675842113
# cost_terms: {"activity": 0.3895669502642296, "att_max": 0.39360382923530934, "att_rms": 0.19589117376762147, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6096275507397718, "pos_rms": 0.10245217183518061}
# raw_terms: {"activity": 1.9478347513211478, "activity_available": true, "att_max": 3.9879875142251855, "att_rms": 0.8535103882429023, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.030481377536988593, "pos_rms": 0.010245217183518063}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.8694336713856419, "attitude.epsilon": 0.8487883490371941, "attitude.fuzzy": 0.2617253163057363, "attitude.k": 0.5830646375377945, "attitude.observer": 3.9563381773073876, "position.c.h": 1.2431269252294517, "position.c.v": 0.9705621285383788, "position.epsilon.h": 0.571197279400803, "position.epsilon.v": 0.3352408734648731, "position.fuzzy.h": 3.9038877551798645, "position.fuzzy.v": 0.7678301431545226, "position.k.h": 1.2332991707535175, "position.k.v": 0.5391029981253226, "position.observer.h": 0.29143737433219197, "position.observer.v": 1.0833134012256074, "velocity.acceleration_filter": 1.2349136472210875, "velocity.c.h": 0.4443928341669582, "velocity.c.v": 3.9542932378929683, "velocity.epsilon.h": 0.38935821156240386, "velocity.epsilon.v": 3.183557141319478, "velocity.fuzzy.h": 3.196313314884759, "velocity.fuzzy.v": 0.7004341003875858, "velocity.k.h": 1.477851521419449, "velocity.k.v": 0.5087752350015958, "velocity.observer.h": 1.2091043411869686, "velocity.observer.v": 0.390650687468395}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 508 (not the study's best: trial 672, cost 1.64387) of the 728 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 508, position cost 0.71208 (terms pos_rms + pos_max), activity 1.94783 rad/s, training cost 1.69114
# front_level: activity <= 0.9 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.97498 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a090 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a090_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a090
    attitude:
      observer_order: reduced
      c: [10.119, 10.119, 10.119]
      epsilon: [0.007812176, 0.007812176, 0.007812176]
      k: [9.914927, 9.914927, 9.914927]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.98414, 17.98414, 17.98414]
      beta2: [7.623309, 10.78099, 10.78099]
      beta3: [4.050729, 6.812487, 6.812487]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.07400043, 0.07400043, 0.07400043]
        delta_beta2_scale: [0.03136807, 0.04436118, 0.04436118]
        delta_beta3_scale: [0.01666777, 0.02803172, 0.02803172]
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
    gain_table: front9r_a090
    position:
      observer_order: reduced
      c: [1.88888, 1.88888, 0.2503968]
      epsilon: [0.04238851, 0.04238851, 0.02896263]
      k: [1.001072, 1.001072, 0.3474656]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9396952, 0.9396952, 10.57661]
      beta2: [0.02943423, 0.02943423, 3.728822]
      beta3: [0.0009718452, 0.0009718452, 1.385719]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.07252385, 0.07252385, 0.06831317]
        delta_beta2_scale: [0.002271676, 0.002271676, 0.02408404]
        delta_beta3_scale: [7.500508e-05, 7.500508e-05, 0.008950204]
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
      acceleration_filter_s: 0.007528379
      jerk_feed_forward: true
      c: [1.176499, 1.176499, 15.13664]
      epsilon: [0.1039756, 0.1039756, 0.1976158]
      k: [1.11426, 1.11426, 12.66741]
      b0: [7.21, 9.35, 1.27]
      beta1: [36.17851, 36.17851, 2.814472]
      beta2: [43.62947, 43.62947, 0.2640417]
      beta3: [55.46105, 55.46105, 0.02611119]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1279594, 0.1279594, 0.3048399]
        delta_beta2_scale: [0.1543127, 0.1543127, 0.02859876]
        delta_beta3_scale: [0.1961596, 0.1961596, 0.002828144]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
