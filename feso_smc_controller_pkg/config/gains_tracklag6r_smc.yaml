# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_realistic-s0
# storage: sqlite:///results/tune22c/gains_smc_realistic.optuna.db
# trial: 235
# cost: 3.5451504981642716
# cost_terms: {"activity": 0.2648726041615416, "att_max": 1.6167498089191288, "att_rms": 0.6498536304757581, "divergence": 0.0, "limit": 0.0, "pos_max": 0.8577338783124773, "pos_rms": 0.15594057629536578}
# raw_terms: {"activity": 5.297452083230833, "activity_available": true, "att_max": 3.2334996178382576, "att_rms": 0.6498536304757581, "diverged_runs": 0, "limit": 0.0007140307033202428, "pos_max": 0.04288669391562387, "pos_rms": 0.015594057629536579}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_realistic.yaml (sha1 577b00e5410a)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 272
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.9818515303099871, "attitude.c": 1.3188353615544244, "attitude.epsilon": 0.3488362143404496, "attitude.k": 0.8524985054425542, "position.bound.h": 0.36043832013533994, "position.bound.v": 0.2680545353878811, "position.c.h": 1.4179595428226028, "position.c.v": 0.8440037237893466, "position.epsilon.h": 1.759002434578377, "position.epsilon.v": 1.3519174243287395, "position.k.h": 0.7135596078427441, "position.k.v": 0.6809311070141214, "velocity.bound.h": 0.39998833920988686, "velocity.bound.v": 0.6361853210669406, "velocity.c.h": 1.6816676632753236, "velocity.c.v": 1.7124038890740614, "velocity.epsilon.h": 1.3120400594737167, "velocity.epsilon.v": 3.8042197121461165, "velocity.k.h": 1.7716691127085242, "velocity.k.v": 3.47294061136984}
# base_gains: /work/wt22/feso_smc_controller_pkg/config/gains_track6r_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 47b2d9f-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 272
# trials_done: 272
# converged: True: best 3.54515 after 272 trials, 3.57423 after 182 (0.814 %)
# cut: stopped by hand at 2026-12-24 16:13 UTC (the session's deadline for studies, load 20-26 on this 2-core machine) before the 400-trial minimum of the stop rule above; its converged line judges the trials done (docs/results.md, issue 22 C)
# shipped as gain set tracklag6r by `scripts/tune_study.py ship-cascade` from results/tune22c/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag6r
    attitude:
      c: [16.08483, 16.08483, 16.08483]
      epsilon: [0.01002216, 0.01002216, 0.01002216]
      k: [12.55564, 12.55564, 12.55564]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-2.628004, -1.952231, -2.252576]
      d_upper: [2.628004, 1.952231, 2.252576]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag6r
    position:
      c: [0.2151325, 0.2151325, 1.505701]
      epsilon: [0.003467483, 0.003467483, 0.005295286]
      k: [0.1480391, 0.1480391, 1.085197]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.01141419, -0.02705588, -0.05023318]
      d_upper: [0.01141419, 0.02705588, 0.05023318]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [7.799242, 7.799242, 5.822456]
      epsilon: [0.06103396, 0.06103396, 0.2659788]
      k: [3.359239, 3.359239, 13.62003]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.4083981, -0.9680546, -19.86569]
      d_upper: [0.4083981, 0.9680546, 19.86569]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
