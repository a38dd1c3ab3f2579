# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 91
# cost: 2.0754045042687923
# cost_terms: {"activity": 0.2215658395585279, "att_max": 0.5170382880687736, "att_rms": 0.3219607170373455, "divergence": 0.0, "limit": 0.0, "pos_max": 0.8807378370382357, "pos_rms": 0.1341018225659094}
# raw_terms: {"activity": 1.1078291977926396, "activity_available": true, "att_max": 3.7259440328856877, "att_rms": 0.8624866283613776, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.044036891851911786, "pos_rms": 0.013410182256590943}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.047094664043078, "attitude.epsilon": 0.640384758175211, "attitude.fuzzy": 0.5421460037573957, "attitude.k": 0.5895803014746511, "attitude.observer": 0.7470186876522479, "position.c.h": 0.6554096603520294, "position.c.v": 1.170352917699184, "position.epsilon.h": 0.38702969258975667, "position.epsilon.v": 0.2513178363115991, "position.fuzzy.h": 0.8512224654841416, "position.fuzzy.v": 1.395175755499011, "position.k.h": 0.642130108857677, "position.k.v": 0.536846078758039, "position.observer.h": 0.2975141622538616, "position.observer.v": 0.8201811427638798, "velocity.acceleration_filter": 2.016771335435674, "velocity.c.h": 0.32906752011994944, "velocity.c.v": 2.7181499361665473, "velocity.epsilon.h": 0.5524954502289487, "velocity.epsilon.v": 2.4143291611871875, "velocity.fuzzy.h": 3.1482327024771477, "velocity.fuzzy.v": 0.3535736031016259, "velocity.k.h": 0.8398944074993564, "velocity.k.v": 0.6555280401894575, "velocity.observer.h": 0.6071108889854552, "velocity.observer.v": 0.3504271044721797}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 91 (not the study's best: trial 672, cost 1.64387) of the 728 finished trials, written at 2026-12-25 03:41 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 91, position cost 1.01484 (terms pos_rms + pos_max), activity 1.10783 rad/s, training cost 2.0754
# front_level: activity <= 0.52 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.1411 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a052 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a052_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a052
    attitude:
      observer_order: reduced
      c: [12.18673, 12.18673, 12.18673]
      epsilon: [0.005894047, 0.005894047, 0.005894047]
      k: [10.02572, 10.02572, 10.02572]
      b0: [1.15, 0.32, 0.65]
      beta1: [3.395688, 3.395688, 3.395688]
      beta2: [0.2717813, 0.3843569, 0.3843569]
      beta3: [0.02726763, 0.0458585, 0.0458585]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.02894295, 0.02894295, 0.02894295]
        delta_beta2_scale: [0.002316512, 0.003276045, 0.003276045]
        delta_beta3_scale: [0.0002324139, 0.0003908719, 0.0003908719]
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
    gain_table: front9r_a052
    position:
      observer_order: reduced
      c: [0.9958681, 0.9958681, 0.3019411]
      epsilon: [0.02872145, 0.02872145, 0.02171223]
      k: [0.5212188, 0.5212188, 0.3460109]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9592889, 0.9592889, 8.007595]
      beta2: [0.0306745, 0.0306745, 2.137386]
      beta3: [0.001033914, 0.001033914, 0.6013707]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01614318, 0.01614318, 0.09397749]
        delta_beta2_scale: [0.0005161987, 0.0005161987, 0.02508444]
        delta_beta3_scale: [1.739898e-05, 1.739898e-05, 0.00705771]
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
      acceleration_filter_s: 0.0122948
      jerk_feed_forward: true
      c: [0.8711836, 0.8711836, 10.40481]
      epsilon: [0.1475404, 0.1475404, 0.1498668]
      k: [0.6332574, 0.6332574, 16.32125]
      b0: [7.21, 9.35, 1.27]
      beta1: [18.16581, 18.16581, 2.524678]
      beta2: [10.99989, 10.99989, 0.2124666]
      beta3: [7.02103, 7.02103, 0.01884751]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.06328401, 0.06328401, 0.1380364]
        delta_beta2_scale: [0.03832019, 0.03832019, 0.01161657]
        delta_beta3_scale: [0.02445906, 0.02445906, 0.001030484]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
