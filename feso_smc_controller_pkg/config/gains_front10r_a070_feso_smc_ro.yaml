# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_feso_smc_ro_realistic.optuna.db
# trial: 103
# cost: 1.74913563837459
# cost_terms: {"activity": 0.21418117169405376, "att_max": 0.4230798324478128, "att_rms": 0.23962805324365993, "divergence": 0.0, "limit": 0.0, "pos_max": 0.7567217984381727, "pos_rms": 0.11552478255089119}
# raw_terms: {"activity": 1.0709058584702686, "activity_available": true, "att_max": 5.875143318310461, "att_rms": 1.6546171378889407, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03783608992190862, "pos_rms": 0.01155247825508912}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 256
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.8616911201738597, "attitude.epsilon": 1.2122395451564358, "attitude.fuzzy": 1.062430756134922, "attitude.k": 0.48898964960436186, "attitude.observer": 3.366266631952481, "position.c.h": 1.6409498662584943, "position.c.v": 0.28036596485249754, "position.epsilon.h": 2.0528565027462133, "position.epsilon.v": 0.9693973399234227, "position.fuzzy.h": 0.29007931444547674, "position.fuzzy.v": 1.1131585163690683, "position.k.h": 0.6040330207172143, "position.k.v": 2.294606780035825, "position.observer.h": 0.3047156861344519, "position.observer.v": 1.006310649359217, "velocity.acceleration_filter": 1.54230580251742, "velocity.c.h": 1.1632300955706352, "velocity.c.v": 0.3848089371908013, "velocity.epsilon.h": 1.1033916950796911, "velocity.epsilon.v": 2.9657719377327907, "velocity.fuzzy.h": 2.5442840168211376, "velocity.fuzzy.v": 3.0564232340078723, "velocity.k.h": 1.1712019273096115, "velocity.k.v": 1.2649746723450408, "velocity.observer.h": 1.8565677374095446, "velocity.observer.v": 1.4907553022303606}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 103 (not the study's best: trial 250, cost 1.69691) of the 256 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 103, position cost 0.872247 (terms pos_rms + pos_max), activity 1.07091 rad/s, training cost 1.74914
# front_level: activity <= 0.7 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.12089 rad/s; the least position cost of the 256 finished, non-diverged trials of the 256 there
# shipped as gain set front10r_a070 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a070_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front10r_a070
    attitude:
      observer_order: reduced
      c: [10.02889, 10.02889, 10.02889]
      epsilon: [0.01115735, 0.01115735, 0.01115735]
      k: [8.315196, 8.315196, 8.315196]
      b0: [1.15, 0.32, 0.65]
      beta1: [15.30188, 15.30188, 15.30188]
      beta2: [5.518915, 7.804925, 7.804925]
      beta3: [2.495161, 4.196343, 4.196343]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.2555902, 0.2555902, 0.2555902]
        delta_beta2_scale: [0.09218346, 0.1303672, 0.1303672]
        delta_beta3_scale: [0.04167712, 0.07009225, 0.07009225]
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
    gain_table: front10r_a070
    position:
      observer_order: reduced
      c: [2.493356, 2.493356, 0.07233204]
      epsilon: [0.1523423, 0.1523423, 0.08374963]
      k: [0.4902953, 0.4902953, 1.478932]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9825091, 0.9825091, 9.824815]
      beta2: [0.03217746, 0.03217746, 3.217567]
      beta3: [0.001110825, 0.001110825, 1.110732]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.005634428, 0.005634428, 0.09199712]
        delta_beta2_scale: [0.0001845291, 0.0001845291, 0.03012847]
        delta_beta3_scale: [6.370287e-06, 6.370287e-06, 0.01040061]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      observer_order: reduced
      acceleration_filter_s: 0.009402328
      jerk_feed_forward: true
      c: [3.079571, 3.079571, 1.47301]
      epsilon: [0.2946537, 0.2946537, 0.184097]
      k: [0.8830542, 0.8830542, 31.49516]
      b0: [7.21, 9.35, 1.27]
      beta1: [55.55174, 55.55174, 10.74026]
      beta2: [102.8665, 102.8665, 3.845103]
      beta3: [200.784, 200.784, 1.451042]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1563996, 0.1563996, 5.076166]
        delta_beta2_scale: [0.289609, 0.289609, 1.81731]
        delta_beta3_scale: [0.5652842, 0.5652842, 0.6858057]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
