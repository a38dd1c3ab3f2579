# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 672
# cost: 1.6438656421751014
# cost_terms: {"activity": 0.2660255668540554, "att_max": 0.4108346131775869, "att_rms": 0.21807736327809807, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6415824798184278, "pos_rms": 0.10734561904693343}
# raw_terms: {"activity": 1.330127834270277, "activity_available": true, "att_max": 4.450269129940108, "att_rms": 1.0050528310590148, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03207912399092139, "pos_rms": 0.010734561904693343}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.767802158084651, "attitude.epsilon": 1.0935958654218862, "attitude.fuzzy": 0.37241893164102957, "attitude.k": 0.5646339391743922, "attitude.observer": 3.9212416691763328, "position.c.h": 1.0375348218010454, "position.c.v": 1.0840667460060394, "position.epsilon.h": 0.37238148749264954, "position.epsilon.v": 0.31428900493944933, "position.fuzzy.h": 3.8954604969503226, "position.fuzzy.v": 0.5955456493603498, "position.k.h": 1.514785669424946, "position.k.v": 0.40526198342989517, "position.observer.h": 0.2754715163734999, "position.observer.v": 1.5093442568922297, "velocity.acceleration_filter": 1.887095019742746, "velocity.c.h": 0.4454542672916225, "velocity.c.v": 3.2600822284294333, "velocity.epsilon.h": 0.34356969509458074, "velocity.epsilon.v": 3.4475420750469463, "velocity.fuzzy.h": 3.1404541136543305, "velocity.fuzzy.v": 0.42702299068393884, "velocity.k.h": 1.1192091043269319, "velocity.k.v": 0.5548178147033063, "velocity.observer.h": 0.8975671130544682, "velocity.observer.v": 0.4171098986640676}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 672 (the study's best) of the 728 finished trials, written at 2026-12-25 03:41 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 672, position cost 0.748928 (terms pos_rms + pos_max), activity 1.33013 rad/s, training cost 1.64387
# front_level: activity <= 0.65 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.42638 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a065 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a065_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a065
    attitude:
      observer_order: reduced
      c: [8.93615, 8.93615, 8.93615]
      epsilon: [0.01006536, 0.01006536, 0.01006536]
      k: [9.601515, 9.601515, 9.601515]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.8246, 17.8246, 17.8246]
      beta2: [7.488657, 10.59056, 10.59056]
      beta3: [3.943881, 6.632791, 6.632791]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.1043639, 0.1043639, 0.1043639]
        delta_beta2_scale: [0.04384644, 0.06200827, 0.06200827]
        delta_beta3_scale: [0.0230916, 0.03883529, 0.03883529]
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
    gain_table: front9r_a065
    position:
      observer_order: reduced
      c: [1.576492, 1.576492, 0.27968]
      epsilon: [0.0276344, 0.0276344, 0.02715253]
      k: [1.229556, 1.229556, 0.2612016]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8882158, 0.8882158, 14.73603]
      beta2: [0.02629757, 0.02629757, 7.238358]
      beta3: [0.0008207133, 0.0008207133, 3.747813]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.06840281, 0.06840281, 0.07382247]
        delta_beta2_scale: [0.002025213, 0.002025213, 0.03626165]
        delta_beta3_scale: [6.320431e-05, 6.320431e-05, 0.01877524]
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
      acceleration_filter_s: 0.01150426
      jerk_feed_forward: true
      c: [1.179309, 1.179309, 12.47927]
      epsilon: [0.09174809, 0.09174809, 0.2140023]
      k: [0.843853, 0.843853, 13.81378]
      b0: [7.21, 9.35, 1.27]
      beta1: [26.85677, 26.85677, 3.0051]
      beta2: [24.04287, 24.04287, 0.3010207]
      beta3: [22.68807, 22.68807, 0.03178428]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09332943, 0.09332943, 0.1984348]
        delta_beta2_scale: [0.0835509, 0.0835509, 0.01987719]
        delta_beta3_scale: [0.0788428, 0.0788428, 0.002098801]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
