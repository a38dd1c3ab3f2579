# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_jerk_realistic-s0
# storage: sqlite:///results/tune22d/gains_feso_smc_ro_realistic.optuna.db
# trial: 395
# cost: 3.6997768675707055
# cost_terms: {"activity": 0.059204670829960906, "att_max": 1.4377484958160196, "att_rms": 0.5977805813694133, "divergence": 0.0, "limit": 0.0, "pos_max": 1.417650886899559, "pos_rms": 0.18739223265575342}
# raw_terms: {"activity": 1.1840934165992183, "activity_available": true, "att_max": 2.875496991632039, "att_rms": 0.5977805813694133, "diverged_runs": 0, "limit": 0.00011900511722004047, "pos_max": 0.07088254434497794, "pos_rms": 0.01873922326557534}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_jerk_realistic.yaml (sha1 0e7ae3d0a8ad)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.0447199285460187, "attitude.epsilon": 1.789905646613177, "attitude.fuzzy": 0.849784131646216, "attitude.k": 1.0735181869037074, "attitude.observer": 0.334049193815563, "position.c.h": 0.42918536049347317, "position.c.v": 1.3488416226179951, "position.epsilon.h": 2.043905170698375, "position.epsilon.v": 1.7210368332288417, "position.fuzzy.h": 3.632731369090136, "position.fuzzy.v": 0.4640055638598991, "position.k.h": 0.8392725290652414, "position.k.v": 1.4883376150591647, "position.observer.h": 0.5619082924671521, "position.observer.v": 1.6445847825496676, "velocity.c.h": 0.6334609821631852, "velocity.c.v": 1.4251365824811741, "velocity.epsilon.h": 1.6674860875810713, "velocity.epsilon.v": 0.4373723801411038, "velocity.fuzzy.h": 0.7280827328438079, "velocity.fuzzy.v": 1.993700511157284, "velocity.k.h": 0.29685155417324416, "velocity.k.v": 2.630642425384518, "velocity.observer.h": 0.624960228764066, "velocity.observer.v": 0.9776769254582046}
# base_gains: /work/wt22d/feso_smc_controller_pkg/config/gains_tracklag6rj_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 5b0828a
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 400
# converged: True: best 3.69978 after 400 trials, 3.71226 after 267 (0.336 %)
# shipped as gain set tracklag7r by `scripts/tune_study.py ship-cascade` from results/tune22d/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag7r
    attitude:
      observer_order: reduced
      c: [25.23909, 25.23909, 25.23909]
      epsilon: [0.03071797, 0.03071797, 0.03071797]
      k: [6.114966, 6.114966, 6.114966]
      b0: [1.15, 0.32, 0.65]
      beta1: [1.377991, 1.377991, 1.377991]
      beta2: [0.04475657, 0.06329535, 0.06329535]
      beta3: [0.00182223, 0.003064614, 0.003064614]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.01511309, 0.01511309, 0.01511309]
        delta_beta2_scale: [0.0004908668, 0.0006941908, 0.0006941908]
        delta_beta3_scale: [1.998527e-05, 3.361107e-05, 3.361107e-05]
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
    gain_table: tracklag7r
    position:
      observer_order: reduced
      c: [0.3871046, 0.3871046, 0.927893]
      epsilon: [0.01869146, 0.01869146, 0.09558145]
      k: [0.2263648, 0.2263648, 0.7853974]
      b0: [2.41, 0.79, 0.92]
      beta1: [2.008278, 2.008278, 3.768311]
      beta2: [0.1344393, 0.1344393, 0.4733389]
      beta3: [0.009486534, 0.009486534, 0.06267237]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1021339, 0.1021339, 0.06046568]
        delta_beta2_scale: [0.006837106, 0.006837106, 0.007595112]
        delta_beta3_scale: [0.0004824514, 0.0004824514, 0.00100563]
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
      acceleration_filter_s: 0.02
      jerk_feed_forward: true
      c: [2.014031, 2.014031, 1.603901]
      epsilon: [0.124472, 0.124472, 0.03489541]
      k: [0.5563197, 0.5563197, 11.89233]
      b0: [7.21, 9.35, 1.27]
      beta1: [8.388085, 8.388085, 7.126066]
      beta2: [2.345332, 2.345332, 1.692693]
      beta3: [0.6912333, 0.6912333, 0.4238239]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01518445, 0.01518445, 0.2971417]
        delta_beta2_scale: [0.004245616, 0.004245616, 0.07058166]
        delta_beta3_scale: [0.001251298, 0.001251298, 0.01767255]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
