# Gain set tracklag8rm (issue 22 F): tracklag8r with the velocity loop's acceleration measured
# (velocity.acceleration_source: measured; HeliState.acceleration_ground, docs/control.md
# "Acceleration source"), every gain as tracklag8r's. The base of the tracklag10r studies.
# tracklag8r's header follows.
# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_realistic-s0
# storage: sqlite:///results/tune22e/gains_smc_realistic.optuna.db
# trial: 396
# cost: 1.6750474253982526
# cost_terms: {"activity": 0.17657148471340078, "att_max": 0.4562401276141951, "att_rms": 0.2689512657592805, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6600541129715407, "pos_rms": 0.1132304343398355}
# raw_terms: {"activity": 3.531429694268015, "activity_available": true, "att_max": 3.6690644763512994, "att_rms": 0.8628416392930095, "diverged_runs": 0, "limit": 0.00040801754475442445, "pos_max": 0.03300270564857704, "pos_rms": 0.011323043433983548}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_realistic.yaml (sha1 ad2804a0912e)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.9971873711032179, "attitude.c": 1.030188607872717, "attitude.epsilon": 2.697975808768456, "attitude.k": 1.024831385197181, "position.bound.h": 0.29928890407275444, "position.bound.v": 1.8969688100894302, "position.c.h": 3.652831376445246, "position.c.v": 0.9823042660136525, "position.epsilon.h": 1.5756412048427184, "position.epsilon.v": 0.4496359594209888, "position.k.h": 3.193307867650072, "position.k.v": 1.1926016924744165, "velocity.bound.h": 0.8547325684793364, "velocity.bound.v": 0.8110452470270147, "velocity.c.h": 1.6712379665402597, "velocity.c.v": 1.6532147241662403, "velocity.epsilon.h": 0.36486146144960774, "velocity.epsilon.v": 1.1971083363885413, "velocity.k.h": 0.289753266391074, "velocity.k.v": 1.0356446524794418}
# base_gains: /work/wt22e/feso_smc_controller_pkg/config/gains_tracklag7r_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 3e3db5b-dirty
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 412
# converged: True: best 1.67505 after 412 trials, 1.68919 after 275 (0.837 %)
# shipped as gain set tracklag8r by `scripts/tune_study.py ship-cascade` from results/tune22e/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag8r
    attitude:
      c: [13.18597, 13.18597, 13.18597]
      epsilon: [0.1030641, 0.1030641, 0.1030641]
      k: [15.74245, 15.74245, 15.74245]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-1.472606, -1.093935, -1.262235]
      d_upper: [1.472606, 1.093935, 1.262235]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag8r
    position:
      c: [2.792218, 2.792218, 3.631101]
      epsilon: [0.001439465, 0.001439465, 0.008209615]
      k: [0.2771473, 0.2771473, 0.7911275]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.001279579, -0.003033078, -0.0241895]
      d_upper: [0.001279579, 0.003033078, 0.0241895]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      c: [5.805361, 5.805361, 33.42286]
      epsilon: [0.06245852, 0.06245852, 0.5152227]
      k: [1.703445, 1.703445, 9.138789]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.3966323, -0.9401657, -5.335013]
      d_upper: [0.3966323, 0.9401657, 5.335013]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
