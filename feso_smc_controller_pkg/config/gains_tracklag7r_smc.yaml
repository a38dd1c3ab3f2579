# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_jerk_realistic-s0
# storage: sqlite:///results/tune22d/gains_smc_realistic.optuna.db
# trial: 341
# cost: 3.4234823109808037
# cost_terms: {"activity": 0.20990141601727888, "att_max": 1.546834638645438, "att_rms": 0.666276123835905, "divergence": 0.0, "limit": 0.0, "pos_max": 0.8473808373628613, "pos_rms": 0.15308929511932048}
# raw_terms: {"activity": 4.198028320345577, "activity_available": true, "att_max": 3.093669277290876, "att_rms": 0.666276123835905, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.04236904186814307, "pos_rms": 0.015308929511932048}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_jerk_realistic.yaml (sha1 0e7ae3d0a8ad)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.5619320737566315, "attitude.c": 0.7957542146153292, "attitude.epsilon": 3.811606307957821, "attitude.k": 1.2234351089104416, "position.bound.h": 0.3745685831324915, "position.bound.v": 0.25384941614095585, "position.c.h": 3.553151856521227, "position.c.v": 2.4550121786750725, "position.epsilon.h": 0.26346891301187586, "position.epsilon.v": 3.448039677179455, "position.k.h": 0.5862642724191232, "position.k.v": 0.6112832353881462, "velocity.bound.h": 1.1362505509610166, "velocity.bound.v": 0.3311209699894826, "velocity.c.h": 0.44538796565414335, "velocity.c.v": 3.472228019189456, "velocity.epsilon.h": 2.8047364660784906, "velocity.epsilon.v": 1.6181341635014665, "velocity.k.h": 1.750083443670974, "velocity.k.v": 0.6478878497029719}
# base_gains: /work/wt22d/feso_smc_controller_pkg/config/gains_tracklag6rj_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 5b0828a
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 400
# converged: True: best 3.42348 after 400 trials, 3.42942 after 267 (0.173 %)
# shipped as gain set tracklag7r by `scripts/tune_study.py ship-cascade` from results/tune22d/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag7r
    attitude:
      c: [12.79957, 12.79957, 12.79957]
      epsilon: [0.03820053, 0.03820053, 0.03820053]
      k: [15.36101, 15.36101, 15.36101]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-1.47676, -1.097021, -1.265795]
      d_upper: [1.47676, 1.097021, 1.265795]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag7r
    position:
      c: [0.7643984, 0.7643984, 3.696514]
      epsilon: [0.000913574, 0.000913574, 0.01825836]
      k: [0.08679004, 0.08679004, 0.6633627]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.004275397, -0.01013428, -0.01275166]
      d_upper: [0.004275397, 0.01013428, 0.01275166]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [3.473689, 3.473689, 20.21689]
      epsilon: [0.1711842, 0.1711842, 0.4303894]
      k: [5.878949, 5.878949, 8.824252]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.4640426, -1.099953, -6.577947]
      d_upper: [0.4640426, 1.099953, 6.577947]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
