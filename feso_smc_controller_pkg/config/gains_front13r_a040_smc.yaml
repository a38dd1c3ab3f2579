# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_conv_realistic-s0
# storage: sqlite:///results/tune13/gains_smc_realistic.optuna.db
# trial: 2
# cost: 6.705426580824452
# cost_terms: {"activity": 0.13336340461097182, "att_max": 1.363811040566959, "att_rms": 0.8439293209007214, "divergence": 0.0, "limit": 0.0, "pos_max": 3.9227035089951183, "pos_rms": 0.4416193057506809}
# raw_terms: {"activity": 0.6668170230548589, "activity_available": true, "att_max": 8.803692363128606, "att_rms": 2.829936209017449, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.19613517544975595, "pos_rms": 0.04416193057506809}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_conv_realistic.yaml (sha1 052fa22d3a26)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 500
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.8358347066137586, "attitude.c": 0.8373946514680489, "attitude.epsilon": 1.147623894382354, "attitude.k": 0.268632344543153, "position.bound.h": 2.613976083741844, "position.bound.v": 0.3117760274213383, "position.c.h": 0.36307003755073236, "position.c.v": 1.0383641539322905, "position.epsilon.h": 2.668263548105351, "position.epsilon.v": 0.9841481053593889, "position.k.h": 0.4168960079512868, "position.k.v": 2.2058590235975886, "velocity.bound.h": 1.3991351540333743, "velocity.bound.v": 1.0841530053838366, "velocity.c.h": 0.8018871964133122, "velocity.c.v": 0.6247449691744135, "velocity.epsilon.h": 0.5737995312695167, "velocity.epsilon.v": 0.5238802939686513, "velocity.k.h": 0.440921745835998, "velocity.k.v": 1.3919273036992346}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 05f1e5e-dirty
# search_space_rule: per_axis_filter
# exported: trial 2 (not the study's best: trial 493, cost 1.96664) of the 500 finished trials, written at 2026-12-25 10:05 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 2, position cost 4.36432 (terms pos_rms + pos_max), activity 0.666817 rad/s, training cost 6.70543
# front_level: activity <= 0.4 x the training activity of smc's best trial 493 (2.489 rad/s, study 'smc-realistic-track_lag_judged_active_conv_realistic-s0' in results/tune13/gains_smc_realistic.optuna.db) = 0.995673 rad/s; the least position cost of the 500 finished, non-diverged trials of the 500 there
# shipped as gain set front13r_a040 by `scripts/tune_study.py ship-cascade` from results/front13/gains_front13r_a040_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front13r_a040
    attitude:
      c: [11.97195, 11.97195, 11.97195]
      epsilon: [0.03222919, 0.03222919, 0.03222919]
      k: [3.918895, 3.918895, 3.918895]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.3915009, -0.290829, -0.3355725]
      d_upper: [0.3915009, 0.290829, 0.3355725]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front13r_a040
    position:
      c: [2.173611, 2.173611, 9.464994]
      epsilon: [0.005808329, 0.005808329, 0.003260932]
      k: [0.04581062, 0.04581062, 1.63995]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.001669519, -0.003957382, -0.01623021]
      d_upper: [0.001669519, 0.003957382, 0.01623021]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.343596, 1.343596, 6.49756]
      epsilon: [0.04016557, 0.04016557, 0.9684137]
      k: [1.518665, 1.518665, 6.02099]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.1575794, -0.3735217, -5.893305]
      d_upper: [0.1575794, 0.3735217, 5.893305]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
