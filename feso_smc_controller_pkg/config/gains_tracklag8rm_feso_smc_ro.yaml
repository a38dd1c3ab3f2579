# Gain set tracklag8rm (issue 22 F): tracklag8r with the velocity loop's acceleration measured
# (velocity.acceleration_source: measured; HeliState.acceleration_ground, docs/control.md
# "Acceleration source"), every gain as tracklag8r's. The base of the tracklag10r studies.
# tracklag8r's header follows.
# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_realistic-s0
# storage: sqlite:///results/tune22e/gains_feso_smc_ro_realistic.optuna.db
# trial: 741
# cost: 1.4998622979720233
# cost_terms: {"activity": 0.1511312563784045, "att_max": 0.3949576415415615, "att_rms": 0.20859026492428104, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6477046555408236, "pos_rms": 0.09747847958695269}
# raw_terms: {"activity": 3.0226251275680895, "activity_available": true, "att_max": 3.8170124174765165, "att_rms": 0.8163379988489865, "diverged_runs": 0, "limit": 0.000867037282603152, "pos_max": 0.03238523277704118, "pos_rms": 0.00974784795869527}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_realistic.yaml (sha1 ad2804a0912e)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.46113433677085036, "attitude.epsilon": 0.2996264028409873, "attitude.fuzzy": 1.4334805689884211, "attitude.k": 2.7808583652118473, "attitude.observer": 3.2987540748843847, "position.c.h": 3.925189521992907, "position.c.v": 0.2780401310460592, "position.epsilon.h": 3.970258591184758, "position.epsilon.v": 0.9038730815715846, "position.fuzzy.h": 0.3887320650268561, "position.fuzzy.v": 0.5242405698528327, "position.k.h": 3.585817227175401, "position.k.v": 0.8206359698791629, "position.observer.h": 1.6055281824830365, "position.observer.v": 2.590869729412769, "velocity.acceleration_filter": 0.304813984634885, "velocity.c.h": 1.3144935999400607, "velocity.c.v": 2.3866185392164265, "velocity.epsilon.h": 2.1454113768942835, "velocity.epsilon.v": 1.7788553275687229, "velocity.fuzzy.h": 0.6112741817515657, "velocity.fuzzy.v": 3.708461368146714, "velocity.k.h": 1.3552866161256534, "velocity.k.v": 2.093606865345737, "velocity.observer.h": 3.5671718282118485, "velocity.observer.v": 1.0110170929434308}
# base_gains: /work/wt22e/feso_smc_controller_pkg/config/gains_tracklag7r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 3e3db5b-dirty
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 800
# converged: False: best 1.49986 after 800 trials, 1.56068 after 534 (3.897 %)
# shipped as gain set tracklag8r by `scripts/tune_study.py ship-cascade` from results/tune22e/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag8r
    attitude:
      observer_order: reduced
      c: [11.63861, 11.63861, 11.63861]
      epsilon: [0.009203915, 0.009203915, 0.009203915]
      k: [17.00485, 17.00485, 17.00485]
      b0: [1.15, 0.32, 0.65]
      beta1: [4.545653, 4.545653, 4.545653]
      beta2: [0.4870311, 0.688766, 0.688766]
      beta3: [0.06541133, 0.1100083, 0.1100083]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.07146527, 0.07146527, 0.07146527]
        delta_beta2_scale: [0.007656942, 0.01082856, 0.01082856]
        delta_beta3_scale: [0.001028375, 0.001729513, 0.001729513]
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
    gain_table: tracklag8r
    position:
      observer_order: reduced
      c: [1.519459, 1.519459, 0.2579915]
      epsilon: [0.07420993, 0.07420993, 0.0863935]
      k: [0.8117028, 0.8117028, 0.6445254]
      b0: [2.41, 0.79, 0.92]
      beta1: [3.224347, 3.224347, 9.763203]
      beta2: [0.346547, 0.346547, 3.177338]
      beta3: [0.039261, 0.039261, 1.089966]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.06374386, 0.06374386, 0.08212685]
        delta_beta2_scale: [0.006851072, 0.006851072, 0.02672735]
        delta_beta3_scale: [0.0007761716, 0.0007761716, 0.009168653]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      observer_order: reduced
      acceleration_filter_s: 0.00609628
      jerk_feed_forward: true
      c: [2.647431, 2.647431, 3.8279]
      epsilon: [0.2670436, 0.2670436, 0.06207389]
      k: [0.7539726, 0.7539726, 24.89786]
      b0: [7.21, 9.35, 1.27]
      beta1: [29.92174, 29.92174, 7.204575]
      beta2: [29.84368, 29.84368, 1.730196]
      beta3: [31.37594, 31.37594, 0.4379867]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.03311, 0.03311, 1.114079]
        delta_beta2_scale: [0.03302363, 0.03302363, 0.2675486]
        delta_beta3_scale: [0.03471913, 0.03471913, 0.06772804]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
