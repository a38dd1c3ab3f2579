# Gain set optuna6r_base: the BASE of the realistic cascade studies (train/cascade_realistic.yaml), not a
# tuned result: the realistic attitude study (optuna5r) with the tuned6r outer loops, as
# gains_optuna6r_eso_smc.yaml was at commit ba9e1a4 before that study's result replaced it. Kept so
# that the documented recipe reproduces optuna6r trial for trial (docs/results.md sec. 8).
# Below: the header the attitude study wrote.
# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: eso_smc-realistic-attitude_realistic-s7
# storage: sqlite:///results/tune/studies_eso_smc.db
# trial: 28
# cost: 3.2244120812982127
# cost_terms: {"activity": 0.01279635469568648, "att_max": 2.2182741163085247, "att_rms": 0.9933416102940018, "divergence": 0.0, "limit": 0.0, "pos_max": 0.0, "pos_rms": 0.0}
# raw_terms: {"activity": 1.2796354695686478, "activity_available": true, "att_max": 4.436548232617049, "att_rms": 0.9933416102940018, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.0, "pos_rms": 0.0}
# controller: eso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/attitude_realistic.yaml (sha1 ec87e69dab6e)
# training_runs: ["tuned_attitude_gust/s0", "tuned_attitude_payload/s0"]
# trials: 30
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 7
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.309507025176187, "attitude.epsilon": 2.203194051742128, "attitude.k": 0.45256577881928556, "attitude.observer": 3.173091405417132}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tuned5r_feso_smc.yaml
# cost_weights: {"activity_weight": 0.01, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 0.5, "position_rms_weight": 1.0}
# git_commit: f8fa8ff-dirty
# shipped as gain set optuna6r by `scripts/tune_study.py ship-study`: attitude_controller from results/tune/gains_attitude_eso_smc_realistic.yaml,
# position_controller (outer loops) from the tuned6r set of the same procedure
attitude_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: optuna6r
    attitude:
      c: [3.09507, 3.09507, 3.09507]
      epsilon: [0.4406388, 0.4406388, 0.4406388]
      k: [9.051316, 9.051316, 9.051316]
      b0: [1.15, 0.32, 0.65]
      beta1: [190.3855, 190.3855, 190.3855]
      beta2: [854.3413, 1208.221, 1208.221]
      beta3: [4805.794, 8082.351, 8082.351]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.903855, 1.903855, 1.903855]
        delta_beta2_scale: [8.543413, 12.08221, 12.08221]
        delta_beta3_scale: [48.05794, 80.82351, 80.82351]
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
    controller_type: eso_smc
    gain_table: optuna6r
    position:
      c: [0.4, 0.4, 0.4]
      epsilon: [0.008, 0.008, 0.008]
      k: [0.8, 0.8, 0.8]
      b0: [2.41, 0.79, 0.92]
      beta1: [2.4, 2.4, 2.4]
      beta2: [0.192, 0.192, 0.192]
      beta3: [0.01619086, 0.01619086, 0.01619086]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.024, 0.024, 0.024]
        delta_beta2_scale: [0.00192, 0.00192, 0.00192]
        delta_beta3_scale: [0.0001619086, 0.0001619086, 0.0001619086]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.0, 2.0, 2.0]
      epsilon: [0.04, 0.04, 0.04]
      k: [4.0, 4.0, 4.0]
      b0: [7.21, 9.35, 1.27]
      beta1: [12.0, 12.0, 12.0]
      beta2: [4.8, 4.8, 4.8]
      beta3: [2.023858, 2.023858, 2.023858]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.12, 0.12, 0.12]
        delta_beta2_scale: [0.048, 0.048, 0.048]
        delta_beta3_scale: [0.02023858, 0.02023858, 0.02023858]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
