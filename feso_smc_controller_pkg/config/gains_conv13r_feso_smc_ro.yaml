# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_conv_realistic-s0
# storage: sqlite:////work/main/results/tune13/gains_feso_smc_ro_realistic.optuna.db
# trial: 323
# cost: 1.5720086355340506
# cost_terms: {"activity": 0.23347862155781424, "att_max": 0.36964073320589996, "att_rms": 0.1879302996523911, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6724261951208936, "pos_rms": 0.10853278599705166}
# raw_terms: {"activity": 1.1673931077890711, "activity_available": true, "att_max": 3.8296060498267943, "att_rms": 0.7703008499486581, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03362130975604468, "pos_rms": 0.010853278599705165}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_conv_realistic.yaml (sha1 052fa22d3a26)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.5390098658916563, "attitude.epsilon": 1.1636765168990593, "attitude.fuzzy": 0.3466340285341682, "attitude.k": 1.8346012176341786, "attitude.observer": 1.0471535875220617, "position.c.h": 0.9384619206780106, "position.c.v": 0.5007728567528346, "position.epsilon.h": 0.3608822217406577, "position.epsilon.v": 3.231392185275169, "position.fuzzy.h": 0.5792608017640518, "position.fuzzy.v": 3.6608829338824105, "position.k.h": 0.938932510480134, "position.k.v": 2.042205089033164, "position.observer.h": 0.3128666004810577, "position.observer.v": 0.48938085479674454, "velocity.acceleration_filter": 1.232855257363095, "velocity.c.h": 1.0195680147767587, "velocity.c.v": 0.4848130950365854, "velocity.epsilon.h": 0.36154789246052815, "velocity.epsilon.v": 2.5270105416774173, "velocity.fuzzy.h": 3.952970852535196, "velocity.fuzzy.v": 0.2913691428559569, "velocity.k.h": 1.946387184601287, "velocity.k.v": 0.5227136960410134, "velocity.observer.h": 0.7854528291261862, "velocity.observer.v": 1.1510987888152353}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 05f1e5e-dirty
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 400
# converged: True: best 1.57201 after 400 trials, 1.57618 after 267 (0.265 %)
# shipped as gain set conv13r by `scripts/tune_study.py ship-cascade` from results/tune13/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: conv13r
    attitude:
      observer_order: reduced
      c: [6.223764, 6.223764, 6.223764]
      epsilon: [0.008975504, 0.008975504, 0.008975504]
      k: [15.14475, 15.14475, 15.14475]
      b0: [1.15, 0.32, 0.65]
      beta1: [18.45084, 18.45084, 18.45084]
      beta2: [8.024101, 11.34779, 11.34779]
      beta3: [4.374339, 7.356732, 7.356732]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.03687361, 0.03687361, 0.03687361]
        delta_beta2_scale: [0.016036, 0.02267836, 0.02267836]
        delta_beta3_scale: [0.008742027, 0.01470228, 0.01470228]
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
    gain_table: conv13r
    position:
      observer_order: reduced
      c: [1.713242, 1.713242, 0.1464998]
      epsilon: [0.009562783, 0.009562783, 0.07322719]
      k: [1.21814, 1.21814, 0.5124038]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.3003686, 0.3003686, 8.556521]
      beta2: [0.003007377, 0.003007377, 2.440469]
      beta3: [3.173949e-05, 3.173949e-05, 0.7337154]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.0125422, 0.0125422, 0.06741714]
        delta_beta2_scale: [0.000125576, 0.000125576, 0.01922853]
        delta_beta3_scale: [1.325315e-06, 1.325315e-06, 0.00578097]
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
      acceleration_filter_s: 0.02154752
      jerk_feed_forward: true
      c: [0.8746413, 0.8746413, 6.264081]
      epsilon: [0.02681158, 0.02681158, 0.577593]
      k: [1.199507, 1.199507, 7.515473]
      b0: [7.21, 9.35, 1.27]
      beta1: [22.47129, 22.47129, 3.043928]
      beta2: [16.83197, 16.83197, 0.3088498]
      beta3: [13.28987, 13.28987, 0.03303231]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.3193178, 0.3193178, 0.06365253]
        delta_beta2_scale: [0.2391829, 0.2391829, 0.006458453]
        delta_beta3_scale: [0.1888493, 0.1888493, 0.0006907491]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
