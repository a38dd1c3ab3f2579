# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:////work/wt22f/results/tune22f/gains_smc_realistic.optuna.db
# trial: 241
# cost: 1.8171498092176215
# cost_terms: {"activity": 0.320254854583354, "att_max": 0.48750571551504923, "att_rms": 0.27835599305241576, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6342058104385021, "pos_rms": 0.09682743562830036}
# raw_terms: {"activity": 1.6012742729167697, "activity_available": true, "att_max": 3.5612250884866277, "att_rms": 0.8873920205166054, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.0317102905219251, "pos_rms": 0.009682743562830035}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 272
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.45875310751450843, "attitude.c": 1.3514532430989847, "attitude.epsilon": 0.9583387032229733, "attitude.k": 0.7251848492928108, "position.bound.h": 1.3614347516317329, "position.bound.v": 3.9582442144708705, "position.c.h": 1.0275165404928324, "position.c.v": 3.1284887817040867, "position.epsilon.h": 1.202524152719644, "position.epsilon.v": 0.3986658305954091, "position.k.h": 3.8783133661526734, "position.k.v": 1.1238309561165203, "velocity.bound.h": 0.8513509728624371, "velocity.bound.v": 1.175984582229526, "velocity.c.h": 0.8282269298445625, "velocity.c.v": 0.4936312745572097, "velocity.epsilon.h": 1.4477131060458002, "velocity.epsilon.v": 0.6099241979358206, "velocity.k.h": 0.8233016659167651, "velocity.k.v": 0.7608190231186204}
# base_gains: /tmp/snap22f/feso_smc_controller_pkg/config/gains_tracklag8rm_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: unknown
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 272
# trials_done: 276
# converged: False: best 1.81715 after 276 trials, 1.85124 after 184 (1.842 %)
# shipped as gain set tracklag10r by `scripts/tune_study.py ship-cascade` from results/tune22f/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag10r
    attitude:
      c: [17.82022, 17.82022, 17.82022]
      epsilon: [0.09877032, 0.09877032, 0.09877032]
      k: [11.41619, 11.41619, 11.41619]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.6755626, -0.5018461, -0.5790542]
      d_upper: [0.6755626, 0.5018461, 0.5790542]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag10r
    position:
      c: [2.86905, 2.86905, 11.35986]
      epsilon: [0.001730991, 0.001730991, 0.003272893]
      k: [1.074864, 1.074864, 0.8890936]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.001742063, -0.004129338, -0.09574795]
      d_upper: [0.001742063, 0.004129338, 0.09574795]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      c: [4.808156, 4.808156, 16.49857]
      epsilon: [0.09042202, 0.09042202, 0.3142468]
      k: [1.402449, 1.402449, 6.952965]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.3376733, -0.800411, -6.273893]
      d_upper: [0.3376733, 0.800411, 6.273893]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
