# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_wind_attitude_ulag3_realistic-s0
# storage: sqlite:///results/tune7x/gains_feso_smc_ro_realistic.optuna.db
# trial: 180
# cost: 1.4667251692734204
# cost_terms: {"activity": 0.2550268646819592, "att_max": 0.47914996944477883, "att_rms": 0.2220606200547205, "divergence": 0.0, "limit": 0.0, "pos_max": 0.4350620497586819, "pos_rms": 0.07542566533327985}
# raw_terms: {"activity": 1.275134323409796, "activity_available": true, "att_max": 3.669742326126498, "att_rms": 0.852811855973874, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.021753102487934096, "pos_rms": 0.007542566533327985}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_wind_attitude_ulag3_realistic.yaml (sha1 d0aebcc3b61e)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust@disturbance/s0", "train_attitude_wind_steps+attitude_max_weight=1@disturbance/s0", "train_attitude_wind_steps+flapping_time_constant_s=0.1+attitude_max_weight=1@disturbance/s0", "train_attitude_wind_steps+flapping_time_constant_s=0.025+attitude_max_weight=1@disturbance/s0"]
# trials: 1000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.input_lag": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.5605279071471209, "attitude.epsilon": 1.7518664364229162, "attitude.fuzzy": 0.2529050053783779, "attitude.input_lag": 0.7317208091231853, "attitude.k": 1.1748550947660545, "attitude.observer": 1.8183823285019232}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_wind12rv_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 513707f
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 200, at most 1000
# trials_done: 200
# converged: True: best 1.46673 after 200 trials, 1.47326 after 134 (0.443 %)
# shipped as gain set wind12rx by `scripts/tune_study.py ship-cascade` from results/tune7x/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: wind12rx
    attitude:
      observer_order: reduced
      input_lag_s: [0.03719361, 0.03719361, 0.007110542]
      c: [5.889618, 5.889618, 5.889618]
      epsilon: [0.01319127, 0.01319127, 0.01319127]
      k: [9.241609, 9.241609, 9.241609]
      b0: [1.15, 0.32, 0.65]
      beta1: [456.0594, 456.0594, 456.0594]
      beta2: [4902.384, 6933.02, 6933.02]
      beta3: [66058.51, 111096.7, 111096.7]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.5121911, 0.5121911, 0.5121911]
        delta_beta2_scale: [5.505765, 7.786336, 7.786336]
        delta_beta3_scale: [74.1889, 124.7703, 124.7703]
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
    gain_table: wind12rx
    position:
      observer_order: reduced
      c: [2.278705, 2.278705, 0.3230846]
      epsilon: [0.03021521, 0.03021521, 0.02393383]
      k: [1.243835, 1.243835, 0.2641744]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8480084, 0.8480084, 13.01]
      beta2: [0.0239706, 0.0239706, 5.642002]
      beta3: [0.0007142275, 0.0007142275, 2.579097]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05814279, 0.05814279, 0.06259695]
        delta_beta2_scale: [0.001643518, 0.001643518, 0.02714618]
        delta_beta3_scale: [4.89702e-05, 4.89702e-05, 0.01240919]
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
      acceleration_filter_s: 0.01432239
      jerk_feed_forward: true
      c: [0.8627158, 0.8627158, 13.87234]
      epsilon: [0.0969271, 0.0969271, 0.2221385]
      k: [0.7871072, 0.7871072, 11.87666]
      b0: [7.21, 9.35, 1.27]
      beta1: [31.26209, 31.26209, 3.180328]
      beta2: [32.57728, 32.57728, 0.3371495]
      beta3: [35.78412, 35.78412, 0.03767486]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1203295, 0.1203295, 0.2473008]
        delta_beta2_scale: [0.1253918, 0.1253918, 0.02621656]
        delta_beta3_scale: [0.137735, 0.137735, 0.002929579]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
