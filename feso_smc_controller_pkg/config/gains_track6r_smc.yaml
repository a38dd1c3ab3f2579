# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_realistic-s0
# storage: sqlite:////work/wt22b/results/tune22/gains_smc_realistic.optuna.db
# trial: 154
# cost: 3.6155231962246894
# cost_terms: {"activity": 0.24521954651246508, "att_max": 1.5801269836144711, "att_rms": 0.6723014367566357, "divergence": 0.0, "limit": 0.0, "pos_max": 0.9598826771456729, "pos_rms": 0.15799255219544486}
# raw_terms: {"activity": 4.904390930249301, "activity_available": true, "att_max": 3.1602539672289423, "att_rms": 0.6723014367566357, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.04799413385728364, "pos_rms": 0.015799255219544485}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 400
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.9780957569641475, "attitude.c": 0.5649209728247483, "attitude.epsilon": 0.8509942111502982, "attitude.k": 1.926303875126204, "position.bound.h": 0.3434927839950016, "position.bound.v": 0.26134567580590734, "position.c.h": 0.3309529344783734, "position.c.v": 3.8915115273219296, "position.epsilon.h": 0.490186647380443, "position.epsilon.v": 0.9739865390126267, "position.k.h": 0.3269039156934902, "position.k.v": 2.5111879720346297, "velocity.bound.h": 0.4894790690633801, "velocity.bound.v": 2.6945751247756706, "velocity.c.h": 0.8082159223359715, "velocity.c.v": 0.5925367198164531, "velocity.epsilon.h": 0.48603482812083293, "velocity.epsilon.v": 0.7305070204157099, "velocity.k.h": 0.7834899266000274, "velocity.k.v": 1.6205256887365704}
# base_gains: /work/wt22b/feso_smc_controller_pkg/config/gains_optuna6r_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: f9c59bc
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 400
# trials_done: 168
# converged: True: best 3.61552 after 168 trials, 3.6489 after 112 (0.915 %)
# shipped as gain set track6r by `scripts/tune_study.py ship-cascade` from results/tune22/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: track6r
    attitude:
      c: [12.19624, 12.19624, 12.19624]
      epsilon: [0.02873026, 0.02873026, 0.02873026]
      k: [14.72805, 14.72805, 14.72805]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-2.67658, -1.988316, -2.294212]
      d_upper: [2.67658, 1.988316, 2.294212]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: track6r
    position:
      c: [0.1517198, 0.1517198, 1.783998]
      epsilon: [0.001971278, 0.001971278, 0.003916871]
      k: [0.2074657, 0.2074657, 1.593696]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.03166754, -0.07506382, -0.1873991]
      d_upper: [0.03166754, 0.07506382, 0.1873991]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [4.637802, 4.637802, 3.400165]
      epsilon: [0.04651837, 0.04651837, 0.06991679]
      k: [1.896087, 1.896087, 3.921758]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-1.021025, -2.420207, -31.22627]
      d_upper: [1.021025, 2.420207, 31.22627]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
