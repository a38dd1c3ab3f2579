# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 1425
# cost: 1.6024488607052425
# cost_terms: {"activity": 0.29129537636194575, "att_max": 0.39892588801680207, "att_rms": 0.20362486882997777, "divergence": 0.0, "limit": 0.0, "pos_max": 0.596217107577724, "pos_rms": 0.11238561991879305}
# raw_terms: {"activity": 1.456476881809729, "activity_available": true, "att_max": 3.8689974119111405, "att_rms": 0.85446491989807, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.02981085537888619, "pos_rms": 0.011238561991879307}
# controller: feso_smc_ro
# profile: realistic
# training_set: results/tune22h/c/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.9920997755527334, "attitude.epsilon": 0.8380192583142373, "attitude.fuzzy": 0.3667160659312899, "attitude.k": 0.4854535123236933, "attitude.observer": 3.87622918716728, "position.c.h": 1.2014706762896044, "position.c.v": 1.1339424516954781, "position.epsilon.h": 0.35707283982816823, "position.epsilon.v": 0.2623020631508196, "position.fuzzy.h": 3.6462682224026084, "position.fuzzy.v": 0.25585538536150193, "position.k.h": 1.5983280317206874, "position.k.v": 0.3892896404907841, "position.observer.h": 0.2977512648157434, "position.observer.v": 1.790844648153707, "velocity.acceleration_filter": 2.866952359751794, "velocity.c.h": 0.32403291819114044, "velocity.c.v": 3.375377797794908, "velocity.epsilon.h": 0.27769907195788646, "velocity.epsilon.v": 3.682188028643696, "velocity.fuzzy.h": 3.248622083932882, "velocity.fuzzy.v": 0.46412000776787754, "velocity.k.h": 0.8173690199020023, "velocity.k.v": 0.5774714995903363, "velocity.observer.h": 0.9561393639987615, "velocity.observer.v": 0.36703998397302673}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 1496
# converged: True: best 1.60245 after 1496 trials, 1.61622 after 998 (0.852 %)
# tracklag12r: the same study and trial as tracklag11r (the complete set of the converged studies of this training set)
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22h/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag12r
    attitude:
      observer_order: reduced
      c: [11.54666, 11.54666, 11.54666]
      epsilon: [0.007713058, 0.007713058, 0.007713058]
      k: [8.255064, 8.255064, 8.255064]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.61999, 17.61999, 17.61999]
      beta2: [7.317717, 10.34881, 10.34881]
      beta3: [3.809617, 6.406986, 6.406986]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.1015861, 0.1015861, 0.1015861]
        delta_beta2_scale: [0.04218947, 0.059665, 0.059665]
        delta_beta3_scale: [0.02196392, 0.03693876, 0.03693876]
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
    gain_table: tracklag12r
    position:
      observer_order: reduced
      c: [1.825585, 1.825585, 0.2925475]
      epsilon: [0.02649835, 0.02649835, 0.02266119]
      k: [1.297367, 1.297367, 0.2509071]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9600534, 0.9600534, 17.48438]
      beta2: [0.03072341, 0.03072341, 10.19012]
      beta3: [0.001036388, 0.001036388, 6.260178]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.06920548, 0.06920548, 0.03763029]
        delta_beta2_scale: [0.002214697, 0.002214697, 0.0219314]
        delta_beta3_scale: [7.470802e-05, 7.470802e-05, 0.0134733]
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
      acceleration_filter_s: 0.01747774
      jerk_feed_forward: true
      c: [0.8578548, 0.8578548, 12.92061]
      epsilon: [0.07415776, 0.07415776, 0.2285677]
      k: [0.6162738, 0.6162738, 14.3778]
      b0: [7.21, 9.35, 1.27]
      beta1: [28.60935, 28.60935, 2.644367]
      beta2: [27.28317, 27.28317, 0.2330892]
      beta3: [27.42587, 27.42587, 0.02165714]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1028441, 0.1028441, 0.189784]
        delta_beta2_scale: [0.09807681, 0.09807681, 0.01672861]
        delta_beta3_scale: [0.0985897, 0.0985897, 0.001554315]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
