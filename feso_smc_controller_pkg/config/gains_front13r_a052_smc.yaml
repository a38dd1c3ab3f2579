# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_conv_realistic-s0
# storage: sqlite:///results/tune13/gains_smc_realistic.optuna.db
# trial: 23
# cost: 4.987490660370844
# cost_terms: {"activity": 0.25101056165123603, "att_max": 0.9114923213292206, "att_rms": 0.5300112096778327, "divergence": 0.0, "limit": 0.0, "pos_max": 3.023353426874101, "pos_rms": 0.2716231408384538}
# raw_terms: {"activity": 1.2550528082561803, "activity_available": true, "att_max": 8.365959367812577, "att_rms": 2.1778181449251646, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.15116767134370507, "pos_rms": 0.027162314083845382}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_conv_realistic.yaml (sha1 052fa22d3a26)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 500
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.8556973798681744, "attitude.c": 0.6184025759927846, "attitude.epsilon": 0.7692077506289045, "attitude.k": 0.6292923345448267, "position.bound.h": 2.3623955151700358, "position.bound.v": 1.5203400119179018, "position.c.h": 0.584584654901668, "position.c.v": 1.8516566304700075, "position.epsilon.h": 0.772793040917074, "position.epsilon.v": 0.8892235411975459, "position.k.h": 0.9630263355127852, "position.k.v": 1.0200776655073291, "velocity.bound.h": 0.8292648884923707, "velocity.bound.v": 1.7116199262341345, "velocity.c.h": 1.1814834891525243, "velocity.c.v": 1.4616507550071518, "velocity.epsilon.h": 2.0803262253407295, "velocity.epsilon.v": 0.8886235446767708, "velocity.k.h": 0.7703343133304603, "velocity.k.v": 0.5516216602619284}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 05f1e5e-dirty
# search_space_rule: per_axis_filter
# exported: trial 23 (not the study's best: trial 493, cost 1.96664) of the 500 finished trials, written at 2026-12-25 10:05 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 23, position cost 3.29498 (terms pos_rms + pos_max), activity 1.25505 rad/s, training cost 4.98749
# front_level: activity <= 0.52 x the training activity of smc's best trial 493 (2.489 rad/s, study 'smc-realistic-track_lag_judged_active_conv_realistic-s0' in results/tune13/gains_smc_realistic.optuna.db) = 1.29438 rad/s; the least position cost of the 500 finished, non-diverged trials of the 500 there
# shipped as gain set front13r_a052 by `scripts/tune_study.py ship-cascade` from results/front13/gains_front13r_a052_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front13r_a052
    attitude:
      c: [8.841091, 8.841091, 8.841091]
      epsilon: [0.02160198, 0.02160198, 0.02160198]
      k: [9.180318, 9.180318, 9.180318]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.8691996, -0.6456906, -0.7450289]
      d_upper: [0.8691996, 0.6456906, 0.7450289]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front13r_a052
    position:
      c: [3.499765, 3.499765, 16.87839]
      epsilon: [0.001682231, 0.001682231, 0.002946404]
      k: [0.1058221, 0.1058221, 0.7583787]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.001508837, -0.003576506, -0.07914474]
      d_upper: [0.001508837, 0.003576506, 0.07914474]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.979625, 1.979625, 15.20166]
      epsilon: [0.1456214, 0.1456214, 1.642656]
      k: [2.653259, 2.653259, 2.386122]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.09339704, -0.2213856, -9.304128]
      d_upper: [0.09339704, 0.2213856, 9.304128]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
