# Gain set optuna6r_base: the BASE of the realistic cascade studies (train/cascade_realistic.yaml), not a
# tuned result: the realistic attitude study (optuna5r) with the tuned6r outer loops, as
# gains_optuna6r_smc.yaml was at commit ba9e1a4 before that study's result replaced it. Kept so
# that the documented recipe reproduces optuna6r trial for trial (docs/results.md sec. 8).
# Below: the header the attitude study wrote.
# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-attitude_realistic-s7
# storage: sqlite:///results/tune/studies.db
# trial: 16
# cost: 4.045194930607142
# cost_terms: {"activity": 0.0514719669291797, "att_max": 2.5373547741411038, "att_rms": 1.456368189536859, "divergence": 0.0, "limit": 0.0, "pos_max": 0.0, "pos_rms": 0.0}
# raw_terms: {"activity": 5.147196692917969, "activity_available": true, "att_max": 5.0747095482822075, "att_rms": 1.456368189536859, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.0, "pos_rms": 0.0}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/attitude_realistic.yaml (sha1 ec87e69dab6e)
# training_runs: ["tuned_attitude_gust/s0", "tuned_attitude_payload/s0"]
# trials: 30
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 7
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.27693477259753174, "attitude.c": 0.6893684538143884, "attitude.epsilon": 0.2630408103470426, "attitude.k": 0.6534433224283948}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tuned5r_smc.yaml
# cost_weights: {"activity_weight": 0.01, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 0.5, "position_rms_weight": 1.0}
# git_commit: dfa237f-dirty
# shipped as gain set optuna6r by `scripts/tune_study.py ship-study`: attitude_controller from results/tune/gains_attitude_smc_realistic.yaml,
# position_controller (outer loops) from the tuned6r set of the same procedure
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: optuna6r
    attitude:
      c: [6.893685, 6.893685, 6.893685]
      epsilon: [0.05260816, 0.05260816, 0.05260816]
      k: [13.06887, 13.06887, 13.06887]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-9.692717, -7.200304, -8.308043]
      d_upper: [9.692717, 7.200304, 8.308043]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: optuna6r
    position:
      c: [0.4, 0.4, 0.4]
      epsilon: [0.008, 0.008, 0.008]
      k: [0.8, 0.8, 0.8]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.027, -0.064, -0.21]
      d_upper: [0.027, 0.064, 0.21]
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
      d_lower: [-2.7, -6.4, -15.0]
      d_upper: [2.7, 6.4, 15.0]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
