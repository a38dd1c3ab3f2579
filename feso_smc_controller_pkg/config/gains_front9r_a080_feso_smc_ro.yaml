# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 529
# cost: 1.6741172215413573
# cost_terms: {"activity": 0.3273745298910073, "att_max": 0.40760234897884673, "att_rms": 0.21528602805823, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6228486426498996, "pos_rms": 0.10100567196337366}
# raw_terms: {"activity": 1.636872649455036, "activity_available": true, "att_max": 4.49813760673743, "att_rms": 0.9920731610937854, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.031142432132494978, "pos_rms": 0.010100567196337366}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.0047366844981278, "attitude.epsilon": 1.1748905634402416, "attitude.fuzzy": 0.39786148098840773, "attitude.k": 0.43294982006258437, "attitude.observer": 3.9353645944988216, "position.c.h": 1.092578833345696, "position.c.v": 1.0888257030801631, "position.epsilon.h": 0.6717825504796895, "position.epsilon.v": 0.28241745723404443, "position.fuzzy.h": 2.462272276582019, "position.fuzzy.v": 1.0389608947319868, "position.k.h": 1.2240501568309614, "position.k.v": 0.5557617266527308, "position.observer.h": 0.28198408130964275, "position.observer.v": 1.6300073770098773, "velocity.acceleration_filter": 1.714167418979237, "velocity.c.h": 0.5439361942034734, "velocity.c.v": 3.441266649525829, "velocity.epsilon.h": 0.2605048159189812, "velocity.epsilon.v": 3.073401481897168, "velocity.fuzzy.h": 2.4666547050063006, "velocity.fuzzy.v": 0.48679337691349733, "velocity.k.h": 1.3617777868095506, "velocity.k.v": 0.5725246796285703, "velocity.observer.h": 1.1177522573700653, "velocity.observer.v": 0.4171015610855043}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 529 (not the study's best: trial 672, cost 1.64387) of the 728 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 529, position cost 0.723854 (terms pos_rms + pos_max), activity 1.63687 rad/s, training cost 1.67412
# front_level: activity <= 0.8 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.75554 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a080 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a080_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a080
    attitude:
      observer_order: reduced
      c: [11.69374, 11.69374, 11.69374]
      epsilon: [0.01081359, 0.01081359, 0.01081359]
      k: [7.362247, 7.362247, 7.362247]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.8888, 17.8888, 17.8888]
      beta2: [7.542697, 10.66698, 10.66698]
      beta3: [3.986648, 6.704716, 6.704716]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.1118953, 0.1118953, 0.1118953]
        delta_beta2_scale: [0.04717993, 0.06672252, 0.06672252]
        delta_beta3_scale: [0.02493666, 0.0419383, 0.0419383]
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
    gain_table: front9r_a080
    position:
      observer_order: reduced
      c: [1.660129, 1.660129, 0.2809078]
      epsilon: [0.04985294, 0.04985294, 0.02439903]
      k: [0.9935649, 0.9935649, 0.3582025]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9092145, 0.9092145, 15.91409]
      beta2: [0.02755569, 0.02755569, 8.441946]
      beta3: [0.000880309, 0.000880309, 4.720431]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.04425873, 0.04425873, 0.139083]
        delta_beta2_scale: [0.001341355, 0.001341355, 0.07377925]
        delta_beta3_scale: [4.285166e-05, 4.285166e-05, 0.04125471]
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
      acceleration_filter_s: 0.01045004
      jerk_feed_forward: true
      c: [1.440034, 1.440034, 13.17282]
      epsilon: [0.06956614, 0.06956614, 0.190778]
      k: [1.026743, 1.026743, 14.25464]
      b0: [7.21, 9.35, 1.27]
      beta1: [33.44509, 33.44509, 3.005039]
      beta2: [37.2858, 37.2858, 0.3010086]
      beta3: [43.81607, 43.81607, 0.03178238]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09128788, 0.09128788, 0.2262051]
        delta_beta2_scale: [0.1017711, 0.1017711, 0.02265849]
        delta_beta3_scale: [0.1195952, 0.1195952, 0.002392426]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
