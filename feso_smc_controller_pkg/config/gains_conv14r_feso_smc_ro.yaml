# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_gusts_realistic-s0
# storage: sqlite:////work/main/results/tune14/gains_feso_smc_ro_realistic.optuna.db
# trial: 794
# cost: 1.408716495264947
# cost_terms: {"activity": 0.22905229673014058, "att_max": 0.28369008618586894, "att_rms": 0.13927309445925226, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6410743471234872, "pos_rms": 0.11562667076619788}
# raw_terms: {"activity": 1.1452614836507027, "activity_available": true, "att_max": 3.6012346194561693, "att_rms": 0.6799935208007836, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03205371735617436, "pos_rms": 0.011562667076619789}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_gusts_realistic.yaml (sha1 c4c6430d16db)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_gust_train+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_gust_train+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.6783683930952275, "attitude.epsilon": 0.7621510425860596, "attitude.fuzzy": 0.2810882082056182, "attitude.k": 1.7258389692433431, "attitude.observer": 0.9555278305890222, "position.c.h": 0.8174316269572692, "position.c.v": 0.6570433205281814, "position.epsilon.h": 0.2727962136953616, "position.epsilon.v": 3.9765698278933934, "position.fuzzy.h": 0.2802472253602813, "position.fuzzy.v": 1.1164117864819008, "position.k.h": 1.0986658825876783, "position.k.v": 0.8741726775413642, "position.observer.h": 0.3865660671014101, "position.observer.v": 1.1208963241067003, "velocity.acceleration_filter": 1.0047086596555757, "velocity.c.h": 0.9721883433616729, "velocity.c.v": 0.5153804392259347, "velocity.epsilon.h": 0.273207445392929, "velocity.epsilon.v": 2.9614331501879767, "velocity.fuzzy.h": 3.239144927810226, "velocity.fuzzy.v": 0.33797636003408826, "velocity.k.h": 2.241745864272881, "velocity.k.v": 0.39583519754000585, "velocity.observer.h": 0.5921702452194355, "velocity.observer.v": 1.1271066863979544}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 13d1be6
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 884
# converged: True: best 1.40872 after 884 trials, 1.41547 after 590 (0.477 %)
# shipped as gain set conv14r by `scripts/tune_study.py ship-cascade` from results/tune14/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: conv14r
    attitude:
      observer_order: reduced
      c: [7.832889, 7.832889, 7.832889]
      epsilon: [0.005878515, 0.005878515, 0.005878515]
      k: [14.24691, 14.24691, 14.24691]
      b0: [1.15, 0.32, 0.65]
      beta1: [16.83639, 16.83639, 16.83639]
      beta2: [6.68132, 9.44881, 9.44881]
      beta3: [3.32362, 5.589639, 5.589639]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.02728477, 0.02728477, 0.02728477]
        delta_beta2_scale: [0.01082763, 0.0153126, 0.0153126]
        delta_beta3_scale: [0.005386201, 0.009058472, 0.009058472]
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
    gain_table: conv14r
    position:
      observer_order: reduced
      c: [1.492291, 1.492291, 0.1922164]
      epsilon: [0.00722865, 0.00722865, 0.0901138]
      k: [1.425373, 1.425373, 0.2193361]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.3711241, 0.3711241, 19.59818]
      beta2: [0.004591101, 0.004591101, 12.80295]
      beta3: [5.986784e-05, 5.986784e-05, 8.816232]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.007497311, 0.007497311, 0.04708986]
        delta_beta2_scale: [9.274768e-05, 9.274768e-05, 0.0307625]
        delta_beta3_scale: [1.209427e-06, 1.209427e-06, 0.02118336]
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
      acceleration_filter_s: 0.01756004
      jerk_feed_forward: true
      c: [0.8339964, 0.8339964, 6.65903]
      epsilon: [0.02026045, 0.02026045, 0.676888]
      k: [1.381529, 1.381529, 5.691239]
      b0: [7.21, 9.35, 1.27]
      beta1: [16.94161, 16.94161, 2.980484]
      beta2: [9.567269, 9.567269, 0.2961094]
      beta3: [5.695084, 5.695084, 0.0310096]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1972679, 0.1972679, 0.07229544]
        delta_beta2_scale: [0.1114012, 0.1114012, 0.007182511]
        delta_beta3_scale: [0.06631346, 0.06631346, 0.0007521775]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
