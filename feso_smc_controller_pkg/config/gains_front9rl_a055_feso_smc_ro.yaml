# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/late_feso_smc_ro.optuna.db
# trial: 1460
# cost: 1.6270170217890154
# cost_terms: {"activity": 0.2392275446204419, "att_max": 0.4154448874944719, "att_rms": 0.22746185587382028, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6301241998237557, "pos_rms": 0.1147585339765255}
# raw_terms: {"activity": 1.1961377231022094, "activity_available": true, "att_max": 3.9958826373902245, "att_rms": 0.8881996711390832, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.031506209991187785, "pos_rms": 0.01147585339765255}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 1496
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.9253279307722375, "attitude.epsilon": 1.0502339104651817, "attitude.fuzzy": 0.41285844405690214, "attitude.k": 0.46811604065070667, "attitude.observer": 3.614633792662297, "position.c.h": 1.3244629514348383, "position.c.v": 0.5996928881111235, "position.epsilon.h": 0.363513800621171, "position.epsilon.v": 0.28823374684733455, "position.fuzzy.h": 2.8345901935175988, "position.fuzzy.v": 0.48451984023946254, "position.k.h": 1.6204236825771399, "position.k.v": 0.5051169330583966, "position.observer.h": 0.2830933109627514, "position.observer.v": 1.1978521392663015, "velocity.acceleration_filter": 2.5084014202209746, "velocity.c.h": 0.27108161925190033, "velocity.c.v": 3.3057545752388853, "velocity.epsilon.h": 0.2721278480045885, "velocity.epsilon.v": 3.838516963287747, "velocity.fuzzy.h": 3.8229041949665876, "velocity.fuzzy.v": 0.527675319652933, "velocity.k.h": 0.9560184074937973, "velocity.k.v": 0.5922875143564553, "velocity.observer.h": 0.9338719846146937, "velocity.observer.v": 0.25856477160736746}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2a1e542
# search_space_rule: per_axis_filter
# exported: trial 1460 (not the study's best: trial 1425, cost 1.60245) of the 1496 finished trials, written at 2026-12-25 04:31 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 1460, position cost 0.744883 (terms pos_rms + pos_max), activity 1.19614 rad/s, training cost 1.62702
# front_level: activity <= 0.55 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/late_smc.optuna.db) = 1.20693 rad/s; the least position cost of the 1496 finished, non-diverged trials of the 1496 there
# shipped as gain set front9rl_a055 by `scripts/tune_study.py ship-cascade` from results/front22h/expl/gains_front9rl_a055_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9rl_a055
    attitude:
      observer_order: reduced
      c: [10.76953, 10.76953, 10.76953]
      epsilon: [0.009666264, 0.009666264, 0.009666264]
      k: [7.960243, 7.960243, 7.960243]
      b0: [1.15, 0.32, 0.65]
      beta1: [16.43087, 16.43087, 16.43087]
      beta2: [6.363343, 8.999126, 8.999126]
      beta3: [3.089199, 5.195393, 5.195393]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.1066499, 0.1066499, 0.1066499]
        delta_beta2_scale: [0.04130335, 0.05841179, 0.05841179]
        delta_beta3_scale: [0.02005144, 0.03372236, 0.03372236]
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
    gain_table: front9rl_a055
    position:
      observer_order: reduced
      c: [2.012467, 2.012467, 0.1547157]
      epsilon: [0.02697633, 0.02697633, 0.02490152]
      k: [1.315302, 1.315302, 0.3255607]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9127911, 0.9127911, 11.69487]
      beta2: [0.02777291, 0.02777291, 4.559003]
      beta3: [0.0008907384, 0.0008907384, 1.873366]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05115148, 0.05115148, 0.04766504]
        delta_beta2_scale: [0.001556353, 0.001556353, 0.01858121]
        delta_beta3_scale: [4.991566e-05, 4.991566e-05, 0.007635311]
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
      acceleration_filter_s: 0.01529192
      jerk_feed_forward: true
      c: [0.7176699, 0.7176699, 12.6541]
      epsilon: [0.07267, 0.07267, 0.2382717]
      k: [0.7208117, 0.7208117, 14.74669]
      b0: [7.21, 9.35, 1.27]
      beta1: [27.94307, 27.94307, 1.862849]
      beta2: [26.02718, 26.02718, 0.1156735]
      beta3: [25.55399, 25.55399, 0.007571274]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1182061, 0.1182061, 0.152003]
        delta_beta2_scale: [0.1101014, 0.1101014, 0.009438613]
        delta_beta3_scale: [0.1080997, 0.1080997, 0.0006177933]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
