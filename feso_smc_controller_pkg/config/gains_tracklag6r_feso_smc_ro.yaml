# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_realistic-s0
# storage: sqlite:///results/tune22c/gains_feso_smc_ro_realistic.optuna.db
# trial: 213
# cost: 4.496184431168817
# cost_terms: {"activity": 0.09262262257164053, "att_max": 1.9083998035978866, "att_rms": 0.8036210590641086, "divergence": 0.0, "limit": 0.0, "pos_max": 1.4961758658542403, "pos_rms": 0.1953650800809401}
# raw_terms: {"activity": 1.8524524514328107, "activity_available": true, "att_max": 3.8167996071957733, "att_rms": 0.8036210590641086, "diverged_runs": 0, "limit": 0.0022015946685707485, "pos_max": 0.074808793292712, "pos_rms": 0.019536508008094013}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_realistic.yaml (sha1 577b00e5410a)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 268
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.7242736990231697, "attitude.epsilon": 1.6732946407824167, "attitude.fuzzy": 0.9575944219553263, "attitude.k": 0.4311341790199933, "attitude.observer": 1.5183728879428582, "position.c.h": 0.8340935089241518, "position.c.v": 3.341559196035434, "position.epsilon.h": 1.1817683775645662, "position.epsilon.v": 1.3916537865313097, "position.fuzzy.h": 2.4701389008839056, "position.fuzzy.v": 1.5522134069887574, "position.k.h": 0.2690807540878037, "position.k.v": 2.7053213612187683, "position.observer.h": 0.807229210973517, "position.observer.v": 0.5974308606707356, "velocity.c.h": 0.7945841256709445, "velocity.c.v": 0.27626868285497136, "velocity.epsilon.h": 0.6111335082014502, "velocity.epsilon.v": 1.3635990936570253, "velocity.fuzzy.h": 1.1686260710530592, "velocity.fuzzy.v": 3.7668459627066517, "velocity.k.h": 1.9132692539485876, "velocity.k.v": 0.8123031003471426, "velocity.observer.h": 2.2531116276341865, "velocity.observer.v": 0.42773089750118853}
# base_gains: /work/wt22/feso_smc_controller_pkg/config/gains_track6r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 47b2d9f-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 268
# trials_done: 268
# converged: False: best 4.49618 after 268 trials, 4.56451 after 179 (1.497 %)
# cut: stopped by hand at 2026-12-24 16:13 UTC (the session's deadline for studies, load 20-26 on this 2-core machine) before the 400-trial minimum of the stop rule above; its converged line judges the trials done (docs/results.md, issue 22 C)
# shipped as gain set tracklag6r by `scripts/tune_study.py ship-cascade` from results/tune22c/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag6r
    attitude:
      observer_order: reduced
      c: [24.15871, 24.15871, 24.15871]
      epsilon: [0.01716178, 0.01716178, 0.01716178]
      k: [5.696192, 5.696192, 5.696192]
      b0: [1.15, 0.32, 0.65]
      beta1: [4.125115, 4.125115, 4.125115]
      beta2: [0.4010846, 0.5672192, 0.5672192]
      beta3: [0.04888458, 0.08221377, 0.08221377]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.05323952, 0.05323952, 0.05323952]
        delta_beta2_scale: [0.005176475, 0.007320645, 0.007320645]
        delta_beta3_scale: [0.0006309138, 0.001061066, 0.001061066]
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
    gain_table: tracklag6r
    position:
      observer_order: reduced
      c: [0.901952, 0.901952, 0.6879184]
      epsilon: [0.009144974, 0.009144974, 0.05553713]
      k: [0.2697155, 0.2697155, 0.5277011]
      b0: [2.41, 0.79, 0.92]
      beta1: [3.574032, 3.574032, 2.291345]
      beta2: [0.4257899, 0.4257899, 0.1750087]
      beta3: [0.05347013, 0.05347013, 0.01408988]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05003469, 0.05003469, 0.07923728]
        delta_beta2_scale: [0.00596085, 0.00596085, 0.006051995]
        delta_beta3_scale: [0.0007485553, 0.0007485553, 0.0004872438]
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
      c: [3.179408, 3.179408, 1.125437]
      epsilon: [0.07464647, 0.07464647, 0.07978421]
      k: [1.874067, 1.874067, 4.520693]
      b0: [7.21, 9.35, 1.27]
      beta1: [13.42179, 13.42179, 7.288774]
      beta2: [6.004813, 6.004813, 1.770873]
      beta3: [2.831832, 2.831832, 0.453523]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.03337074, 0.03337074, 0.1524433]
        delta_beta2_scale: [0.01492984, 0.01492984, 0.03703746]
        delta_beta3_scale: [0.007040815, 0.007040815, 0.009485348]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
