# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc_bl-realistic-track_realistic-s0
# storage: sqlite:////work/wt22b/results/tune22/gains_smc_bl_realistic.optuna.db
# trial: 131
# cost: 3.227524370016564
# cost_terms: {"activity": 0.20006613215718197, "att_max": 1.4434173848554268, "att_rms": 0.6531467862471646, "divergence": 0.0, "limit": 0.0, "pos_max": 0.8105594233695324, "pos_rms": 0.120334643387258}
# raw_terms: {"activity": 4.00132264314364, "activity_available": true, "att_max": 2.8868347697108536, "att_rms": 0.6531467862471646, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.04052797116847662, "pos_rms": 0.0120334643387258}
# controller: smc_bl
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.boundary_layer": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.boundary_layer.h": [0.25, 4.0], "position.boundary_layer.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.boundary_layer.h": [0.25, 4.0], "velocity.boundary_layer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.046893427748684, "attitude.boundary_layer": 0.3523459465987811, "attitude.c": 0.6405775074962167, "attitude.epsilon": 0.5962228346064941, "attitude.k": 0.4762397994689871, "position.bound.h": 0.5084081266072389, "position.bound.v": 0.5337645089072105, "position.boundary_layer.h": 0.7394785502018154, "position.boundary_layer.v": 1.5402463326508757, "position.c.h": 3.19187038707889, "position.c.v": 0.8198522281559829, "position.epsilon.h": 1.4460728430651004, "position.epsilon.v": 0.6077583944698924, "position.k.h": 1.4527247326850161, "position.k.v": 3.8693245702298213, "velocity.bound.h": 0.4253631866176896, "velocity.bound.v": 2.008319492835703, "velocity.boundary_layer.h": 2.404018488669476, "velocity.boundary_layer.v": 1.0083784976592207, "velocity.c.h": 0.9370278070539811, "velocity.c.v": 1.3244621549321036, "velocity.epsilon.h": 0.3742581591784412, "velocity.epsilon.v": 2.9519467202274208, "velocity.k.h": 1.1337539190521688, "velocity.k.v": 1.6251188402054992}
# base_gains: /work/wt22b/feso_smc_controller_pkg/config/gains_optuna6r_smc_bl.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 0468dfb-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 800
# trials_done: 200
# converged: True: best 3.22752 after 200 trials, 3.22752 after 134 (0.000 %)
# shipped as gain set track6r by `scripts/tune_study.py ship-cascade` from results/tune22/gains_smc_bl_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: track6r
    attitude:
      c: [6.968036, 6.968036, 6.968036]
      epsilon: [0.1748004, 0.1748004, 0.1748004]
      k: [3.789484, 3.789484, 3.789484]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-18.90589, -14.04438, -16.20505]
      d_upper: [18.90589, 14.04438, 16.20505]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.5308892, 0.3951503, 0.4554787]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: track6r
    position:
      c: [1.276748, 1.276748, 0.3279409]
      epsilon: [0.01156858, 0.01156858, 0.004862067]
      k: [1.16218, 1.16218, 3.09546]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.01372702, -0.03253812, -0.1120905]
      d_upper: [0.01372702, 0.03253812, 0.1120905]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.001294087, 0.002662123, 0.01678869]
    velocity:
      c: [1.874056, 1.874056, 2.648924]
      epsilon: [0.01497033, 0.01497033, 0.1180779]
      k: [4.535016, 4.535016, 6.500475]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-1.148481, -2.722324, -30.12479]
      d_upper: [1.148481, 2.722324, 30.12479]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.3293505, 0.774094, 0.7583006]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
