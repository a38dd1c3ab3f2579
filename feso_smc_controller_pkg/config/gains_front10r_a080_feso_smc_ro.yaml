# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_feso_smc_ro_realistic.optuna.db
# trial: 156
# cost: 1.7720749399505709
# cost_terms: {"activity": 0.24656381631182012, "att_max": 0.4288499309985021, "att_rms": 0.25211864875896645, "divergence": 0.0, "limit": 0.0, "pos_max": 0.7367210199947292, "pos_rms": 0.10782152388655283}
# raw_terms: {"activity": 1.2328190815591005, "activity_available": true, "att_max": 5.790094711993158, "att_rms": 1.543137436766826, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03683605099973646, "pos_rms": 0.010782152388655283}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 256
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.9859397932394853, "attitude.epsilon": 1.2082373511152527, "attitude.fuzzy": 1.3347189458630657, "attitude.k": 0.3562956704072678, "attitude.observer": 3.720849037726963, "position.c.h": 2.0160828167330416, "position.c.v": 0.34087002559880236, "position.epsilon.h": 2.223550106793886, "position.epsilon.v": 1.0876040687892627, "position.fuzzy.h": 0.6756104101206725, "position.fuzzy.v": 1.2141451705164814, "position.k.h": 0.7983156826880358, "position.k.v": 2.5322188613306094, "position.observer.h": 0.3188228868241318, "position.observer.v": 1.1520017728104421, "velocity.acceleration_filter": 1.5366650925622762, "velocity.c.h": 0.9935559952551926, "velocity.c.v": 0.4736729516303726, "velocity.epsilon.h": 0.9307726160805538, "velocity.epsilon.v": 3.2573509155199942, "velocity.fuzzy.h": 2.294654008612744, "velocity.fuzzy.v": 2.647093238333294, "velocity.k.h": 1.35776216784748, "velocity.k.v": 0.9478831204028257, "velocity.observer.h": 2.7201873506059333, "velocity.observer.v": 0.8108554357632549}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 156 (not the study's best: trial 250, cost 1.69691) of the 256 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 156, position cost 0.844543 (terms pos_rms + pos_max), activity 1.23282 rad/s, training cost 1.77207
# front_level: activity <= 0.8 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.28102 rad/s; the least position cost of the 256 finished, non-diverged trials of the 256 there
# shipped as gain set front10r_a080 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a080_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front10r_a080
    attitude:
      observer_order: reduced
      c: [11.47497, 11.47497, 11.47497]
      epsilon: [0.01112051, 0.01112051, 0.01112051]
      k: [6.058754, 6.058754, 6.058754]
      b0: [1.15, 0.32, 0.65]
      beta1: [16.91369, 16.91369, 16.91369]
      beta2: [6.742808, 9.535771, 9.535771]
      beta3: [3.369606, 5.666979, 5.666979]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.3549171, 0.3549171, 0.3549171]
        delta_beta2_scale: [0.1414912, 0.2000989, 0.2000989]
        delta_beta3_scale: [0.07070783, 0.1189159, 0.1189159]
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
    gain_table: front10r_a080
    position:
      observer_order: reduced
      c: [3.063355, 3.063355, 0.08794157]
      epsilon: [0.1650095, 0.1650095, 0.09396192]
      k: [0.6479951, 0.6479951, 1.632079]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.027996, 1.027996, 11.24723]
      beta2: [0.03522582, 0.03522582, 4.216671]
      beta3: [0.001272359, 0.001272359, 1.666374]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01373043, 0.01373043, 0.1148706]
        delta_beta2_scale: [0.0004704937, 0.0004704937, 0.04306583]
        delta_beta3_scale: [1.699427e-05, 1.699427e-05, 0.01701906]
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
      acceleration_filter_s: 0.009367941
      jerk_feed_forward: true
      c: [2.630371, 2.630371, 1.813173]
      epsilon: [0.2485569, 0.2485569, 0.2021964]
      k: [1.023715, 1.023715, 23.60026]
      b0: [7.21, 9.35, 1.27]
      beta1: [81.39274, 81.39274, 5.841869]
      beta2: [220.8259, 220.8259, 1.137581]
      beta3: [631.5289, 631.5289, 0.2335023]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.2066689, 0.2066689, 2.39127]
        delta_beta2_scale: [0.5607118, 0.5607118, 0.4656491]
        delta_beta3_scale: [1.60355, 1.60355, 0.09558024]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
